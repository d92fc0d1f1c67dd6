//! Runs. Each uses only the caller's buffers: no allocation, no shared mutable state.
//! Input sizes follow from the shape arguments; outputs are given with their capacity in
//! floats and must hold at least what the shape implies.

use crate::boundary::{count, guard, handle, out_opt, put, slice, slice_mut, workspace};
use crate::model::{part, tm_model, tm_target};
use crate::status::tm_status;
use crate::tm_options;
use std::ffi::c_void;
use tm::{Model, Part};

type M = Model<crate::model::Storage>;

/// The first `needed` floats of an output of capacity `len`.
///
/// Pointers: `p` must be writable for `len` floats.
pub(crate) unsafe fn output<'a>(
    p: *mut f32,
    len: usize,
    needed: usize,
) -> Result<&'a mut [f32], tm_status> {
    if len < needed {
        return Err(tm_status::TM_BUFFER_TOO_SMALL);
    }
    // SAFETY: forwarded contract (needed <= len).
    unsafe { crate::boundary::slice_mut_of(p, len, needed) }
}

/// Learning-space input `(batch, 30, frames)`.
///
/// Pointers: `p` must be readable for `batch * 30 * frames` floats.
unsafe fn input<'a>(p: *const f32, batch: usize, frames: usize) -> Result<&'a [f32], tm_status> {
    if batch == 0 {
        return Err(tm_status::TM_INVALID_ARGUMENT);
    }
    // SAFETY: forwarded contract.
    unsafe { slice(p, count(&[batch, 30, frames])?) }
}

/// ======================================================================================
/// Runs: the network in its learning space (batched), pixels to pixels, onto an encoded target
/// ======================================================================================
///
/// tm_encode_motion() :
/// Motion codes `(batch, Cm, L)` (L from tm_code_len(TM_PART_MOTION)) of learning-space
/// sequences `x` `(batch, 30, frames)`.
/// @param workspace tm_encode_workspace_size(TM_PART_MOTION) bytes, 4-byte aligned.
/// @return TM_OK or an error status (then `out` is unspecified; nothing past `out_len` or
///         `workspace_size` is ever touched). The same holds for every run below.
///
/// Pointers: `model` live; `x` readable as shaped; `out` writable for `out_len` floats; `workspace`
/// writable for `workspace_size` bytes and not shared with another running call.
#[no_mangle]
pub unsafe extern "C" fn tm_encode_motion(
    model: *const tm_model,
    x: *const f32,
    batch: usize,
    frames: usize,
    out: *mut f32,
    out_len: usize,
    workspace: *mut c_void,
    workspace_size: usize,
) -> tm_status {
    guard(|| {
        // SAFETY: forwarded contracts.
        let m: &M = &unsafe { handle(model) }?.inner;
        let n = count(&[
            batch,
            m.arch().code_channels(Part::Motion),
            m.arch().code_len(Part::Motion, frames)?,
        ])?;
        let (x, o, ws) = unsafe {
            (
                input(x, batch, frames)?,
                output(out, out_len, n)?,
                self::workspace(workspace, workspace_size)?,
            )
        };
        Ok(m.encode_motion(x, batch, frames, o, ws)?)
    })
}

/// tm_encode_pooled() :
/// Body (`part` = TM_PART_BODY) or view (TM_PART_VIEW) codes of `x` `(batch, 30, frames)`:
/// the pooled code `(batch, C)` into `code` and the per-window sequence `(batch, C, L)` into
/// `seq` (both required; `seq` doubles as scratch).
/// @param workspace tm_encode_workspace_size(part) bytes.
/// @return TM_OK, TM_NULL_PARAMETER, TM_INVALID_SHAPE or TM_BUFFER_TOO_SMALL (buffer lengths),
///         TM_WORKSPACE_TOO_SMALL, TM_MISALIGNED, TM_NON_FINITE (NaN/Inf input),
///         TM_SEQUENCE_TOO_SHORT, TM_INVALID_LENGTH or TM_INVALID_ARGUMENT.
///
/// Pointers: As tm_encode_motion(); `code`/`seq` writable for `code_len`/`seq_len` floats.
#[no_mangle]
pub unsafe extern "C" fn tm_encode_pooled(
    model: *const tm_model,
    part: u32,
    x: *const f32,
    batch: usize,
    frames: usize,
    code: *mut f32,
    code_len: usize,
    seq: *mut f32,
    seq_len: usize,
    workspace: *mut c_void,
    workspace_size: usize,
) -> tm_status {
    guard(|| {
        let p = self::part(part)?;
        if p == Part::Motion {
            return Err(tm_status::TM_INVALID_ARGUMENT);
        }
        // SAFETY: forwarded contracts.
        let m: &M = &unsafe { handle(model) }?.inner;
        let c = m.arch().code_channels(p);
        let nc = count(&[batch, c])?;
        let ns = count(&[batch, c, m.arch().code_len(p, frames)?])?;
        let (x, co, so, ws) = unsafe {
            (
                input(x, batch, frames)?,
                output(code, code_len, nc)?,
                output(seq, seq_len, ns)?,
                self::workspace(workspace, workspace_size)?,
            )
        };
        Ok(m.encode_pooled(p, x, batch, frames, co, so, ws)?)
    })
}

