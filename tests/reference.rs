//! Every numerical path against the PyTorch fixtures of `tools/gen_fixtures.py`.
//!
//! Tolerances: network outputs (learning space, values of order 1) 1e-4 absolute; world and
//! projected joints (hundreds of units, f64 arithmetic on f32 inputs) 1e-3; pixel results of
//! the full pipeline 1e-2 px (the bar); preprocessing 1e-5.

mod common;

use common::{assert_close, model, models_per_isa, pipeline_options as options, Cases, MODELS};
use transmomo::{geometry, skeleton, Part};

const NET_TOL: f32 = 1e-4;

#[test]
fn encoders_match_pytorch() {
    for name in MODELS {
        let c = Cases::new(name);
        for (label, m) in models_per_isa(name) {
            let name = label.as_str();
            let x = c.get("x");
            let (b, t) = (3, 64);
            let lm = m.arch().code_len(Part::Motion, t).unwrap();
            let mut out = vec![0.0; b * m.arch().code_channels(Part::Motion) * lm];
            let mut ws = vec![0.0; m.encode_workspace_len(Part::Motion, t).unwrap()];
            m.encode_motion(&x, b, t, &mut out, &mut ws).unwrap();
            assert_close(&out, &c.get("motion"), NET_TOL, &format!("{name} motion"));
            for (part, key) in [(Part::Body, "body"), (Part::View, "view")] {
                let ch = m.arch().code_channels(part);
                let len = m.arch().code_len(part, t).unwrap();
                let mut code = vec![0.0; b * ch];
                let mut seq = vec![0.0; b * ch * len];
                let mut ws = vec![0.0; m.encode_workspace_len(part, t).unwrap()];
                m.encode_pooled(part, &x, b, t, &mut code, &mut seq, &mut ws)
                    .unwrap();
                assert_close(
                    &seq,
                    &c.get(&format!("{key}_seq")),
                    NET_TOL,
                    &format!("{name} {key} seq"),
                );
                assert_close(
                    &code,
                    &c.get(&format!("{key}_code")),
                    NET_TOL,
                    &format!("{name} {key} code"),
                );
            }
        }
    }
}

#[test]
fn decoder_and_cross_operations_match_pytorch() {
    for name in MODELS {
        let c = Cases::new(name);
        for (label, m) in models_per_isa(name) {
            let name = label.as_str();
            let (b, t) = (3, 64);
            let (x, xb, xc) = (c.get("x"), c.get("x_body"), c.get("x_view"));
            // decode(motion, body rolled by 1, view rolled by 2) over the batch
            let (cb, cv) = (
                m.arch().code_channels(Part::Body),
                m.arch().code_channels(Part::View),
            );
            let body = c.get("body_code");
            let view = c.get("view_code");
            let roll = |v: &[f32], ch: usize, k: usize| -> Vec<f32> {
                (0..b)
                    .flat_map(|i| v[((i + b - k) % b) * ch..][..ch].to_vec())
                    .collect()
            };
            let lm = m.arch().code_len(Part::Motion, t).unwrap();
            let mut out = vec![0.0; b * 45 * t];
            let mut ws = vec![0.0; m.decode_workspace_len(lm).unwrap()];
            m.decode(
                &c.get("motion"),
                &roll(&body, cb, 1),
                &roll(&view, cv, 2),
                b,
                lm,
                &mut out,
                &mut ws,
            )
            .unwrap();
            assert_close(&out, &c.get("decode"), NET_TOL, &format!("{name} decode"));

            let mut ws = vec![0.0; m.cross_workspace_len(64, 40, 56).unwrap()];
            m.cross3d(&x, &xb, &xc, b, [64, 40, 56], &mut out, &mut ws)
                .unwrap();
            assert_close(&out, &c.get("cross3d"), NET_TOL, &format!("{name} cross3d"));

            let mut ws = vec![0.0; m.cross_workspace_len(64, 64, 64).unwrap()];
            m.reconstruct3d(&x, b, t, &mut out, &mut ws).unwrap();
            assert_close(
                &out,
                &c.get("reconstruct3d"),
                NET_TOL,
                &format!("{name} reconstruct3d"),
            );

            let mut out2 = vec![0.0; b * 30 * t];
            let mut ws = vec![0.0; m.retarget_workspace_len(64, 40).unwrap()];
            m.retarget(&x, &xb, b, 64, 40, &mut out2, &mut ws).unwrap();
            assert_close(
                &out2,
                &c.get("retarget"),
                NET_TOL,
                &format!("{name} retarget"),
            );
        }
    }
}

