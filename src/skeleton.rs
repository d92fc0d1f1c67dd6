//! The 15-joint skeleton, the learning space the network reads, its inverse, and limb
//! scaling (SPEC.md). Raw sequences are `(15, D, T)` channel-major `f32`: value
//! `raw[(joint * D + coord) * T + t]`, pixels, y down. Arithmetic is `f64` throughout, as
//! the official numpy code's is, and the hip track is accumulated in `f64`.

#![forbid(unsafe_code)]

use crate::error::{check_finite, check_len, elems, Error, Result};

/// Joints per skeleton (the first 15 of OpenPose BODY_25).
pub const JOINTS: usize = 15;
/// The root joint (MidHip).
pub const HIP: usize = 8;
/// The joints' names, OpenPose BODY_25's first 15.
pub const JOINT_NAMES: [&str; JOINTS] = [
    "Nose",
    "Neck",
    "RShoulder",
    "RElbow",
    "RWrist",
    "LShoulder",
    "LElbow",
    "LWrist",
    "MidHip",
    "RHip",
    "RKnee",
    "RAnkle",
    "LHip",
    "LKnee",
    "LAnkle",
];
/// Channels of the 2D learning space: 14 local joints and the hip velocity, x and y each.
pub const LEARN_2D: usize = 2 * JOINTS;
/// Channels of the network output: the same 15 rows with horizontal, depth, vertical.
pub const LEARN_3D: usize = 3 * JOINTS;

/// Limbs as `(child, parent)`: neck, r_shoulder, r_arm, r_forearm, l_shoulder, l_arm,
/// l_forearm, spine, r_pelvis, r_thigh, r_shin, l_pelvis, l_thigh, l_shin.
pub const LIMBS: [(usize, usize); 14] = [
    (0, 1),
    (2, 1),
    (3, 2),
    (4, 3),
    (5, 1),
    (6, 5),
    (7, 6),
    (1, 8),
    (9, 8),
    (10, 9),
    (11, 10),
    (12, 8),
    (13, 12),
    (14, 13),
];

/// Which of the 8 scale coefficients (neck, shoulders, arms, forearms, spine, pelvis,
/// thighs, shins) each limb uses.
pub const LIMB_COEF: [usize; 14] = [0, 1, 2, 3, 1, 2, 3, 4, 5, 6, 7, 5, 6, 7];

/// Joints moved by each limb (its child and everything below it).
const DEPENDENTS: [&[usize]; 14] = [
    &[0],
    &[2, 3, 4],
    &[3, 4],
    &[4],
    &[5, 6, 7],
    &[6, 7],
    &[7],
    &[0, 1, 2, 3, 4, 5, 6, 7],
    &[9, 10, 11],
    &[10, 11],
    &[11],
    &[12, 13, 14],
    &[13, 14],
    &[14],
];

/// The order the official `scale_limbs` applies the limb deltas in.
const SCALE_ORDER: [usize; 14] = [7, 1, 4, 2, 5, 3, 6, 0, 8, 11, 9, 12, 10, 13];

/// Joint shown by learning-space row `r` (rows 0–13); row 14 is the hip velocity.
#[inline]
pub fn row_joint(r: usize) -> usize {
    if r < HIP {
        r
    } else {
        r + 1
    }
}

/// The dataset statistics of the learning space: `(15, 3)` each, rows in learning-space
/// order, columns horizontal, depth, vertical.
#[derive(Clone, Copy, Debug)]
pub struct Stats<'a> {
    pub mean: &'a [f32],
    pub std: &'a [f32],
}

impl Stats<'_> {
    #[inline]
    fn get(&self, row: usize, col: usize) -> (f64, f64) {
        (
            f64::from(self.mean[row * 3 + col]),
            f64::from(self.std[row * 3 + col]),
        )
    }
}

/// Statistics column of coordinate `c` of a `dims`-D sequence (2D uses columns 0 and 2).
#[inline]
fn stat_col(dims: usize, c: usize) -> usize {
    if dims == 2 {
        2 * c
    } else {
        c
    }
}

