//! Stream groups from C (experimental): many members on one model pushed together, in
//! caller memory (no allocation, no `_free`).

use crate::boundary::{claim, count, guard, handle, out, put, slice, slice_mut_of, Lent, Res};
use crate::model::{bytes, tm_model, tm_target, Storage};
use crate::status::tm_status;
use crate::tm_stream_options;
use std::ffi::c_void;
use tm::stream::{MemberSlot, StreamGroup, MAX_MEMBERS};

/// Many live retargets on one model (opaque), built by tm_stream_group_init() inside caller
/// memory.
pub struct tm_stream_group {
    inner: StreamGroup<'static, Storage>,
    /// Bytes of the caller's memory the group occupies (handle, slots, state).
    bytes: usize,
    /// Where its model lives in caller memory (0 bytes unless tm_model_init_static()).
    model: (usize, usize),
    /// Set while a call that changes the group runs: still set only after a panic.
    broken: bool,
    shared: bool,
}

/// Bytes of the handle and of `members` slots, each region 16-aligned.
fn head(members: usize) -> usize {
    std::mem::size_of::<tm_stream_group>().next_multiple_of(16)
        + (members * std::mem::size_of::<MemberSlot>()).next_multiple_of(16)
}

fn members_of(members: usize) -> Result<usize, tm_status> {
    if members == 0 || members > MAX_MEMBERS {
        return Err(tm_status::TM_INVALID_ARGUMENT);
    }
    Ok(members)
}

fn shared_of(shared: u32) -> Result<bool, tm_status> {
    match shared {
        0 => Ok(false),
        1 => Ok(true),
        _ => Err(tm_status::TM_INVALID_ARGUMENT),
    }
}

/// ======================================================================================
/// Stream groups (experimental): many characters live
/// ======================================================================================
///
/// tm_stream_group_state_size() :
/// Bytes of caller memory tm_stream_group_init() needs for `members` slots (1 to 1024);
/// `shared` 1: one source for every member (its motion encoder's state once), 0:
/// independent members.
/// @return TM_OK, TM_NULL_PARAMETER or TM_INVALID_ARGUMENT (members or `shared` out of
///         range, a model that cannot stream).
///
/// Pointers: `model` live; `bytes_out` writable.
#[cfg(feature = "experimental")]
#[no_mangle]
pub unsafe extern "C" fn tm_stream_group_state_size(
    model: *const tm_model,
    members: usize,
    shared: u32,
    bytes_out: *mut usize,
) -> tm_status {
    guard(|| {
        // SAFETY: forwarded contract.
        let m = &unsafe { handle(model) }?.inner;
        let n = members_of(members)?;
        let len = m.pipeline().stream_group_state_len(n, shared_of(shared)?)?;
        // SAFETY: forwarded contract.
        unsafe { put(bytes_out, head(n) + bytes(len)) }
    })
}

