//! Readings of one source at several speeds (`Options::half_speed`,
//! `Options::adaptive_speed`): the source slowed down in the learning space, a slowed
//! reading added back at full speed, and the frame-by-frame choice of how many readings
//! to average, made from the network's reconstruction of the source itself.

use super::learning::{rows_2d, stat_col};
use super::*;

/// The speeds `adaptive_speed` reads at, as slow-down factors: 1, 1/2 and 1/3.
pub(crate) const ADAPTIVE_SPEEDS: [usize; 3] = [1, 2, 3];

/// Half-width in frames of the window over which the readings' reconstruction errors are
/// compared (33 frames, about a second at 30 fps).
const CHOICE_WINDOW: usize = 16;
/// Half-width in frames over which a choice is blended into the next.
const CHOICE_BLEND: usize = 4;
/// Distances this share of the least apart count as a tie: the weight of each mean is
/// `exp(−(d − d_min) / (CHOICE_TIE · d_min))`, so a clear winner takes the frame and
/// near-equal means share it (a real detector's track, whose readings all reconstruct it
/// alike, gets no switching on noise).
const CHOICE_TIE: f64 = 0.01;
/// σ (frames) of the smoothing of the source the reconstructions are compared with: it
/// takes a detector's frame-to-frame jitter out of the comparison.
const CHOICE_SIGMA: f64 = 1.0;

/// Normalised 2D learning rows `(30, frames)` → the same motion `slow` times slower,
/// `(30, slow·(frames − 1) + 1)` in `dst`: `slow − 1` frames between each pair, as the
/// pixels' linear interpolation gives them (joints about the hip interpolated, each step
/// of the hip split into `slow` equal parts).
pub(crate) fn slow_down(
    src: &[f32],
    frames: usize,
    slow: usize,
    stats: Stats<'_>,
    dst: &mut [f32],
) {
    let len = slow * (frames - 1) + 1;
    let vel = JOINTS - 1;
    let k = slow as f64;
    for (ch, (s, d)) in rows_2d(src, frames, dst, len) {
        let r = ch / 2;
        d[0] = s[0];
        if r == vel {
            let (m, sd) = stats.get(r, stat_col(2, ch % 2));
            for (t, &v) in s.iter().enumerate().skip(1) {
                let part = (((f64::from(v) * sd + m) / k - m) / sd) as f32;
                d[slow * (t - 1) + 1..][..slow].fill(part);
            }
        } else {
            for (t, w) in s.windows(2).enumerate() {
                let (a, b) = (f64::from(w[0]), f64::from(w[1]));
                for i in 1..slow {
                    let f = i as f64 / k;
                    d[slow * t + i] = (a + (b - a) * f) as f32;
                }
                d[slow * (t + 1)] = w[1];
            }
        }
    }
}

/// Adds a reading of normalised output rows `(45, ·)` (row `r` at `x[r·stride + from..]`) at
/// full speed into `sum` `(45, frames)`: the frames themselves (`slow` = 1), or every
/// `slow`-th frame of a slowed reading (`slow·(frames − 1) + 1` frames), each step of the
/// hip the sum of its `slow` parts, so the hip track is the slow track's every `slow`-th
/// point.
pub(crate) fn add_reading(
    x: &[f32],
    stride: usize,
    from: usize,
    slow: usize,
    stats: Stats<'_>,
    sum: &mut [f32],
) {
    let frames = sum.len() / LEARN_3D;
    let vel = JOINTS - 1;
    for (ch, s) in sum.chunks_exact_mut(frames).enumerate() {
        let row = &x[ch * stride + from..];
        if slow == 1 {
            s.iter_mut().zip(row).for_each(|(s, v)| *s += v);
        } else if ch / 3 == vel {
            let (m, sd) = stats.get(vel, ch % 3);
            let extra = (slow - 1) as f64 * m / sd;
            s[0] += row[0];
            for (t, s) in s.iter_mut().enumerate().skip(1) {
                let parts = &row[slow * (t - 1) + 1..][..slow];
                *s += (parts.iter().map(|&v| f64::from(v)).sum::<f64>() + extra) as f32;
            }
        } else {
            s.iter_mut()
                .zip(row.iter().step_by(slow))
                .for_each(|(s, v)| *s += v);
        }
    }
}

