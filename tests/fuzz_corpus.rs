//! Replays every committed fuzz input (`fuzz/corpus/TARGET/`: seeds and what AFL++ kept;
//! `fuzz/regressions/TARGET/`: every crash or hang ever found) through the fuzz targets, so
//! the normal test run checks them without a fuzzer. See `tools/fuzz.sh`.
#![cfg(feature = "std")]

mod fuzz_targets;
#[path = "fuzz_targets/replay.rs"]
mod replay;

fn replay(target: &str, f: fn(&[u8])) {
    replay::replay(concat!(env!("CARGO_MANIFEST_DIR"), "/fuzz"), target, f);
}

#[test]
fn safetensors_corpus() {
    replay("safetensors", fuzz_targets::safetensors);
}

#[test]
fn ops_corpus() {
    replay("ops", fuzz_targets::ops);
}

#[test]
fn npy_corpus() {
    replay("npy", fuzz_targets::npy);
}

#[test]
fn json_corpus() {
    replay("json", fuzz_targets::json);
}
