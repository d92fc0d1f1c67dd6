//! The one FFI boundary: every exported body runs inside [`guard`], which catches panics,
//! and every pointer goes through the checked conversions below.
//!
//! A buffer a call writes must not overlap any other buffer of the same call (Rust may
//! not hold a `&mut` slice beside another view of the same memory, and an in-place kernel
//! would read values it already wrote): each call records the byte spans of its slices
//! and refuses an overlap with `TM_INVALID_ARGUMENT`, before any slice exists.

use crate::status::tm_status;
use std::cell::Cell;
use std::ffi::c_void;
use std::panic::{catch_unwind, AssertUnwindSafe};

/// Byte spans `[start, end)` of one call's buffers, and whether each is written. More
/// buffers than any call takes are not tracked (none exists: the most is 7).
const SPANS: usize = 16;
type Span = (usize, usize, bool);

thread_local! {
    static CALL: Cell<(usize, [Span; SPANS])> = const { Cell::new((0, [(0, 0, false); SPANS])) };
}

/// Records `[p, p + bytes)` for this call, refusing an overlap with a buffer recorded
/// earlier in it where either of the two is written.
pub(crate) fn claim(p: usize, bytes: usize, write: bool) -> Res {
    if bytes == 0 {
        return Ok(());
    }
    let end = p.checked_add(bytes).ok_or(tm_status::TM_INVALID_ARGUMENT)?;
    CALL.with(|c| {
        let (n, mut spans) = c.get();
        let clash = spans[..n.min(SPANS)]
            .iter()
            .any(|&(a, b, w)| (w || write) && p < b && a < end);
        if clash {
            return Err(tm_status::TM_INVALID_ARGUMENT);
        }
        if n < SPANS {
            spans[n] = (p, end, write);
        }
        c.set((n + 1, spans));
        Ok(())
    })
}

/// What an exported body returns before it becomes a status.
pub type Res = Result<(), tm_status>;

/// Runs `f`, mapping `Err(status)` to that status and a panic to `TM_PANIC`.
pub fn guard(f: impl FnOnce() -> Res) -> tm_status {
    // A call starts with no buffers recorded and leaves none behind (the count restored, so
    // a guarded body may run inside another).
    let outer = CALL.with(|c| {
        let (n, spans) = c.get();
        c.set((0, spans));
        n
    });
    let status = match catch_unwind(AssertUnwindSafe(f)) {
        Ok(Ok(())) => tm_status::TM_OK,
        Ok(Err(s)) => s,
        Err(_) => tm_status::TM_PANIC,
    };
    CALL.with(|c| c.set((outer, c.get().1)));
    status
}

/// `a * b * ...` or `TM_INVALID_ARGUMENT` on overflow (sizes that cannot be real buffers).
pub fn count(dims: &[usize]) -> Result<usize, tm_status> {
    dims.iter()
        .try_fold(1usize, |a, &d| a.checked_mul(d))
        .filter(|&n| n <= isize::MAX as usize / 8)
        .ok_or(tm_status::TM_INVALID_ARGUMENT)
}

fn check_ptr<T>(p: *const T, n: usize) -> Res {
    if n == 0 {
        return Ok(());
    }
    if p.is_null() {
        return Err(tm_status::TM_NULL_PARAMETER);
    }
    if !(p as usize).is_multiple_of(std::mem::align_of::<T>()) {
        return Err(tm_status::TM_MISALIGNED);
    }
    if n > isize::MAX as usize / std::mem::size_of::<T>().max(1) {
        return Err(tm_status::TM_INVALID_ARGUMENT);
    }
    Ok(())
}

/// # Safety
/// `p` must be NULL or point to `n` readable `T`s that stay valid and unmodified for `'a`.
pub unsafe fn slice<'a, T>(p: *const T, n: usize) -> Result<&'a [T], tm_status> {
    check_ptr(p, n)?;
    if n == 0 {
        return Ok(&[]);
    }
    claim(p as usize, n * std::mem::size_of::<T>(), false)?;
    // SAFETY: non-null, aligned, and the caller promises `n` valid elements.
    Ok(unsafe { std::slice::from_raw_parts(p, n) })
}

/// # Safety
/// `p` must be NULL or point to `n` writable `T`s not aliased elsewhere during `'a`.
pub unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Result<&'a mut [T], tm_status> {
    check_ptr(p, n)?;
    if n == 0 {
        return Ok(&mut []);
    }
    claim(p as usize, n * std::mem::size_of::<T>(), true)?;
    // SAFETY: non-null, aligned, and the caller promises `n` writable, unaliased elements.
    Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

/// The first `needed` of the `len` writable `T`s at `p`: all `len` are recorded (the caller
/// lent them: none may overlap another buffer of the call), only `needed` are touched.
///
/// # Safety
/// `p` must be NULL or point to `len` writable `T`s not aliased elsewhere during `'a`.
pub unsafe fn slice_mut_of<'a, T>(
    p: *mut T,
    len: usize,
    needed: usize,
) -> Result<&'a mut [T], tm_status> {
    debug_assert!(needed <= len);
    check_ptr(p, len)?;
    if len == 0 {
        return Ok(&mut []);
    }
    claim(p as usize, len * std::mem::size_of::<T>(), true)?;
    // SAFETY: non-null, aligned, and the caller promises `len >= needed` writable elements.
    Ok(unsafe { std::slice::from_raw_parts_mut(p, needed) })
}

