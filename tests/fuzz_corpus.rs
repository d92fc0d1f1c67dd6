//! Replays every committed fuzz input (`fuzz/corpus/TARGET/`: seeds and what AFL++ kept;
//! `fuzz/regressions/TARGET/`: every crash or hang ever found) through the fuzz targets, so
//! the normal test run checks them without a fuzzer. See `tools/fuzz.sh`.
#![cfg(feature = "std")]

mod fuzz_targets;

fn replay(target: &str, f: fn(&[u8])) {
    let mut n = 0;
    for dir in ["corpus", "regressions"] {
        let d = format!("{}/fuzz/{dir}/{target}", env!("CARGO_MANIFEST_DIR"));
        let Ok(entries) = std::fs::read_dir(&d) else {
            continue;
        };
        let mut files: Vec<_> = entries.filter_map(|e| e.ok()).map(|e| e.path()).collect();
        files.sort();
        for p in files.into_iter().filter(|p| p.is_file()) {
            let data = std::fs::read(&p).unwrap();
            let r = std::panic::catch_unwind(|| f(&data));
            assert!(r.is_ok(), "{target}: {} panics", p.display());
            n += 1;
        }
    }
    assert!(n > 0, "{target}: no corpus");
    eprintln!("{target}: {n} inputs replayed");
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
