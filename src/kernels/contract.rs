//! The microkernel contract every SIMD module (x86_64, aarch64) implements and the safe
//! drivers in [`super::packed`] rely on: the checks a [`Tile`] passes before any unchecked
//! load, and the address helpers the kernels form every address with. Both sides depend
//! on this module, not on each other.
#![allow(dead_code)] // on targets without a SIMD module some helpers go unused

use super::isa::Isa;
use super::packed::{Tile, MAX_R, MAX_TAPS, NB, NO_TAP};

/// Checks every index and length of `t` for `isa`'s kernels: after this, the unchecked
/// loads of the microkernels stay inside the tile's slices.
#[inline(always)] // so a SIMD module can compile it with its features (`x86_64::checked`)
pub(super) fn check(isa: Isa, t: &Tile<'_>) {
    assert!(t.nr >= 1 && t.nr <= MAX_R.min(isa.max_rows()) && t.ntaps >= 1 && t.ntaps <= MAX_TAPS);
    assert!(t.nblk >= 1 && t.nblk <= isa.max_blocks(t.nr));
    assert!(t.x.len() >= t.cin * t.len && t.bias.len() >= t.nblk * NB);
    assert!(t.wstride >= t.cin * NB && t.bstride >= t.taps_total * t.wstride);
    for group in &t.taps[..t.ntaps] {
        assert!(group[0] != NO_TAP);
        assert!(group
            .iter()
            .all(|&q| q == NO_TAP || (q as usize) < t.taps_total));
    }
    assert!(t.taps_total >= 1);
    let last = (t.nblk - 1) * t.bstride + (t.taps_total - 1) * t.wstride + t.cin * NB;
    assert!(t.w.len() >= t.fmt.slots(last));
    // Reads reach `idx + (cin - 1) * len` (rows may belong to different items). Whole rows
    // are checked, the unused taps too (the drivers leave earlier tiles' indices into the
    // same input there): a fixed-length max the compiler vectorises, where a loop over
    // `ntaps` with an early exit was 1.5 % of a retarget.
    let limit = t.x.len() - (t.cin - 1) * t.len;
    let mut max = [0u32; MAX_TAPS];
    for row in &t.idx[..t.nr] {
        for (m, &i) in max.iter_mut().zip(row) {
            *m = (*m).max(i);
        }
    }
    assert!((max.into_iter().fold(0, u32::max) as usize) < limit);
}

/// A tap group's weight offsets (`wstride` weights per tap) and its size.
#[inline(always)]
pub(super) fn group(g: &[u8; 4], wstride: usize) -> ([usize; 4], usize) {
    let n = g.iter().take_while(|&&q| q != NO_TAP).count();
    let off = core::array::from_fn(|q| if q < n { g[q] as usize * wstride } else { 0 });
    (off, n)
}

pub(super) const F32: u8 = 0;
pub(super) const F16: u8 = 1;
pub(super) const BF16: u8 = 2;

/// The address of `s[i]`, where `n` elements are read from it. With the `checked-kernels`
/// feature every address the microkernels form is bounds-checked here (the stable stand-in
/// for Miri, which CI cannot install); without it the asserts of [`tile`] are the proof.
///
/// # Safety
/// `i + n <= s.len()`.
#[inline(always)]
pub(super) unsafe fn at<T>(s: &[T], i: usize, n: usize) -> *const T {
    #[cfg(feature = "checked-kernels")]
    assert!(
        i.checked_add(n).is_some_and(|e| e <= s.len()),
        "microkernel address {i}+{n} outside a slice of {}",
        s.len()
    );
    let _ = n;
    // SAFETY: the caller keeps `i` inside the slice.
    unsafe { s.as_ptr().add(i) }
}

/// The packed weights as 16-bit elements (two per `f32` slot).
#[inline(always)]
pub(super) fn halves(w: &[f32]) -> &[u16] {
    // SAFETY: `u16` has no invalid bit patterns and a smaller alignment than `f32`; the
    // view covers exactly the slice's bytes.
    unsafe { core::slice::from_raw_parts(w.as_ptr().cast::<u16>(), 2 * w.len()) }
}
