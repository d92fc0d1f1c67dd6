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
