//! The ensemble (`Options::ensemble`) against its definition, built independently in pixel
//! space from single runs: the mean of the source as given, mirrored about a vertical line
//! (left and right joints swapped) and played backwards, each output flipped back. Joints
//! relative to the hip must agree in every frame, and so must the hip's frame-to-frame
//! motion (a reversed run anchors its hip track at the other end, so the tracks themselves
//! differ by a constant).

#![cfg(feature = "std")]

mod common;

use common::{demo_model as demo, example_npy as npy};
use transmomo::pipeline::{Options, Units};
use transmomo::Part;

const PAIRS: [(usize, usize); 6] = [(2, 5), (3, 6), (4, 7), (9, 12), (10, 13), (11, 14)];

/// `(15, 2, n)` mirrored about `x = axis` (`mirror`) and/or reversed in time (`reverse`).
fn flip(x: &[f32], n: usize, axis: f32, mirror: bool, reverse: bool) -> Vec<f32> {
    let mut y = vec![0f32; x.len()];
    for j in 0..15 {
        let src = if mirror {
            PAIRS
                .iter()
                .find_map(|&(a, b)| (a == j).then_some(b).or((b == j).then_some(a)))
                .unwrap_or(j)
        } else {
            j
        };
        for c in 0..2 {
            for t in 0..n {
                let v = x[(src * 2 + c) * n + if reverse { n - 1 - t } else { t }];
                y[(j * 2 + c) * n + t] = if mirror && c == 0 { 2.0 * axis - v } else { v };
            }
        }
    }
    y
}

/// Joints minus the hip, and the hip's motion from frame t − 1 to t (t ≥ 1).
fn shape_and_motion(x: &[f32], n: usize) -> (Vec<f32>, Vec<f32>) {
    let hip = |c: usize, t: usize| x[(8 * 2 + c) * n + t];
    let mut rel = Vec::new();
    for j in 0..15 {
        for c in 0..2 {
            rel.extend((0..n).map(|t| x[(j * 2 + c) * n + t] - hip(c, t)));
        }
    }
    let motion = (0..2)
        .flat_map(|c| (1..n).map(move |t| hip(c, t) - hip(c, t - 1)))
        .collect();
    (rel, motion)
}

fn compare(got: &[f32], members: &[Vec<f32>], n: usize, what: &str) {
    let k = members.len() as f32;
    let (rel, motion) = shape_and_motion(got, n);
    let (mut want_rel, mut want_motion) = (vec![0f32; rel.len()], vec![0f32; motion.len()]);
    for m in members {
        let (r, v) = shape_and_motion(m, n);
        want_rel.iter_mut().zip(r).for_each(|(w, r)| *w += r / k);
        want_motion.iter_mut().zip(v).for_each(|(w, v)| *w += v / k);
    }
    // Official units (512 px high): f32 rounding of the flips in normalised space only.
    common::assert_close(
        &rel,
        &want_rel,
        2e-3,
        &format!("{what}: joints about the hip"),
    );
    common::assert_close(&motion, &want_motion, 2e-3, &format!("{what}: hip motion"));
    // And the ensemble is not one of its members: the flips change the network's reading.
    let (single, _) = shape_and_motion(&members[0], n);
    let apart = rel
        .iter()
        .zip(&single)
        .map(|(a, b)| (a - b).abs())
        .fold(0f32, f32::max);
    assert!(
        apart > 0.05,
        "{what}: ensemble equals the single run ({apart})"
    );
}