/// tm_decode() :
/// Decodes `motion` `(batch, Cm, code_len)`, `body` `(batch, Cb)` and `view` `(batch, Cv)`
/// into `(batch, 45, frames)` (frames: tm_decoded_frames(), `code_len * 8` for the
/// official model); body and view are repeated along time.
/// @param workspace tm_decode_workspace_size(code_len) bytes.
/// @return TM_OK, TM_NULL_PARAMETER, TM_INVALID_SHAPE or TM_BUFFER_TOO_SMALL (buffer lengths),
///         TM_WORKSPACE_TOO_SMALL, TM_MISALIGNED, TM_NON_FINITE (NaN/Inf input),
///         TM_SEQUENCE_TOO_SHORT, TM_INVALID_LENGTH or TM_INVALID_ARGUMENT.
///
/// Pointers: As tm_encode_motion(); the three codes readable as shaped.
#[no_mangle]
pub unsafe extern "C" fn tm_decode(
    model: *const tm_model,
    motion: *const f32,
    body: *const f32,
    view: *const f32,
    batch: usize,
    code_len: usize,
    out: *mut f32,
    out_len: usize,
    workspace: *mut c_void,
    workspace_size: usize,
) -> tm_status {
    guard(|| {
        // SAFETY: forwarded contracts.
        let m: &M = &unsafe { handle(model) }?.inner;
        if batch == 0 {
            return Err(tm_status::TM_INVALID_ARGUMENT);
        }
        let frames = m.arch().decoded_len(code_len)?;
        let (cm, cb, cv) = (
            m.arch().code_channels(Part::Motion),
            m.arch().code_channels(Part::Body),
            m.arch().code_channels(Part::View),
        );
        let (mo, bo, vo, o, ws) = unsafe {
            (
                slice(motion, count(&[batch, cm, code_len])?)?,
                slice(body, count(&[batch, cb])?)?,
                slice(view, count(&[batch, cv])?)?,
                output(out, out_len, count(&[batch, 45, frames])?)?,
                self::workspace(workspace, workspace_size)?,
            )
        };
        Ok(m.decode(mo, bo, vo, batch, code_len, o, ws)?)
    })
}

/// tm_cross3d() :
/// `decode(motion(a), body(b), view(c))`: `(batch, 45, frames_a)` from three learning-space
/// batches `(batch, 30, frames_*)`. `frames_a` must be a motion length (tm_motion_frames()).
/// @param workspace tm_cross_workspace_size(frames_a, frames_b, frames_c) bytes.
/// @return TM_OK, TM_NULL_PARAMETER, TM_INVALID_SHAPE or TM_BUFFER_TOO_SMALL (buffer lengths),
///         TM_WORKSPACE_TOO_SMALL, TM_MISALIGNED, TM_NON_FINITE (NaN/Inf input),
///         TM_SEQUENCE_TOO_SHORT, TM_INVALID_LENGTH or TM_INVALID_ARGUMENT.
///
/// Pointers: As tm_encode_motion(); `a`, `b`, `c` readable as shaped.
#[no_mangle]
pub unsafe extern "C" fn tm_cross3d(
    model: *const tm_model,
    a: *const f32,
    b: *const f32,
    c: *const f32,
    batch: usize,
    frames_a: usize,
    frames_b: usize,
    frames_c: usize,
    out: *mut f32,
    out_len: usize,
    workspace: *mut c_void,
    workspace_size: usize,
) -> tm_status {
    guard(|| {
        // SAFETY: forwarded contracts.
        let m: &M = &unsafe { handle(model) }?.inner;
        let (a, b, c, o, ws) = unsafe {
            (
                input(a, batch, frames_a)?,
                input(b, batch, frames_b)?,
                input(c, batch, frames_c)?,
                output(out, out_len, count(&[batch, 45, frames_a])?)?,
                self::workspace(workspace, workspace_size)?,
            )
        };
        Ok(m.cross3d(a, b, c, batch, [frames_a, frames_b, frames_c], o, ws)?)
    })
}

