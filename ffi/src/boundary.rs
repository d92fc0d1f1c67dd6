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

/// A caller workspace of `bytes` bytes as `f32`s (4-byte alignment required).
///
/// # Safety
/// `p` must be NULL or point to `bytes` writable bytes not aliased during `'a`.
pub unsafe fn workspace<'a>(p: *mut c_void, bytes: usize) -> Result<&'a mut [f32], tm_status> {
    // SAFETY: forwarded contract; a partial trailing float is not used.
    unsafe { slice_mut(p.cast::<f32>(), bytes / 4) }
}

/// `&T` from a handle pointer, or `TM_NULL_PARAMETER`.
///
/// # Safety
/// `p` must be NULL or a live handle from the matching `_new`.
pub unsafe fn handle<'a, T>(p: *const T) -> Result<&'a T, tm_status> {
    // SAFETY: the caller promises a live handle.
    unsafe { p.as_ref() }.ok_or(tm_status::TM_NULL_PARAMETER)
}

/// Writes `v` through an out-pointer, or `TM_NULL_PARAMETER`.
///
/// # Safety
/// `p` must be NULL or valid for a write of `T`.
pub unsafe fn put<T>(p: *mut T, v: T) -> Res {
    if p.is_null() {
        return Err(tm_status::TM_NULL_PARAMETER);
    }
    if !(p as usize).is_multiple_of(std::mem::align_of::<T>()) {
        return Err(tm_status::TM_MISALIGNED);
    }
    // SAFETY: non-null and aligned; the caller promises it is writable.
    unsafe { p.write(v) };
    Ok(())
}
