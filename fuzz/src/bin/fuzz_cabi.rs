//! AFL++ harness: the C-ABI target of `ffi/tests/fuzz_cabi` (see tools/fuzz.sh).
#[path = "../../../ffi/tests/fuzz_cabi/mod.rs"]
mod fuzz_cabi;

fn main() {
    afl::fuzz!(|data: &[u8]| fuzz_cabi::cabi(data));
}
