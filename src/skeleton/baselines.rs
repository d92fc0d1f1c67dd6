//! The robust rule-based baselines: a temporal median filter, robust limb normalisation
//! and Everybody-Dance-Now's global transform.

use super::limbs::length_ratios;
use super::*;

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
    check_finite(out, "output (inputs too large for f32)")
}