#[test]
fn world_space_and_novel_views_match_pytorch() {
    for name in ["official_f16", "small_f32"] {
        let c = Cases::new(name);
        for (label, m) in models_per_isa(name) {
            let name = label.as_str();
            let t = 64;
            let rec = c.get("reconstruct3d");
            let world = c.get("world");
            let a = c.get("angles");
            let angles = [f64::from(a[0]), f64::from(a[1]), f64::from(a[2])];
            let (proj, rot) = (c.get("projected"), c.get("rotated"));
            // A batch of exactly three: each sequence gets its own basis (no batch-axis cross).
            for i in 0..3 {
                let mut w = vec![0.0; 45 * t];
                skeleton::postprocess(
                    &rec[i * 45 * t..][..45 * t],
                    3,
                    t,
                    [0.0; 3],
                    1.0,
                    m.stats(),
                    &mut w,
                )
                .unwrap();
                let wi = &world[i * 45 * t..][..45 * t];
                assert_close(&w, wi, 1e-3, &format!("{name} world {i}"));
                let mut p = vec![0.0; 30 * t];
                geometry::rotate_and_project(wi, t, angles, true, &mut p).unwrap();
                assert_close(
                    &p,
                    &proj[i * 30 * t..][..30 * t],
                    1e-3,
                    &format!("{name} projected {i}"),
                );
                let mut r = vec![0.0; 45 * t];
                geometry::rotate_and_project(wi, t, angles, false, &mut r).unwrap();
                assert_close(
                    &r,
                    &rot[i * 45 * t..][..45 * t],
                    1e-3,
                    &format!("{name} rotated {i}"),
                );
            }
        }
    }
}

#[test]
fn pixel_pipeline_matches_pytorch_for_every_length_unit_and_view() {
    let keys = [
        "eq64",
        "eq24",
        "eq120",
        "neq_official",
        "neq",
        "short",
        "one",
        "long",
        "units_source",
        "units_target",
        "view",
        "view_neq_target",
    ];
    let mut checked = 0;
    for name in MODELS {
        let c = Cases::new(name);
        for (label, m) in models_per_isa(name) {
            let name = label.as_str();
            for key in keys {
                if !c.has(&format!("p_{key}_src")) {
                    continue;
                }
                let src = c.get(&format!("p_{key}_src"));
                let tgt = c.get(&format!("p_{key}_tgt"));
                let want = c.get(&format!("p_{key}_out"));
                let opts = options(&c.get(&format!("p_{key}_opts")));
                let (ts, tt) = (src.len() / 30, tgt.len() / 30);
                let mut ws = vec![0.0; m.pipeline().pipeline_workspace_len(ts, tt, &opts).unwrap()];
                let mut out = vec![0.0; want.len()];
                let n = m
                    .pipeline()
                    .retarget_pixels(&src, ts, &tgt, tt, &opts, &mut out, &mut ws)
                    .unwrap();
                assert_eq!(n * 30, want.len(), "{name} {key}: frames");
                assert_close(&out, &want, 1e-2, &format!("{name} pipeline {key}"));
                checked += 1;
            }
        }
    }
    assert_eq!(
        checked,
        (12 + 12 + 4) * transmomo::kernels::Isa::available().count()
    );
}