#[test]
fn the_ensemble_is_the_mean_of_the_flipped_runs() {
    let m = demo();
    // An odd length: the motion encoder's padding is applied to every member.
    let ts = 61;
    let (src, tgt) = common::example_pair(ts);
    let tt = tgt.len() / 30;
    let single = common::example_options();
    let ens = Options {
        ensemble: true,
        ..single
    };
    let run = |s: &[f32], o: &Options| common::run_pixels(&m, s, ts, &tgt, o);
    let mut got = run(&src, &ens);
    assert!(
        m.pipeline_workspace_len(ts, tt, &ens).unwrap()
            > m.pipeline_workspace_len(ts, tt, &single).unwrap()
    );
    let axis = 640.0;
    let members: Vec<Vec<f32>> = [(false, false), (true, false), (false, true), (true, true)]
        .iter()
        .map(|&(mi, re)| {
            let out = run(&flip(&src, ts, axis, mi, re), &single);
            // Outputs are in the source's 512-px units: the mirror line scales with them.
            flip(&out, ts, axis * 512.0 / 720.0, mi, re)
        })
        .collect();
    compare(&got, &members, ts, "retarget_pixels");

    // With a given view code: time reversal only (a mirror would contradict the view).
    let (body, info) = common::encoded(&m, &tgt, 1080.0);
    let view = vec![0.5f32; m.code_channels(Part::View)];
    let codes = |s: &[f32], o: &Options| {
        let mut ws = vec![0f32; m.source_workspace_len(ts, o).unwrap()];
        let mut out = vec![0f32; 30 * ts];
        m.retarget_pixels_codes(s, ts, &body, &view, &info, o, &mut out, &mut ws)
            .unwrap();
        out
    };
    got = codes(&src, &ens);
    // The source-side query is exact (the run itself checks it, with the view encoded): one
    // float less is refused.
    let len = m.source_workspace_len(ts, &ens).unwrap();
    let mut out = vec![0f32; 30 * ts];
    let mut ws = vec![0f32; len];
    m.retarget_pixels_with(&src, ts, &body, &info, &ens, &mut out, &mut ws)
        .unwrap();
    let r = m.retarget_pixels_with(&src, ts, &body, &info, &ens, &mut out, &mut ws[1..]);
    assert!(r.is_err());
    let members: Vec<Vec<f32>> = [false, true]
        .iter()
        .map(|&re| {
            flip(
                &codes(&flip(&src, ts, 0.0, false, re), &single),
                ts,
                0.0,
                false,
                re,
            )
        })
        .collect();
    compare(&got, &members, ts, "retarget_pixels_codes");
}

#[test]
fn the_ensemble_runs_on_every_output_and_a_stream_refuses_it() {
    let m = demo();
    let (src, tgt) = (npy("source_1280x720.npy"), npy("target_1440x1080.npy"));
    let (ts, tt) = (src.len() / 30, tgt.len() / 30);
    let o = Options {
        source_height: 720.0,
        target_height: 1080.0,
        units: Units::Target,
        angles: Some([0.2, 0.0, 1.0]),
        ensemble: true,
        ..Options::default()
    };
    let mut ws = vec![0f32; m.pipeline_workspace_len(ts, tt, &o).unwrap()];
    let mut out = vec![0f32; 30 * ts];
    m.retarget_pixels(&src, ts, &tgt, tt, &o, &mut out, &mut ws)
        .unwrap();
    assert!(out.iter().all(|v| v.is_finite()));
    let o3 = Options { angles: None, ..o };
    let mut ws = vec![0f32; m.joints3d_workspace_len(ts, tt, &o3).unwrap()];
    let mut out3 = vec![0f32; 45 * ts];
    m.retarget_joints3d(&src, ts, &tgt, tt, &o3, &mut out3, &mut ws)
        .unwrap();
    // The 3D joints' x and −y are the 2D ensemble's joints, as for one run.
    let mut ws = vec![0f32; m.pipeline_workspace_len(ts, tt, &o3).unwrap()];
    let mut out2 = vec![0f32; 30 * ts];
    m.retarget_pixels(&src, ts, &tgt, tt, &o3, &mut out2, &mut ws)
        .unwrap();
    for j in 0..15 {
        for t in 0..ts {
            assert!((out3[(j * 3) * ts + t] - out2[(j * 2) * ts + t]).abs() < 1e-3);
            assert!((out3[(j * 3 + 1) * ts + t] + out2[(j * 2 + 1) * ts + t]).abs() < 1e-3);
        }
    }
    let mut body = vec![0f32; m.code_channels(Part::Body)];
    let view = vec![0f32; m.code_channels(Part::View)];
    let mut tws = vec![0f32; m.target_workspace_len(tt).unwrap()];
    let info = m
        .encode_target(&tgt, tt, 1080.0, &mut body, &mut tws)
        .unwrap();
    let mut state = vec![0f32; m.stream_state_len().unwrap()];
    let err = m
        .stream(&body, &view, &info, &o3, &mut state)
        .err()
        .unwrap();
    assert!(err.to_string().contains("ensemble"), "{err}");
}
