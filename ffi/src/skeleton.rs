//! Pre/post-processing, novel views and limb scaling: the core's `skeleton` and `geometry`.

use crate::boundary::{count, guard, handle, put, slice, slice_mut_opt, workspace};
use crate::model::bytes;
use crate::model::tm_model;
use crate::run::output;
use crate::status::tm_status;

/// ======================================================================================
/// Learning space, geometry, the rule-based baselines, pose-detector tracks
/// ======================================================================================
///
/// tm_preprocess() :
/// Raw `(15, 2, frames)` pixels from a frame `height` pixels high -> the 2D learning space
/// `(30, frames)` (unit scale 512/height, neck and mid-hip recomputed, localised with the
/// velocity row, normalised with the model's statistics).
/// @param start_out NULL, or receives the frame-0 hip (scaled units) tm_postprocess() needs.
/// @return TM_OK, TM_NULL_PARAMETER, TM_INVALID_SHAPE or TM_BUFFER_TOO_SMALL (buffer lengths),
///         TM_WORKSPACE_TOO_SMALL, TM_MISALIGNED, TM_NON_FINITE (NaN/Inf input),
///         TM_SEQUENCE_TOO_SHORT, TM_INVALID_LENGTH or TM_INVALID_ARGUMENT.
///
/// Pointers: `raw` readable for `30*frames` floats; `out` writable for `out_len`; `start_out` NULL or
/// writable for 2 doubles.
#[no_mangle]
pub unsafe extern "C" fn tm_preprocess(
    model: *const tm_model,
    raw: *const f32,
    frames: usize,
    height: f64,
    out: *mut f32,
    out_len: usize,
    start_out: *mut f64,
) -> tm_status {
    guard(|| {
        // SAFETY: forwarded contracts.
        let m = &unsafe { handle(model) }?.inner;
        let n = count(&[30, frames])?;
        let (x, o, so) = unsafe {
            (
                slice(raw, n)?,
                output(out, out_len, n)?,
                slice_mut_opt(start_out, 2)?,
            )
        };
        let start = tm::skeleton::preprocess(
            x,
            frames,
            tm::skeleton::unit_for_height(height)?,
            m.stats(),
            o,
        )?;
        if let Some(so) = so {
            so.copy_from_slice(&start);
        }
        Ok(())
    })
}

/// tm_postprocess() :
/// Learning space `(15*dims, frames)` -> joints `(15, dims, frames)`: un-normalise, rebuild
/// the hip track `start + cumulative velocity` (in double), re-insert the hip, divide by
/// `divisor`. `dims` 2: a tm_retarget() output (with `start` from tm_preprocess() and
/// divisor 1, this is the official `postprocess`; divisor 512/height gives pixels). `dims`
/// 3: a decoder output; `start` NULL and divisor 1 give the official 3D world space.
/// @param start NULL (zeros) or `dims` doubles.
/// @return TM_OK, TM_NULL_PARAMETER, TM_INVALID_SHAPE or TM_BUFFER_TOO_SMALL (buffer lengths),
///         TM_WORKSPACE_TOO_SMALL, TM_MISALIGNED, TM_NON_FINITE (NaN/Inf input),
///         TM_SEQUENCE_TOO_SHORT, TM_INVALID_LENGTH or TM_INVALID_ARGUMENT.
///
/// Pointers: `learn` readable for `15*dims*frames` floats; `out` writable for `out_len`.
#[no_mangle]
pub unsafe extern "C" fn tm_postprocess(
    model: *const tm_model,
    learn: *const f32,
    dims: u32,
    frames: usize,
    start: *const f64,
    divisor: f64,
    out: *mut f32,
    out_len: usize,
) -> tm_status {
    guard(|| {
        // SAFETY: forwarded contracts.
        let m = &unsafe { handle(model) }?.inner;
        let d = match dims {
            2 => 2usize,
            3 => 3,
            _ => return Err(tm_status::TM_INVALID_ARGUMENT),
        };
        let n = count(&[15, d, frames])?;
        let mut s = [0.0f64; 3];
        if !start.is_null() {
            // SAFETY: non-null; the caller promises `dims` readable doubles.
            s[..d].copy_from_slice(unsafe { slice(start, d) }?);
        }
        let (x, o) = unsafe { (slice(learn, n)?, output(out, out_len, n)?) };
        Ok(tm::skeleton::postprocess(
            x,
            d,
            frames,
            s,
            divisor,
            m.stats(),
            o,
        )?)
    })
}