/// The decoder's 3D joints through the pixel pipeline (`retarget_joints3d`, one-shot and
/// onto an encoded target) against PyTorch, for every length and unit case; their x and −y
/// are the 2D result.
#[test]
fn joints3d_match_pytorch_for_every_length_and_unit() {
    let mut checked = 0;
    for name in MODELS {
        let c = Cases::new(name);
        for (label, m) in models_per_isa(name) {
            let name = label.as_str();
            for key in [
                "eq64",
                "eq24",
                "eq120",
                "neq_official",
                "neq",
                "short",
                "one",
                "long",
                "units_source",
                "units_target",
            ] {
                if !c.has(&format!("p_{key}_out3d")) {
                    continue;
                }
                let src = c.get(&format!("p_{key}_src"));
                let tgt = c.get(&format!("p_{key}_tgt"));
                let want = c.get(&format!("p_{key}_out3d"));
                let want2 = c.get(&format!("p_{key}_out"));
                let opts = options(&c.get(&format!("p_{key}_opts")));
                let (ts, tt) = (src.len() / 30, tgt.len() / 30);
                let mut ws = vec![0.0; m.pipeline().joints3d_workspace_len(ts, tt, &opts).unwrap()];
                let mut out = vec![0.0; want.len()];
                let n = m
                    .pipeline()
                    .retarget_joints3d(&src, ts, &tgt, tt, &opts, &mut out, &mut ws)
                    .unwrap();
                assert_eq!(n * 45, want.len(), "{name} {key}: frames");
                assert_close(&out, &want, 1e-2, &format!("{name} joints3d {key}"));
                for j in 0..15 {
                    for (c2, sign) in [(0, 1.0), (1, -1.0)] {
                        for t in 0..n {
                            let (a, b) = (
                                out[(j * 3 + c2) * n + t] * sign,
                                want2[(j * 2 + c2) * n + t],
                            );
                            assert!(
                                (a - b).abs() <= 1e-3 * (1.0 + b.abs()),
                                "{name} {key}: 3D vs 2D"
                            );
                        }
                    }
                }
                if !opts.official_length {
                    let mut body = vec![0.0; m.arch().code_channels(transmomo::Part::Body)];
                    let mut tws = vec![0.0; m.pipeline().target_workspace_len(tt).unwrap()];
                    let info = m
                        .pipeline()
                        .encode_target(&tgt, tt, opts.target_height, &mut body, &mut tws)
                        .unwrap();
                    let mut sws = vec![
                        0.0;
                        m.pipeline()
                            .source_joints3d_workspace_len(ts, &opts)
                            .unwrap()
                    ];
                    let mut again = vec![0.0; want.len()];
                    m.pipeline()
                        .retarget_joints3d_with(&src, ts, &body, &info, &opts, &mut again, &mut sws)
                        .unwrap();
                    assert!(again == out, "{name} {key}: encoded target differs");
                }
                checked += 1;
            }
            let opts = transmomo::pipeline::Options {
                angles: Some([0.1, 0.0, 0.2]),
                ..Default::default()
            };
            let src = c.get("p_eq64_src");
            // Refused by the size query and by the run (in a workspace sized without them).
            assert!(m.pipeline().joints3d_workspace_len(64, 64, &opts).is_err());
            let plain = transmomo::pipeline::Options::default();
            let mut ws = vec![0.0; m.pipeline().joints3d_workspace_len(64, 64, &plain).unwrap()];
            let r = m.pipeline().retarget_joints3d(
                &src,
                64,
                &src,
                64,
                &opts,
                &mut vec![0.0; 45 * 64],
                &mut ws,
            );
            assert!(r.is_err(), "angles with 3D joints are refused");
        }
    }
    assert_eq!(
        checked,
        (10 + 10 + 3) * transmomo::kernels::Isa::available().count()
    );
}

