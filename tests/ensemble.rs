//! The ensemble (`Options::ensemble`) against its definition, built independently in pixel
//! space from single runs: the mean of the source as given, mirrored about a vertical line
//! (left and right joints swapped) and played backwards, each output flipped back. Joints
//! relative to the hip must agree in every frame, and so must the hip's frame-to-frame
//! motion (a reversed run anchors its hip track at the other end, so the tracks themselves
//! differ by a constant).

#![cfg(feature = "std")]

mod common;

use common::{demo_model as demo, example_npy as npy, reading};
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
        reading: reading(true, false, 1),
        ..single
    };
    let run = |s: &[f32], o: &Options| common::run_pixels(&m, s, ts, &tgt, o);
    let mut got = run(&src, &ens);
    assert!(
        m.pipeline().pipeline_workspace_len(ts, tt, &ens).unwrap()
            > m.pipeline()
                .pipeline_workspace_len(ts, tt, &single)
                .unwrap()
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
    let view = vec![0.5f32; m.arch().code_channels(Part::View)];
    let codes = |s: &[f32], o: &Options| common::run_codes(&m, s, ts, (&body, &view, &info), o);
    got = codes(&src, &ens);
    // The source-side query is exact (the run itself checks it, with the view encoded): one
    // float less is refused.
    let len = m.pipeline().source_workspace_len(ts, &ens).unwrap();
    let mut out = vec![0f32; 30 * ts];
    let mut ws = vec![0f32; len];
    m.pipeline()
        .retarget_pixels_with(&src, ts, &body, &info, &ens, &mut out, &mut ws)
        .unwrap();
    let r = m
        .pipeline()
        .retarget_pixels_with(&src, ts, &body, &info, &ens, &mut out, &mut ws[1..]);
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

/// The ensemble, and the readings at several speeds with it, on every output: a novel
/// view, 3D joints whose x and −y are the 2D result's, as for one run.
#[test]
fn the_ensemble_and_the_speeds_run_on_every_output() {
    let m = demo();
    let (src, tgt) = (npy("source_1280x720.npy"), npy("target_1440x1080.npy"));
    let (ts, tt) = (src.len() / 30, tgt.len() / 30);
    for speeds in 1..=3 {
        let o = Options {
            source_height: 720.0,
            target_height: 1080.0,
            units: Units::Target,
            reading: reading(true, speeds > 1, speeds),
            ..Options::default()
        };
        let mut ws = vec![0f32; m.pipeline().joints3d_workspace_len(ts, tt, &o).unwrap()];
        let mut out3 = vec![0f32; 45 * ts];
        m.pipeline()
            .retarget_joints3d(&src, ts, &tgt, tt, &o, &mut out3, &mut ws)
            .unwrap();
        let out2 = common::run_pixels(&m, &src, ts, &tgt, &o);
        for j in 0..15 {
            for t in 0..ts {
                assert!((out3[(j * 3) * ts + t] - out2[(j * 2) * ts + t]).abs() < 1e-3);
                assert!((out3[(j * 3 + 1) * ts + t] + out2[(j * 2 + 1) * ts + t]).abs() < 1e-3);
            }
        }
        let ov = Options {
            angles: Some([0.2, 0.0, 1.0]),
            ..o
        };
        let outv = common::run_pixels(&m, &src, ts, &tgt, &ov);
        assert!(outv.iter().all(|v| v.is_finite()));
        assert!(outv.iter().zip(&out2).any(|(a, b)| (a - b).abs() > 1.0));
    }
}

/// `(15, 2, n)` → the same motion `k` times slower, `(15, 2, k(n − 1) + 1)`: `k − 1` frames
/// linearly interpolated between each pair.
fn slowed(x: &[f32], n: usize, k: usize) -> Vec<f32> {
    x.chunks_exact(n)
        .flat_map(|row| {
            (0..k * (n - 1) + 1).map(move |t| {
                let (i, f) = (t / k, (t % k) as f32 / k as f32);
                if f == 0.0 {
                    row[i]
                } else {
                    row[i] + (row[i + 1] - row[i]) * f
                }
            })
        })
        .collect()
}

/// Every `k`-th frame of `(15, 2, k(n − 1) + 1)`: back to full speed.
fn every_kth(x: &[f32], n: usize, k: usize) -> Vec<f32> {
    x.chunks_exact(k * (n - 1) + 1)
        .flat_map(|row| row.iter().step_by(k).copied())
        .collect()
}

#[test]
fn half_speed_is_the_mean_of_the_plain_and_the_slowed_runs() {
    let m = demo();
    let ts = 45;
    let (src, tgt) = common::example_pair(ts);
    let tt = tgt.len() / 30;
    let axis = 640.0;
    for (ensemble, hold_edges) in [(false, false), (false, true), (true, true)] {
        let single = Options {
            reading: reading(false, hold_edges, 1),
            ..common::example_options()
        };
        let half = Options {
            reading: reading(ensemble, hold_edges, 2),
            ..single
        };
        let got = common::run_pixels(&m, &src, ts, &tgt, &half);
        let flips: &[(bool, bool)] = if ensemble {
            &[(false, false), (true, false), (false, true), (true, true)]
        } else {
            &[(false, false)]
        };
        let mut members = Vec::new();
        for &(mi, re) in flips {
            let s = flip(&src, ts, axis, mi, re);
            let back = |out: &[f32], n| flip(out, n, axis * 512.0 / 720.0, mi, re);
            members.push(back(&common::run_pixels(&m, &s, ts, &tgt, &single), ts));
            let slow = common::run_pixels(&m, &slowed(&s, ts, 2), 2 * ts - 1, &tgt, &single);
            members.push(back(&every_kth(&slow, ts, 2), ts));
        }
        let what = format!("half speed, ensemble {ensemble}, held edges {hold_edges}");
        compare(&got, &members, ts, &what);
        // The workspace query is exact and grows with the slowed reading.
        let need = m.pipeline().pipeline_workspace_len(ts, tt, &half).unwrap();
        let plain = m
            .pipeline()
            .pipeline_workspace_len(
                ts,
                tt,
                &Options {
                    reading: reading(ensemble, hold_edges, 1),
                    ..half
                },
            )
            .unwrap();
        assert!(need > plain, "{what}: {need} <= {plain}");
        let mut ws = vec![0f32; need - 1];
        let mut out = vec![0f32; 30 * ts];
        let r = m
            .pipeline()
            .retarget_pixels(&src, ts, &tgt, tt, &half, &mut out, &mut ws);
        assert!(r.is_err(), "{what}: a workspace one float short ran");
        let plan = m.pipeline().plan(ts, tt, &half).unwrap();
        assert!(plan.motion >= 2 * ts - 1, "{what}: {plan:?}");
    }

    // With a given view code: as given and reversed, each at both speeds.
    let (body, info) = common::encoded(&m, &tgt, 1080.0);
    let view = vec![0.5f32; m.arch().code_channels(Part::View)];
    let codes =
        |s: &[f32], n: usize, o: &Options| common::run_codes(&m, s, n, (&body, &view, &info), o);
    let single = common::example_options();
    let half = Options {
        reading: reading(true, false, 2),
        ..single
    };
    let got = codes(&src, ts, &half);
    let mut members = Vec::new();
    for re in [false, true] {
        let s = flip(&src, ts, 0.0, false, re);
        members.push(flip(&codes(&s, ts, &single), ts, 0.0, false, re));
        let slow = codes(&slowed(&s, ts, 2), 2 * ts - 1, &single);
        members.push(flip(&every_kth(&slow, ts, 2), ts, 0.0, false, re));
    }
    compare(&got, &members, ts, "retarget_pixels_codes, half speed");
}

/// Mean of `x` over `[t − w, t + w]`, cut at the ends.
fn box_mean(x: &[f64], w: usize) -> Vec<f64> {
    let n = x.len();
    (0..n)
        .map(|t| {
            let (lo, hi) = (t.saturating_sub(w), (t + w + 1).min(n));
            x[lo..hi].iter().sum::<f64>() / (hi - lo) as f64
        })
        .collect()
}

/// `adaptive_speed` against its definition from plain runs in pixel space: readings at
/// speeds 1, 1/2 and 1/3 onto the target (`ret`) and onto the source itself (`own`: the
/// source's body code), each flip's output flipped back; at each frame the mean of the
/// first K readings whose reconstruction is nearest the source (smoothed, σ = 1) over ±16
/// frames (near ties shared), blended over ±4 frames.
#[test]
fn adaptive_speed_averages_as_many_readings_as_reconstruct_the_source_best() {
    let m = demo();
    let ts = 90;
    let (src, tgt) = common::example_pair(ts);
    let axis = 640.0;
    for (ensemble, hold_edges) in [(false, false), (true, true)] {
        let single = Options {
            reading: reading(false, hold_edges, 1),
            ..common::example_options()
        };
        let adaptive = Options {
            reading: reading(ensemble, hold_edges, 3),
            ..single
        };
        let got = common::run_pixels(&m, &src, ts, &tgt, &adaptive);
        let own_opts = Options {
            target_height: 720.0,
            ..single
        };
        let flips: &[(bool, bool)] = if ensemble {
            &[(false, false), (true, false), (false, true), (true, true)]
        } else {
            &[(false, false)]
        };
        let ret_run = |s: &[f32], n| common::run_pixels(&m, s, n, &tgt, &single);
        let own_run = |s: &[f32], n| common::run_pixels(&m, s, n, &src, &own_opts);
        let what = format!("adaptive speed, ensemble {ensemble}, held edges {hold_edges}");
        check_adaptive(&got, &src, ts, flips, axis, &ret_run, &own_run, &what);
        // The workspace query is exact.
        let tt = tgt.len() / 30;
        let need = m
            .pipeline()
            .pipeline_workspace_len(ts, tt, &adaptive)
            .unwrap();
        let mut ws = vec![0f32; need - 1];
        let mut out = vec![0f32; 30 * ts];
        let r = m
            .pipeline()
            .retarget_pixels(&src, ts, &tgt, tt, &adaptive, &mut out, &mut ws);
        assert!(r.is_err(), "{what}: a workspace one float short ran");
    }

    // With a given view code: as given and reversed; the reconstructions from the source's
    // own view code (not the given one, which would measure the view).
    let (body, info) = common::encoded(&m, &tgt, 1080.0);
    let view = vec![0.5f32; m.arch().code_channels(Part::View)];
    let (own_body, own_info) = common::encoded(&m, &src, 720.0);
    let mut own_view = vec![0f32; m.arch().code_channels(Part::View)];
    let mut ws = vec![0f32; m.pipeline().source_view_workspace_len(ts).unwrap()];
    m.pipeline()
        .source_view_code(&src, ts, 720.0, &mut own_view, &mut ws)
        .unwrap();
    let single = common::example_options();
    let adaptive = Options {
        reading: reading(true, false, 3),
        ..single
    };
    let got = common::run_codes(&m, &src, ts, (&body, &view, &info), &adaptive);
    let ret_run = |s: &[f32], n| common::run_codes(&m, s, n, (&body, &view, &info), &single);
    let own = (&own_body[..], &own_view[..], &own_info);
    let own_run = |s: &[f32], n| common::run_codes(&m, s, n, own, &single);
    let flips = [(false, false), (false, true)];
    let what = "adaptive speed, retarget_pixels_codes";
    check_adaptive(&got, &src, ts, &flips, 0.0, &ret_run, &own_run, what);
}

/// Checks `got` against `adaptive_speed`'s definition: `ret_run` and `own_run` run a plain
/// reading (`(15, 2, n)` frames) onto the target and onto the source's own codes.
#[allow(clippy::too_many_arguments)]
fn check_adaptive(
    got: &[f32],
    src: &[f32],
    ts: usize,
    flips: &[(bool, bool)],
    axis: f32,
    ret_run: &dyn Fn(&[f32], usize) -> Vec<f32>,
    own_run: &dyn Fn(&[f32], usize) -> Vec<f32>,
    what: &str,
) {
    // Per speed: the mean over flips of the retarget and of the reconstruction.
    let mut ret = Vec::new();
    let mut own = Vec::new();
    for k in 1..=3 {
        let (mut r, mut o) = (vec![0f32; 30 * ts], vec![0f32; 30 * ts]);
        for &(mi, re) in flips {
            let s = slowed(&flip(src, ts, axis, mi, re), ts, k);
            let n = k * (ts - 1) + 1;
            let back = |out: &[f32]| flip(&every_kth(out, ts, k), ts, axis * 512.0 / 720.0, mi, re);
            let a = back(&ret_run(&s, n));
            let b = back(&own_run(&s, n));
            let w = 1.0 / flips.len() as f32;
            r.iter_mut().zip(&a).for_each(|(r, v)| *r += v * w);
            o.iter_mut().zip(&b).for_each(|(o, v)| *o += v * w);
        }
        ret.push(shape_and_motion(&r, ts));
        own.push(shape_and_motion(&o, ts).0);
    }
    // The source about its hip in official units, smoothed, as the network reads it: neck
    // and hip rebuilt as the midpoints of the shoulders and of the hips.
    let mut rebuilt = src.to_vec();
    for (j, a, b) in [(1, 2, 5), (8, 9, 12)] {
        for i in 0..2 * ts {
            rebuilt[j * 2 * ts + i] = (src[a * 2 * ts + i] + src[b * 2 * ts + i]) / 2.0;
        }
    }
    let (rel, _) = shape_and_motion(&rebuilt, ts);
    let rel: Vec<f32> = rel.iter().map(|v| v * 512.0 / 720.0).collect();
    let mut want_src = vec![0f32; rel.len()];
    transmomo::input::smooth(&rel, 2, ts, 1.0, &mut want_src).unwrap();
    // Distances of the means of the first 1, 2, 3 reconstructions, per frame.
    let mean_of = |sets: &[Vec<f32>], upto: usize, i: usize| {
        sets[..upto].iter().map(|s| f64::from(s[i])).sum::<f64>() / upto as f64
    };
    let local: Vec<Vec<f64>> = (1..=3)
        .map(|upto| {
            let e: Vec<f64> = (0..ts)
                .map(|t| {
                    (0..15)
                        .filter(|&j| j != 8)
                        .flat_map(|j| (0..2).map(move |c| (j * 2 + c) * ts + t))
                        .map(|i| (mean_of(&own, upto, i) - f64::from(want_src[i])).abs())
                        .sum()
                })
                .collect();
            box_mean(&e, 16)
        })
        .collect();
    // Each mean weighted by exp(−(distance − least) / (1 % of the least)), blended over
    // ±4 frames.
    let mut picks = [0usize; 3];
    let weight: Vec<Vec<f64>> = {
        let soft: Vec<Vec<f64>> = (0..3)
            .map(|c| {
                (0..ts)
                    .map(|t| {
                        let least = (0..3).map(|d| local[d][t]).fold(f64::INFINITY, f64::min);
                        (-(local[c][t] - least) / (0.01 * least)).exp()
                    })
                    .collect()
            })
            .collect();
        for t in 0..ts {
            picks[(0..3).fold(0, |b, c| if soft[c][t] > soft[b][t] { c } else { b })] += 1;
        }
        let blended: Vec<Vec<f64>> = soft.iter().map(|w| box_mean(w, 4)).collect();
        (0..3)
            .map(|c| {
                (0..ts)
                    .map(|t| blended[c][t] / (0..3).map(|d| blended[d][t]).sum::<f64>())
                    .collect()
            })
            .collect()
    };
    let (ret_rel, ret_motion): (Vec<_>, Vec<_>) = ret.into_iter().unzip();
    let blend = |sets: &[Vec<f32>], i: usize, t: usize| {
        (0..3)
            .map(|c| weight[c][t] * mean_of(sets, c + 1, i))
            .sum::<f64>() as f32
    };
    let (got_rel, got_motion) = shape_and_motion(got, ts);
    let (rel_t, motion_t) = (|i: usize| i % ts, |i: usize| i % (ts - 1) + 1);
    let want_rel: Vec<f32> = (0..got_rel.len())
        .map(|i| blend(&ret_rel, i, rel_t(i)))
        .collect();
    let want_motion: Vec<f32> = (0..got_motion.len())
        .map(|i| blend(&ret_motion, i, motion_t(i)))
        .collect();
    let what = format!("{what}, picks {picks:?}");
    common::assert_close(
        &got_rel,
        &want_rel,
        2e-3,
        &format!("{what}: joints about the hip"),
    );
    common::assert_close(
        &got_motion,
        &want_motion,
        2e-3,
        &format!("{what}: hip motion"),
    );
    // Not one fixed mean: the choice moves with the motion.
    assert!(picks.iter().filter(|&&p| p > 0).count() >= 2, "{what}");
}
