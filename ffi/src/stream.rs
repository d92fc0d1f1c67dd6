//! Live retargeting from C: a stream built in caller memory (no allocation, no `_free`).

use crate::boundary::{claim, guard, handle, put, slice, Lent};
use crate::model::{bytes, tm_model, tm_target, Storage};
use crate::run::output;
use crate::status::tm_status;
use crate::tm_stream_options;
use std::ffi::c_void;
use tm::stream::Stream;

/// A live retarget (opaque), built by tm_stream_init() inside caller memory.
pub struct tm_stream {
    inner: Stream<'static, Storage>,
    /// Bytes of the caller's memory the stream occupies (the handle and its state), recorded
    /// with each call's buffers so that none of them may lie inside it.
    bytes: usize,
    /// Where its model lives in caller memory (tm_model_init_static(); 0 bytes otherwise):
    /// read by every push, so no output may lie inside it either.
    model: (usize, usize),
    /// Set while a push, flush or provisional call runs, cleared when it returns: still set
    /// only after a panic, which may have left the state half-updated, so every later call
    /// returns TM_PANIC until tm_stream_init() starts the stream again.
    broken: bool,
}

/// Where the handle ends and the float state starts in the caller's memory.
fn head() -> usize {
    std::mem::size_of::<tm_stream>().next_multiple_of(16)
}

/// Alignment (bytes) tm_stream_init() needs of its memory.
pub const TM_STREAM_ALIGN: usize = 16;

/// ======================================================================================
/// Live retargeting, a frame at a time
/// ======================================================================================
///
/// tm_stream_state_size() :
/// Bytes of caller memory tm_stream_init() needs (the stream and each conv layer's ring of
/// recent inputs: 68,048 bytes for the official model on 64-bit targets), for this model.
/// @return TM_OK, TM_NULL_PARAMETER or TM_INVALID_ARGUMENT (a model whose motion encoder
///         pools cannot stream).
///
/// Pointers: `model` live; `bytes_out` writable.
#[no_mangle]
pub unsafe extern "C" fn tm_stream_state_size(
    model: *const tm_model,
    bytes_out: *mut usize,
) -> tm_status {
    guard(|| {
        // SAFETY: forwarded contract.
        let m = &unsafe { handle(model) }?.inner;
        let n = head() + bytes(m.pipeline().stream_state_len()?);
        // SAFETY: forwarded contract.
        unsafe { put(bytes_out, n) }
    })
}

/// tm_stream_latency() :
/// Most frames a pushed frame waits before tm_stream_push() returns it (49 for the
/// official model: 42 to 49 by the frame's phase mod 8, at most 1.63 s at 30 fps, 0.82 s
/// at 60 fps); tm_stream_flush() returns the rest.
/// @return TM_OK, TM_NULL_PARAMETER or TM_INVALID_ARGUMENT.
///
/// Pointers: `model` live; `frames_out` writable.
#[no_mangle]
pub unsafe extern "C" fn tm_stream_latency(
    model: *const tm_model,
    frames_out: *mut usize,
) -> tm_status {
    guard(|| {
        // SAFETY: forwarded contract.
        let m = &unsafe { handle(model) }?.inner;
        let n = m.pipeline().stream_latency()?;
        // SAFETY: forwarded contract.
        unsafe { put(frames_out, n) }
    })
}

/// tm_source_view_workspace_size() :
/// Bytes of workspace tm_source_view_code() needs for a clip of `frames`.
/// @return TM_OK, TM_NULL_PARAMETER, TM_SEQUENCE_TOO_SHORT or TM_INVALID_LENGTH (a length
///         this model cannot take), TM_INVALID_ARGUMENT (an unknown enum value, overflow).
///
/// Pointers: `model` live; `bytes_out` writable.
#[no_mangle]
pub unsafe extern "C" fn tm_source_view_workspace_size(
    model: *const tm_model,
    frames: usize,
    bytes_out: *mut usize,
) -> tm_status {
    guard(|| {
        // SAFETY: forwarded contract.
        let m = &unsafe { handle(model) }?.inner;
        let n = bytes(m.pipeline().source_view_workspace_len(frames)?);
        // SAFETY: forwarded contract.
        unsafe { put(bytes_out, n) }
    })
}