/// Smallest and largest frame height accepted, in pixels: every real frame (a thumbnail to
/// a gigapixel scan) fits, and the scale `512 / height` keeps every intermediate finite in
/// `f32` for joints inside a frame of that size.
pub const FRAME_HEIGHT_RANGE: (f64, f64) = (1.0, 1.0e6);

/// The official frame scale: `512 / frame_height` (`pad_to_height` in the official code).
/// Heights outside [`FRAME_HEIGHT_RANGE`] are refused.
pub fn unit_for_height(height: f64) -> Result<f64> {
    let (lo, hi) = FRAME_HEIGHT_RANGE;
    if !(height.is_finite() && (lo..=hi).contains(&height)) {
        return Err(Error::InvalidArgument(
            "frame height must be finite and within 1 to 1e6 pixels",
        ));
    }
    Ok(512.0 / height)
}

/// Raw `(15, 2, T)` pixels → 2D learning space `(30, T)`, returning the hip position of
/// frame 0 (in scaled units), which [`postprocess`] needs. `unit` is the frame scale
/// ([`unit_for_height`]). Neck and mid-hip are recomputed from shoulders and hips, as
/// the official `preprocess_test` does.
pub fn preprocess(
    raw: &[f32],
    frames: usize,
    unit: f64,
    stats: Stats<'_>,
    out: &mut [f32],
) -> Result<[f64; 2]> {
    preprocess_prefix(raw, frames, frames, unit, stats, out)
}

/// [`preprocess`] of the first `frames` of a raw sequence `(15, 2, raw_frames)`.
pub fn preprocess_prefix(
    raw: &[f32],
    raw_frames: usize,
    frames: usize,
    unit: f64,
    stats: Stats<'_>,
    out: &mut [f32],
) -> Result<[f64; 2]> {
    if frames == 0 {
        return Err(Error::SequenceTooShort { frames, min: 1 });
    }
    if frames > raw_frames {
        return Err(Error::InvalidArgument("prefix longer than the sequence"));
    }
    check_len(
        raw.len(),
        elems(&[JOINTS, 2, raw_frames])?,
        "raw sequence must be (15, 2, frames)",
    )?;
    check_len(
        out.len(),
        LEARN_2D * frames,
        "learning-space output must be (30, frames)",
    )?;
    check_finite(raw, "raw sequence")?;
    if !(unit.is_finite() && unit > 0.0) {
        return Err(Error::InvalidArgument("unit must be positive and finite"));
    }
    let t_n = frames;
    let at = |j: usize, c: usize, t: usize| f64::from(raw[(j * 2 + c) * raw_frames + t]) * unit;
    let hip = |c: usize, t: usize| (at(9, c, t) + at(12, c, t)) / 2.0;
    let joint = |j: usize, c: usize, t: usize| match j {
        1 => (at(2, c, t) + at(5, c, t)) / 2.0,
        HIP => hip(c, t),
        _ => at(j, c, t),
    };
    for t in 0..frames {
        for c in 0..2 {
            let h = hip(c, t);
            for r in 0..JOINTS {
                let v = if r == JOINTS - 1 {
                    if t == 0 {
                        0.0
                    } else {
                        h - hip(c, t - 1)
                    }
                } else {
                    joint(row_joint(r), c, t) - h
                };
                let (m, s) = stats.get(r, stat_col(2, c));
                out[(2 * r + c) * t_n + t] = ((v - m) / s) as f32;
            }
        }
    }
    Ok([hip(0, 0), hip(1, 0)])
}