#[test]
fn preprocessing_and_limb_scaling_match_numpy() {
    for name in ["official_f16", "small_f32"] {
        let c = Cases::new(name);
        for (label, m) in models_per_isa(name) {
            let name = label.as_str();
            let raw = c.get("pre_raw");
            let t = raw.len() / 30;
            let mut learn = vec![0.0; 30 * t];
            let unit = skeleton::unit_for_height(720.0).unwrap();
            let start = skeleton::preprocess(&raw, t, unit, m.stats(), &mut learn).unwrap();
            assert_close(
                &learn,
                &c.get("pre_learn"),
                1e-5,
                &format!("{name} preprocess"),
            );
            assert_close(
                &[start[0] as f32, start[1] as f32],
                &c.get("pre_start"),
                1e-3,
                "start",
            );

            let s = c.get("limb_s");
            let local: [f64; 8] = core::array::from_fn(|i| f64::from(s[i]));
            let g = f64::from(c.get("limb_g")[0]);
            let mut out = vec![0.0; raw.len()];
            skeleton::scale_limbs(&raw, 2, t, g, &local, &mut out).unwrap();
            assert_close(&out, &c.get("limb_out"), 1e-3, "scale_limbs");

            let tgt = c.get("limbnorm_tgt");
            skeleton::limb_norm(&raw, t, &tgt, tgt.len() / 30, &mut out).unwrap();
            assert_close(&out, &c.get("limbnorm_out"), 1e-3, "limb_norm");
            skeleton::global_norm(&raw, t, &tgt, tgt.len() / 30, &mut out).unwrap();
            assert_close(&out, &c.get("globalnorm_out"), 1e-3, "global_norm");
        }
    }
}

/// The first item of `x` `(B, 30, 64)` played forth and back to `frames`.
fn forth_and_back(x: &[f32], frames: usize) -> Vec<f32> {
    (0..30)
        .flat_map(|r| {
            let row = &x[r * 64..(r + 1) * 64];
            (0..frames).map(move |t| {
                let k = t % 126;
                row[if k < 64 { k } else { 126 - k }]
            })
        })
        .collect()
}

/// One clip's `retarget` (batch 1).
#[cfg(feature = "std")]
fn one_thread(
    m: &transmomo::Model<Vec<f32>>,
    src: &[f32],
    tgt: &[f32],
    frames: usize,
    ft: usize,
) -> Vec<f32> {
    let mut ws = vec![0.0; m.retarget_workspace_len(frames, ft).unwrap()];
    let mut out = vec![0.0; 30 * frames];
    m.retarget(src, tgt, 1, frames, ft, &mut out, &mut ws)
        .unwrap();
    out
}

/// One clip's `retarget_threads` on `threads` threads, in a NaN-filled workspace of the
/// size its query gives.
#[cfg(feature = "std")]
fn on_threads(
    m: &transmomo::Model<Vec<f32>>,
    src: &[f32],
    tgt: &[f32],
    frames: usize,
    ft: usize,
    threads: usize,
) -> Vec<f32> {
    let n = m
        .batch()
        .retarget_threads_workspace_len(frames, ft, threads)
        .unwrap();
    let mut ws = vec![f32::NAN; n];
    let mut out = vec![0.0; 30 * frames];
    m.batch()
        .retarget_threads(src, tgt, 1, frames, ft, &mut out, &mut ws, threads)
        .unwrap();
    out
}

#[cfg(feature = "std")]
#[test]
fn threaded_retarget_is_bit_identical_to_one_thread() {
    for name in ["official_f16", "small_f32"] {
        let c = Cases::new(name);
        let (x, xb) = (c.get("x"), c.get("x_body"));
        for (label, m) in models_per_isa(name) {
            let mut ws = vec![0.0; m.retarget_workspace_len(64, 40).unwrap()];
            let mut one = vec![0.0; 3 * 30 * 64];
            m.retarget(&x, &xb, 3, 64, 40, &mut one, &mut ws).unwrap();
            assert_close(&one, &c.get("retarget"), NET_TOL, &label);
            for threads in 1..=4 {
                let n = m
                    .batch()
                    .retarget_threads_workspace_len(64, 40, threads)
                    .unwrap();
                let mut ws = vec![f32::NAN; n];
                let mut par = vec![0.0; 3 * 30 * 64];
                m.batch()
                    .retarget_threads(&x, &xb, 3, 64, 40, &mut par, &mut ws, threads)
                    .unwrap();
                assert!(par == one, "{label}: {threads} threads differ from one");
                let r =
                    m.batch()
                        .retarget_threads(&x, &xb, 3, 64, 40, &mut par, &mut ws[1..], threads);
                assert!(matches!(r, Err(transmomo::Error::WorkspaceTooSmall { .. })));
            }
            // Clips long enough to be cut in time among threads (THREADS_PAY_FROM), onto a
            // short target and onto a long one (whose body encoder is cut too).
            let long = transmomo::model::THREADS_PAY_FROM;
            for (frames, ft) in [(long, 40), (long + 8, long + 3), (2048, 1000)] {
                let xl = forth_and_back(&x, frames);
                let tl = if ft == 40 {
                    xb[..1200].to_vec()
                } else {
                    forth_and_back(&x[1920..], ft)
                };
                let one_l = one_thread(&m, &xl, &tl, frames, ft);
                for threads in [2, 3, 5] {
                    let par = on_threads(&m, &xl, &tl, frames, ft, threads);
                    assert!(
                        par == one_l,
                        "{label}: T={frames} onto {ft}, {threads} threads differ from one"
                    );
                }
            }
        }
    }
}