/// tm_reconstruct3d() :
/// `cross3d(x, x, x)`: the network's 3D reading of `x`, `(batch, 45, frames)`.
/// @param workspace tm_cross_workspace_size(frames, frames, frames) bytes.
/// @return TM_OK, TM_NULL_PARAMETER, TM_INVALID_SHAPE or TM_BUFFER_TOO_SMALL (buffer lengths),
///         TM_WORKSPACE_TOO_SMALL, TM_MISALIGNED, TM_NON_FINITE (NaN/Inf input),
///         TM_SEQUENCE_TOO_SHORT, TM_INVALID_LENGTH or TM_INVALID_ARGUMENT.
///
/// Pointers: As tm_encode_motion().
#[no_mangle]
pub unsafe extern "C" fn tm_reconstruct3d(
    model: *const tm_model,
    x: *const f32,
    batch: usize,
    frames: usize,
    out: *mut f32,
    out_len: usize,
    workspace: *mut c_void,
    workspace_size: usize,
) -> tm_status {
    // SAFETY: forwarded contracts.
    unsafe {
        tm_cross3d(
            model,
            x,
            x,
            x,
            batch,
            frames,
            frames,
            frames,
            out,
            out_len,
            workspace,
            workspace_size,
        )
    }
}

/// tm_retarget() :
/// The official retarget `cross2d(src, tgt, src)` in the learning space: motion and view
/// from `src` `(batch, 30, frames_src)`, body from `tgt` `(batch, 30, frames_tgt)`, depth
/// dropped: `(batch, 30, frames_src)`. `frames_src` must be a motion length
/// (tm_motion_frames()) the view encoder can read too (at least `view_min_frames`: 24 is
/// the official model's shortest), `frames_tgt` at least `body_min_frames`.
/// @param workspace tm_retarget_workspace_size(frames_src, frames_tgt) bytes.
/// @return TM_OK, TM_NULL_PARAMETER, TM_INVALID_SHAPE or TM_BUFFER_TOO_SMALL (buffer lengths),
///         TM_WORKSPACE_TOO_SMALL, TM_MISALIGNED, TM_NON_FINITE (NaN/Inf input),
///         TM_SEQUENCE_TOO_SHORT, TM_INVALID_LENGTH or TM_INVALID_ARGUMENT.
///
/// Pointers: As tm_encode_motion().
#[no_mangle]
pub unsafe extern "C" fn tm_retarget(
    model: *const tm_model,
    src: *const f32,
    tgt: *const f32,
    batch: usize,
    frames_src: usize,
    frames_tgt: usize,
    out: *mut f32,
    out_len: usize,
    workspace: *mut c_void,
    workspace_size: usize,
) -> tm_status {
    guard(|| {
        // SAFETY: forwarded contracts.
        let m: &M = &unsafe { handle(model) }?.inner;
        let (s, t, o, ws) = unsafe {
            (
                input(src, batch, frames_src)?,
                input(tgt, batch, frames_tgt)?,
                output(out, out_len, count(&[batch, 30, frames_src])?)?,
                self::workspace(workspace, workspace_size)?,
            )
        };
        Ok(m.retarget(s, t, batch, frames_src, frames_tgt, o, ws)?)
    })
}

/// tm_retarget_grouped() :
/// tm_retarget() running `group` items through each layer together, so a batch streams each
/// weight once per group instead of once per item (faster for batches; the workspace grows
/// with `group`). Bit-identical to tm_retarget().
/// @param workspace tm_retarget_grouped_workspace_size(frames_src, frames_tgt, group) bytes.
/// @return TM_OK, TM_NULL_PARAMETER, TM_INVALID_SHAPE or TM_BUFFER_TOO_SMALL (buffer lengths),
///         TM_WORKSPACE_TOO_SMALL, TM_MISALIGNED, TM_NON_FINITE (NaN/Inf input),
///         TM_SEQUENCE_TOO_SHORT, TM_INVALID_LENGTH or TM_INVALID_ARGUMENT.
///
/// Pointers: As tm_retarget().
#[cfg(feature = "experimental")]
#[no_mangle]
pub unsafe extern "C" fn tm_retarget_grouped(
    model: *const tm_model,
    src: *const f32,
    tgt: *const f32,
    batch: usize,
    frames_src: usize,
    frames_tgt: usize,
    group: usize,
    out: *mut f32,
    out_len: usize,
    workspace: *mut c_void,
    workspace_size: usize,
) -> tm_status {
    guard(|| {
        // SAFETY: forwarded contracts.
        let m: &M = &unsafe { handle(model) }?.inner;
        let (s, t, o, ws) = unsafe {
            (
                input(src, batch, frames_src)?,
                input(tgt, batch, frames_tgt)?,
                output(out, out_len, count(&[batch, 30, frames_src])?)?,
                self::workspace(workspace, workspace_size)?,
            )
        };
        Ok(m.batch()
            .retarget_grouped(s, t, batch, frames_src, frames_tgt, o, ws, group)?)
    })
}