/// tm_source_view_code() :
/// The view code tm_retarget_pixels() pools over a source clip `src` `(15, 2, frames)` from
/// a frame `height` pixels high (`tm_model_info.view_channels` floats into `view`): a
/// stream's fixed view, from a calibration clip.
/// @return TM_OK or an error status.
///
/// Pointers: `src` readable for `30*frames` floats; `view` writable for `view_len`;
/// `workspace` tm_source_view_workspace_size() bytes.
#[no_mangle]
pub unsafe extern "C" fn tm_source_view_code(
    model: *const tm_model,
    src: *const f32,
    frames: usize,
    height: f64,
    view: *mut f32,
    view_len: usize,
    workspace: *mut c_void,
    workspace_size: usize,
) -> tm_status {
    guard(|| {
        // SAFETY: forwarded contract.
        let m = &unsafe { handle(model) }?.inner;
        let cv = m.arch().code_channels(tm::Part::View);
        // SAFETY: forwarded contracts.
        let (s, v, ws) = unsafe {
            (
                slice(src, crate::boundary::count(&[30, frames])?)?,
                output(view, view_len, cv)?,
                crate::boundary::workspace(workspace, workspace_size)?,
            )
        };
        Ok(m.pipeline().source_view_code(s, frames, height, v, ws)?)
    })
}

/// tm_stream_init() :
/// Starts a live retarget onto `target` (tm_target_new()) with the fixed view code `view`
/// (`view_len` = tm_model_info.view_channels floats, e.g. from tm_source_view_code()), in
/// `memory` (tm_stream_state_size() bytes, aligned to TM_STREAM_ALIGN). Each frame pushed
/// comes out once it is final, equal to tm_target_retarget() of the whole clip with that
/// view. `options` (NULL: defaults): the source frame height and units. The stream needs
/// no freeing: it lives in `memory`, which must stay untouched, like `model`, while the
/// stream is used.
/// @return TM_OK, TM_NULL_PARAMETER, TM_MISALIGNED, TM_WORKSPACE_TOO_SMALL, TM_INVALID_SHAPE,
///         TM_NON_FINITE or TM_INVALID_ARGUMENT.
///
/// Pointers: `model`, `target` live; `view` readable; `memory` writable for `memory_size`
/// bytes; `stream_out` writable.
#[no_mangle]
pub unsafe extern "C" fn tm_stream_init(
    model: *const tm_model,
    target: *const tm_target,
    view: *const f32,
    view_len: usize,
    options: *const tm_stream_options,
    memory: *mut c_void,
    memory_size: usize,
    stream_out: *mut *mut tm_stream,
) -> tm_status {
    // SAFETY: forwarded contract.
    unsafe {
        stream_init(
            model,
            target,
            view,
            view_len,
            options,
            memory,
            memory_size,
            stream_out,
            false,
        )
    }
}

/// tm_stream_init_joints3d() :
/// tm_stream_init() for a stream whose output frames are the decoder's 3D joints, 45 floats
/// `[x0, y0, z0, ..., x14, y14, z14]` (right-handed, y up, as tm_retarget_joints3d())
/// instead of their projection. With the clip's own view code (tm_source_view_code() of
/// the whole clip) the frames equal tm_target_retarget_joints3d() of the whole clip.
/// @return as tm_stream_init().
///
/// Pointers: as tm_stream_init().
#[no_mangle]
pub unsafe extern "C" fn tm_stream_init_joints3d(
    model: *const tm_model,
    target: *const tm_target,
    view: *const f32,
    view_len: usize,
    options: *const tm_stream_options,
    memory: *mut c_void,
    memory_size: usize,
    stream_out: *mut *mut tm_stream,
) -> tm_status {
    // SAFETY: forwarded contract.
    unsafe {
        stream_init(
            model,
            target,
            view,
            view_len,
            options,
            memory,
            memory_size,
            stream_out,
            true,
        )
    }
}

