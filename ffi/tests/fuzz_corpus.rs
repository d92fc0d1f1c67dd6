//! Replays the C-ABI fuzz target's committed inputs (`fuzz/corpus/cabi/`: seeds and what
//! AFL++ kept; `fuzz/regressions/cabi/`: every crash ever found), so that the normal test run
//! checks them without a fuzzer. See `tools/fuzz.sh`.
extern crate transmomo as transmomo_ffi;

mod fuzz_cabi;

#[test]
fn cabi_corpus() {
    let mut n = 0;
    for dir in ["corpus", "regressions"] {
        let d = format!("{}/../fuzz/{dir}/cabi", env!("CARGO_MANIFEST_DIR"));
        let Ok(entries) = std::fs::read_dir(&d) else {
            continue;
        };
        let mut files: Vec<_> = entries.filter_map(|e| e.ok()).map(|e| e.path()).collect();
        files.sort();
        for p in files.into_iter().filter(|p| p.is_file()) {
            let data = std::fs::read(&p).unwrap();
            let r = std::panic::catch_unwind(|| fuzz_cabi::cabi(&data));
            assert!(r.is_ok(), "cabi: {} fails", p.display());
            n += 1;
        }
    }
    assert!(n > 0, "cabi: no corpus");
    eprintln!("cabi: {n} inputs replayed");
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
