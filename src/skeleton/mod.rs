//! The 15-joint skeleton (this file), the learning space the network reads and its inverse
//! (`learning`), limb scaling and limb normalisation (`limbs`) and the robust baselines
//! (`baselines`), on the joint layout of [`crate::joints`]. Raw sequences are `(15, D, T)` channel-major `f32`: value
//! `raw[(joint * D + coord) * T + t]`, pixels, y down. Arithmetic is `f64` throughout, as
//! the official numpy code's is, and the hip track is accumulated in `f64`.

#![forbid(unsafe_code)]

use crate::error::{check_finite, check_len, elems, Error, Result};

mod baselines;
mod learning;
mod limbs;
mod speeds;

pub use baselines::*;
pub use learning::*;
pub use limbs::*;
pub(crate) use speeds::*;

pub use crate::joints::{HIP, JOINTS, JOINT_NAMES, LEARN_2D, LEARN_3D};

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