/// tm_rotate_project() :
/// A 3D joint sequence `(15, 3, frames)` (horizontal, depth, vertical) seen from `angles`
/// (3 doubles, radians, relative to the body basis; `angles[1]` ignored, as the official
/// `rotate_and_maybe_project_world`). `project` non-zero: `(15, 2, frames)`; zero: the
/// rotated `(15, 3, frames)`. Needs no model.
/// @return TM_OK, TM_NULL_PARAMETER, TM_INVALID_SHAPE or TM_BUFFER_TOO_SMALL (buffer lengths),
///         TM_MISALIGNED, TM_NON_FINITE (NaN/Inf input), TM_SEQUENCE_TOO_SHORT (0 frames) or
///         TM_INVALID_ARGUMENT.
///
/// Pointers: `world` readable for `45*frames` floats; `angles` for 3 doubles; `out` writable.
#[no_mangle]
pub unsafe extern "C" fn tm_rotate_project(
    world: *const f32,
    frames: usize,
    angles: *const f64,
    project: u32,
    out: *mut f32,
    out_len: usize,
) -> tm_status {
    guard(|| {
        let d = if project != 0 { 2 } else { 3 };
        // SAFETY: forwarded contracts.
        let (x, a, o) = unsafe {
            (
                slice(world, count(&[45, frames])?)?,
                slice(angles, 3)?,
                output(out, out_len, count(&[15, d, frames])?)?,
            )
        };
        Ok(tm::geometry::rotate_and_project(
            x,
            frames,
            [a[0], a[1], a[2]],
            project != 0,
            o,
        )?)
    })
}

/// tm_scale_limbs() :
/// Structural perturbation (official `scale_limbs`) of `x` `(15, dims, frames)`, dims 2 or 3:
/// each limb scaled by `global * local[coef]` (8 coefficients: neck, shoulders, arms,
/// forearms, spine, pelvis, thighs, shins), the joints below it moved along. Needs no model.
/// @return TM_OK, TM_NULL_PARAMETER, TM_INVALID_SHAPE or TM_BUFFER_TOO_SMALL (buffer lengths),
///         TM_MISALIGNED, TM_NON_FINITE (NaN/Inf input), TM_SEQUENCE_TOO_SHORT (0 frames) or
///         TM_INVALID_ARGUMENT.
///
/// Pointers: `x` readable for `15*dims*frames` floats; `local` for 8 doubles; `out` writable.
#[no_mangle]
pub unsafe extern "C" fn tm_scale_limbs(
    x: *const f32,
    dims: u32,
    frames: usize,
    global: f64,
    local: *const f64,
    out: *mut f32,
    out_len: usize,
) -> tm_status {
    guard(|| {
        let n = count(&[15, dims2or3(dims)?, frames])?;
        // SAFETY: forwarded contracts.
        let (x, l, o) = unsafe { (slice(x, n)?, slice(local, 8)?, output(out, out_len, n)?) };
        let l: &[f64; 8] = l.try_into().map_err(|_| tm_status::TM_NULL_PARAMETER)?;
        Ok(tm::skeleton::scale_limbs(
            x,
            dims as usize,
            frames,
            global,
            l,
            o,
        )?)
    })
}

/// `dims` of a `(15, dims, frames)` sequence: 2 or 3.
fn dims2or3(dims: u32) -> Result<usize, tm_status> {
    match dims {
        2 | 3 => Ok(dims as usize),
        _ => Err(tm_status::TM_INVALID_ARGUMENT),
    }
}

/// tm_limb_norm() :
/// The paper's "limb normalisation" baseline (official `limb_norm`): each limb of `src`
/// `(15, 2, frames_src)` scaled to the target's length (longest over frames, left/right
/// paired by max; a source limb shorter than 1e-3 counts as 1e-3). Output `(15, 2, frames_src)`. Needs no model.
/// @return TM_OK, TM_NULL_PARAMETER, TM_INVALID_SHAPE or TM_BUFFER_TOO_SMALL (buffer lengths),
///         TM_MISALIGNED, TM_NON_FINITE (NaN/Inf input), TM_SEQUENCE_TOO_SHORT (0 frames) or
///         TM_INVALID_ARGUMENT.
///
/// Pointers: `src`/`tgt` readable as shaped; `out` writable for `out_len` floats.
#[no_mangle]
pub unsafe extern "C" fn tm_limb_norm(
    src: *const f32,
    frames_src: usize,
    tgt: *const f32,
    frames_tgt: usize,
    out: *mut f32,
    out_len: usize,
) -> tm_status {
    guard(|| {
        let (ns, nt) = (count(&[30, frames_src])?, count(&[30, frames_tgt])?);
        // SAFETY: forwarded contracts.
        let (s, t, o) = unsafe { (slice(src, ns)?, slice(tgt, nt)?, output(out, out_len, ns)?) };
        Ok(tm::skeleton::limb_norm(s, frames_src, t, frames_tgt, o)?)
    })
}