/// tm_retarget_pixels() :
/// Pixels to pixels, as the official `infer_pair.py` (generalised): `src` `(15, 2, frames_src)`
/// and `tgt` `(15, 2, frames_tgt)` raw joints -> `(15, 2, frames)` in `options->units`, seen
/// from `options->angles` if `use_angles`. Any lengths >= 1 (8 with `official_length`; short or odd clips are mirrored
/// to a valid length and cropped back; see README). `options` may be NULL (defaults).
/// @param workspace   tm_pipeline_workspace_size() bytes.
/// @param frames_out  NULL, or receives the frames written (tm_pipeline_output_frames()).
/// @return TM_OK, TM_NULL_PARAMETER, TM_INVALID_SHAPE or TM_BUFFER_TOO_SMALL (buffer lengths),
///         TM_WORKSPACE_TOO_SMALL, TM_MISALIGNED, TM_NON_FINITE (NaN/Inf input),
///         TM_SEQUENCE_TOO_SHORT, TM_INVALID_LENGTH or TM_INVALID_ARGUMENT.
///
/// Pointers: `src`/`tgt` readable for `30*frames_*` floats; others as tm_encode_motion().
#[no_mangle]
pub unsafe extern "C" fn tm_retarget_pixels(
    model: *const tm_model,
    src: *const f32,
    frames_src: usize,
    tgt: *const f32,
    frames_tgt: usize,
    options: *const tm_options,
    out: *mut f32,
    out_len: usize,
    workspace: *mut c_void,
    workspace_size: usize,
    frames_out: *mut usize,
) -> tm_status {
    // SAFETY: forwarded contract.
    unsafe {
        pixels_run(
            model,
            src,
            frames_src,
            tgt,
            frames_tgt,
            options,
            false,
            out,
            out_len,
            workspace,
            workspace_size,
            frames_out,
        )
    }
}

/// tm_retarget_joints3d() :
/// tm_retarget_pixels() returning the decoder's 3D joints `(15, 3, frames)` instead of their
/// projection, for a 3D character: right-handed, y up (x is the image's x, y the negated
/// image y, z towards the camera), in `options->units`; the hip's x and y tracks are
/// tm_retarget_pixels()'s (y negated). `options->use_angles` must be 0 (TM_INVALID_ARGUMENT:
/// turn the joints instead). tm_joints3d_to_metres() rescales to metres.
/// @param workspace   tm_joints3d_workspace_size() bytes.
/// @param frames_out  NULL, or receives the frames written (tm_pipeline_output_frames()).
/// @return as tm_retarget_pixels().
///
/// Pointers: `out` writable for `out_len` floats (at least `45*frames`); others as
/// tm_retarget_pixels().
#[no_mangle]
pub unsafe extern "C" fn tm_retarget_joints3d(
    model: *const tm_model,
    src: *const f32,
    frames_src: usize,
    tgt: *const f32,
    frames_tgt: usize,
    options: *const tm_options,
    out: *mut f32,
    out_len: usize,
    workspace: *mut c_void,
    workspace_size: usize,
    frames_out: *mut usize,
) -> tm_status {
    // SAFETY: forwarded contract.
    unsafe {
        pixels_run(
            model,
            src,
            frames_src,
            tgt,
            frames_tgt,
            options,
            true,
            out,
            out_len,
            workspace,
            workspace_size,
            frames_out,
        )
    }
}