/// The halo bound against every alignment: each source length from 512 to 1208 frames (a
/// multiple of 8) onto a target of its own length and of 300, on 2 and 3 threads (threads
/// or not, the arithmetic and the cut are the same on every ISA; the best one runs it).
#[cfg(feature = "std")]
#[test]
fn threaded_retarget_is_bit_identical_at_every_length() {
    for name in ["official_f16", "small_f32"] {
        let m = model(name);
        let c = Cases::new(name);
        let x = c.get("x");
        // Under aarch64 emulation (much slower) every 10th length.
        let step = if cfg!(target_arch = "aarch64") { 80 } else { 8 };
        for frames in (512..=1208).step_by(step) {
            let src = forth_and_back(&x, frames);
            for ft in [frames, 300] {
                let tgt = forth_and_back(&x[1920..], ft);
                let one = one_thread(&m, &src, &tgt, frames, ft);
                for threads in [2, 3] {
                    let par = on_threads(&m, &src, &tgt, frames, ft, threads);
                    assert!(
                        par == one,
                        "{name}: T={frames} onto {ft}, {threads} threads"
                    );
                }
            }
        }
    }
}

#[test]
fn task_split_retarget_is_bit_identical_in_any_order() {
    use transmomo::model::Task;
    for name in ["official_f16", "small_f32"] {
        let c = Cases::new(name);
        let (x, xb) = (c.get("x"), c.get("x_body"));
        for (label, m) in models_per_isa(name) {
            for (frames, ft, parts, chunks) in
                [(64, 40, 3, 1), (1024, 700, 3, 3), (1024, 40, 16, 4)]
            {
                let src = forth_and_back(&x, frames);
                let tgt = if ft == 40 {
                    xb[..1200].to_vec()
                } else {
                    forth_and_back(&x[1920..], ft)
                };
                let mut ws = vec![0.0; m.retarget_workspace_len(frames, ft).unwrap()];
                let mut want = vec![0.0; 30 * frames];
                m.retarget(&src, &tgt, 1, frames, ft, &mut want, &mut ws)
                    .unwrap();
                let plan = m.tasks().task_plan(frames, ft, parts).unwrap();
                assert_eq!((plan.chunks, plan.stages), (chunks, 4), "{label}");
                let mut ws = vec![f32::NAN; plan.workspace_len];
                let mut out = vec![0.0; 30 * frames];
                for stage in 0..plan.stages {
                    // A job system may run a stage's tasks in any order.
                    for task in (0..plan.tasks[stage]).rev() {
                        match m.tasks().task(&plan, stage, task).unwrap() {
                            Task::Encode { chunk, area } => m
                                .tasks()
                                .run_encode_task(&plan, chunk, &src, &tgt, &mut ws[area])
                                .unwrap(),
                            Task::Gather { codes, areas } => {
                                let (c, a) = ws.split_at_mut(areas.start);
                                m.tasks()
                                    .run_gather_task(&plan, &a[..areas.len()], &mut c[codes])
                                    .unwrap()
                            }
                            Task::Decode { chunk, codes, area } => {
                                let (c, a) = ws.split_at_mut(area.start);
                                m.tasks()
                                    .run_decode_task(&plan, chunk, &c[codes], &mut a[..area.len()])
                                    .unwrap()
                            }
                            Task::Output { areas } => m
                                .tasks()
                                .run_output_task(&plan, &ws[areas], &mut out)
                                .unwrap(),
                        }
                    }
                }
                assert!(
                    out == want,
                    "{label}: T={frames}, {parts} parts differ from retarget"
                );
            }
            assert!(m
                .tasks()
                .task(&m.tasks().task_plan(64, 40, 2).unwrap(), 99, 0)
                .is_err());
            assert!(m.tasks().task_plan(64, 40, 0).is_err());
        }
    }
}