/// [`slice_mut`] of an optional output (NULL: not wanted), recorded with the call's buffers.
///
/// # Safety
/// As [`slice_mut`].
pub unsafe fn slice_mut_opt<'a, T>(p: *mut T, n: usize) -> Result<Option<&'a mut [T]>, tm_status> {
    if p.is_null() {
        return Ok(None);
    }
    // SAFETY: forwarded contract.
    unsafe { slice_mut(p, n) }.map(Some)
}

/// A caller workspace of `bytes` bytes as `f32`s (4-byte alignment required).
///
/// # Safety
/// `p` must be NULL or point to `bytes` writable bytes not aliased during `'a`.
pub unsafe fn workspace<'a>(p: *mut c_void, bytes: usize) -> Result<&'a mut [f32], tm_status> {
    // SAFETY: forwarded contract; a partial trailing float is not used.
    unsafe { slice_mut(p.cast::<f32>(), bytes / 4) }
}

/// A handle that may live in caller memory (`_init_static`): its bytes there are recorded
/// as a buffer each call reads, so that no output may lie inside it.
pub trait Lent {
    /// Bytes of caller memory the handle occupies from its own address (0: allocated here).
    fn lent_bytes(&self) -> usize {
        0
    }
}

/// `&T` from a handle pointer, or `TM_NULL_PARAMETER`.
///
/// # Safety
/// `p` must be NULL or a live handle from the matching `_new`.
pub unsafe fn handle<'a, T: Lent>(p: *const T) -> Result<&'a T, tm_status> {
    // SAFETY: the caller promises a live handle.
    let h = unsafe { p.as_ref() }.ok_or(tm_status::TM_NULL_PARAMETER)?;
    claim(p as usize, h.lent_bytes(), false)?;
    Ok(h)
}

/// A single-value out-parameter, checked and recorded with the call's other buffers before
/// anything is read or written (so it may not overlap them either).
pub struct Out<T>(*mut T);

impl<T> Out<T> {
    /// Writes the value.
    pub fn set(self, v: T) {
        // SAFETY: checked non-null and aligned by `out`; the caller promised it writable.
        unsafe { self.0.write(v) }
    }
}

/// The out-parameter `p`: `TM_NULL_PARAMETER`, `TM_MISALIGNED`, or an overlap with a buffer
/// recorded earlier in the call refused.
///
/// # Safety
/// `p` must be NULL or valid for a write of `T` for the rest of the call.
pub unsafe fn out<T>(p: *mut T) -> Result<Out<T>, tm_status> {
    if p.is_null() {
        return Err(tm_status::TM_NULL_PARAMETER);
    }
    if !(p as usize).is_multiple_of(std::mem::align_of::<T>()) {
        return Err(tm_status::TM_MISALIGNED);
    }
    claim(p as usize, std::mem::size_of::<T>(), true)?;
    Ok(Out(p))
}

/// [`out`] of an optional out-parameter (NULL: not wanted).
///
/// # Safety
/// As [`out`].
pub unsafe fn out_opt<T>(p: *mut T) -> Result<Option<Out<T>>, tm_status> {
    if p.is_null() {
        return Ok(None);
    }
    // SAFETY: forwarded contract.
    unsafe { out(p) }.map(Some)
}

/// Writes `v` through an out-pointer, or `TM_NULL_PARAMETER`: for a call whose only other
/// arguments are handles and values (a call with buffers takes its [`out`] first).
///
/// # Safety
/// `p` must be NULL or valid for a write of `T`.
pub unsafe fn put<T>(p: *mut T, v: T) -> Res {
    // SAFETY: forwarded contract.
    unsafe { out(p) }?.set(v);
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A panic inside a call is caught and becomes `TM_PANIC`, and the call's buffer record is
    /// left as before (the next call starts clean).
    #[test]
    fn a_panic_is_tm_panic_and_leaves_no_record() {
        let buf = [0f32; 8];
        let s = guard(|| {
            // SAFETY: a live local array.
            let _ = unsafe { slice(buf.as_ptr(), 8) }?;
            panic!("inside the boundary");
        });
        assert_eq!(s, tm_status::TM_PANIC);
        let mut out = [0f32; 8];
        // SAFETY: live local arrays.
        let s = guard(|| unsafe {
            slice_mut(out.as_mut_ptr(), 8)?;
            slice(buf.as_ptr(), 8)?;
            Ok(())
        });
        assert_eq!(s, tm_status::TM_OK, "no span left from the panicked call");
        // SAFETY: the same live array twice, once written.
        let s = guard(|| unsafe {
            slice_mut(out.as_mut_ptr(), 8)?;
            slice(out.as_ptr(), 4)?;
            Ok(())
        });
        assert_eq!(s, tm_status::TM_INVALID_ARGUMENT);
    }
}