/// Learning space `(dims·15, T)` → joints `(15, dims, T)`: un-normalise, rebuild the hip
/// track `start + Σ_{i≤t} v[i]` in `f64`, re-insert the hip, then divide by `div`.
/// `dims` is 2 (channels `2·row + c`) or 3 (`3·row + c`, the network output). With
/// `start = 0` and `dims = 3` this is the official `restore_world_space`.
pub fn postprocess(
    learn: &[f32],
    dims: usize,
    frames: usize,
    start: [f64; 3],
    div: f64,
    stats: Stats<'_>,
    out: &mut [f32],
) -> Result<()> {
    if dims != 2 && dims != 3 {
        return Err(Error::InvalidArgument("dims must be 2 or 3"));
    }
    if frames == 0 {
        return Err(Error::SequenceTooShort { frames, min: 1 });
    }
    check_len(
        learn.len(),
        elems(&[dims, JOINTS, frames])?,
        "learning-space input must be (15*dims, frames)",
    )?;
    check_finite(learn, "learning-space input")?;
    if !start[..dims].iter().all(|v| v.is_finite()) {
        return Err(Error::NonFinite("start"));
    }
    check_len(
        out.len(),
        elems(&[dims, JOINTS, frames])?,
        "joint output must be (15, dims, frames)",
    )?;
    if !(div.is_finite() && div != 0.0) {
        return Err(Error::InvalidArgument(
            "divisor must be finite and non-zero",
        ));
    }
    let value = |r: usize, c: usize, t: usize| {
        let (m, s) = stats.get(r, stat_col(dims, c));
        f64::from(learn[(dims * r + c) * frames + t]) * s + m
    };
    for c in 0..dims {
        let mut hip = start[c];
        for t in 0..frames {
            hip += value(JOINTS - 1, c, t);
            out[(HIP * dims + c) * frames + t] = (hip / div) as f32;
            for r in 0..JOINTS - 1 {
                let j = row_joint(r);
                out[(j * dims + c) * frames + t] = ((value(r, c, t) + hip) / div) as f32;
            }
        }
    }
    Ok(())
}

/// `x` is `(15, dims, frames)` and `out` the same size.
pub(crate) fn check_same_shape(x: &[f32], dims: usize, frames: usize, out: &[f32]) -> Result<()> {
    if frames == 0 {
        return Err(Error::SequenceTooShort { frames, min: 1 });
    }
    check_len(
        x.len(),
        elems(&[JOINTS, dims, frames])?,
        "sequence must be (15, dims, frames)",
    )?;
    check_len(out.len(), x.len(), "output must match the input")
}

/// Structural perturbation (official `scale_limbs`): every limb's delta
/// `limb·g·s[coef] − limb` is computed from the original pose, then added to the joints
/// below that limb. `x` and `out` are `(15, dims, T)`.
pub fn scale_limbs(
    x: &[f32],
    dims: usize,
    frames: usize,
    global: f64,
    local: &[f64; 8],
    out: &mut [f32],
) -> Result<()> {
    check_same_shape(x, dims, frames, out)?;
    check_finite(x, "sequence")?;
    if !global.is_finite() || local.iter().any(|s| !s.is_finite()) {
        return Err(Error::NonFinite("limb scales"));
    }
    let idx = |j: usize, c: usize, t: usize| (j * dims + c) * frames + t;
    out.copy_from_slice(x);
    for c in 0..dims {
        for t in 0..frames {
            let mut acc = [0.0f64; JOINTS];
            for &l in &SCALE_ORDER {
                let (child, parent) = LIMBS[l];
                let limb = f64::from(x[idx(child, c, t)]) - f64::from(x[idx(parent, c, t)]);
                let delta = limb * global * local[LIMB_COEF[l]] - limb;
                for &j in DEPENDENTS[l] {
                    acc[j] += delta;
                }
            }
            for (j, a) in acc.iter().enumerate() {
                out[idx(j, c, t)] = (f64::from(x[idx(j, c, t)]) + a) as f32;
            }
        }
    }
    Ok(())
}

/// The 8 limb lengths of a 2D sequence as the official `get_limb_lengths` takes them: each
/// limb's longest length over the frames, left and right paired by their maximum.
pub fn limb_lengths_2d(x: &[f32], frames: usize) -> Result<[f64; 8]> {
    check_len(
        x.len(),
        elems(&[JOINTS, 2, frames])?,
        "sequence must be (15, 2, frames)",
    )?;
    if frames == 0 {
        return Err(Error::SequenceTooShort { frames, min: 1 });
    }
    check_finite(x, "sequence")?;
    let mut longest = [0.0f64; 14];
    for (l, &(child, parent)) in LIMBS.iter().enumerate() {
        for t in 0..frames {
            let d = |c: usize| {
                f64::from(x[(child * 2 + c) * frames + t])
                    - f64::from(x[(parent * 2 + c) * frames + t])
            };
            longest[l] = longest[l].max(libm::hypot(d(0), d(1)));
        }
    }
    let mut out = [0.0f64; 8];
    for (l, &len) in longest.iter().enumerate() {
        out[LIMB_COEF[l]] = out[LIMB_COEF[l]].max(len);
    }
    Ok(out)
}

