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

/// The tool, run through `TRANSMOMO_TEST_RUNNER` when set (`qemu-aarch64` for the
/// cross-built tests under emulation, where the binary cannot be spawned directly).
fn transmomo() -> Command {
    match std::env::var("TRANSMOMO_TEST_RUNNER") {
        Ok(runner) if !runner.is_empty() => {
            let mut c = Command::new(runner);
            c.arg(env!("CARGO_BIN_EXE_transmomo"));
            c
        }
        _ => Command::new(env!("CARGO_BIN_EXE_transmomo")),
    }
}

fn run(args: &[&str]) -> (i32, String) {
    let out = transmomo().args(args).output().unwrap();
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
            // One run: the PyTorch reference is the official single pass.
            args.push("--single");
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

fn run_stdout(args: &[&str]) -> (i32, String, String) {
    let out = transmomo()
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// `retarget` of a source in the bundled source's frame onto one in the bundled target's,
/// in source pixels.
fn example_retarget<'a>(src: &'a str, tgt: &'a str) -> [&'a str; 11] {
    [
        "retarget",
        "--source",
        src,
        "--target",
        tgt,
        "--source-size",
        "1280x720",
        "--target-size",
        "1440x1080",
        "--units",
        "source",
    ]
}

#[test]
fn bundled_model_is_the_default_and_a_preview_is_written() {
    let root = env!("CARGO_MANIFEST_DIR");
    let src = format!("{root}/examples/data/source_1280x720.npy");
    let tgt = format!("{root}/examples/data/target_1440x1080.npy");
    let (a, b, svg) = (tmp("default.npy"), tmp("explicit.npy"), tmp("preview.svg"));
    let turn = tmp("turn.svg");
    let common = example_retarget(&src, &tgt);
    let mut args = common.to_vec();
    args.extend([
        "--out",
        a.to_str().unwrap(),
        "--preview",
        svg.to_str().unwrap(),
        "--turntable",
        turn.to_str().unwrap(),
    ]);
    let (code, err) = run(&args);
    assert_eq!(code, 0, "{err}");
    let demo = format!("{root}/models/demo_f16.safetensors");
    let mut args = common.to_vec();
    args.extend(["--model", &demo, "--out", b.to_str().unwrap()]);
    assert_eq!(run(&args).0, 0);
    let out = read_npy(&a);
    assert_eq!(out.len(), 30 * 96);
    assert!(out.iter().all(|v| v.is_finite()));
    assert_eq!(std::fs::read(&a).unwrap(), std::fs::read(&b).unwrap());

    let turn = std::fs::read_to_string(&turn).unwrap();
    assert_eq!(
        turn.matches("<animate attributeName=\"points\"").count(),
        12
    );
    assert!(turn.contains(">result, view turning once<"));
    let svg = std::fs::read_to_string(&svg).unwrap();
    assert!(svg.starts_with("<svg xmlns=\"http://www.w3.org/2000/svg\""));
    assert!(svg.trim_end().ends_with("</svg>"));
    for title in [">source<", ">target<", ">result<"] {
        assert!(svg.contains(title), "{title}");
    }
    // 6 polylines per figure, each animated through every frame of the longest clip.
    let anims: Vec<&str> = svg
        .split("<animate attributeName=\"points\"")
        .skip(1)
        .collect();
    assert_eq!(anims.len(), 18);
    for a in anims {
        let values = a
            .split("values=\"")
            .nth(1)
            .unwrap()
            .split('"')
            .next()
            .unwrap();
        assert_eq!(values.split(';').count(), 96);
        assert!(values
            .split([';', ' ', ','])
            .all(|v| v.parse::<f64>().is_ok_and(f64::is_finite)));
    }
}

/// The `eval` table on the committed ground-truth set; the identity row is recomputed here
/// from `clean.npy` directly, so the metric itself is checked.
#[test]
fn eval_scores_the_model_and_the_baselines() {
    let (code, out, err) = run_stdout(&["eval", "--set", "fixtures/eval"]);
    assert_eq!(code, 0, "{err}");
    assert!(out.starts_with("240 cases (5 clips x 4 skeletons"), "{out}");
    let row = |name: &str| -> Vec<f64> {
        let line = out
            .lines()
            .find(|l| l.starts_with(&format!("| {name}")))
            .unwrap_or_else(|| panic!("no row {name} in\n{out}"));
        line.split('|')
            .skip(2)
            .filter(|c| !c.trim().is_empty())
            .map(|c| c.trim().parse().unwrap())
            .collect()
    };
    let (model, held, ens, ln, robust, edn, id) = (
        row("TransMoMo, one run (--single)"),
        row("TransMoMo, one run, held edges"),
        row("TransMoMo, 4-run ensemble"),
        row("limb normalisation"),
        row("robust limb normalisation"),
        row("global normalisation"),
        row("identity"),
    );
    for r in [&model, &held, &ens, &ln, &robust, &edn, &id] {
        assert_eq!(r.len(), 6);
        assert!(r.iter().all(|v| v.is_finite() && *v >= 0.0));
    }
    // Limb normalisation fixes the body proportions the identity keeps.
    assert!(ln[1] < id[1] / 2.0, "{ln:?} vs {id:?}");
    // Outlier joints hurt the max-over-frames limb lengths; the robust rule resists them.
    assert!(robust[4] < ln[4], "{robust:?} vs {ln:?}");
    assert!(edn[1] < id[1] * 1.5);
    // The bundled demo model: trained on noisy inputs, its error moves little with the
    // noise (the leg-10 model: 12.56 -> 13.25 px, 5.5 %; limb normalisation's grows 6x), and
    // on the noisy variant it beats limb normalisation's MAE (README table).
    assert!((model[4] - model[1]).abs() < 0.1 * model[1], "{model:?}");
    assert!(model[4] < ln[4], "{model:?} vs {ln:?}");
    // Held edges lower the bundled model's error, clean and noisy, and the ensemble with
    // held edges (retarget's default) lowers it again.
    assert!(
        held[1] < model[1] && held[4] < model[4],
        "{held:?} vs {model:?}"
    );
    assert!(ens[1] < held[1] && ens[4] < held[4], "{ens:?} vs {held:?}");
    // Despiked inputs: lower noisy error, clean within 2 %.
    let despiked = row("TransMoMo, 4 runs, held edges, despiked");
    assert!(despiked[4] < ens[4], "{despiked:?} vs {ens:?}");
    assert!(despiked[1] < 1.02 * ens[1], "{despiked:?} vs {ens:?}");
    // The half-speed reading too: lower again, clean and noisy (these clips' fast motion:
    // 0.93 / 0.98 -> 0.84 / 0.90 % H).
    let two = row("TransMoMo, 4 runs at two speeds, held edges, despiked");
    assert!(
        two[1] < 0.95 * despiked[1] && two[4] < 0.95 * despiked[4],
        "{two:?} vs {despiked:?}"
    );
    // Speeds chosen among three (retarget's default): lower again (the leg-16 model: 0.84 /
    // 0.90 -> 0.81 / 0.87 % H).
    let default = row("TransMoMo, recommended reading, despiked (retarget's default)");
    assert!(
        default[1] < 0.99 * two[1] && default[4] < 0.99 * two[4],
        "{default:?} vs {two:?}"
    );

    // 3D against clean3d.npy: the bundled model's depth carries information. As output (no
    // fit: right-handed, z towards the camera, as documented) its one run beats the flat
    // baselines that know no depth, in depth error and MPJPE, and the depth correlates.
    let (_, tail) = out.split_once("\n3D: ").expect("a 3D table");
    let row3d = |name: &str| -> Vec<f64> {
        let line = tail
            .lines()
            .find(|l| l.starts_with(&format!("| {name}")))
            .unwrap_or_else(|| panic!("no 3D row {name} in\n{tail}"));
        line.split('|')
            .skip(2)
            .filter(|c| !c.trim().is_empty() && !c.contains('/'))
            .map(|c| c.trim().parse().unwrap())
            .collect()
    };
    let (one3, flat_own, flat_true) = (
        row3d("TransMoMo, one run (--single)"),
        row3d("flat: the one run's 2D"),
        row3d("flat: the true 2D"),
    );
    assert_eq!(one3.len(), 6, "{one3:?}");
    assert!(
        one3[1] < flat_true[1] && one3[0] < flat_own[0],
        "{one3:?} vs {flat_own:?}, {flat_true:?}"
    );
    assert!(one3[2] > 0.3, "{one3:?}");
    // Turned to a side view, its projection beats the flat skeleton's.
    assert!(one3[5] < flat_own[5], "{one3:?} vs {flat_own:?}");

    // The identity's clean MAE / MSE by hand: source = clip A on P, truth = clip A on Q.
    let b = std::fs::read(format!(
        "{}/fixtures/eval/clean.npy",
        env!("CARGO_MANIFEST_DIR")
    ))
    .unwrap();
    let hlen = u16::from_le_bytes([b[8], b[9]]) as usize;
    let x: Vec<f64> = b[10 + hlen..]
        .chunks_exact(4)
        .map(|c| f64::from(f32::from_le_bytes([c[0], c[1], c[2], c[3]])))
        .collect();
    let (clips, skels, t) = (5, 4, 64);
    assert_eq!(x.len(), clips * skels * 30 * t);
    let at = |a: usize, s: usize, j: usize, c: usize, f: usize| {
        x[(((a * skels + s) * 15 + j) * 2 + c) * t + f]
    };
    let (mut sq, mut abs, mut n) = (0.0, 0.0, 0.0);
    for a in 0..clips {
        for p in 0..skels {
            for q in (0..skels).filter(|&q| q != p) {
                for j in 0..15 {
                    for c in 0..2 {
                        for f in 0..t {
                            let d = (at(a, p, j, c, f) - at(a, p, 8, c, f))
                                - (at(a, q, j, c, f) - at(a, q, 8, c, f));
                            // Each (A, P, Q) appears once per B != A: 4 times, same error.
                            sq += 4.0 * d * d;
                            abs += 4.0 * d.abs();
                            n += 4.0;
                        }
                    }
                }
            }
        }
    }
    assert!(
        (id[0] - sq / n).abs() < 0.051 + 1e-6 * id[0],
        "{id:?} vs {}",
        sq / n
    );
    assert!((id[1] - abs / n).abs() < 0.0051, "{id:?} vs {}", abs / n);
    assert!((id[2] - 100.0 * abs / n / 1080.0).abs() < 0.0051);
}

/// `--despike`: a detector-like jump of the source's right wrist is found and filled (the
/// default), so the result stays near the one from the clean source; `--despike 0` and
/// `--single` keep the jump; bad thresholds are usage errors.
#[test]
fn despike_fills_a_jumping_joint() {
    let root = env!("CARGO_MANIFEST_DIR");
    let clean = common::example_npy("source_1280x720.npy");
    let t = clean.len() / 30;
    let mut jump = clean.clone();
    for f in 40..43 {
        jump[2 * 4 * t + f] += 150.0; // right wrist x, 3 frames
        jump[(2 * 4 + 1) * t + f] -= 100.0;
    }
    let (cp, jp) = (tmp("despike_clean.npy"), tmp("despike_jump.npy"));
    std::fs::write(&cp, npy(&[15, 2, t], &clean)).unwrap();
    std::fs::write(&jp, npy(&[15, 2, t], &jump)).unwrap();
    let tgt = format!("{root}/examples/data/target_1440x1080.npy");
    let go = |src: &Path, name: &str, extra: &[&str]| -> (i32, String, Vec<f32>) {
        let out = tmp(name);
        let mut args = example_retarget(src.to_str().unwrap(), &tgt).to_vec();
        args.extend(["--out", out.to_str().unwrap()]);
        args.extend(extra);
        let (code, err) = run(&args);
        let o = if code == 0 { read_npy(&out) } else { vec![] };
        (code, err, o)
    };
    let dist = |a: &[f32], b: &[f32]| {
        a.iter()
            .zip(b)
            .map(|(x, y)| (x - y).abs())
            .fold(0f32, f32::max)
    };
    let (code, err, base) = go(&cp, "despike_base.npy", &[]);
    assert_eq!(code, 0, "{err}");
    assert!(
        !err.contains("outlier"),
        "nothing to find in the clean source: {err}"
    );
    let (code, err, fixed) = go(&jp, "despike_fixed.npy", &[]);
    assert_eq!(code, 0, "{err}");
    assert!(err.contains("3 outlier joint-frames filled"), "{err}");
    let (code, _, kept) = go(&jp, "despike_off.npy", &["--despike", "0"]);
    assert_eq!(code, 0);
    assert!(
        dist(&fixed, &base) < 0.25 * dist(&kept, &base),
        "despiked {} px from the clean result, kept {} px",
        dist(&fixed, &base),
        dist(&kept, &base)
    );
    let (code, err, single) = go(&jp, "despike_single.npy", &["--single"]);
    assert_eq!(code, 0);
    assert!(
        !err.contains("outlier"),
        "--single runs the inputs as given: {err}"
    );
    let (_, _, single_on) = go(
        &jp,
        "despike_single_on.npy",
        &["--single", "--despike", "0.12"],
    );
    assert_ne!(single, single_on);
    // The real MediaPipe track: the detector flips the walker's upper body for 5 frames.
    let real = format!("{root}/fixtures/detector/real/mediapipe33.npy");
    let conv = tmp("despike_real.npy");
    let convert = |extra: &[&str]| {
        let mut args = vec![
            "convert",
            "--source",
            &real,
            "--source-format",
            "mediapipe33",
            "--range",
            "8:170",
            "--source-size",
            "1768x994",
            "--out",
            conv.to_str().unwrap(),
        ];
        args.extend(extra);
        run(&args)
    };
    let (code, err) = convert(&[]);
    assert_eq!(code, 0, "{err}");
    assert!(
        err.contains("upper body's left and right swapped back in 5 frames"),
        "{err}"
    );
    let (code, err) = convert(&["--despike", "0"]);
    assert_eq!(code, 0, "{err}");
    assert!(err.contains("despiked: off"), "{err}");
    for bad in ["-0.1", "1.5", "nan", "x"] {
        let (code, err, _) = go(&jp, "despike_bad.npy", &["--despike", bad]);
        assert_eq!(code, 2, "--despike {bad}");
        assert!(err.contains("--despike expects"), "{err}");
    }
}

#[test]
fn eval_bad_set_is_an_error() {
    let (code, _, err) = run_stdout(&["eval", "--set", "no/such/dir"]);
    assert_eq!(code, 1);
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.contains("no/such/dir/frame.txt"), "{err}");
    // A 3-D array where a 5-D render set belongs.
    let d = tmp("badset");
    std::fs::create_dir_all(&d).unwrap();
    std::fs::write(d.join("frame.txt"), "100x100\n").unwrap();
    std::fs::write(d.join("clean.npy"), npy(&[15, 2, 4], &[0.0; 120])).unwrap();
    std::fs::write(d.join("noisy.npy"), npy(&[15, 2, 4], &[0.0; 120])).unwrap();
    let (code, _, err) = run_stdout(&["eval", "--set", d.to_str().unwrap()]);
    assert_eq!(code, 1);
    assert!(err.contains("expected shape (clips >= 2"), "{err}");
}