/// The body of tm_retarget_pixels() and tm_retarget_joints3d().
///
/// # Safety
/// As tm_retarget_pixels().
#[allow(clippy::too_many_arguments)]
unsafe fn pixels_run(
    model: *const tm_model,
    src: *const f32,
    frames_src: usize,
    tgt: *const f32,
    frames_tgt: usize,
    options: *const tm_options,
    joints3d: bool,
    out: *mut f32,
    out_len: usize,
    workspace: *mut c_void,
    workspace_size: usize,
    frames_out: *mut usize,
) -> tm_status {
    guard(|| {
        // SAFETY: forwarded contracts.
        let m: &M = &unsafe { handle(model) }?.inner;
        let opts = unsafe { crate::options(options) }?;
        let (ns, nt) = (count(&[30, frames_src])?, count(&[30, frames_tgt])?);
        let n = m.pipeline().plan(frames_src, frames_tgt, &opts)?.source;
        let dims = if joints3d { 45 } else { 30 };
        let fo = unsafe { out_opt(frames_out) }?;
        let (s, t, o, ws) = unsafe {
            (
                slice(src, ns)?,
                slice(tgt, nt)?,
                output(out, out_len, count(&[dims, n])?)?,
                self::workspace(workspace, workspace_size)?,
            )
        };
        let (fs, ft) = (frames_src, frames_tgt);
        let n = if joints3d {
            m.pipeline().retarget_joints3d(s, fs, t, ft, &opts, o, ws)?
        } else {
            m.pipeline().retarget_pixels(s, fs, t, ft, &opts, o, ws)?
        };
        if let Some(f) = fo {
            f.set(n);
        }
        Ok(())
    })
}

/// tm_track_workspace_size() :
/// Bytes of workspace tm_retarget_tracks() needs: tm_pipeline_workspace_size() plus room
/// for the cleaned copies of both tracks.
/// @return as tm_pipeline_workspace_size().
///
/// Pointers: `model` live; `options` NULL or readable; `bytes_out` writable.
#[no_mangle]
pub unsafe extern "C" fn tm_track_workspace_size(
    model: *const tm_model,
    frames_src: usize,
    frames_tgt: usize,
    options: *const tm_options,
    bytes_out: *mut usize,
) -> tm_status {
    guard(|| {
        // SAFETY: forwarded contracts.
        let m: &M = &unsafe { handle(model) }?.inner;
        let opts = unsafe { crate::options(options) }?;
        let n = track_len(m, frames_src, frames_tgt, &opts)?;
        // SAFETY: forwarded contract.
        unsafe { put(bytes_out, crate::model::bytes(n)) }
    })
}

/// Floats of tm_retarget_tracks()' workspace: both cleaned tracks, then the pipeline's
/// workspace, which first serves as the cleaning's scratch (a despike mask of `15 * frames`, a
/// smoothed copy of `30 * frames`): at least that long.
fn track_len(
    m: &M,
    frames_src: usize,
    frames_tgt: usize,
    opts: &tm::pipeline::Options,
) -> Result<usize, tm_status> {
    let scratch = count(&[30, frames_src.max(frames_tgt)])?;
    let (ns, nt) = (count(&[30, frames_src])?, count(&[30, frames_tgt])?);
    m.pipeline()
        .pipeline_workspace_len(frames_src, frames_tgt, opts)?
        .max(scratch)
        .checked_add(ns + nt)
        .ok_or(tm_status::TM_INVALID_ARGUMENT)
}

