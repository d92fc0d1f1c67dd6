//! AFL++ harness: `tests/fuzz_targets`' `safetensors` target (see tools/fuzz.sh).
#[path = "../../../tests/fuzz_targets/mod.rs"]
mod fuzz_targets;

fn main() {
    afl::fuzz!(|data: &[u8]| fuzz_targets::safetensors(data));
}