/// tm_stream_group_init() :
/// Starts a group of `members` free slots in `memory` (tm_stream_group_state_size() bytes,
/// aligned to TM_STREAM_ALIGN). With `shared` 1 every member retargets the one source
/// pushed, from frames `source_height` pixels high (ignored with `shared` 0: each member's
/// tm_stream_options say). The group needs no freeing: it lives in `memory`, which must
/// stay untouched, like `model`, while the group is used.
/// @return TM_OK, TM_NULL_PARAMETER, TM_MISALIGNED, TM_WORKSPACE_TOO_SMALL or
///         TM_INVALID_ARGUMENT (members or `shared` out of range; for a shared source, a
///         height that is NaN or outside 1 to 1e6 pixels).
///
/// Pointers: `model` live for the group's life; `memory` writable for `memory_size` bytes;
/// `group_out` writable.
#[cfg(feature = "experimental")]
#[no_mangle]
pub unsafe extern "C" fn tm_stream_group_init(
    model: *const tm_model,
    members: usize,
    shared: u32,
    source_height: f64,
    memory: *mut c_void,
    memory_size: usize,
    group_out: *mut *mut tm_stream_group,
) -> tm_status {
    guard(|| {
        // SAFETY: forwarded contract.
        let go = unsafe { out(group_out) }?;
        if memory.is_null() {
            return Err(tm_status::TM_NULL_PARAMETER);
        }
        let align = crate::stream::TM_STREAM_ALIGN.max(std::mem::align_of::<tm_stream_group>());
        if !(memory as usize).is_multiple_of(align) {
            return Err(tm_status::TM_MISALIGNED);
        }
        // SAFETY: forwarded contract: the model outlives the group (documented).
        let m: &'static tm_model = unsafe { handle(model) }?;
        let n = members_of(members)?;
        let sh = shared_of(shared)?;
        let need = head(n) + bytes(m.inner.pipeline().stream_group_state_len(n, sh)?);
        if memory_size < need {
            return Err(tm_status::TM_WORKSPACE_TOO_SMALL);
        }
        claim(memory as usize, need, true)?;
        let base = memory.cast::<u8>();
        let hb = std::mem::size_of::<tm_stream_group>().next_multiple_of(16);
        // SAFETY: `memory` holds `need` writable bytes the caller lends for the group's life
        // (documented), 16-aligned: the handle, then `n` slots (8-aligned, written before
        // use), then the floats at `head(n)`; the three regions do not overlap.
        let (slots, state): (&'static mut [MemberSlot], &'static mut [f32]) = unsafe {
            let sp = base.add(hb).cast::<MemberSlot>();
            for i in 0..n {
                sp.add(i).write(MemberSlot::EMPTY);
            }
            (
                std::slice::from_raw_parts_mut(sp, n),
                std::slice::from_raw_parts_mut(
                    base.add(head(n)).cast::<f32>(),
                    (need - head(n)) / 4,
                ),
            )
        };
        let p = m.inner.pipeline();
        let inner = if sh {
            p.stream_group_shared(slots, state, source_height)?
        } else {
            p.stream_group(slots, state)?
        };
        let g = memory.cast::<tm_stream_group>();
        // SAFETY: aligned for the handle (16), `hb` bytes reserved for it; each field written
        // in place (the group is large: no second copy of it on the stack).
        unsafe {
            std::ptr::addr_of_mut!((*g).inner).write(inner);
            std::ptr::addr_of_mut!((*g).bytes).write(need);
            std::ptr::addr_of_mut!((*g).model)
                .write((m as *const tm_model as usize, m.lent_bytes()));
            std::ptr::addr_of_mut!((*g).broken).write(false);
            std::ptr::addr_of_mut!((*g).shared).write(sh);
        }
        go.set(g);
        Ok(())
    })
}

/// Runs `f` on the group inside one boundary, its memory and model recorded first; a panic
/// inside leaves it refusing with TM_PANIC (as a stream).
///
/// # Safety
/// `group` NULL or from tm_stream_group_init(), used by one thread at a time.
unsafe fn with(
    group: *mut tm_stream_group,
    f: impl FnOnce(&mut tm_stream_group) -> Res,
) -> tm_status {
    guard(|| {
        // SAFETY: forwarded contract.
        let g = unsafe { group.as_mut() }.ok_or(tm_status::TM_NULL_PARAMETER)?;
        claim(group as usize, g.bytes, true)?;
        claim(g.model.0, g.model.1, false)?;
        if g.broken {
            return Err(tm_status::TM_PANIC);
        }
        g.broken = true;
        let r = f(g);
        g.broken = false;
        r
    })
}

/// A push's or flush's `out` (members x `out_stride` floats at least) and `counts` (one per
/// member), recorded with the call's buffers.
///
/// # Safety
/// As tm_stream_group_push().
unsafe fn outputs<'a>(
    members: usize,
    out: *mut f32,
    out_len: usize,
    out_stride: usize,
    counts: *mut usize,
    counts_len: usize,
) -> Result<(&'a mut [f32], &'a mut [usize]), tm_status> {
    let room = count(&[members, out_stride])?;
    if counts_len != members {
        return Err(tm_status::TM_INVALID_SHAPE);
    }
    if out_len < room {
        return Err(tm_status::TM_BUFFER_TOO_SMALL);
    }
    // SAFETY: forwarded contracts.
    unsafe {
        Ok((
            slice_mut_of(out, out_len, room)?,
            slice_mut_of(counts, counts_len, members)?,
        ))
    }
}