/// Plans are plain data: one made for another model or length, or edited by hand, gets an
/// error from every task, never a panic or a read out of bounds.
#[test]
fn foreign_or_hand_made_plans_are_refused() {
    let m = model("official_f16");
    let other = model("small_f32");
    let c = Cases::new("official_f16");
    let src = forth_and_back(&c.get("x"), 1024);
    let tgt = c.get("x_body")[..1200].to_vec();
    let plan = m.tasks().task_plan(1024, 40, 2).unwrap();
    let mut ws = vec![0f32; plan.workspace_len];
    let mut edited = plan;
    edited.chunks = 1;
    let mut bigger = plan;
    bigger.workspace_len += 1;
    for bad in [
        other.tasks().task_plan(1024, 40, 2).unwrap(),
        edited,
        bigger,
    ] {
        let area = plan.workspace_len / 2..plan.workspace_len;
        assert!(m
            .tasks()
            .run_encode_task(&bad, 0, &src, &tgt, &mut ws[area.clone()])
            .is_err());
        let (a, b) = ws.split_at_mut(area.start);
        assert!(m.tasks().run_gather_task(&bad, b, a).is_err());
        assert!(m.tasks().run_decode_task(&bad, 0, a, b).is_err());
        assert!(m
            .tasks()
            .run_output_task(&bad, b, &mut vec![0f32; 30 * 1024])
            .is_err());
    }
    // The plan's own tasks check their ranges and chunk.
    let (a, b) = ws.split_at_mut(10);
    assert!(
        m.tasks().run_encode_task(&plan, 0, &src, &tgt, b).is_err(),
        "wrong area"
    );
    assert!(
        m.tasks().run_decode_task(&plan, 9, a, b).is_err(),
        "no such chunk"
    );
    assert!(
        m.tasks()
            .run_encode_task(&plan, 0, &src[1..], &tgt, b)
            .is_err(),
        "short source"
    );
}

#[cfg(feature = "std")]
#[test]
fn batch_on_threads_is_bit_identical_and_checked_against_pytorch() {
    for name in ["official_f16", "small_f32"] {
        let c = Cases::new(name);
        let (x, xb) = (c.get("x"), c.get("x_body"));
        let want = c.get("retarget");
        for (label, m) in models_per_isa(name) {
            for threads in 1..=4 {
                for group in [1, 2] {
                    let n = m
                        .batch()
                        .retarget_batch_threads_workspace_len(64, 40, threads, group)
                        .unwrap();
                    let mut ws = vec![f32::NAN; n];
                    let mut got = vec![0.0; 3 * 30 * 64];
                    m.batch()
                        .retarget_batch_threads(
                            &x, &xb, 3, 64, 40, &mut got, &mut ws, threads, group,
                        )
                        .unwrap();
                    let mut one = vec![0.0; 3 * 30 * 64];
                    let mut ws1 = vec![0.0; m.retarget_workspace_len(64, 40).unwrap()];
                    m.retarget(&x, &xb, 3, 64, 40, &mut one, &mut ws1).unwrap();
                    assert!(
                        got == one,
                        "{label}: {threads} threads, group {group} differ"
                    );
                    assert_close(
                        &got,
                        &want,
                        1e-4,
                        &format!("{label}: batch threads vs PyTorch"),
                    );
                }
            }
            assert!(m
                .batch()
                .retarget_batch_threads_workspace_len(64, 40, 0, 1)
                .is_err());
        }
    }
}