/// tm_retarget_tracks() :
/// tm_retarget_pixels() for pose-detector tracks with per-joint confidences: `src_conf`
/// `(15, frames_src)` and `tgt_conf` `(15, frames_tgt)` (either may be NULL: all
/// confident). Joints below `min_confidence` are filled in time (tm_fill_missing(), `fill`
/// TM_FILL_LINEAR or TM_FILL_NEAREST), with `| TM_FILL_DESPIKE` outliers are then removed
/// (tm_despike() at its default threshold), and, if `sigma > 0`, both tracks are smoothed
/// (tm_smooth(), frames), in the workspace; the caller's arrays are not changed.
/// @param workspace tm_track_workspace_size() bytes.
/// @return those of tm_retarget_pixels(), tm_fill_missing(), tm_despike() and tm_smooth().
///
/// Pointers: as tm_retarget_pixels(); `src_conf`/`tgt_conf` NULL or readable for
/// `15*frames_*` floats.
#[no_mangle]
pub unsafe extern "C" fn tm_retarget_tracks(
    model: *const tm_model,
    src: *const f32,
    src_conf: *const f32,
    frames_src: usize,
    tgt: *const f32,
    tgt_conf: *const f32,
    frames_tgt: usize,
    min_confidence: f32,
    fill: u32,
    sigma: f64,
    options: *const tm_options,
    out: *mut f32,
    out_len: usize,
    workspace: *mut c_void,
    workspace_size: usize,
    frames_out: *mut usize,
) -> tm_status {
    guard(|| {
        // SAFETY: forwarded contracts.
        let m: &M = &unsafe { handle(model) }?.inner;
        let opts = unsafe { crate::options(options) }?;
        let despike = fill & crate::skeleton::TM_FILL_DESPIKE != 0;
        let mode = crate::skeleton::fill_mode(fill & !crate::skeleton::TM_FILL_DESPIKE)?;
        if frames_src == 0 || frames_tgt == 0 {
            return Err(tm_status::TM_SEQUENCE_TOO_SHORT);
        }
        let (ns, nt) = (count(&[30, frames_src])?, count(&[30, frames_tgt])?);
        let n = m.pipeline().plan(frames_src, frames_tgt, &opts)?.source;
        let need = track_len(m, frames_src, frames_tgt, &opts)?;
        let fo = unsafe { out_opt(frames_out) }?;
        // SAFETY: forwarded contracts (a NULL confidence array means all confident).
        let conf = |c: *const f32, frames| -> Result<Option<&[f32]>, tm_status> {
            (!c.is_null())
                .then(|| unsafe { slice(c, count(&[15, frames])?) })
                .transpose()
        };
        let (s, t, sc, tc, o, ws) = unsafe {
            (
                slice(src, ns)?,
                slice(tgt, nt)?,
                conf(src_conf, frames_src)?,
                conf(tgt_conf, frames_tgt)?,
                output(out, out_len, count(&[30, n])?)?,
                self::workspace(workspace, workspace_size)?,
            )
        };
        if ws.len() < need {
            return Err(tm_status::TM_WORKSPACE_TOO_SMALL);
        }
        let (cs, rest) = ws.split_at_mut(ns);
        let (ct, rest) = rest.split_at_mut(nt);
        for (clean, raw, c, frames) in
            [(&mut *cs, s, sc, frames_src), (&mut *ct, t, tc, frames_tgt)]
        {
            match c {
                Some(c) => {
                    clean.copy_from_slice(raw);
                    tm::input::fill_missing(clean, c, frames, min_confidence, mode)?;
                }
                None => clean.copy_from_slice(raw),
            }
            if despike {
                let (mask, _) = rest.split_at_mut(15 * frames);
                tm::input::despike(clean, frames, tm::input::DESPIKE_THRESHOLD, mask)?;
            }
            if sigma > 0.0 {
                let (tmp, _) = rest.split_at_mut(clean.len());
                tm::input::smooth(clean, 2, frames, sigma, tmp)?;
                clean.copy_from_slice(tmp);
            } else if !sigma.is_finite() || sigma < 0.0 {
                return Err(tm_status::TM_INVALID_ARGUMENT);
            }
        }
        let n = m
            .pipeline()
            .retarget_pixels(cs, frames_src, ct, frames_tgt, &opts, o, rest)?;
        if let Some(f) = fo {
            f.set(n);
        }
        Ok(())
    })
}

/// tm_target_retarget_many() :
/// tm_target_retarget() of one source onto `count` targets (`targets[i]` from
/// tm_target_new() with this model), their `(15, 2, frames_src)` results one after another
/// in `out` (`count * 30 * frames_src` floats), each bit-identical to its own
/// tm_target_retarget(). With a plain or fast reading the source is encoded once (per 64
/// targets) and only the decoder runs per target; other readings run each in turn.
/// @param workspace tm_source_workspace_size(frames_src, options) bytes, whatever `count`.
/// @return as tm_target_retarget(), and TM_INVALID_ARGUMENT for `count` 0.
///
/// Pointers: `targets` readable for `count` pointers, each a live target of this model;
/// others as tm_target_retarget().
#[cfg(feature = "experimental")]
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn tm_target_retarget_many(
    model: *const tm_model,
    targets: *const *const tm_target,
    count: usize,
    src: *const f32,
    frames_src: usize,
    options: *const tm_options,
    out: *mut f32,
    out_len: usize,
    workspace: *mut c_void,
    workspace_size: usize,
    frames_out: *mut usize,
) -> tm_status {
    /// Targets per pass of the encoders (a stack table, no allocation).
    const PASS: usize = 64;
    guard(|| {
        // SAFETY: forwarded contracts.
        let m: &M = &unsafe { handle(model) }?.inner;
        let opts = unsafe { crate::options(options) }?;
        let fo = unsafe { out_opt(frames_out) }?;
        if count == 0 {
            return Err(tm_status::TM_INVALID_ARGUMENT);
        }
        let ptrs = unsafe { slice(targets, count) }?;
        let each = crate::boundary::count(&[30, frames_src])?;
        let (s, o, ws) = unsafe {
            (
                slice(src, each)?,
                output(out, out_len, crate::boundary::count(&[count, each])?)?,
                self::workspace(workspace, workspace_size)?,
            )
        };
        let info = tm::pipeline::TargetInfo {
            unit: 1.0,
            hip0: [0.0; 2],
        };
        let mut n = 0;
        for (pass, chunk) in ptrs.chunks(PASS).enumerate() {
            let mut list: [(&[f32], &tm::pipeline::TargetInfo); PASS] = [(&[], &info); PASS];
            for (l, &p) in list.iter_mut().zip(chunk) {
                // SAFETY: forwarded contract (each a live target of this model).
                let t = unsafe { handle(p) }?;
                *l = (&t.body, &t.info);
            }
            let o = &mut o[pass * PASS * each..][..chunk.len() * each];
            n = m.pipeline().retarget_pixels_many(
                s,
                frames_src,
                &list[..chunk.len()],
                &opts,
                o,
                ws,
            )?;
        }
        if let Some(f) = fo {
            f.set(n);
        }
        Ok(())
    })
}