/// tm_stream_group_join() :
/// Puts a member in free slot `slot`: a stream onto `target` (tm_target_new(); it need not
/// outlive the call) with the fixed view code `view` (`view_len` = view channels), as
/// tm_stream_init() (`joints3d` 1: as tm_stream_init_joints3d()). Independent members
/// join between any two pushes and start their clip at their next push; a shared source's
/// members join before its first push (TM_INVALID_ARGUMENT after), and its
/// `source_height` is the group's (`options->source_height` is not read).
/// @return TM_OK, TM_NULL_PARAMETER, TM_INVALID_SHAPE, TM_NON_FINITE or TM_INVALID_ARGUMENT
///         (no such slot, a slot in use, `joints3d` not 0 or 1, too late for a shared source).
///
/// Pointers: `group` from tm_stream_group_init(); `target` live; `view` readable for
/// `view_len` floats; `options` NULL (defaults) or a tm_stream_options.
#[cfg(feature = "experimental")]
#[no_mangle]
pub unsafe extern "C" fn tm_stream_group_join(
    group: *mut tm_stream_group,
    slot: usize,
    target: *const tm_target,
    view: *const f32,
    view_len: usize,
    options: *const tm_stream_options,
    joints3d: u32,
) -> tm_status {
    // SAFETY: forwarded contract.
    unsafe {
        with(group, |g| {
            let (t, v, opts) = (
                target.as_ref().ok_or(tm_status::TM_NULL_PARAMETER)?,
                slice(view, view_len)?,
                crate::stream_options(options)?,
            );
            let j3 = shared_of(joints3d)?;
            Ok(g.inner.join(slot, &t.body, v, &t.info, &opts, j3)?)
        })
    }
}

/// tm_stream_group_leave() :
/// Frees slot `slot` (its member's frames not yet returned are dropped).
/// @return TM_OK, TM_NULL_PARAMETER or TM_INVALID_ARGUMENT (no member there).
///
/// Pointers: `group` from tm_stream_group_init().
#[cfg(feature = "experimental")]
#[no_mangle]
pub unsafe extern "C" fn tm_stream_group_leave(
    group: *mut tm_stream_group,
    slot: usize,
) -> tm_status {
    // SAFETY: forwarded contract.
    unsafe { with(group, |g| Ok(g.inner.leave(slot)?)) }
}

/// tm_stream_group_push() :
/// Pushes one frame to every member: `frames` holds 30 floats per slot, slot after slot
/// (`frames_len` = 30 x members; free, flushed or failed slots' floats are not read), or
/// for a shared source the one frame (`frames_len` = 30). Member `m`'s final frames go to
/// `out + m * out_stride` (at most `out_stride` floats; room for tm_stream_latency() + 1
/// frames is always enough; `out_len` at least members x `out_stride`) and their count to
/// `counts[m]` (`counts_len` = members; 0 for free slots). Each member's frames are
/// bit-identical to its own tm_stream_push() of the same frames.
/// @return TM_OK, TM_NULL_PARAMETER, TM_INVALID_SHAPE (a length), TM_BUFFER_TOO_SMALL (some
///         member's frames do not fit its `out_stride`; nothing taken: push again with more
///         room), TM_NON_FINITE (a NaN/Inf frame: nothing taken; or after the push, a
///         member whose outputs left float's range: that member failed, see
///         tm_stream_group_failed(), the others' frames are written) or TM_INVALID_ARGUMENT
///         (a flushed shared source).
///
/// Pointers: `group` from tm_stream_group_init(), one thread at a time; `frames` readable,
/// `out` and `counts` writable for their lengths.
#[cfg(feature = "experimental")]
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn tm_stream_group_push(
    group: *mut tm_stream_group,
    frames: *const f32,
    frames_len: usize,
    out: *mut f32,
    out_len: usize,
    out_stride: usize,
    counts: *mut usize,
    counts_len: usize,
) -> tm_status {
    // SAFETY: forwarded contract.
    unsafe {
        with(group, |g| {
            let n = g.inner.slots();
            let want = if g.shared { 30 } else { count(&[30, n])? };
            if frames_len != want {
                return Err(tm_status::TM_INVALID_SHAPE);
            }
            // The frames are read after the outputs are recorded.
            let (o, c) = outputs(n, out, out_len, out_stride, counts, counts_len)?;
            let f = slice(frames, frames_len)?;
            Ok(g.inner.push(f, o, out_stride, c)?)
        })
    }
}

