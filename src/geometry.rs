//! Novel views: the body basis of a 3D joint sequence and the Rodrigues rotate-and-project
//! of the official `get_body_basis`, `rotate_basis_euler` and `rotate_and_maybe_project_world`.
//! Sequences are `(15, 3, T)` (horizontal, depth, vertical) or `(15, 2, T)` projected.
//! Cross products are taken per sequence (the official code crosses along the batch axis for
//! a batch of exactly 3; that defect is not reproduced).

#![forbid(unsafe_code)]

use crate::error::{check_finite, check_len, Error, Result};
use crate::skeleton::JOINTS;

/// A 3×3 matrix, row-major.
pub type Mat3 = [[f64; 3]; 3];

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn normalise(v: [f64; 3]) -> Result<[f64; 3]> {
    let n = libm::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if !(n > 1e-12 && n.is_finite()) {
        return Err(Error::InvalidArgument(
            "degenerate body basis (hips and shoulders coincide or are vertical)",
        ));
    }
    Ok([v[0] / n, v[1] / n, v[2] / n])
}

fn matmul(a: &Mat3, b: &Mat3) -> Mat3 {
    core::array::from_fn(|i| core::array::from_fn(|j| (0..3).map(|k| a[i][k] * b[k][j]).sum()))
}

/// The body basis, columns = body axes `x, y, z`: `h` = time mean of
/// `((X2 − X5) + (X9 − X12)) / 2`, normalised; `z = (0, 0, 1)`; `y = normalise(h × z)`;
/// `x = y × z`. `x` is `(15, 3, T)`.
pub fn body_basis(x: &[f32], frames: usize) -> Result<Mat3> {
    check_len(
        x.len(),
        JOINTS * 3 * frames,
        "3D sequence must be (15, 3, frames)",
    )?;
    if frames == 0 {
        return Err(Error::SequenceTooShort { frames, min: 1 });
    }
    check_finite(x, "3D sequence")?;
    let mut h = [0.0f64; 3];
    for (c, hc) in h.iter_mut().enumerate() {
        let at = |j: usize, t: usize| f64::from(x[(j * 3 + c) * frames + t]);
        let sum: f64 = (0..frames)
            .map(|t| (at(2, t) - at(5, t) + at(9, t) - at(12, t)) / 2.0)
            .sum();
        *hc = sum / frames as f64;
    }
    let h = normalise(h)?;
    let z = [0.0, 0.0, 1.0];
    let y = normalise(cross(h, z))?;
    let xa = cross(y, z);
    Ok(core::array::from_fn(|i| [xa[i], y[i], z[i]]))
}

/// The rotated basis `B · Rxᵀ · Rz` for angles `(ax, ay, az)` (radians): `Rx` turns by `ax`
/// about the first row of `B` (Rodrigues), `Rz` by `az` about the vertical; `ay` is
/// ignored, as in the official code.
pub fn rotate_basis(basis: &Mat3, angles: [f64; 3]) -> Mat3 {
    let (sx, cx) = libm::sincos(angles[0]);
    let (sz, cz) = libm::sincos(angles[2]);
    let a = basis[0];
    let cpm: Mat3 = [[0.0, -a[2], a[1]], [a[2], 0.0, -a[0]], [-a[1], a[0], 0.0]];
    let rx: Mat3 = core::array::from_fn(|i| {
        core::array::from_fn(|j| {
            let eye = if i == j { 1.0 } else { 0.0 };
            cx * eye + sx * cpm[i][j] + (1.0 - cx) * a[i] * a[j]
        })
    });
    let rxt: Mat3 = core::array::from_fn(|i| core::array::from_fn(|j| rx[j][i]));
    let rz: Mat3 = [[cz, sz, 0.0], [-sz, cz, 0.0], [0.0, 0.0, 1.0]];
    matmul(&matmul(basis, &rxt), &rz)
}