/// `f32`s of scratch [`choose_speeds`] takes for `n` frames and `k` readings.
pub(crate) fn choice_scratch_len(n: usize, k: usize) -> usize {
    LEARN_2D * n + 3 * k * n
}

/// Frame-by-frame choice among the means of the first 1, 2, …, `k` readings of a source,
/// written into `out` `(45, n)`: at each frame, the mean whose reconstruction of the source
/// (`recon`: `k` sums of `members` decoded readings `(45, n)` with the source's own body
/// code) is nearest the source (`source`: its normalised rows `(30, n)`, lightly smoothed
/// here) over the surrounding [`CHOICE_WINDOW`] frames (near ties shared:
/// [`CHOICE_TIE`]), blended into the next choice over [`CHOICE_BLEND`] frames, applied to
/// the retargeted readings (`readings`, `k` sums of `members` like `recon`). Distances are in
/// the learning space's units (pixels at its frame scale), over the 14 joints about the hip.
#[allow(clippy::too_many_arguments)]
pub(crate) fn choose_speeds(
    readings: &[f32],
    recon: &[f32],
    source: &[f32],
    n: usize,
    k: usize,
    members: usize,
    stats: Stats<'_>,
    out: &mut [f32],
    scratch: &mut [f32],
) -> Result<()> {
    let (smooth, rest) = scratch.split_at_mut(LEARN_2D * n);
    let (err, rest) = rest.split_at_mut(k * n);
    let (local, weight) = rest.split_at_mut(k * n);
    crate::input::smooth(source, 2, n, CHOICE_SIGMA, smooth)?;
    let one = LEARN_3D * n;
    let per = 1.0 / members as f64;
    // err[c][t]: the distance of the mean of the first c + 1 reconstructions.
    for c in 0..k {
        let e = &mut err[c * n..][..n];
        e.fill(0.0);
        for r in 0..JOINTS - 1 {
            for d in 0..2 {
                let col = stat_col(2, d);
                let (_, sd) = stats.get(r, col);
                let want = &smooth[(2 * r + d) * n..][..n];
                for (t, e) in e.iter_mut().enumerate() {
                    let mean = (0..=c)
                        .map(|i| f64::from(recon[i * one + (3 * r + col) * n + t]))
                        .sum::<f64>()
                        * per
                        / (c + 1) as f64;
                    *e += ((mean - f64::from(want[t])).abs() * sd) as f32;
                }
            }
        }
    }
    for c in 0..k {
        box_mean(&err[c * n..][..n], CHOICE_WINDOW, &mut local[c * n..][..n]);
    }
    // Each mean's weight by its distance above the least (all of it to the least where
    // that is 0), then blended in time.
    for t in 0..n {
        let least = (0..k)
            .map(|c| f64::from(local[c * n + t]))
            .fold(f64::INFINITY, f64::min);
        let scale = CHOICE_TIE * least;
        for c in 0..k {
            let above = f64::from(local[c * n + t]) - least;
            err[c * n + t] = if scale > 0.0 {
                libm::exp(-above / scale) as f32
            } else {
                f32::from(u8::from(above == 0.0))
            };
        }
    }
    for c in 0..k {
        box_mean(&err[c * n..][..n], CHOICE_BLEND, &mut weight[c * n..][..n]);
    }
    for t in 0..n {
        let total: f64 = (0..k).map(|c| f64::from(weight[c * n + t])).sum();
        for c in 0..k {
            weight[c * n + t] = (f64::from(weight[c * n + t]) / total) as f32;
        }
    }
    for (ch, o) in out.chunks_exact_mut(n).enumerate() {
        for (t, o) in o.iter_mut().enumerate() {
            let (mut acc, mut run) = (0.0f64, 0.0f64);
            for c in 0..k {
                run += f64::from(readings[c * one + ch * n + t]);
                acc += f64::from(weight[c * n + t]) * run / (c + 1) as f64;
            }
            *o = (acc * per) as f32;
        }
    }
    Ok(())
}

/// Mean of `x` over `[t − w, t + w]` (cut at the ends) for every `t`, into `out`.
fn box_mean(x: &[f32], w: usize, out: &mut [f32]) {
    let n = x.len();
    for (t, o) in out.iter_mut().enumerate() {
        let (lo, hi) = (t.saturating_sub(w), (t + w + 1).min(n));
        let s: f64 = x[lo..hi].iter().map(|&v| f64::from(v)).sum();
        *o = (s / (hi - lo) as f64) as f32;
    }
}