/// tm_global_norm() :
/// The Everybody-Dance-Now global transform (official `global_norm`): `src`
/// `(15, 2, frames_src)` scaled vertically by the ratio of the target's to the source's
/// nose-to-ankle heights of the mean poses, its base point moved onto the target's. Output
/// `(15, 2, frames_src)`. Needs no model.
/// @return TM_OK, TM_NULL_PARAMETER, TM_INVALID_SHAPE or TM_BUFFER_TOO_SMALL (buffer lengths),
///         TM_MISALIGNED, TM_NON_FINITE (NaN/Inf input), TM_SEQUENCE_TOO_SHORT (0 frames) or
///         TM_INVALID_ARGUMENT.
///
/// Pointers: `src`/`tgt` readable as shaped; `out` writable for `out_len` floats.
#[no_mangle]
pub unsafe extern "C" fn tm_global_norm(
    src: *const f32,
    frames_src: usize,
    tgt: *const f32,
    frames_tgt: usize,
    out: *mut f32,
    out_len: usize,
) -> tm_status {
    guard(|| {
        let (ns, nt) = (count(&[30, frames_src])?, count(&[30, frames_tgt])?);
        // SAFETY: forwarded contracts.
        let (s, t, o) = unsafe { (slice(src, ns)?, slice(tgt, nt)?, output(out, out_len, ns)?) };
        Ok(tm::skeleton::global_norm(s, frames_src, t, frames_tgt, o)?)
    })
}

/// tm_median_filter() :
/// Temporal median of every coordinate of `x` `(15, dims, frames)` over windows of
/// `2*radius + 1` frames (shrunk at the ends), `radius <= 8`: removes outlier joints that
/// last at most `radius` frames. Output has the input's shape. Needs no model.
/// @return TM_OK, TM_NULL_PARAMETER, TM_INVALID_SHAPE or TM_BUFFER_TOO_SMALL (buffer lengths),
///         TM_MISALIGNED, TM_NON_FINITE (NaN/Inf input), TM_SEQUENCE_TOO_SHORT (0 frames) or
///         TM_INVALID_ARGUMENT.
///
/// Pointers: `x` readable as shaped; `out` writable for `out_len` floats.
#[no_mangle]
pub unsafe extern "C" fn tm_median_filter(
    x: *const f32,
    dims: u32,
    frames: usize,
    radius: u32,
    out: *mut f32,
    out_len: usize,
) -> tm_status {
    guard(|| {
        let n = count(&[15, dims2or3(dims)?, frames])?;
        // SAFETY: forwarded contracts.
        let (x, o) = unsafe { (slice(x, n)?, output(out, out_len, n)?) };
        Ok(tm::skeleton::median_filter(
            x,
            dims as usize,
            frames,
            radius as usize,
            o,
        )?)
    })
}

/// tm_limb_norm_robust_workspace_size() :
/// Bytes of workspace tm_limb_norm_robust() needs.
/// @return TM_OK, TM_NULL_PARAMETER, TM_SEQUENCE_TOO_SHORT (0 frames, which the run refuses
///         too) or TM_INVALID_ARGUMENT (a size that overflows).
///
/// Pointers: `bytes_out` writable.
#[no_mangle]
pub unsafe extern "C" fn tm_limb_norm_robust_workspace_size(
    frames_src: usize,
    frames_tgt: usize,
    bytes_out: *mut usize,
) -> tm_status {
    guard(|| {
        if frames_src == 0 || frames_tgt == 0 {
            return Err(tm_status::TM_SEQUENCE_TOO_SHORT);
        }
        let n = count(&[30, frames_src.max(frames_tgt), 4])?;
        // SAFETY: forwarded contract.
        unsafe { put(bytes_out, n) }
    })
}