/// The body of tm_stream_init() and tm_stream_init_joints3d().
///
/// # Safety
/// As tm_stream_init().
#[allow(clippy::too_many_arguments)]
unsafe fn stream_init(
    model: *const tm_model,
    target: *const tm_target,
    view: *const f32,
    view_len: usize,
    options: *const tm_stream_options,
    memory: *mut c_void,
    memory_size: usize,
    stream_out: *mut *mut tm_stream,
    joints3d: bool,
) -> tm_status {
    guard(|| {
        // SAFETY: forwarded contract.
        let so = unsafe { crate::boundary::out(stream_out) }?;
        if memory.is_null() {
            return Err(tm_status::TM_NULL_PARAMETER);
        }
        if !(memory as usize).is_multiple_of(TM_STREAM_ALIGN.max(std::mem::align_of::<tm_stream>()))
        {
            return Err(tm_status::TM_MISALIGNED);
        }
        // SAFETY: forwarded contracts: the model and target outlive the stream (documented).
        let (m, t): (&'static tm_model, &'static tm_target) = unsafe {
            (
                handle(model)?,
                target.as_ref().ok_or(tm_status::TM_NULL_PARAMETER)?,
            )
        };
        // SAFETY: forwarded contract.
        let v = unsafe { slice(view, view_len) }?;
        // SAFETY: forwarded contract.
        let opts = unsafe { crate::stream_options(options) }?;
        let need = head() + bytes(m.inner.pipeline().stream_state_len()?);
        if memory_size < need {
            return Err(tm_status::TM_WORKSPACE_TOO_SMALL);
        }
        claim(memory as usize, need, true)?;
        // SAFETY: `memory` holds `need` writable bytes that the caller lends for the stream's
        // life (documented); the floats start `head()` bytes in (16-aligned), after the
        // handle, and do not overlap it.
        let state: &'static mut [f32] = unsafe {
            std::slice::from_raw_parts_mut(
                memory.cast::<u8>().add(head()).cast::<f32>(),
                (need - head()) / 4,
            )
        };
        let inner = if joints3d {
            m.inner
                .pipeline()
                .stream_joints3d(&t.body, v, &t.info, &opts, state)?
        } else {
            m.inner
                .pipeline()
                .stream(&t.body, v, &t.info, &opts, state)?
        };
        let p = memory.cast::<tm_stream>();
        // SAFETY: aligned for tm_stream (checked), `head()` bytes reserved for it.
        let model = (m as *const tm_model as usize, m.lent_bytes());
        unsafe {
            p.write(tm_stream {
                inner,
                bytes: need,
                model,
                broken: false,
            })
        };
        so.set(p);
        Ok(())
    })
}

/// tm_stream_push() :
/// Pushes one source frame, 30 floats `[x0, y0, ..., x14, y14]` (pixels); writes the frames
/// that became final into `out` (30 floats each, 45 for a tm_stream_init_joints3d() stream;
/// room for tm_stream_latency() + 1 frames is always enough) and their count into
/// `*frames_out`.
/// @return TM_OK, TM_NULL_PARAMETER, TM_NON_FINITE (a NaN/Inf frame, or one too large for
///         f32 at this scale: not taken), TM_BUFFER_TOO_SMALL (the stream is left as it was,
///         the frame not taken: push it again with more room) or TM_INVALID_ARGUMENT (after
///         flush). A frame that is taken but whose outputs leave float's range (pixels near
///         1e38) makes this call and tm_stream_provisional() return TM_NON_FINITE from the
///         first output that depends on it, for every later frame: start a new stream.
///
/// Pointers: `stream` from tm_stream_init(), used by one thread at a time; `frame` readable
/// for 30 floats; `out` writable for `out_len` floats; `frames_out` writable.
#[no_mangle]
pub unsafe extern "C" fn tm_stream_push(
    stream: *mut tm_stream,
    frame: *const f32,
    out: *mut f32,
    out_len: usize,
    frames_out: *mut usize,
) -> tm_status {
    // SAFETY: forwarded contract; the frame is converted inside the boundary, after `out`,
    // so that an overlap of the two is refused.
    unsafe {
        emit(stream, out, out_len, frames_out, |s, o| {
            let f = slice(frame, 30)?;
            Ok(s.push(f, o)?)
        })
    }
}

/// tm_stream_push_confidence() :
/// tm_stream_push() of a detector frame with per-joint confidences `conf` (15 floats): a
/// joint below `min_conf` (or NaN) is missing and filled causally with its last confident
/// position (a missing neck or mid-hip: the midpoint of its shoulders or hips); missing
/// joints' coordinates may hold anything, NaN included.
/// @return as tm_stream_push(), and TM_MISSING_JOINT when a limb joint is missing before
///         it was ever confident (the frame is not taken: a stream starts at the first
///         frame in which every limb joint has been seen; every joint of a tm_stream_push()
///         frame counts as seen), TM_NON_FINITE for a NaN
///         `min_conf` or a confident joint that is not finite.
///
/// Pointers: as tm_stream_push(); `conf` readable for 15 floats.
#[no_mangle]
pub unsafe extern "C" fn tm_stream_push_confidence(
    stream: *mut tm_stream,
    frame: *const f32,
    conf: *const f32,
    min_conf: f32,
    out: *mut f32,
    out_len: usize,
    frames_out: *mut usize,
) -> tm_status {
    // SAFETY: forwarded contracts (converted inside the boundary, as in tm_stream_push()).
    unsafe {
        emit(stream, out, out_len, frames_out, |s, o| {
            let (f, c) = (slice(frame, 30)?, slice(conf, 15)?);
            Ok(s.push_with_confidence(f, c, min_conf, o)?)
        })
    }
}