/// tm_target_retarget() :
/// tm_retarget_pixels() onto a target encoded once by tm_target_new(): `src`
/// `(15, 2, frames_src)` -> `(15, 2, frames_src)`. Gives the same numbers as
/// tm_retarget_pixels() with that target. `options->official_length` is refused
/// (TM_INVALID_ARGUMENT: the cut needs the target clip).
/// @param workspace tm_source_workspace_size(frames_src, options) bytes.
/// @return TM_OK, TM_NULL_PARAMETER, TM_INVALID_SHAPE or TM_BUFFER_TOO_SMALL (buffer lengths),
///         TM_WORKSPACE_TOO_SMALL, TM_MISALIGNED, TM_NON_FINITE (NaN/Inf input),
///         TM_SEQUENCE_TOO_SHORT, TM_INVALID_LENGTH or TM_INVALID_ARGUMENT.
///
/// Pointers: `target` a live target of this model; others as tm_retarget_pixels().
#[no_mangle]
pub unsafe extern "C" fn tm_target_retarget(
    model: *const tm_model,
    target: *const tm_target,
    src: *const f32,
    frames_src: usize,
    options: *const tm_options,
    out: *mut f32,
    out_len: usize,
    workspace: *mut c_void,
    workspace_size: usize,
    frames_out: *mut usize,
) -> tm_status {
    // SAFETY: forwarded contract.
    unsafe {
        target_run(
            model,
            target,
            None,
            false,
            src,
            frames_src,
            options,
            out,
            out_len,
            workspace,
            workspace_size,
            frames_out,
        )
    }
}

/// tm_target_retarget_view() :
/// tm_target_retarget() with a given view code (`view_len` = tm_model_info.view_channels
/// floats) instead of the source's own: to hold a view fixed, or to interpolate views
/// (tm_interpolate_codes()). With the code tm_source_view_code() gives for `src`, the
/// result is tm_target_retarget()'s.
/// @param workspace tm_source_workspace_size(frames_src, options) bytes.
/// @return as tm_target_retarget().
///
/// Pointers: `view` readable for `view_len` floats; others as tm_target_retarget().
#[no_mangle]
pub unsafe extern "C" fn tm_target_retarget_view(
    model: *const tm_model,
    target: *const tm_target,
    view: *const f32,
    view_len: usize,
    src: *const f32,
    frames_src: usize,
    options: *const tm_options,
    out: *mut f32,
    out_len: usize,
    workspace: *mut c_void,
    workspace_size: usize,
    frames_out: *mut usize,
) -> tm_status {
    // SAFETY: forwarded contract.
    unsafe {
        target_run(
            model,
            target,
            Some((view, view_len)),
            false,
            src,
            frames_src,
            options,
            out,
            out_len,
            workspace,
            workspace_size,
            frames_out,
        )
    }
}

/// tm_target_retarget_joints3d() :
/// tm_target_retarget() returning 3D joints `(15, 3, frames_src)` as tm_retarget_joints3d()
/// does (the same numbers as tm_retarget_joints3d() with that target).
/// @param workspace tm_source_joints3d_workspace_size(frames_src, options) bytes.
/// @return as tm_target_retarget().
///
/// Pointers: `out` writable for `out_len` floats (at least `45*frames_src`); others as
/// tm_target_retarget().
#[no_mangle]
pub unsafe extern "C" fn tm_target_retarget_joints3d(
    model: *const tm_model,
    target: *const tm_target,
    src: *const f32,
    frames_src: usize,
    options: *const tm_options,
    out: *mut f32,
    out_len: usize,
    workspace: *mut c_void,
    workspace_size: usize,
    frames_out: *mut usize,
) -> tm_status {
    // SAFETY: forwarded contract.
    unsafe {
        target_run(
            model,
            target,
            None,
            true,
            src,
            frames_src,
            options,
            out,
            out_len,
            workspace,
            workspace_size,
            frames_out,
        )
    }
}