#[test]
fn grouped_retarget_is_bit_identical_to_item_by_item() {
    for name in ["official_f16", "small_f32", "small_bf16"] {
        let c = Cases::new(name);
        let (x, xb) = (c.get("x"), c.get("x_body"));
        for (label, m) in models_per_isa(name) {
            let mut ws = vec![0.0; m.retarget_workspace_len(64, 40).unwrap()];
            let mut one = vec![0.0; 3 * 30 * 64];
            m.retarget(&x, &xb, 3, 64, 40, &mut one, &mut ws).unwrap();
            for group in 1..=4 {
                let n = m
                    .batch()
                    .retarget_grouped_workspace_len(64, 40, group)
                    .unwrap();
                let mut ws = vec![f32::NAN; n];
                let mut got = vec![0.0; 3 * 30 * 64];
                m.batch()
                    .retarget_grouped(&x, &xb, 3, 64, 40, &mut got, &mut ws, group)
                    .unwrap();
                assert!(got == one, "{label}: group {group} differs");
                let r =
                    m.batch()
                        .retarget_grouped(&x, &xb, 3, 64, 40, &mut got, &mut ws[1..], group);
                assert!(matches!(r, Err(transmomo::Error::WorkspaceTooSmall { .. })));
            }
            assert_close(&one, &c.get("retarget"), NET_TOL, &label);
        }
    }
}

/// The robust limb-normalisation baseline and its parts against numpy (sequences with
/// injected outlier joints, so the median and the quantile matter).
#[test]
fn robust_baselines_match_numpy() {
    let c = Cases::new("baselines");
    let (src, tgt) = (c.get("src"), c.get("tgt"));
    let (ts, tt) = (src.len() / 30, tgt.len() / 30);
    let mut out = vec![0.0; src.len()];
    for r in [0, 1, 2, 8] {
        skeleton::median_filter(&src, 2, ts, r, &mut out).unwrap();
        assert_close(&out, &c.get(&format!("median_r{r}")), 1e-4, "median_filter");
    }
    for q in [0.5, 0.9, 1.0] {
        let l = skeleton::limb_lengths_quantile_2d(&src, ts, q).unwrap();
        let l: Vec<f32> = l.iter().map(|&v| v as f32).collect();
        assert_close(
            &l,
            &c.get(&format!("lengths_q{q:?}")),
            1e-4,
            "quantile lengths",
        );
    }
    // q = 1 is the official maximum.
    let max = skeleton::limb_lengths_2d(&src, ts).unwrap();
    assert_eq!(
        max,
        skeleton::limb_lengths_quantile_2d(&src, ts, 1.0).unwrap()
    );
    let mut scratch = vec![0.0; 30 * ts.max(tt)];
    skeleton::limb_norm_robust(&src, ts, &tgt, tt, 2, 0.9, &mut out, &mut scratch).unwrap();
    assert_close(&out, &c.get("robust_r2_q0.9"), 1e-3, "limb_norm_robust");
    skeleton::limb_norm_robust(&src, ts, &tgt, tt, 0, 1.0, &mut out, &mut scratch).unwrap();
    assert_close(&out, &c.get("limbnorm"), 1e-3, "robust(0, 1) = limb_norm");
    // Errors, not panics.
    assert!(
        skeleton::limb_norm_robust(&src, ts, &tgt, tt, 9, 0.9, &mut out, &mut scratch).is_err()
    );
    assert!(
        skeleton::limb_norm_robust(&src, ts, &tgt, tt, 2, 0.0, &mut out, &mut scratch).is_err()
    );
    assert!(
        skeleton::limb_norm_robust(&src, ts, &tgt, tt, 2, f64::NAN, &mut out, &mut scratch)
            .is_err()
    );
    assert!(
        skeleton::limb_norm_robust(&src, ts, &tgt, tt, 2, 0.9, &mut out, &mut scratch[1..])
            .is_err()
    );
    let mut bad = src.clone();
    bad[7] = f32::NAN;
    assert!(
        skeleton::limb_norm_robust(&bad, ts, &tgt, tt, 2, 0.9, &mut out, &mut scratch).is_err()
    );
}