/// tm_stream_flush() :
/// Ends the clip: writes the frames not yet returned (at most tm_stream_latency() + 8) into
/// `out` and their count into `*frames_out`. The stream takes no more frames.
/// @return TM_OK, TM_NULL_PARAMETER, TM_SEQUENCE_TOO_SHORT (nothing pushed),
///         TM_BUFFER_TOO_SMALL or TM_INVALID_ARGUMENT (flushed already).
///
/// Pointers: as tm_stream_push().
#[no_mangle]
pub unsafe extern "C" fn tm_stream_flush(
    stream: *mut tm_stream,
    out: *mut f32,
    out_len: usize,
    frames_out: *mut usize,
) -> tm_status {
    // SAFETY: forwarded contract.
    unsafe { emit(stream, out, out_len, frames_out, |s, o| Ok(s.flush(o)?)) }
}

/// tm_stream_provisional() :
/// Low-latency preview: writes provisional frames from the next final one up to the frame
/// `lag` behind the newest pushed (the clip computed as if it ended now) into `out`, as
/// tm_stream_push() lays frames out, and their count into `*frames_out` (0 when none is
/// due). The newest is `lag` frames behind the input instead of up to tm_stream_latency();
/// tm_stream_push() later returns the final frames that supersede them. Changes nothing in
/// the stream. Their error against the final frames by `lag`: see the README.
/// @return TM_OK, TM_NULL_PARAMETER, TM_BUFFER_TOO_SMALL, TM_NON_FINITE (a frame too large
///         for f32 at this scale) or TM_INVALID_ARGUMENT (after flush).
///
/// Pointers: as tm_stream_push().
#[no_mangle]
pub unsafe extern "C" fn tm_stream_provisional(
    stream: *mut tm_stream,
    lag: usize,
    out: *mut f32,
    out_len: usize,
    frames_out: *mut usize,
) -> tm_status {
    // SAFETY: forwarded contract.
    unsafe {
        emit(stream, out, out_len, frames_out, |s, o| {
            Ok(s.provisional(lag, o)?)
        })
    }
}