/// Every detector format of `--source-format`, read from the fixtures of
/// tools/gen_detector_fixtures.py (lost joints, an empty frame, a second person, OpenPose
/// files whose names sort apart from their numbers): the cleaned track equals the Python
/// reference's.
#[test]
fn detector_formats_read_clean_and_agree_with_the_reference() {
    let dir = format!("{}/fixtures/detector", env!("CARGO_MANIFEST_DIR"));
    let want = read_npy(Path::new(&format!("{dir}/expected.npy")));
    for (file, format, size) in [
        ("body15.npy", "body15", None),
        ("coco17.npy", "coco17", None),
        ("coco17.json", "coco17", None),
        ("coco18.npy", "openpose-coco18", None),
        ("body25b.npy", "openpose-body25b", None),
        ("halpe26.npy", "halpe26", None),
        ("mediapipe33.npy", "mediapipe33", Some("1280x720")),
        ("openpose", "openpose", None),
    ] {
        let out = tmp(&format!("det-{file}.npy"));
        let src = format!("{dir}/{file}");
        let mut args = vec![
            "convert",
            "--source",
            &src,
            "--source-format",
            format,
            "--out",
            out.to_str().unwrap(),
        ];
        if let Some(s) = size {
            args.extend(["--source-size", s]);
        }
        let (code, err) = run(&args);
        assert_eq!(code, 0, "{file}: {err}");
        assert!(
            err.contains("48 frames") && err.contains("1 without a person"),
            "{file}: {err}"
        );
        assert_close(&read_npy(&out), &want, 1e-3, file);
    }
    // The same track retargets from its detector form as from the clean array.
    let out = tmp("det-retarget.npy");
    let (code, err) = run(&[
        "retarget",
        "--source",
        &format!("{dir}/openpose"),
        "--source-format",
        "openpose",
        "--quiet",
        "--target",
        &format!(
            "{}/examples/data/target_1440x1080.npy",
            env!("CARGO_MANIFEST_DIR")
        ),
        "--source-size",
        "1280x720",
        "--target-size",
        "1440x1080",
        "--units",
        "source",
        "--smooth",
        "2",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(
        !err.contains("without a person"),
        "--quiet prints no summary: {err}"
    );
    assert!(read_npy(&out).iter().all(|v| v.is_finite()));
    // OpenPose JSON out, read back in.
    let jdir = tmp("det-json-out");
    let (code, err) = run(&[
        "convert",
        "--source",
        &format!("{dir}/coco17.npy"),
        "--source-format",
        "coco17",
        "--out",
        jdir.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let back = tmp("det-json-back.npy");
    let (code, err) = run(&[
        "convert",
        "--source",
        jdir.to_str().unwrap(),
        "--source-format",
        "openpose",
        "--out",
        back.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    assert_close(
        &read_npy(&back),
        &want,
        1e-3,
        "OpenPose JSON written and read back",
    );
}

#[test]
fn bad_detector_input_gets_one_line_and_exit_1() {
    let dir = format!("{}/fixtures/detector", env!("CARGO_MANIFEST_DIR"));
    let out = tmp("det-bad.npy");
    let o = out.to_str().unwrap();
    let bad_json = tmp("det-bad.json");
    std::fs::write(&bad_json, "[{\"image_id\": 1, \"keypoints\": [1, 2,").unwrap();
    let empty_dir = tmp("det-empty-dir");
    std::fs::create_dir_all(&empty_dir).unwrap();
    std::fs::write(empty_dir.join("f_1_keypoints.json"), "{\"people\": []}").unwrap();
    let coco = format!("{dir}/coco17.npy");
    let mp = format!("{dir}/mediapipe33.npy");
    // A wrist the detector never finds.
    let mut b15 = read_npy(Path::new(&format!("{dir}/body15.npy")));
    for t in 0..48 {
        b15[(t * 15 + 7) * 3 + 2] = 0.0;
    }
    let no_wrist = tmp("det-no-wrist.npy");
    std::fs::write(&no_wrist, npy(&[48, 15, 3], &b15)).unwrap();
    for (args, needle) in [
        (
            vec![
                "--source",
                &coco,
                "--source-format",
                "mediapipe33",
                "--source-size",
                "9x9",
            ],
            "keypoints per person",
        ),
        (
            vec!["--source", &mp, "--source-format", "mediapipe33"],
            "image size",
        ),
        (
            vec![
                "--source",
                bad_json.to_str().unwrap(),
                "--source-format",
                "coco17",
            ],
            "det-bad.json",
        ),
        (
            vec![
                "--source",
                empty_dir.to_str().unwrap(),
                "--source-format",
                "openpose",
            ],
            "no person in any frame",
        ),
        (
            vec![
                "--source",
                &coco,
                "--source-format",
                "coco17",
                "--min-confidence",
                "1.0",
            ],
            "no person",
        ),
        (
            vec![
                "--source",
                no_wrist.to_str().unwrap(),
                "--source-format",
                "body15",
            ],
            "LWrist",
        ),
    ] {
        let mut a = vec!["convert"];
        a.extend(args.iter().copied());
        a.extend(["--out", o]);
        let (code, err) = run(&a);
        assert_eq!(code, 1, "{a:?}: {err}");
        assert!(err.contains(needle), "{a:?}: {err}");
        assert_eq!(err.trim().lines().count(), 1, "{a:?}: one line: {err}");
    }
    let (code, err) = run(&[
        "convert",
        "--source",
        &coco,
        "--source-format",
        "coco99",
        "--out",
        o,
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("coco17"), "{err}");
}

/// Real MediaPipe output of a real video (tools/detect_video.py): the three readers agree
/// on the frames the fixture holds in all three forms (the COCO and OpenPose versions were
/// mapped from the landmarks by the script's own tables), and the whole track is usable.
#[test]
fn real_detector_output_reads_the_same_in_every_format() {
    let dir = format!("{}/fixtures/detector/real", env!("CARGO_MANIFEST_DIR"));
    let conv = |src: &str, format: &str, extra: &[&str], name: &str| {
        let out = tmp(name);
        let s = format!("{dir}/{src}");
        let mut a = vec![
            "convert",
            "--source",
            &s,
            "--source-format",
            format,
            "--quiet",
        ];
        a.extend_from_slice(extra);
        a.extend(["--out", out.to_str().unwrap()]);
        let (code, err) = run(&a);
        assert_eq!(code, 0, "{src}: {err}");
        read_npy(&out)
    };
    let size = ["--source-size", "1768x994"];
    let range = ["--source-size", "1768x994", "--range", "8:56"];
    let mp = conv("mediapipe33.npy", "mediapipe33", &range, "real-mp.npy");
    let op = conv("openpose", "openpose", &["--range", "8:56"], "real-op.npy");
    let cj = conv("coco17.json", "coco17", &["--range", "8:56"], "real-cj.npy");
    assert_close(&op, &mp, 0.05, "OpenPose reader vs MediaPipe reader");
    assert_close(&cj, &mp, 0.05, "COCO-17 reader vs MediaPipe reader");
    let all = conv("mediapipe33.npy", "mediapipe33", &size, "real-all.npy");
    assert_eq!(all.len(), 30 * 230);
    assert!(all.iter().all(|v| v.is_finite()));
}

#[test]
fn grid_draws_the_latent_interpolation() {
    let out = tmp("grid.svg");
    let root = env!("CARGO_MANIFEST_DIR");
    let (code, err) = run(&[
        "grid",
        "--source",
        &format!("{root}/examples/data/source_1280x720.npy"),
        "--target",
        &format!("{root}/examples/data/target_1440x1080.npy"),
        "--source-size",
        "1280x720",
        "--target-size",
        "1440x1080",
        "--steps",
        "3",
        "--preview",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let svg = std::fs::read_to_string(&out).unwrap();
    for t in [
        "body 0.00",
        "body 0.50",
        "body 1.00",
        "view 0.00",
        "view 1.00",
    ] {
        assert!(svg.contains(t), "{t} missing");
    }
    let (code, _) = run(&[
        "grid",
        "--source",
        "x.npy",
        "--target",
        "y.npy",
        "--source-size",
        "9x9",
        "--target-size",
        "9x9",
        "--steps",
        "1",
        "--preview",
        out.to_str().unwrap(),
    ]);
    assert_ne!(code, 0);
}

/// `--out3d` and `--bvh`: the 3D joints match the PyTorch fixture, their x and −y are the 2D
/// output, `transmomo bvh` converts the npy, and bad combinations are usage errors.
#[test]
fn three_d_outputs() {
    let c = Cases::new("official_f16");
    let (src, tgt) = (tmp("s3.npy"), tmp("t3.npy"));
    std::fs::write(&src, npy(&[15, 2, 64], &c.get("p_eq64_src"))).unwrap();
    std::fs::write(&tgt, npy(&[15, 2, 64], &c.get("p_eq64_tgt"))).unwrap();
    let (o2, o3, bvh, bvh2) = (tmp("o2.npy"), tmp("o3.npy"), tmp("o.bvh"), tmp("o2.bvh"));
    let m = model_path("official_f16");
    let base = [
        "retarget",
        "--model",
        &m,
        "--source",
        src.to_str().unwrap(),
        "--target",
        tgt.to_str().unwrap(),
        "--source-size",
        "1280x720",
        "--target-size",
        "1440x1080",
        "--single",
    ];
    let mut args = base.to_vec();
    args.extend([
        "--out",
        o2.to_str().unwrap(),
        "--out3d",
        o3.to_str().unwrap(),
    ]);
    args.extend(["--bvh", bvh.to_str().unwrap(), "--fps", "25"]);
    let (code, err) = run(&args);
    assert_eq!(code, 0, "{err}");
    let (j3, j2) = (read_npy(&o3), read_npy(&o2));
    assert_close(&j3, &c.get("p_eq64_out3d"), 1e-2, "cli joints3d");
    for j in 0..15 {
        for t in 0..64 {
            assert!((j3[(j * 3) * 64 + t] - j2[(j * 2) * 64 + t]).abs() < 1e-3);
            assert!((j3[(j * 3 + 1) * 64 + t] + j2[(j * 2 + 1) * 64 + t]).abs() < 1e-3);
        }
    }
    let text = std::fs::read_to_string(&bvh).unwrap();
    assert!(text.starts_with("HIERARCHY\nROOT MidHip"));
    assert!(text.contains("Frames: 64\nFrame Time: 0.04000000"));
    let (code, err) = run(&[
        "bvh",
        "--source",
        o3.to_str().unwrap(),
        "--out",
        bvh2.to_str().unwrap(),
        "--fps",
        "25",
    ]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(
        std::fs::read_to_string(&bvh2).unwrap(),
        text,
        "bvh command = retarget --bvh"
    );
    // Metres: floor at 0, first mid-hip at the origin in x and z.
    let o3m = tmp("o3m.npy");
    let mut args = base.to_vec();
    args.extend(["--out3d", o3m.to_str().unwrap(), "--metres", "1.8"]);
    let (code, err) = run(&args);
    assert_eq!(code, 0, "{err}");
    let jm = read_npy(&o3m);
    assert!(jm[(8 * 3) * 64].abs() < 1e-5 && jm[(8 * 3 + 2) * 64].abs() < 1e-5);
    let floor = (0..64)
        .map(|t| jm[(11 * 3 + 1) * 64 + t].min(jm[(14 * 3 + 1) * 64 + t]))
        .fold(f32::MAX, f32::min);
    assert!(floor.abs() < 1e-5, "floor {floor}");
    for bad in [
        vec!["--out3d", "x.npy", "--angles", "0,0,1"],
        vec!["--out", "x.npy", "--metres", "1.8"],
        vec!["--out3d", "x.npy", "--metres", "-1"],
        vec!["--bvh", "x.bvh", "--fps", "0"],
    ] {
        let mut args = base.to_vec();
        args.extend(bad.iter());
        let (code, err) = run(&args);
        assert_eq!(code, 2, "{bad:?}: {err}");
    }
    let (code, _) = run(&[
        "bvh",
        "--source",
        o2.to_str().unwrap(),
        "--out",
        bvh2.to_str().unwrap(),
    ]);
    assert_eq!(code, 1, "a (15, 2, T) file is not 3D joints");
}

/// The README's two commands write `out.npy`, `preview.svg`, `real.npy` and `real.svg` at the
/// repository's root (and `--turntable turn.svg`): git ignores them, so a newcomer's first
/// run leaves the checkout clean.
#[test]
fn the_readmes_outputs_are_git_ignored() {
    let root = env!("CARGO_MANIFEST_DIR");
    if !std::path::Path::new(&format!("{root}/.git")).exists() {
        eprintln!("not a git checkout: skipped");
        return;
    }
    let files = ["out.npy", "preview.svg", "real.npy", "real.svg", "turn.svg"];
    let out = Command::new("git")
        .args(["-C", root, "check-ignore"])
        .args(files)
        .output();
    let Ok(out) = out else {
        eprintln!("no git: skipped");
        return;
    };
    let ignored = String::from_utf8_lossy(&out.stdout);
    for f in files {
        assert!(
            ignored.lines().any(|l| l == f),
            "{f} is not git-ignored: {ignored}"
        );
    }
}

/// The bundled pair as a BVH an engine can use: a T-pose rest (hips, neck and shoulders
/// straight across and up), and the joints on average within 5 % of the stature of the
/// network's 3D joints (the printed figure; its maximum is the network's bone-length change).
#[test]
fn bundled_pair_bvh_is_a_t_pose_that_fits() {
    let (o, bvh) = (tmp("bvh-pair.npy"), tmp("bvh-pair.bvh"));
    let mut args = example_retarget(
        "examples/data/source_1280x720.npy",
        "examples/data/target_1440x1080.npy",
    )
    .to_vec();
    args.extend(["--out", o.to_str().unwrap(), "--bvh", bvh.to_str().unwrap()]);
    args.extend(["--metres", "1.75", "--single"]);
    let (code, err) = run(&args);
    assert_eq!(code, 0, "{err}");
    let line = err
        .lines()
        .find(|l| l.contains("on average"))
        .expect("a fit line");
    let pct: Vec<f64> = line
        .split('(')
        .nth(1)
        .unwrap()
        .split('%')
        .take(2)
        .map(|s| s.trim_start_matches(" /").trim().parse().unwrap())
        .collect();
    assert!(pct[1] <= 5.0 && pct[1] <= pct[0], "{line}");
    let text = std::fs::read_to_string(&bvh).unwrap();
    let offset = |joint: &str| -> Vec<f64> {
        let at = text.find(&format!("JOINT {joint}\n")).unwrap();
        let l = text[at..].lines().nth(2).unwrap().trim();
        l.split_whitespace()
            .skip(1)
            .map(|v| v.parse().unwrap())
            .collect()
    };
    for j in ["RHip", "LHip", "RShoulder", "LShoulder"] {
        let o = offset(j);
        assert!(o[0].abs() > 0.0 && o[1] == 0.0 && o[2] == 0.0, "{j}: {o:?}");
    }
    let neck = offset("Neck");
    assert!(
        neck[0] == 0.0 && neck[1] > 0.2 && neck[2] == 0.0,
        "Neck: {neck:?}"
    );
}