/// tm_limb_norm_robust() :
/// Limb normalisation made robust to pose-detector outliers: both sequences are
/// median-filtered (tm_median_filter(), `radius`), limb lengths are the `quantile`-th over
/// frames (in (0, 1]; 1 = the longest, as tm_limb_norm()) and the filtered source's limbs
/// are scaled to the target's. `radius = 0, quantile = 1` is tm_limb_norm(). Output
/// `(15, 2, frames_src)`. Needs no model.
/// @param workspace tm_limb_norm_robust_workspace_size() bytes, 4-byte aligned.
/// @return TM_OK, TM_NULL_PARAMETER, TM_INVALID_SHAPE or TM_BUFFER_TOO_SMALL (buffer lengths),
///         TM_MISALIGNED, TM_NON_FINITE (NaN/Inf input), TM_SEQUENCE_TOO_SHORT (0 frames) or
///         TM_INVALID_ARGUMENT.
///
/// Pointers: `src`/`tgt` readable as shaped; `out` writable for `out_len` floats; `workspace`
/// writable for `workspace_size` bytes.
#[no_mangle]
pub unsafe extern "C" fn tm_limb_norm_robust(
    src: *const f32,
    frames_src: usize,
    tgt: *const f32,
    frames_tgt: usize,
    radius: u32,
    quantile: f64,
    out: *mut f32,
    out_len: usize,
    workspace: *mut core::ffi::c_void,
    workspace_size: usize,
) -> tm_status {
    guard(|| {
        let (ns, nt) = (count(&[30, frames_src])?, count(&[30, frames_tgt])?);
        if workspace_size < bytes(ns.max(nt)) {
            return Err(tm_status::TM_WORKSPACE_TOO_SMALL);
        }
        // SAFETY: forwarded contracts.
        let (s, t, o, ws) = unsafe {
            (
                slice(src, ns)?,
                slice(tgt, nt)?,
                output(out, out_len, ns)?,
                self::workspace(workspace, workspace_size)?,
            )
        };
        Ok(tm::skeleton::limb_norm_robust(
            s,
            frames_src,
            t,
            frames_tgt,
            radius as usize,
            quantile,
            o,
            &mut ws[..ns.max(nt)],
        )?)
    })
}

/// How tm_fill_missing() fills a missing joint between confident frames.
pub const TM_FILL_LINEAR: u32 = 0;
/// The nearest confident frame's position (the paper's rule).
pub const TM_FILL_NEAREST: u32 = 1;

/// OR into tm_retarget_tracks()'s `fill`: after filling, remove detector outliers
/// (tm_despike() at its default threshold), as the `transmomo` tool does by default.
pub const TM_FILL_DESPIKE: u32 = 16;

pub(crate) fn fill_mode(mode: u32) -> Result<tm::input::Fill, tm_status> {
    match mode {
        TM_FILL_LINEAR => Ok(tm::input::Fill::Linear),
        TM_FILL_NEAREST => Ok(tm::input::Fill::Nearest),
        _ => Err(tm_status::TM_INVALID_ARGUMENT),
    }
}

/// tm_fill_missing() :
/// Pose-detector tracks: joints of `x` `(15, 2, frames)` whose confidence in `conf`
/// `(15, frames)` is below `min_confidence` (or NaN) are missing and are filled in place
/// from the same joint's confident frames: TM_FILL_LINEAR in time between the nearest ones
/// before and after, or TM_FILL_NEAREST; at the clip's ends the nearest is copied. Their
/// coordinates may hold anything (0 or NaN); confident ones must be finite. Neck and
/// mid-hip missing are taken as the midpoints of the shoulders and hips. Needs no model.
/// @param filled_out NULL, or 15 counts: frames filled per joint.
/// @return TM_OK, TM_MISSING_JOINT (a joint below the threshold in every frame),
///         TM_NON_FINITE, TM_SEQUENCE_TOO_SHORT, TM_NULL_PARAMETER or TM_INVALID_ARGUMENT.
///
/// Pointers: `x` readable and writable for `30*frames` floats, `conf` readable for `15*frames`;
/// `filled_out` NULL or writable for 15 `size_t`.
#[no_mangle]
pub unsafe extern "C" fn tm_fill_missing(
    x: *mut f32,
    conf: *const f32,
    frames: usize,
    min_confidence: f32,
    mode: u32,
    filled_out: *mut usize,
) -> tm_status {
    guard(|| {
        let mode = fill_mode(mode)?;
        if frames == 0 {
            return Err(tm_status::TM_SEQUENCE_TOO_SHORT);
        }
        // SAFETY: forwarded contracts.
        let (x, c, fo) = unsafe {
            (
                crate::boundary::slice_mut(x, count(&[30, frames])?)?,
                slice(conf, count(&[15, frames])?)?,
                slice_mut_opt(filled_out, 15)?,
            )
        };
        let r = tm::input::fill_missing(x, c, frames, min_confidence, mode)?;
        if let Some(f) = fo {
            f.copy_from_slice(&r.filled);
        }
        Ok(())
    })
}