/// Runs `f` (push or flush) on the stream with the caller's output buffer and writes the
/// frames it returned into `*frames_out`, all inside one boundary: `f` converts its own
/// input pointers there, after `out` is recorded.
///
/// # Safety
/// As tm_stream_push(); `f` may convert pointers of the same call.
unsafe fn emit(
    stream: *mut tm_stream,
    out: *mut f32,
    out_len: usize,
    frames_out: *mut usize,
    f: impl FnOnce(&mut Stream<'static, Storage>, &mut [f32]) -> Result<usize, tm_status>,
) -> tm_status {
    guard(|| {
        // SAFETY: forwarded contract.
        let s = unsafe { stream.as_mut() }.ok_or(tm_status::TM_NULL_PARAMETER)?;
        claim(stream as usize, s.bytes, true)?;
        claim(s.model.0, s.model.1, false)?;
        // SAFETY: forwarded contracts.
        let (fo, o) = unsafe {
            (
                crate::boundary::out(frames_out)?,
                crate::boundary::slice_mut(out, out_len)?,
            )
        };
        if s.broken {
            return Err(tm_status::TM_PANIC);
        }
        s.broken = true;
        let r = f(&mut s.inner, o);
        s.broken = false;
        fo.set(r?);
        Ok(())
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{
        tm_model_free, tm_model_new, tm_target_free, tm_target_new, tm_target_workspace_size,
    };
    use tm::loader::safetensors::SafeTensors;

    /// A clip `name` (15, 2, frames) of the official fixtures' cases, first `frames` frames.
    fn clip(cases: &SafeTensors<'_>, name: &str, frames: usize) -> Vec<f32> {
        let t = cases.require(name).unwrap();
        let mut all = vec![0f32; t.numel()];
        t.read_f32(&mut all).unwrap();
        let n = all.len() / 30;
        (0..30)
            .flat_map(|r| all[r * n..r * n + frames].to_vec())
            .collect()
    }

    /// The header's TM_PANIC: "the call had no effect on its inputs". A push that panics
    /// after the stream's state moved (the real push ran, then the panic) leaves the frame
    /// as it was and the stream refusing with TM_PANIC, provisional and flush included, until
    /// tm_stream_init() on the same memory starts it again, bit-identical to a fresh stream.
    #[test]
    fn a_panicked_push_leaves_the_stream_refusing_until_init() {
        let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../fixtures/");
        let bytes = std::fs::read(format!("{dir}official_f16.safetensors")).unwrap();
        let cases_bytes = std::fs::read(format!("{dir}official_f16_cases.safetensors")).unwrap();
        let cases = SafeTensors::parse(&cases_bytes).unwrap();
        let (frames, pushes) = (64, 80);
        let (src, tgt) = (
            clip(&cases, "p_long_src", pushes),
            clip(&cases, "p_long_tgt", frames),
        );
        let ok = |s: tm_status| assert_eq!(s, tm_status::TM_OK);
        let (mut m, mut t) = (core::ptr::null_mut(), core::ptr::null_mut());
        // SAFETY: live buffers of the stated lengths throughout; handles freed once, the
        // stream's memory outliving its use.
        unsafe {
            ok(tm_model_new(
                bytes.as_ptr(),
                bytes.len(),
                core::ptr::null_mut(),
                0,
                &mut m,
            ));
            let mut n = 0usize;
            ok(tm_target_workspace_size(m, frames, &mut n));
            let mut ws = vec![0f32; n.div_ceil(4)];
            ok(tm_target_new(
                m,
                tgt.as_ptr(),
                frames,
                512.0,
                ws.as_mut_ptr().cast(),
                n,
                &mut t,
            ));
            // The view code of the source's first 64 frames (any view would do).
            let view_src: Vec<f32> = (0..30)
                .flat_map(|r| src[r * pushes..r * pushes + frames].to_vec())
                .collect();
            let mut view = vec![0f32; 64];
            ok(tm_source_view_workspace_size(m, frames, &mut n));
            let mut ws = vec![0f32; n.div_ceil(4)];
            let cv = (*m).inner.arch().code_channels(tm::Part::View);
            ok(tm_source_view_code(
                m,
                view_src.as_ptr(),
                frames,
                512.0,
                view.as_mut_ptr(),
                cv,
                ws.as_mut_ptr().cast(),
                n,
            ));
            ok(tm_stream_state_size(m, &mut n));
            let mut mem = vec![0u128; n.div_ceil(16)];
            let frame_at =
                |i: usize| -> Vec<f32> { (0..30).map(|r| src[r * pushes + i]).collect() };
            // Every output of a stream given all the frames, then flushed.
            let run = |st: *mut tm_stream, from: usize| -> Vec<f32> {
                let (mut out, mut all) = (vec![0f32; 30 * 64], Vec::new());
                let mut got = 0usize;
                for i in from..pushes {
                    let f = frame_at(i);
                    ok(tm_stream_push(
                        st,
                        f.as_ptr(),
                        out.as_mut_ptr(),
                        out.len(),
                        &mut got,
                    ));
                    all.extend_from_slice(&out[..30 * got]);
                }
                ok(tm_stream_flush(st, out.as_mut_ptr(), out.len(), &mut got));
                all.extend_from_slice(&out[..30 * got]);
                all
            };
            let mut st = core::ptr::null_mut();
            let init = |st: &mut *mut tm_stream, mem: &mut [u128]| {
                ok(tm_stream_init(
                    m,
                    t,
                    view.as_ptr(),
                    cv,
                    core::ptr::null(),
                    mem.as_mut_ptr().cast(),
                    mem.len() * 16,
                    st,
                ));
            };
            init(&mut st, &mut mem);
            let want = run(st, 0);

            init(&mut st, &mut mem);
            let mut out = vec![0f32; 30 * 64];
            let mut got = 0usize;
            for i in 0..40 {
                let f = frame_at(i);
                ok(tm_stream_push(
                    st,
                    f.as_ptr(),
                    out.as_mut_ptr(),
                    out.len(),
                    &mut got,
                ));
            }
            let f = frame_at(40);
            let before = f.clone();
            let s = emit(st, out.as_mut_ptr(), out.len(), &mut got, |s, o| {
                let _ = s.push(&f, o);
                panic!("a panic after the state moved (test)");
            });
            assert_eq!(s, tm_status::TM_PANIC);
            assert_eq!(f, before, "the frame is as it was");
            let f = frame_at(41);
            assert_eq!(
                tm_stream_push(st, f.as_ptr(), out.as_mut_ptr(), out.len(), &mut got),
                tm_status::TM_PANIC
            );
            assert_eq!(
                tm_stream_provisional(st, 0, out.as_mut_ptr(), out.len(), &mut got),
                tm_status::TM_PANIC
            );
            assert_eq!(
                tm_stream_flush(st, out.as_mut_ptr(), out.len(), &mut got),
                tm_status::TM_PANIC
            );
            init(&mut st, &mut mem);
            assert_eq!(
                run(st, 0),
                want,
                "a stream started again on the same memory"
            );
            tm_target_free(t);
            tm_model_free(m);
        }
    }
}
