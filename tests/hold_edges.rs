//! Held edges (`Options::hold_edges`) against PyTorch (`tools/gen_fixtures.py --only hold`:
//! the reference pipeline on the held source, cropped) on both fixture architectures, and
//! against their definition built independently in pixel space on the bundled model: the
//! source with its first pose repeated 8 times before it and its last pose 8 times after
//! it, run as usual (the official path, checked against PyTorch in `reference.rs`), and
//! the 8 extra frames cropped from each end. Joints relative to the hip must agree in every
//! frame, and so must the hip's frame-to-frame motion (the cropped run anchors its hip track
//! at the source's first frame, the padded one 8 frames earlier, so the tracks differ by a
//! constant).

#![cfg(feature = "std")]

mod common;

use common::{assert_close, demo_model as demo, models_per_isa, Cases};
use transmomo::pipeline::Options;
use transmomo::Part;

/// Every case of the PyTorch fixture, 2D and 3D, one-shot and onto an encoded target, on
/// every instruction set. The small architecture's motion encoder strides by 4 in all, so
/// it holds 4 frames: the hold follows the model.
#[test]
fn held_edges_match_pytorch() {
    let c = Cases::file("hold_edges_cases");
    let mut checked = 0;
    for name in ["official_f16", "small_f32"] {
        for (label, m) in models_per_isa(name) {
            for key in ["neq", "short", "view"] {
                let k = format!("{name}/{key}");
                let (src, tgt) = (c.get(&format!("{k}_src")), c.get(&format!("{k}_tgt")));
                let opts = Options {
                    reading: common::reading(false, true, 1),
                    ..common::pipeline_options(&c.get(&format!("{k}_opts")))
                };
                let (ts, tt) = (src.len() / 30, tgt.len() / 30);
                let want = c.get(&format!("{k}_out"));
                let out = common::run_pixels(&m, &src, ts, &tgt, &opts);
                assert_close(&out, &want, 1e-2, &format!("{label} {key}: held edges"));
                // Onto an encoded target: the same numbers.
                let (body, info) = common::encoded(&m, &tgt, opts.target_height);
                let mut sws = vec![0f32; m.pipeline().source_workspace_len(ts, &opts).unwrap()];
                let mut out2 = vec![0f32; want.len()];
                m.pipeline()
                    .retarget_pixels_with(&src, ts, &body, &info, &opts, &mut out2, &mut sws)
                    .unwrap();
                assert_eq!(out, out2, "{label} {key}: encoded target");
                if c.has(&format!("{k}_out3d")) {
                    let want3 = c.get(&format!("{k}_out3d"));
                    let mut ws =
                        vec![0f32; m.pipeline().joints3d_workspace_len(ts, tt, &opts).unwrap()];
                    let mut out3 = vec![0f32; want3.len()];
                    m.pipeline()
                        .retarget_joints3d(&src, ts, &tgt, tt, &opts, &mut out3, &mut ws)
                        .unwrap();
                    assert_close(&out3, &want3, 1e-2, &format!("{label} {key}: held, 3D"));
                }
                checked += 1;
            }
        }
    }
    assert_eq!(checked, 6 * transmomo::kernels::Isa::available().count());
}

const HOLD: usize = 8;

/// `(rows, n)` with the first frame repeated `HOLD` times before and the last after.
fn held(x: &[f32], rows: usize, n: usize) -> Vec<f32> {
    let mut y = Vec::with_capacity(rows * (n + 2 * HOLD));
    for r in x.chunks_exact(n).take(rows) {
        y.extend(std::iter::repeat_n(r[0], HOLD));
        y.extend_from_slice(r);
        y.extend(std::iter::repeat_n(r[n - 1], HOLD));
    }
    y
}

/// Frames `HOLD..HOLD + n` of `(rows, n + 2·HOLD)`.
fn cropped(x: &[f32], rows: usize, n: usize) -> Vec<f32> {
    x.chunks_exact(n + 2 * HOLD)
        .take(rows)
        .flat_map(|r| r[HOLD..HOLD + n].to_vec())
        .collect()
}

/// Joints minus the hip, and the hip's motion from frame 0 (`dims` coordinates each).
fn shape_and_track(x: &[f32], dims: usize, n: usize) -> (Vec<f32>, Vec<f32>) {
    let hip = |c: usize, t: usize| x[(8 * dims + c) * n + t];
    let mut rel = Vec::new();
    for j in 0..15 {
        for c in 0..dims {
            rel.extend((0..n).map(|t| x[(j * dims + c) * n + t] - hip(c, t)));
        }
    }
    let track = (0..dims)
        .flat_map(|c| (0..n).map(move |t| hip(c, t) - hip(c, 0)))
        .collect();
    (rel, track)
}