/// tm_stream_group_push_confidence() :
/// tm_stream_group_push() of detector frames with per-joint confidences `conf`: 15 floats
/// per slot, slot after slot (`conf_len` = 15 x members), or 15 for a shared source; each
/// member's frame is filled as tm_stream_push_confidence() fills it.
/// @return as tm_stream_group_push(), and TM_MISSING_JOINT when a member's limb joint is
///         missing before it was ever confident (nothing is taken), TM_NON_FINITE for a
///         NaN `min_conf` or a confident joint that is not finite.
///
/// Pointers: as tm_stream_group_push(); `conf` readable for `conf_len` floats.
#[cfg(feature = "experimental")]
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn tm_stream_group_push_confidence(
    group: *mut tm_stream_group,
    frames: *const f32,
    frames_len: usize,
    conf: *const f32,
    conf_len: usize,
    min_conf: f32,
    out: *mut f32,
    out_len: usize,
    out_stride: usize,
    counts: *mut usize,
    counts_len: usize,
) -> tm_status {
    // SAFETY: forwarded contract.
    unsafe {
        with(group, |g| {
            let n = g.inner.slots();
            let per = if g.shared { 1 } else { n };
            if frames_len != count(&[30, per])? || conf_len != count(&[15, per])? {
                return Err(tm_status::TM_INVALID_SHAPE);
            }
            let (o, c) = outputs(n, out, out_len, out_stride, counts, counts_len)?;
            let (f, cf) = (slice(frames, frames_len)?, slice(conf, conf_len)?);
            Ok(g.inner
                .push_with_confidence(f, cf, min_conf, o, out_stride, c)?)
        })
    }
}

/// tm_stream_group_flush_member() :
/// Ends independent member `slot`'s clip as tm_stream_flush(): its frames not yet returned
/// into `out`, their count into `*frames_out`. It takes no more frames: leave the slot to
/// reuse it.
/// @return TM_OK, TM_NULL_PARAMETER, TM_BUFFER_TOO_SMALL, TM_SEQUENCE_TOO_SHORT (no frame
///         pushed), TM_NON_FINITE or TM_INVALID_ARGUMENT (no member, flushed, a shared group).
///
/// Pointers: `group` from tm_stream_group_init(); `out` writable for `out_len` floats;
/// `frames_out` writable.
#[cfg(feature = "experimental")]
#[no_mangle]
pub unsafe extern "C" fn tm_stream_group_flush_member(
    group: *mut tm_stream_group,
    slot: usize,
    out: *mut f32,
    out_len: usize,
    frames_out: *mut usize,
) -> tm_status {
    // SAFETY: forwarded contract.
    unsafe {
        with(group, |g| {
            let (fo, o) = (
                crate::boundary::out(frames_out)?,
                crate::boundary::slice_mut(out, out_len)?,
            );
            fo.set(g.inner.flush_member(slot, o)?);
            Ok(())
        })
    }
}

/// tm_stream_group_flush() :
/// Ends a shared source's clip: every member's frames not yet returned, laid out as
/// tm_stream_group_push() writes them. The group takes no more frames.
/// @return as tm_stream_group_push() (TM_SEQUENCE_TOO_SHORT: no frame pushed;
///         TM_INVALID_ARGUMENT: an independent group, or flushed already).
///
/// Pointers: as tm_stream_group_push().
#[cfg(feature = "experimental")]
#[no_mangle]
pub unsafe extern "C" fn tm_stream_group_flush(
    group: *mut tm_stream_group,
    out: *mut f32,
    out_len: usize,
    out_stride: usize,
    counts: *mut usize,
    counts_len: usize,
) -> tm_status {
    // SAFETY: forwarded contract.
    unsafe {
        with(group, |g| {
            let (o, c) = outputs(
                g.inner.slots(),
                out,
                out_len,
                out_stride,
                counts,
                counts_len,
            )?;
            Ok(g.inner.flush_shared(o, out_stride, c)?)
        })
    }
}

