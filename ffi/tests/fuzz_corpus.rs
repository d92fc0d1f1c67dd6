//! Replays the C-ABI fuzz target's committed inputs (`fuzz/corpus/cabi/`: seeds and what
//! AFL++ kept; `fuzz/regressions/cabi/`: every crash ever found), so that the normal test run
//! checks them without a fuzzer. See `tools/fuzz.sh`.
extern crate transmomo as transmomo_ffi;

mod fuzz_cabi;
#[path = "../../tests/fuzz_targets/replay.rs"]
mod replay;

#[test]
fn cabi_corpus() {
    replay::replay(
        concat!(env!("CARGO_MANIFEST_DIR"), "/../fuzz"),
        "cabi",
        fuzz_cabi::cabi,
    );
}

/// Random inputs beyond the corpus (a fixed seed: the same ones every run).
#[test]
fn cabi_random_inputs() {
    let mut x = 0x2545_f491_4f6c_dd1du64;
    for len in 0..400usize {
        let data: Vec<u8> = (0..len * 7 % 3000)
            .map(|_| {
                x ^= x << 13;
                x ^= x >> 7;
                x ^= x << 17;
                (x >> 24) as u8
            })
            .collect();
        fuzz_cabi::cabi(&data);
    }
}

/// Random inputs that drive a stream group (the target's selector 250 or 251), so that the
/// normal test run reaches those calls too.
#[test]
fn cabi_stream_group_inputs() {
    let mut x = 0x9e37_79b9_7f4a_7c15u64;
    for i in 0..300usize {
        let mut data: Vec<u8> = (0..2000 + i * 13 % 2000)
            .map(|_| {
                x ^= x << 13;
                x ^= x >> 7;
                x ^= x << 17;
                (x >> 24) as u8
            })
            .collect();
        data[0] = 250 + (i % 2) as u8;
        fuzz_cabi::cabi(&data);
    }
}
