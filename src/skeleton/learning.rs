//! The learning space the network reads, on the [`crate::joints`] layout: pixels to
//! normalised rows, and back.

use super::*;

/// The dataset statistics of the learning space: `(15, 3)` each, rows in learning-space
/// order, columns horizontal, depth, vertical.
#[derive(Clone, Copy, Debug)]
pub struct Stats<'a> {
    pub mean: &'a [f32],
    pub std: &'a [f32],
}

impl Stats<'_> {
    #[inline]
    pub(super) fn get(&self, row: usize, col: usize) -> (f64, f64) {
        (
            f64::from(self.mean[row * 3 + col]),
            f64::from(self.std[row * 3 + col]),
        )
    }
}

/// Statistics column of coordinate `c` of a `dims`-D sequence (2D uses columns 0 and 2).
#[inline]
pub(super) fn stat_col(dims: usize, c: usize) -> usize {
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
    // Finite pixels at a finite scale can still leave f32 (a joint near f32::MAX).
    check_finite(
        out,
        "learning-space output (inputs too large for f32 at this scale)",
    )?;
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
    check_finite(out, "joint output (inputs too large for f32)")
}

/// Learning-space rows of a left/right pair of joints (shoulders to wrists, hips to ankles).
const MIRROR_PAIRS: [(usize, usize); 6] = [(2, 5), (3, 6), (4, 7), (8, 11), (9, 12), (10, 13)];

/// The same motion seen in a mirror (`mirror`: horizontal negated, left and right swapped)
/// and/or played backwards (`reverse`), in place on normalised learning rows
/// `(15·dims, frames)` (`dims` 2 or 3; horizontal is coordinate 0). Each is its own
/// inverse, so the same call maps a network output of a flipped input back. A reversed
/// velocity row is `v'[t] = −v[frames − t]` (and `v'[0] = −v[0]`): the hip track run
/// backwards.
pub(crate) fn flip(
    x: &mut [f32],
    dims: usize,
    frames: usize,
    stats: Stats<'_>,
    mirror: bool,
    reverse: bool,
) {
    if !(mirror || reverse) {
        return;
    }
    let n = frames;
    let rows = |x: &mut [f32], f: &dyn Fn(usize, usize, &mut [f32])| {
        for (ch, row) in x.chunks_exact_mut(n).enumerate().take(dims * JOINTS) {
            f(ch / dims, ch % dims, row);
        }
    };
    let vel = JOINTS - 1;
    rows(x, &|r, c, row| {
        let (m, s) = stats.get(r, stat_col(dims, c));
        let sign = if (mirror && c == 0) != (reverse && r == vel) {
            -1.0
        } else {
            1.0
        };
        for v in row.iter_mut() {
            *v = ((f64::from(*v) * s + m) * sign) as f32;
        }
        if reverse {
            let tail = if r == vel { &mut row[1..] } else { row };
            tail.reverse();
        }
    });
    if mirror {
        for (a, b) in MIRROR_PAIRS {
            let (lo, hi) = x.split_at_mut(b * dims * n);
            lo[a * dims * n..][..dims * n].swap_with_slice(&mut hi[..dims * n]);
        }
    }
    rows(x, &|r, c, row| {
        let (m, s) = stats.get(r, stat_col(dims, c));
        for v in row.iter_mut() {
            *v = ((f64::from(*v) - m) / s) as f32;
        }
    });
}

/// The 30 channels of 2D learning rows `(30, frames)` beside those of `dst` `(30, len)`.
pub(super) fn rows_2d<'a>(
    src: &'a [f32],
    frames: usize,
    dst: &'a mut [f32],
    len: usize,
) -> impl Iterator<Item = (usize, (&'a [f32], &'a mut [f32]))> {
    src.chunks_exact(frames)
        .zip(dst.chunks_exact_mut(len))
        .enumerate()
        .take(2 * JOINTS)
}

/// Normalised learning rows `(30, frames)` → `(30, frames + 2·hold)` in `dst`: the first
/// pose held still for `hold` frames before the clip and the last for `hold` after it
/// (joints repeated, the hip's velocity zero), as a performer standing before and after.
pub(crate) fn hold_edges(
    src: &[f32],
    frames: usize,
    hold: usize,
    stats: Stats<'_>,
    dst: &mut [f32],
) {
    let len = frames + 2 * hold;
    let vel = JOINTS - 1;
    for (ch, (s, d)) in rows_2d(src, frames, dst, len) {
        let (r, c) = (ch / 2, ch % 2);
        let (first, last) = if r == vel {
            let (m, sd) = stats.get(r, stat_col(2, c));
            let still = (-m / sd) as f32;
            (still, still)
        } else {
            (s[0], s[frames - 1])
        };
        d[..hold].fill(first);
        d[hold..hold + frames].copy_from_slice(s);
        d[hold + frames..].fill(last);
    }
}
