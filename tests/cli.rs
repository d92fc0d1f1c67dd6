//! The `transmomo` tool end to end: fixture cases through `.npy` files, and bad input.
#![cfg(feature = "std")]

mod common;

use common::{assert_close, Cases};
use std::path::{Path, PathBuf};
use std::process::Command;

fn npy(shape: &[usize], data: &[f32]) -> Vec<u8> {
    let dims: Vec<String> = shape.iter().map(|d| d.to_string()).collect();
    let mut h = format!(
        "{{'descr': '<f4', 'fortran_order': False, 'shape': ({}), }}",
        dims.join(", ")
    );
    while (h.len() + 11) % 64 != 0 {
        h.push(' ');
    }
    h.push('\n');
    let mut out = b"\x93NUMPY\x01\x00".to_vec();
    out.extend_from_slice(&(h.len() as u16).to_le_bytes());
    out.extend_from_slice(h.as_bytes());
    data.iter()
        .for_each(|v| out.extend_from_slice(&v.to_le_bytes()));
    out
}

fn read_npy(path: &Path) -> Vec<f32> {
    let b = std::fs::read(path).unwrap();
    let hlen = u16::from_le_bytes([b[8], b[9]]) as usize;
    b[10 + hlen..]
        .chunks_exact(4)
        .map(|c| f32::from_le_bytes([c[0], c[1], c[2], c[3]]))
        .collect()
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("transmomo-cli-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d.join(name)
}

fn model_path(name: &str) -> String {
    format!("{}/fixtures/{name}.safetensors", env!("CARGO_MANIFEST_DIR"))
}

fn run(args: &[&str]) -> (i32, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_transmomo"))
        .args(args)
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn retarget_command_matches_pytorch() {
    let cases = [
        ("eq64", vec![]),
        ("neq_official", vec!["--official-length"]),
        ("neq", vec![]),
        ("units_source", vec!["--units", "source"]),
        ("units_target", vec!["--units", "target"]),
        ("view", vec!["--angles", "0.3,0,2.0"]),
        (
            "view_neq_target",
            vec!["--angles", "-0.2,0.5,-1.0", "--units", "target"],
        ),
    ];
    for name in ["official_f16", "small_f32"] {
        let c = Cases::new(name);
        let model = model_path(name);
        for (key, extra) in &cases {
            let src = c.get(&format!("p_{key}_src"));
            let tgt = c.get(&format!("p_{key}_tgt"));
            let o = c.get(&format!("p_{key}_opts"));
            let (sp, tp, op) = (
                tmp(&format!("{key}_s.npy")),
                tmp(&format!("{key}_t.npy")),
                tmp(&format!("{key}_o.npy")),
            );
            std::fs::write(&sp, npy(&[15, 2, src.len() / 30], &src)).unwrap();
            std::fs::write(&tp, npy(&[15, 2, tgt.len() / 30], &tgt)).unwrap();
            let (ss, tsz) = (format!("999x{}", o[0]), format!("640x{}", o[1]));
            let mut args = vec![
                "retarget",
                "--model",
                &model,
                "--source",
                sp.to_str().unwrap(),
                "--target",
                tp.to_str().unwrap(),
                "--source-size",
                &ss,
                "--target-size",
                &tsz,
                "--out",
                op.to_str().unwrap(),
            ];
            args.extend(extra.iter().copied());
            let (code, err) = run(&args);
            assert_eq!(code, 0, "{name} {key}: {err}");
            assert_close(
                &read_npy(&op),
                &c.get(&format!("p_{key}_out")),
                1e-2,
                &format!("cli {name} {key}"),
            );
        }
    }
}

#[test]
fn bad_input_gets_one_line_and_nonzero_exit() {
    let good: Vec<f32> = (0..30 * 32).map(|i| 100.0 + (i % 97) as f32).collect();
    let g = tmp("good.npy");
    std::fs::write(&g, npy(&[15, 2, 32], &good)).unwrap();
    let mut nan = good.clone();
    nan[17] = f32::NAN;
    let n = tmp("nan.npy");
    std::fs::write(&n, npy(&[15, 2, 32], &nan)).unwrap();
    let w = tmp("wrong.npy");
    std::fs::write(&w, npy(&[14, 2, 32], &good[..14 * 64])).unwrap();
    let trunc = tmp("trunc.npy");
    std::fs::write(&trunc, &npy(&[15, 2, 32], &good)[..300]).unwrap();
    let bad_model = tmp("bad.safetensors");
    let mut m = std::fs::read(model_path("small_f32")).unwrap();
    m.truncate(m.len() / 2);
    std::fs::write(&bad_model, &m).unwrap();
    let i32_file = tmp("i32.npy");
    let mut b = npy(&[15, 2, 32], &good);
    let at = b.windows(3).position(|x| x == b"<f4").unwrap();
    b[at..at + 3].copy_from_slice(b"<i4");
    std::fs::write(&i32_file, &b).unwrap();

    let model = model_path("small_f32");
    let (gs, ns, ws, ts, ms, is) = (
        g.to_str().unwrap(),
        n.to_str().unwrap(),
        w.to_str().unwrap(),
        trunc.to_str().unwrap(),
        bad_model.to_str().unwrap(),
        i32_file.to_str().unwrap(),
    );
    let out = tmp("o.npy");
    let os = out.to_str().unwrap();
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (
            vec!["--model", &model, "--source", ns, "--target", gs],
            "NaN",
        ),
        (
            vec!["--model", &model, "--source", gs, "--target", ws],
            "shape",
        ),
        (
            vec!["--model", &model, "--source", ts, "--target", gs],
            "truncated",
        ),
        (
            vec!["--model", &model, "--source", is, "--target", gs],
            "dtype",
        ),
        (
            vec!["--model", ms, "--source", gs, "--target", gs],
            "safetensors",
        ),
        (
            vec![
                "--model",
                &model,
                "--source",
                "/nonexistent.npy",
                "--target",
                gs,
            ],
            "No such file",
        ),
    ];
    for (args, want) in cases {
        let mut full = vec!["retarget"];
        full.extend(args);
        full.extend([
            "--source-size",
            "640x480",
            "--target-size",
            "640x480",
            "--out",
            os,
        ]);
        let (code, err) = run(&full);
        assert_ne!(code, 0, "{full:?}");
        assert_eq!(err.trim_end().lines().count(), 1, "{full:?}: {err}");
        assert!(err.contains(want), "{full:?}: {err}");
    }
    let (code, err) = run(&[
        "retarget",
        "--model",
        &model,
        "--source",
        gs,
        "--target",
        gs,
        "--source-size",
        "640",
        "--target-size",
        "1x1",
        "--out",
        os,
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("WxH"));
    let (code, _) = run(&["frobnicate"]);
    assert_eq!(code, 2);
    let (code, err) = run(&[
        "retarget",
        "--model",
        &model,
        "--source",
        gs,
        "--target",
        gs,
        "--source-size",
        "640x480",
        "--target-size",
        "640x480",
        "--out",
        os,
    ]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(read_npy(&out).len(), 30 * 32);
}
