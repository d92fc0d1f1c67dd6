//! Replays a fuzz target's committed inputs (`fuzz/corpus/TARGET/`: seeds and what AFL++
//! kept; `fuzz/regressions/TARGET/`: every crash or hang ever found) through it: shared by
//! the core's and the C ABI's corpus tests.

/// Runs `f` on every input of `target` under `fuzz_dir`, failing on a panic; returns how many.
pub fn replay(fuzz_dir: &str, target: &str, f: fn(&[u8])) -> usize {
    let mut n = 0;
    for dir in ["corpus", "regressions"] {
        let d = format!("{fuzz_dir}/{dir}/{target}");
        let Ok(entries) = std::fs::read_dir(&d) else {
            continue;
        };
        let mut files: Vec<_> = entries.filter_map(|e| e.ok()).map(|e| e.path()).collect();
        files.sort();
        for p in files.into_iter().filter(|p| p.is_file()) {
            let data = std::fs::read(&p).unwrap();
            let r = std::panic::catch_unwind(|| f(&data));
            assert!(r.is_ok(), "{target}: {} fails", p.display());
            n += 1;
        }
    }
    assert!(n > 0, "{target}: no corpus");
    eprintln!("{target}: {n} inputs replayed");
    n
}