/// tm_joints3d_to_metres() :
/// Rescales 3D joints `(15, 3, frames)` (tm_retarget_joints3d()) to metres for a person
/// `stature_m` tall: the clip's mean length of the chain nose-neck-mid-hip-knee-ankle
/// (the two legs' hip-knee-ankle lengths averaged) becomes 0.9 * stature_m. The origin moves to the first frame's mid-hip in x and z and to
/// the lowest ankle of the clip in y (the floor). `out` may not alias `x`.
/// @param scale_out  NULL, or receives the factor applied (metres per input unit).
/// @return TM_OK, TM_NULL_PARAMETER, TM_MISALIGNED, TM_BUFFER_TOO_SMALL, TM_NON_FINITE,
///         TM_SEQUENCE_TOO_SHORT (0 frames) or TM_INVALID_ARGUMENT (stature not positive, a
///         body of no extent, or `frames` too large).
///
/// Pointers: `x` readable for `45*frames` floats; `out` writable for `out_len` floats.
#[no_mangle]
pub unsafe extern "C" fn tm_joints3d_to_metres(
    x: *const f32,
    frames: usize,
    stature_m: f64,
    out: *mut f32,
    out_len: usize,
    scale_out: *mut f64,
) -> tm_status {
    guard(|| {
        if frames == 0 {
            return Err(tm_status::TM_SEQUENCE_TOO_SHORT);
        }
        let n = count(&[45, frames])?;
        // SAFETY: forwarded contracts.
        let (so, xs, o) = unsafe { (out_opt(scale_out)?, slice(x, n)?, output(out, out_len, n)?) };
        let k = tm::geometry::joints3d_to_metres(xs, frames, stature_m, o)?;
        if let Some(s) = so {
            s.set(k);
        }
        Ok(())
    })
}

/// The body of tm_target_retarget() and tm_target_retarget_view(): onto an encoded
/// target, with its source's own view code or a given one.
///
/// # Safety
/// As tm_target_retarget().
unsafe fn target_run(
    model: *const tm_model,
    target: *const tm_target,
    view: Option<(*const f32, usize)>,
    joints3d: bool,
    src: *const f32,
    frames_src: usize,
    options: *const tm_options,
    out: *mut f32,
    out_len: usize,
    workspace: *mut c_void,
    workspace_size: usize,
    frames_out: *mut usize,
) -> tm_status {
    guard(|| {
        // SAFETY: forwarded contracts.
        let m: &M = &unsafe { handle(model) }?.inner;
        let t = unsafe { handle(target) }?;
        let opts = unsafe { crate::options(options) }?;
        let dims = if joints3d { 45 } else { 30 };
        let fo = unsafe { out_opt(frames_out) }?;
        // The view code is converted here, with the call's other buffers.
        let view = view.map(|(p, n)| unsafe { slice(p, n) }).transpose()?;
        let (s, o, ws) = unsafe {
            (
                slice(src, count(&[30, frames_src])?)?,
                output(out, out_len, count(&[dims, frames_src])?)?,
                self::workspace(workspace, workspace_size)?,
            )
        };
        let (b, i) = (&t.body, &t.info);
        let n = match (view, joints3d) {
            (None, false) => m
                .pipeline()
                .retarget_pixels_with(s, frames_src, b, i, &opts, o, ws)?,
            (None, true) => m
                .pipeline()
                .retarget_joints3d_with(s, frames_src, b, i, &opts, o, ws)?,
            (Some(v), _) => m
                .pipeline()
                .retarget_pixels_codes(s, frames_src, b, v, i, &opts, o, ws)?,
        };
        if let Some(f) = fo {
            f.set(n);
        }
        Ok(())
    })
}

/// tm_interpolate_codes() :
/// `out = (1 - alpha) * a + alpha * b` over `len` floats: a point between two body codes
/// (tm_target_body_code()) or two view codes, for the paper's latent-space interpolation.
/// @return TM_OK, TM_NULL_PARAMETER, TM_MISALIGNED or TM_NON_FINITE.
///
/// Pointers: `a`, `b` readable and `out` writable for `len` floats.
#[no_mangle]
pub unsafe extern "C" fn tm_interpolate_codes(
    a: *const f32,
    b: *const f32,
    len: usize,
    alpha: f32,
    out: *mut f32,
) -> tm_status {
    guard(|| {
        // SAFETY: forwarded contracts.
        let (x, y, o) = unsafe { (slice(a, len)?, slice(b, len)?, slice_mut(out, len)?) };
        Ok(tm::pipeline::interpolate_codes(x, y, alpha, o)?)
    })
}