/// tm_stream_group_provisional_member() :
/// Low-latency preview of independent member `slot`, as tm_stream_provisional(): its
/// frames not yet final up to `lag` behind its input into `out`, their count into
/// `*frames_out`. Changes nothing in the group.
/// @return TM_OK, TM_NULL_PARAMETER, TM_BUFFER_TOO_SMALL, TM_NON_FINITE or
///         TM_INVALID_ARGUMENT (no member, flushed, a shared group).
///
/// Pointers: as tm_stream_group_flush_member().
#[cfg(feature = "experimental")]
#[no_mangle]
pub unsafe extern "C" fn tm_stream_group_provisional_member(
    group: *mut tm_stream_group,
    slot: usize,
    lag: usize,
    out: *mut f32,
    out_len: usize,
    frames_out: *mut usize,
) -> tm_status {
    // SAFETY: forwarded contract.
    unsafe {
        with(group, |g| {
            let (fo, o) = (
                crate::boundary::out(frames_out)?,
                crate::boundary::slice_mut(out, out_len)?,
            );
            fo.set(g.inner.provisional_member(slot, lag, o)?);
            Ok(())
        })
    }
}

/// tm_stream_group_provisional() :
/// Low-latency preview of a shared source's members: each member's frames not yet final up
/// to `lag` behind the input, laid out as tm_stream_group_push() writes them. Changes
/// nothing in the group.
/// @return as tm_stream_group_flush() (no TM_SEQUENCE_TOO_SHORT: before any push, no frame).
///
/// Pointers: as tm_stream_group_push().
#[cfg(feature = "experimental")]
#[no_mangle]
pub unsafe extern "C" fn tm_stream_group_provisional(
    group: *mut tm_stream_group,
    lag: usize,
    out: *mut f32,
    out_len: usize,
    out_stride: usize,
    counts: *mut usize,
    counts_len: usize,
) -> tm_status {
    // SAFETY: forwarded contract.
    unsafe {
        with(group, |g| {
            let (o, c) = outputs(
                g.inner.slots(),
                out,
                out_len,
                out_stride,
                counts,
                counts_len,
            )?;
            Ok(g.inner.provisional_shared(lag, o, out_stride, c)?)
        })
    }
}