fn compare(got: &[f32], want: &[f32], dims: usize, n: usize, what: &str) {
    let (r, v) = shape_and_track(got, dims, n);
    let (wr, wv) = shape_and_track(want, dims, n);
    // Official units (512 px high): the same network input; f32 rounding of the hip tracks'
    // different anchors only.
    common::assert_close(&r, &wr, 2e-3, &format!("{what}: joints about the hip"));
    common::assert_close(&v, &wv, 2e-3, &format!("{what}: hip track"));
}

#[test]
fn held_edges_are_the_run_of_the_source_held_in_pixels() {
    let m = demo();
    let plain = common::example_options();
    // 61: the held source (77 frames) is mirrored up to 80 for the motion encoder; 64 and 9
    // (shorter than the view encoder takes even when held: mirrored up to 22).
    for ts in [61, 64, 9] {
        let (src, tgt) = common::example_pair(ts);
        let tt = tgt.len() / 30;
        let padded = held(&src, 30, ts);
        for ensemble in [false, true] {
            let base = Options {
                reading: common::reading(ensemble, false, 1),
                ..plain
            };
            let hold = Options {
                reading: common::reading(ensemble, true, 1),
                ..base
            };
            let run = |s: &[f32], n: usize, o: &Options| common::run_pixels(&m, s, n, &tgt, o);
            let what = format!("ts {ts}, ensemble {ensemble}");
            let got = run(&src, ts, &hold);
            let want = cropped(&run(&padded, ts + 2 * HOLD, &base), 30, ts);
            compare(&got, &want, 2, ts, &what);
            // The hip track starts at the source's first hip (plus the network's reading of
            // the first frame's motion, a fraction of a pixel), as the plain run's does; and
            // the holds change the network's reading (not a copy of the plain run).
            let one = run(&src, ts, &base);
            for c in 0..2 {
                let hip0 = (src[(9 * 2 + c) * ts] + src[(12 * 2 + c) * ts]) / 2.0 * 512.0 / 720.0;
                for (name, r) in [("held", &got), ("plain", &one)] {
                    let h = r[(8 * 2 + c) * ts];
                    assert!((h - hip0).abs() < 2.0, "{what}: {name} hip {h} vs {hip0}");
                }
            }
            let apart = got
                .iter()
                .zip(&one)
                .map(|(a, b)| (a - b).abs())
                .fold(0f32, f32::max);
            assert!(apart > 0.05, "{what}: held edges change nothing ({apart})");
            let plan = m.pipeline().plan(ts, tt, &hold).unwrap();
            assert_eq!(plan.source, ts);
            assert!(
                plan.motion >= ts + 2 * HOLD && plan.motion.is_multiple_of(8),
                "{plan:?}"
            );

            // 3D joints: the same crop of the same run.
            let run3 = |s: &[f32], n: usize, o: &Options| {
                let mut ws = vec![0f32; m.pipeline().joints3d_workspace_len(n, tt, o).unwrap()];
                let mut out = vec![0f32; 45 * n];
                m.pipeline()
                    .retarget_joints3d(s, n, &tgt, tt, o, &mut out, &mut ws)
                    .unwrap();
                out
            };
            let want3 = cropped(&run3(&padded, ts + 2 * HOLD, &base), 45, ts);
            compare(
                &run3(&src, ts, &hold),
                &want3,
                3,
                ts,
                &format!("3D, {what}"),
            );
        }
    }
}

#[test]
fn held_edges_onto_given_codes_have_exact_workspaces() {
    let m = demo();
    let ts = 50;
    let (src, tgt) = common::example_pair(ts);
    let base = common::example_options();
    let hold = Options {
        reading: common::reading(false, true, 1),
        ..base
    };
    let (body, info) = common::encoded(&m, &tgt, 1080.0);
    let view = vec![0.5f32; m.arch().code_channels(Part::View)];
    let codes =
        |s: &[f32], n: usize, o: &Options| common::run_codes(&m, s, n, (&body, &view, &info), o);
    let want = cropped(&codes(&held(&src, 30, ts), ts + 2 * HOLD, &base), 30, ts);
    compare(
        &codes(&src, ts, &hold),
        &want,
        2,
        ts,
        "retarget_pixels_codes",
    );

    // The source-side query is exact with the view encoded: one float less is refused, and
    // it grows with the holds.
    let len = m.pipeline().source_workspace_len(ts, &hold).unwrap();
    assert!(len > m.pipeline().source_workspace_len(ts, &base).unwrap());
    let mut out = vec![0f32; 30 * ts];
    let mut ws = vec![0f32; len];
    m.pipeline()
        .retarget_pixels_with(&src, ts, &body, &info, &hold, &mut out, &mut ws)
        .unwrap();
    let r =
        m.pipeline()
            .retarget_pixels_with(&src, ts, &body, &info, &hold, &mut out, &mut ws[1..]);
    assert!(r.is_err());
}