/// Per-coefficient scales taking limb lengths `from` to `to` (`from` floored at 1e-3, as
/// the official `limb_norm`).
fn length_ratios(from: &[f64; 8], to: &[f64; 8]) -> [f64; 8] {
    core::array::from_fn(|i| to[i] / from[i].max(1e-3))
}

/// The paper's "limb normalisation" baseline (official `limb_norm`): scale each limb of
/// `source` to the target's length (lengths floored at 1e-3). Both are `(15, 2, T)`.
pub fn limb_norm(
    source: &[f32],
    source_frames: usize,
    target: &[f32],
    target_frames: usize,
    out: &mut [f32],
) -> Result<()> {
    let a = limb_lengths_2d(source, source_frames)?;
    let b = limb_lengths_2d(target, target_frames)?;
    scale_limbs(source, 2, source_frames, 1.0, &length_ratios(&a, &b), out)
}

/// Like [`limb_lengths_2d`] but each limb's length is the `q`-quantile over the frames
/// (`q = 1` is the maximum, as there): a detector's outlier joints make a few frames' limbs
/// far too long, and the maximum takes exactly those. Left and right pair by their maximum.
/// Exact (the smallest length with at least `⌈q·T⌉` frames at or below it), found by
/// bisection over the values, so it needs no buffer.
pub fn limb_lengths_quantile_2d(x: &[f32], frames: usize, q: f64) -> Result<[f64; 8]> {
    check_len(
        x.len(),
        elems(&[JOINTS, 2, frames])?,
        "sequence must be (15, 2, frames)",
    )?;
    if frames == 0 {
        return Err(Error::SequenceTooShort { frames, min: 1 });
    }
    if !(q > 0.0 && q <= 1.0) {
        return Err(Error::InvalidArgument("quantile must be in (0, 1]"));
    }
    check_finite(x, "sequence")?;
    // The rank asked for, 1-based: at least `need` lengths are <= the answer.
    let need = libm::ceil(q * frames as f64).clamp(1.0, frames as f64) as usize;
    let mut out = [0.0f64; 8];
    for (l, &(child, parent)) in LIMBS.iter().enumerate() {
        let len = |t: usize| {
            let d = |c: usize| {
                f64::from(x[(child * 2 + c) * frames + t])
                    - f64::from(x[(parent * 2 + c) * frames + t])
            };
            libm::hypot(d(0), d(1))
        };
        // Invariant: fewer than `need` lengths are <= lo, at least `need` are <= hi.
        let (mut lo, mut hi) = (-1.0f64, (0..frames).map(len).fold(0.0, f64::max));
        for _ in 0..64 {
            let mid = 0.5 * (lo + hi);
            if mid <= lo || mid >= hi {
                break;
            }
            if (0..frames).filter(|&t| len(t) <= mid).count() >= need {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        // The answer is the smallest length above `lo`.
        let v = (0..frames)
            .map(len)
            .filter(|&v| v > lo)
            .fold(f64::INFINITY, f64::min);
        out[LIMB_COEF[l]] = out[LIMB_COEF[l]].max(v);
    }
    Ok(out)
}

/// Longest window [`median_filter`] takes: `2 * MAX_MEDIAN_RADIUS + 1` frames.
pub const MAX_MEDIAN_RADIUS: usize = 8;

/// Temporal median filter of every coordinate of a `(15, dims, T)` sequence over windows
/// of `2·radius + 1` frames (shrunk at the ends), which removes a detector's outlier
/// joints that last at most `radius` frames and leaves steady motion alone.
pub fn median_filter(
    x: &[f32],
    dims: usize,
    frames: usize,
    radius: usize,
    out: &mut [f32],
) -> Result<()> {
    check_same_shape(x, dims, frames, out)?;
    if radius > MAX_MEDIAN_RADIUS {
        return Err(Error::InvalidArgument("median radius must be at most 8"));
    }
    check_finite(x, "sequence")?;
    let mut win = [0f32; 2 * MAX_MEDIAN_RADIUS + 1];
    for (src, dst) in x.chunks_exact(frames).zip(out.chunks_exact_mut(frames)) {
        for (t, o) in dst.iter_mut().enumerate() {
            let (a, b) = (t.saturating_sub(radius), (t + radius + 1).min(frames));
            let w = &mut win[..b - a];
            w.copy_from_slice(&src[a..b]);
            w.sort_unstable_by(f32::total_cmp);
            let n = w.len();
            *o = if n % 2 == 1 {
                w[n / 2]
            } else {
                0.5 * (w[n / 2 - 1] + w[n / 2])
            };
        }
    }
    Ok(())
}

/// Robust limb normalisation: [`limb_norm`] on the median-filtered source (window
/// `2·radius + 1`), with limb lengths taken as the `q`-quantile over frames of both
/// median-filtered sequences instead of the maximum. `radius = 0, q = 1` is [`limb_norm`].
/// `scratch` holds `30 · max(source_frames, target_frames)` values.
#[allow(clippy::too_many_arguments)]
pub fn limb_norm_robust(
    source: &[f32],
    source_frames: usize,
    target: &[f32],
    target_frames: usize,
    radius: usize,
    q: f64,
    out: &mut [f32],
    scratch: &mut [f32],
) -> Result<()> {
    if source_frames == 0 || target_frames == 0 {
        return Err(Error::SequenceTooShort { frames: 0, min: 1 });
    }
    let (ns, nt) = (
        elems(&[JOINTS, 2, source_frames])?,
        elems(&[JOINTS, 2, target_frames])?,
    );
    check_len(
        scratch.len(),
        ns.max(nt),
        "scratch must be (15, 2, max(frames))",
    )?;
    check_len(out.len(), ns, "output must match the source")?;
    median_filter(target, 2, target_frames, radius, &mut scratch[..nt])?;
    let b = limb_lengths_quantile_2d(&scratch[..nt], target_frames, q)?;
    median_filter(source, 2, source_frames, radius, &mut scratch[..ns])?;
    let a = limb_lengths_quantile_2d(&scratch[..ns], source_frames, q)?;
    scale_limbs(
        &scratch[..ns],
        2,
        source_frames,
        1.0,
        &length_ratios(&a, &b),
        out,
    )
}

/// The Everybody-Dance-Now global transform, the paper's other rule-based baseline (official
/// `lib/util/global_norm.py`): from the time-mean poses, the vertical scale is the ratio of
/// the target's to the source's nose-to-mid-ankle height, and the source's base point (box
/// centre x, lowest y) moves onto the target's; x is translated, not scaled, as there.
/// Both are `(15, 2, T)`; `out` is `(15, 2, source_frames)`.
pub fn global_norm(
    source: &[f32],
    source_frames: usize,
    target: &[f32],
    target_frames: usize,
    out: &mut [f32],
) -> Result<()> {
    check_len(
        source.len(),
        elems(&[JOINTS, 2, source_frames])?,
        "source must be (15, 2, frames)",
    )?;
    check_len(
        target.len(),
        elems(&[JOINTS, 2, target_frames])?,
        "target must be (15, 2, frames)",
    )?;
    check_len(out.len(), source.len(), "output must match the source")?;
    if source_frames == 0 || target_frames == 0 {
        return Err(Error::SequenceTooShort { frames: 0, min: 1 });
    }
    check_finite(source, "source")?;
    check_finite(target, "target")?;
    let mean = |x: &[f32], n: usize| -> [[f64; 2]; JOINTS] {
        core::array::from_fn(|j| {
            core::array::from_fn(|c| {
                x[(j * 2 + c) * n..][..n]
                    .iter()
                    .map(|&v| f64::from(v))
                    .sum::<f64>()
                    / n as f64
            })
        })
    };
    let height = |p: &[[f64; 2]; JOINTS]| {
        let d = |c: usize| (p[14][c] + p[11][c]) / 2.0 - p[0][c];
        libm::hypot(d(0), d(1))
    };
    let base = |p: &[[f64; 2]; JOINTS]| {
        let (lo, hi) = p
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), q| {
                (lo.min(q[0]), hi.max(q[0]))
            });
        [
            (lo + hi) / 2.0,
            p.iter().fold(f64::NEG_INFINITY, |m, q| m.max(q[1])),
        ]
    };
    let (ms, mt) = (mean(source, source_frames), mean(target, target_frames));
    let hs = height(&ms);
    if !(hs > 0.0 && hs.is_finite()) {
        return Err(Error::InvalidArgument(
            "source has zero nose-to-ankle height",
        ));
    }
    let k = [1.0, height(&mt) / hs];
    let (bs, bt) = (base(&ms), base(&mt));
    for j in 0..JOINTS {
        for c in 0..2 {
            let row = (j * 2 + c) * source_frames;
            for (o, &v) in out[row..][..source_frames]
                .iter_mut()
                .zip(&source[row..][..source_frames])
            {
                *o = ((f64::from(v) - bs[c]) * k[c] + bt[c]) as f32;
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn postprocess_inverts_preprocess() {
        let frames = 5;
        let mut raw = [0f32; 150];
        for (i, v) in raw.iter_mut().enumerate() {
            *v = ((i * 37) % 101) as f32 + 0.5 * i as f32;
        }
        // Neck and mid-hip are recomputed by preprocess; make them consistent first.
        for c in 0..2 {
            for t in 0..frames {
                let g = |raw: &[f32], j: usize| raw[(j * 2 + c) * frames + t];
                raw[(2 + c) * frames + t] = (g(&raw, 2) + g(&raw, 5)) / 2.0;
                raw[(16 + c) * frames + t] = (g(&raw, 9) + g(&raw, 12)) / 2.0;
            }
        }
        let mean: [f32; 45] = core::array::from_fn(|i| i as f32 * 0.3 - 4.0);
        let std: [f32; 45] = core::array::from_fn(|i| 1.0 + i as f32 * 0.1);
        let stats = Stats {
            mean: &mean,
            std: &std,
        };
        let mut learn = [0f32; 150];
        let unit = unit_for_height(1024.0).unwrap();
        let start = preprocess(&raw, frames, unit, stats, &mut learn).unwrap();
        let mut back = [0f32; 150];
        // The velocity row already carries v[0] = 0, so the track starts at `start`.
        postprocess(
            &learn,
            2,
            frames,
            [start[0], start[1], 0.0],
            unit,
            stats,
            &mut back,
        )
        .unwrap();
        for (a, b) in raw.iter().zip(&back) {
            assert!((a - b).abs() < 1e-3, "{a} vs {b}");
        }
    }

    #[test]
    fn limb_scaling_by_one_is_identity_and_by_two_doubles_limbs() {
        let frames = 3;
        let x: [f32; 90] = core::array::from_fn(|i| ((i * 13) % 29) as f32);
        let mut y = [0f32; 90];
        scale_limbs(&x, 2, frames, 1.0, &[1.0; 8], &mut y).unwrap();
        assert_eq!(x, y);
        scale_limbs(&x, 2, frames, 2.0, &[1.0; 8], &mut y).unwrap();
        for &(child, parent) in &LIMBS {
            for c in 0..2 {
                for t in 0..frames {
                    let l = |v: &[f32]| {
                        v[(child * 2 + c) * frames + t] - v[(parent * 2 + c) * frames + t]
                    };
                    assert!((l(&y) - 2.0 * l(&x)).abs() < 1e-4);
                }
            }
        }
        // The hip does not move.
        for t in 0..frames {
            assert_eq!(y[16 * frames + t], x[16 * frames + t]);
        }
    }
}