/// tm_stream_group_failed() :
/// `*failed_out` = 1 if member `slot`'s outputs left float's range (it takes no more
/// frames: leave the slot), else 0 (a free slot included).
/// @return TM_OK, TM_NULL_PARAMETER or TM_INVALID_ARGUMENT (no such slot).
///
/// Pointers: `group` from tm_stream_group_init(); `failed_out` writable.
#[cfg(feature = "experimental")]
#[no_mangle]
pub unsafe extern "C" fn tm_stream_group_failed(
    group: *mut tm_stream_group,
    slot: usize,
    failed_out: *mut u32,
) -> tm_status {
    // SAFETY: forwarded contract.
    unsafe {
        with(group, |g| {
            let fo = crate::boundary::out(failed_out)?;
            if slot >= g.inner.slots() {
                return Err(tm_status::TM_INVALID_ARGUMENT);
            }
            fo.set(u32::from(g.inner.failed(slot)));
            Ok(())
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{
        tm_model_free, tm_model_new, tm_target_free, tm_target_new, tm_target_workspace_size,
    };
    use crate::stream::{tm_source_view_code, tm_source_view_workspace_size};

    /// TM_PANIC for a group, as for a stream: a call that panics after the group's state
    /// moved (a real push, then the panic) leaves every later call TM_PANIC until
    /// tm_stream_group_init() starts it again on the same memory.
    #[test]
    fn a_panicked_push_leaves_the_group_refusing_until_init() {
        let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../fixtures/");
        let bytes = std::fs::read(format!("{dir}official_f16.safetensors")).unwrap();
        // A smooth synthetic body: the joints of a standing figure, swaying.
        let frames = 64;
        let clip: Vec<f32> = (0..30 * frames)
            .map(|i| {
                let (r, t) = (i / frames, (i % frames) as f32);
                let base = [
                    256.0, 100.0, 256.0, 140.0, 220.0, 140.0, 200.0, 200.0, 190.0, 260.0, 292.0,
                    140.0, 312.0, 200.0, 322.0, 260.0, 256.0, 280.0, 236.0, 280.0, 236.0, 380.0,
                    236.0, 470.0, 276.0, 280.0, 276.0, 380.0, 276.0, 470.0,
                ][r];
                base + 8.0 * (0.1 * t + r as f32).sin()
            })
            .collect();
        let ok = |s: tm_status| assert_eq!(s, tm_status::TM_OK);
        let (mut m, mut t) = (core::ptr::null_mut(), core::ptr::null_mut());
        // SAFETY: live buffers of the stated lengths; handles freed once.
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
                clip.as_ptr(),
                frames,
                512.0,
                ws.as_mut_ptr().cast(),
                n,
                &mut t,
            ));
            let cv = (*m).inner.arch().code_channels(tm::Part::View);
            let mut view = vec![0f32; cv];
            ok(tm_source_view_workspace_size(m, frames, &mut n));
            let mut ws = vec![0f32; n.div_ceil(4)];
            ok(tm_source_view_code(
                m,
                clip.as_ptr(),
                frames,
                512.0,
                view.as_mut_ptr(),
                cv,
                ws.as_mut_ptr().cast(),
                n,
            ));
            ok(tm_stream_group_state_size(m, 2, 0, &mut n));
            let mut mem = vec![0u128; n.div_ceil(16)];
            let mut g = core::ptr::null_mut();
            let (stride, mut counts) = (30 * 64, [0usize; 2]);
            let mut outs = vec![0f32; 2 * stride];
            let frame = |i: usize| -> Vec<f32> {
                (0..60)
                    .map(|k| clip[(k % 30) * frames + i % frames])
                    .collect()
            };
            let mut run = |g: *mut tm_stream_group, pushes: usize| -> Vec<f32> {
                let mut all = Vec::new();
                for i in 0..pushes {
                    let f = frame(i);
                    ok(tm_stream_group_push(
                        g,
                        f.as_ptr(),
                        60,
                        outs.as_mut_ptr(),
                        outs.len(),
                        stride,
                        counts.as_mut_ptr(),
                        2,
                    ));
                    all.extend_from_slice(&outs[..30 * counts[0]]);
                }
                all
            };
            let init = |mem: &mut [u128], g: &mut *mut tm_stream_group| {
                ok(tm_stream_group_init(
                    m,
                    2,
                    0,
                    512.0,
                    mem.as_mut_ptr().cast(),
                    mem.len() * 16,
                    g,
                ));
                for k in 0..2 {
                    ok(tm_stream_group_join(
                        *g,
                        k,
                        t,
                        view.as_ptr(),
                        cv,
                        core::ptr::null(),
                        0,
                    ));
                }
            };
            init(&mut mem, &mut g);
            let want = run(g, 80);
            assert!(want.len() >= 30 * 20, "frames come out");
            init(&mut mem, &mut g);
            run(g, 30);
            let f = frame(30);
            let before = f.clone();
            let mut o = vec![0f32; 2 * stride];
            let mut c = [0usize; 2];
            let s = with(g, |gr| {
                let _ = gr.inner.push(&f, &mut o, stride, &mut c);
                panic!("a panic after the state moved (test)");
            });
            assert_eq!(s, tm_status::TM_PANIC);
            assert_eq!(f, before, "the frames are as they were");
            assert_eq!(
                tm_stream_group_push(
                    g,
                    f.as_ptr(),
                    60,
                    o.as_mut_ptr(),
                    o.len(),
                    stride,
                    c.as_mut_ptr(),
                    2
                ),
                tm_status::TM_PANIC
            );
            assert_eq!(tm_stream_group_leave(g, 0), tm_status::TM_PANIC);
            let mut fl = 0u32;
            assert_eq!(tm_stream_group_failed(g, 0, &mut fl), tm_status::TM_PANIC);
            init(&mut mem, &mut g);
            assert_eq!(run(g, 80), want, "a group started again on the same memory");
            tm_target_free(t);
            tm_model_free(m);
        }
    }
}