/// tm_smooth() :
/// Temporal Gaussian smoothing of `x` `(15, dims, frames)` into `out` (same shape), σ in
/// frames within 0 to 16 (the paper smooths detector tracks with σ = 2; 0 copies). The
/// ends are continued by point reflection, so motion through them is not pulled back.
/// Needs no model.
/// @return TM_OK, TM_NON_FINITE, TM_SEQUENCE_TOO_SHORT, TM_BUFFER_TOO_SMALL,
///         TM_NULL_PARAMETER or TM_INVALID_ARGUMENT.
///
/// Pointers: `x` readable as shaped; `out` writable for `out_len` floats.
#[no_mangle]
pub unsafe extern "C" fn tm_smooth(
    x: *const f32,
    dims: u32,
    frames: usize,
    sigma: f64,
    out: *mut f32,
    out_len: usize,
) -> tm_status {
    guard(|| {
        if frames == 0 {
            return Err(tm_status::TM_SEQUENCE_TOO_SHORT);
        }
        let n = count(&[15, dims2or3(dims)?, frames])?;
        // SAFETY: forwarded contracts.
        let (x, o) = unsafe { (slice(x, n)?, output(out, out_len, n)?) };
        Ok(tm::input::smooth(x, dims as usize, frames, sigma, o)?)
    })
}

/// tm_despike() :
/// Cleans two kinds of pose-detector error in `x` `(15, 2, frames)`, in place (needs no
/// model; `x` must be finite: fill missing joints first):
/// 1. Left/right swaps: a detector often trades the left and right labels of the upper
///    body (shoulders, elbows, wrists) or the lower body (hips, knees, ankles) for a few
///    frames. For each, the labelling of least frame-to-frame motion, each change costing
///    one person size, is found over the whole clip (exactly: a Viterbi pass) and applied.
/// 2. Outliers: a joint more than `threshold` person sizes (0: the default, 0.12, the
///    `transmomo` tool's) from its running median over 9 frames (4 either side, the ends
///    repeated) jumped away, as a detector's wrong match does, and is filled as
///    tm_fill_missing() fills missing joints (TM_FILL_LINEAR). Motion that keeps its
///    direction over the window is its own median and passes.
///
/// The person size is the 90th percentile over frames of the larger side of each frame's
/// bounding box in the running median (each joint's 9-frame median, as above).
/// @param mask_out receives `(15, frames)` confidences: 0 where an outlier was filled, 1
///        elsewhere (also the function's scratch, so it is required).
/// @param filled_out NULL, or 15 counts: frames filled per joint.
/// @param swapped_out NULL, or 2 counts: frames whose upper and lower body were swapped back.
/// @return TM_OK, TM_NON_FINITE, TM_SEQUENCE_TOO_SHORT, TM_BUFFER_TOO_SMALL (`mask_len`),
///         TM_NULL_PARAMETER or TM_INVALID_ARGUMENT (`threshold` negative, NaN or infinite).
///
/// Pointers: `x` readable and writable for `30*frames` floats, `mask_out` writable for
/// `mask_len` floats; `filled_out` NULL or writable for 15 `size_t`, `swapped_out` NULL or
/// writable for 2.
#[no_mangle]
pub unsafe extern "C" fn tm_despike(
    x: *mut f32,
    frames: usize,
    threshold: f32,
    mask_out: *mut f32,
    mask_len: usize,
    filled_out: *mut usize,
    swapped_out: *mut usize,
) -> tm_status {
    guard(|| {
        if frames == 0 {
            return Err(tm_status::TM_SEQUENCE_TOO_SHORT);
        }
        // SAFETY: forwarded contracts.
        let (x, m, fo, so) = unsafe {
            (
                crate::boundary::slice_mut(x, count(&[30, frames])?)?,
                output(mask_out, mask_len, count(&[15, frames])?)?,
                slice_mut_opt(filled_out, 15)?,
                slice_mut_opt(swapped_out, 2)?,
            )
        };
        let threshold = if threshold == 0.0 {
            tm::input::DESPIKE_THRESHOLD
        } else {
            threshold
        };
        let r = tm::input::despike(x, frames, threshold, m)?;
        if let Some(f) = fo {
            f.copy_from_slice(&r.filled);
        }
        if let Some(s) = so {
            s.copy_from_slice(&r.swapped);
        }
        Ok(())
    })
}
