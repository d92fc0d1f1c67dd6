//! Limb scaling and limb lengths (on the [`crate::joints`] layout), and limb normalisation,
//! the rule the network is measured against.

use super::*;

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
    // Finite scales can still carry a joint beyond f32.
    check_finite(out, "output (scales too large for f32)")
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
pub(super) fn length_ratios(from: &[f64; 8], to: &[f64; 8]) -> [f64; 8] {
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