/// Seen from `angles` relative to the body basis (official `rotate_and_maybe_project_world`
/// with `body_reference`): `out = B'[rows] · X` per joint and frame, where `rows` is
/// `[0, 2]` when `project` (output `(15, 2, T)`) and `[0, 1, 2]` otherwise (`(15, 3, T)`).
pub fn rotate_and_project(
    x: &[f32],
    frames: usize,
    angles: [f64; 3],
    project: bool,
    out: &mut [f32],
) -> Result<()> {
    // angles[1] is ignored (the official code ignores it), so any value passes.
    if !(angles[0].is_finite() && angles[2].is_finite()) {
        return Err(Error::NonFinite("angles"));
    }
    let basis = rotate_basis(&body_basis(x, frames)?, angles);
    let rows: &[usize] = if project { &[0, 2] } else { &[0, 1, 2] };
    let dims = rows.len();
    check_len(
        out.len(),
        JOINTS * dims * frames,
        "output must be (15, 2 or 3, frames)",
    )?;
    for j in 0..JOINTS {
        for t in 0..frames {
            let p: [f64; 3] = core::array::from_fn(|c| f64::from(x[(j * 3 + c) * frames + t]));
            for (r, &row) in rows.iter().enumerate() {
                let b = basis[row];
                out[(j * dims + r) * frames + t] = (b[0] * p[0] + b[1] * p[1] + b[2] * p[2]) as f32;
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn basis_of_a_body_facing_depth_is_orthonormal() {
        let frames = 2;
        let mut x = [0f32; 90];
        // Right joints at +x, left joints at -x, tilted a little in depth.
        for t in 0..frames {
            for (j, sx) in [(2, 1.0), (5, -1.0), (9, 1.0), (12, -1.0)] {
                x[(j * 3) * frames + t] = sx;
                x[(j * 3 + 1) * frames + t] = 0.1 * sx;
            }
        }
        let b = body_basis(&x, frames).unwrap();
        for i in 0..3 {
            for j in 0..3 {
                let d: f64 = (0..3).map(|k| b[k][i] * b[k][j]).sum();
                assert!((d - if i == j { 1.0 } else { 0.0 }).abs() < 1e-12);
            }
        }
        // Zero angles keep the basis; a quarter turn about the vertical swaps x and y.
        let r = rotate_basis(&b, [0.0, 0.0, 0.0]);
        assert_eq!(r, b);
        let q = rotate_basis(&b, [0.0, 0.0, core::f64::consts::FRAC_PI_2]);
        for i in 0..3 {
            assert!((q[i][0] + b[i][1]).abs() < 1e-12 && (q[i][1] - b[i][0]).abs() < 1e-12);
        }
    }
}

/// The chain whose mean length over a clip measures the body in [`joints3d_to_metres`]:
/// nose–neck–mid-hip, then each leg's hip–knee–ankle (the two legs averaged).
const HEIGHT_SPINE: [(usize, usize); 2] = [(0, 1), (1, 8)];
const HEIGHT_LEGS: [(usize, usize); 4] = [(9, 10), (10, 11), (12, 13), (13, 14)];

/// Share of an adult's stature that chain spans (nose at about 0.93 of the stature, ankles
/// at 0.04, the segments nearly straight when standing).
pub const CHAIN_PER_STATURE: f64 = 0.9;

/// Rescales 3D joints `(15, 3, T)` (as [`crate::Pipeline::retarget_joints3d`] writes them, y up)
/// to metres for a person `stature_m` tall: the mean length over the clip of the chain
/// nose–neck–mid-hip–knee–ankle becomes [`CHAIN_PER_STATURE`]` · stature_m` (segment
/// lengths, so the pose does not matter). The origin moves to the first frame's mid-hip in x
/// and z and to the lowest ankle of the clip in y (the floor). Returns the factor applied
/// (metres per input unit).
pub fn joints3d_to_metres(
    x: &[f32],
    frames: usize,
    stature_m: f64,
    out: &mut [f32],
) -> Result<f64> {
    crate::skeleton::check_same_shape(x, 3, frames, out)?;
    check_finite(x, "joints")?;
    if !(stature_m.is_finite() && stature_m > 0.0) {
        return Err(Error::InvalidArgument(
            "stature must be a positive number of metres",
        ));
    }
    let at = |j: usize, c: usize, t: usize| f64::from(x[(j * 3 + c) * frames + t]);
    let dist = |(a, b): (usize, usize), t: usize| {
        let d2 = (0..3)
            .map(|c| (at(a, c, t) - at(b, c, t)) * (at(a, c, t) - at(b, c, t)))
            .sum::<f64>();
        libm::sqrt(d2)
    };
    let mut chain = 0.0;
    for t in 0..frames {
        chain += HEIGHT_SPINE.iter().map(|&p| dist(p, t)).sum::<f64>()
            + 0.5 * HEIGHT_LEGS.iter().map(|&p| dist(p, t)).sum::<f64>();
    }
    let chain = chain / frames as f64;
    if !(chain.is_finite() && chain > 0.0) {
        return Err(Error::InvalidArgument("the body has no extent to scale"));
    }
    let k = CHAIN_PER_STATURE * stature_m / chain;
    let floor = (0..frames)
        .flat_map(|t| [at(11, 1, t), at(14, 1, t)])
        .fold(f64::INFINITY, f64::min);
    let origin = [at(8, 0, 0), floor, at(8, 2, 0)];
    for j in 0..15 {
        for (c, o) in origin.iter().enumerate() {
            for t in 0..frames {
                out[(j * 3 + c) * frames + t] = ((at(j, c, t) - o) * k) as f32;
            }
        }
    }
    check_finite(out, "joints in metres (a body too small for its motion)")?;
    Ok(k)
}

#[cfg(test)]
mod metres_tests {
    use super::*;

    /// A standing body whose chain is 90 units: at stature 1.8 m every unit is 1.8 cm, the
    /// floor is the ankles and the first mid-hip is the origin in x and z.
    #[test]
    fn joints3d_to_metres_scales_to_the_stature() {
        // (x, y up, z) of the 15 joints, nose 10 above the neck, neck 30 above the
        // mid-hip, thigh and shin 25 each (chain 10 + 30 + 50 = 90).
        let pose: [[f32; 3]; 15] = [
            [0.0, 140.0, 0.0],
            [0.0, 130.0, 0.0],
            [-20.0, 130.0, 0.0],
            [-40.0, 130.0, 0.0],
            [-60.0, 130.0, 0.0],
            [20.0, 130.0, 0.0],
            [40.0, 130.0, 0.0],
            [60.0, 130.0, 0.0],
            [0.0, 100.0, 0.0],
            [-10.0, 100.0, 0.0],
            [-10.0, 75.0, 0.0],
            [-10.0, 50.0, 0.0],
            [10.0, 100.0, 0.0],
            [10.0, 75.0, 0.0],
            [10.0, 50.0, 0.0],
        ];
        let frames = 2;
        let mut x = [0f32; 90];
        for (j, p) in pose.iter().enumerate() {
            for c in 0..3 {
                for t in 0..frames {
                    x[(j * 3 + c) * frames + t] = p[c] + t as f32;
                }
            }
        }
        let mut out = [0f32; 90];
        let k = joints3d_to_metres(&x, frames, 1.8, &mut out).unwrap();
        assert!((k - 0.018).abs() < 1e-12);
        // Mid-hip at frame 0: x, z origin; ankles at frame 0 on the floor; frame 1 moved
        // by one unit in each axis.
        assert!(out[(8 * 3) * frames].abs() < 1e-6 && out[(8 * 3 + 2) * frames].abs() < 1e-6);
        assert!(out[(11 * 3 + 1) * frames].abs() < 1e-6);
        assert!((out[(3 + 1) * frames] - 80.0 * 0.018).abs() < 1e-5);
        assert!((out[(8 * 3) * frames + 1] - 0.018).abs() < 1e-6);
        assert!(joints3d_to_metres(&x, frames, 0.0, &mut out).is_err());
        assert!(joints3d_to_metres(&x, frames, f64::NAN, &mut out).is_err());
        assert!(joints3d_to_metres(&x[..60], frames, 1.8, &mut out).is_err());
    }
}
