#![allow(clippy::needless_range_loop)]
//! x86_64 microkernels (AVX2+FMA, AVX-512F) of the packed conv in [`super::packed`].
//!
//! One call computes a tile of `R` output times × 16 output channels:
//! `out[r][c] = bias[c] + Σ_i Σ_j (w[i][a_j][c] + w[i][b_j][c]) · x[i·len + idx[r][j]]` (the
//! second weight only for merged polyphase taps), vectorised over
//! the 16 channels (two `ymm` or one `zmm`), broadcasting each input sample. The loop over
//! input channels is innermost, so each tap's `R` input pointers just step by `len`.
//! Reflection borders, strides and the upsample phases are all in the index table, which
//! the safe driver builds and [`tile`] checks before any unchecked load.

use core::arch::x86_64::*;

use super::contract::{at, check, group, halves, Acc, Budget, Tile, WFormat, BF16, F16, F32, NB};
use super::isa::{Isa, Kind};

/// Runs one tile on `isa`. Returns `false` (doing nothing) when the ISA is not x86 SIMD.
/// Every index and length is checked here, so the unchecked loads below stay in bounds.
pub fn tile(isa: Isa, t: &Tile<'_>, out: &mut Acc) -> bool {
    // SAFETY: an `Isa` of these kinds exists only where detection found their features
    // (`kernels::isa`), and `checked` bounds every offset the kernels form and admits only
    // the shapes of their tables.
    unsafe {
        match isa.kind() {
            Kind::Avx2Fma => {
                checked(&AVX2, t);
                run_avx2(t, out)
            }
            Kind::Avx512 => {
                checked(&AVX512, t);
                run_avx512(t, out)
            }
            Kind::Generic | Kind::Neon => return false,
        }
    }
    true
}

// 16 ymm registers: up to 6 rows of one block, 2 of two, 1 of three.
kernels!(AVX2, run_avx2, avx2; 1,1; 2,1; 3,1; 4,1; 5,1; 6,1; 1,2; 2,2; 1,3);
// 32 zmm registers: 14 rows of up to two blocks, 6 of four, 2 of eight.
kernels!(AVX512, run_avx512, avx512;
    1,1; 2,1; 3,1; 4,1; 5,1; 6,1; 7,1; 8,1; 9,1; 10,1; 11,1; 12,1; 13,1; 14,1;
    1,2; 2,2; 3,2; 4,2; 5,2; 6,2; 7,2; 8,2; 9,2; 10,2; 11,2; 12,2; 13,2; 14,2;
    1,4; 2,4; 3,4; 4,4; 5,4; 6,4;
    1,8; 2,8);

/// [`check`] compiled with AVX2, whose unsigned compares and maxima vectorise its index
/// checks (the baseline x86-64 target has none).
///
/// # Safety
/// AVX2 must be available.
#[target_feature(enable = "avx2")]
unsafe fn checked(budget: &Budget, t: &Tile<'_>) {
    check(budget, t);
}

/// Eight weights from element `e` of `w` stored as format `F`.
///
/// # Safety
/// AVX2, F16C must be available; `w` must hold `e + 8` weights.
#[inline(always)]
unsafe fn ld8<const F: u8>(w: &[f32], e: usize) -> __m256 {
    // SAFETY: forwarded contract; 16-bit formats pack two weights per f32 slot.
    unsafe {
        match F {
            F32 => _mm256_loadu_ps(at(w, e, 8)),
            F16 => _mm256_cvtph_ps(_mm_loadu_si128(at(halves(w), e, 8).cast())),
            _ => _mm256_castsi256_ps(_mm256_slli_epi32(
                _mm256_cvtepu16_epi32(_mm_loadu_si128(at(halves(w), e, 8).cast())),
                16,
            )),
        }
    }
}

/// Sixteen weights from element `e` of `w` stored as format `F`.
///
/// # Safety
/// AVX-512F must be available; `w` must hold `e + 16` weights.
#[inline(always)]
unsafe fn ld16<const F: u8>(w: &[f32], e: usize) -> __m512 {
    // SAFETY: forwarded contract.
    unsafe {
        match F {
            F32 => _mm512_loadu_ps(at(w, e, 16)),
            F16 => _mm512_cvtph_ps(_mm256_loadu_si256(at(halves(w), e, 16).cast())),
            _ => _mm512_castsi512_ps(_mm512_slli_epi32(
                _mm512_cvtepu16_epi32(_mm256_loadu_si256(at(halves(w), e, 16).cast())),
                16,
            )),
        }
    }
}

/// # Safety
/// AVX2, FMA and F16C must be available and `t` must satisfy the asserts of [`tile`], with
/// `R == t.nr` and `B == t.nblk`.
#[target_feature(enable = "avx2,fma,f16c")]
unsafe fn avx2<const R: usize, const B: usize, const F: u8>(t: &Tile<'_>, out: &mut Acc) {
    let (x, w) = (t.x, t.w);
    // SAFETY (whole body): every address is formed by `at` from an index that the checks
    // in `tile` bound (i < cin, idx + (cin-1)*len < x.len(), taps < taps_total,
    // b < nblk); the stores go to the fixed-size `out` with r < R <= MAX_R, b < B <= MAX_B.
    unsafe {
        let mut acc = [[[_mm256_setzero_ps(); 2]; B]; R];
        for r in 0..R {
            for b in 0..B {
                acc[r][b][0] = _mm256_loadu_ps(at(t.bias, b * NB, 8));
                acc[r][b][1] = _mm256_loadu_ps(at(t.bias, b * NB + 8, 8));
            }
        }
        for j in 0..t.ntaps {
            let mut xi = [0usize; R];
            for r in 0..R {
                xi[r] = t.idx[r][j] as usize;
            }
            let (off, n) = group(&t.taps[j], t.wstride);
            let mut we = 0usize;
            // As in `avx512`: one unrolled channel loop per group size.
            macro_rules! channels {
                ($n:expr) => {
                    for _ in 0..t.cin {
                        let mut wv = [[_mm256_setzero_ps(); 2]; B];
                        for b in 0..B {
                            let wb = we + b * t.bstride;
                            wv[b][0] = ld8::<F>(w, wb + off[0]);
                            wv[b][1] = ld8::<F>(w, wb + off[0] + 8);
                            for &o in &off[1..$n] {
                                wv[b][0] = _mm256_add_ps(wv[b][0], ld8::<F>(w, wb + o));
                                wv[b][1] = _mm256_add_ps(wv[b][1], ld8::<F>(w, wb + o + 8));
                            }
                        }
                        for r in 0..R {
                            let xv = _mm256_set1_ps(*at(x, xi[r], 1));
                            for b in 0..B {
                                acc[r][b][0] = _mm256_fmadd_ps(xv, wv[b][0], acc[r][b][0]);
                                acc[r][b][1] = _mm256_fmadd_ps(xv, wv[b][1], acc[r][b][1]);
                            }
                            // An index, not a pointer: after the last channel it points
                            // past the input, where no pointer may be formed.
                            xi[r] += t.len;
                        }
                        we += NB;
                    }
                };
            }
            match n {
                1 => channels!(1),
                2 => channels!(2),
                _ => channels!(n),
            }
        }
        if let Some(s) = t.slope {
            // Leaky ReLU as the reference: negative values times the slope.
            let (sv, zero) = (_mm256_set1_ps(s), _mm256_setzero_ps());
            for r in 0..R {
                for b in 0..B {
                    for h in 0..2 {
                        let v = acc[r][b][h];
                        let neg = _mm256_cmp_ps::<_CMP_LT_OQ>(v, zero);
                        acc[r][b][h] = _mm256_blendv_ps(v, _mm256_mul_ps(v, sv), neg);
                    }
                }
            }
        }
        for r in 0..R {
            for b in 0..B {
                _mm256_storeu_ps(out[b][r].as_mut_ptr(), acc[r][b][0]);
                _mm256_storeu_ps(out[b][r].as_mut_ptr().add(8), acc[r][b][1]);
            }
        }
    }
}

/// # Safety
/// AVX-512F must be available; as [`avx2`] otherwise.
#[target_feature(enable = "avx512f")]
unsafe fn avx512<const R: usize, const B: usize, const F: u8>(t: &Tile<'_>, out: &mut Acc) {
    let (x, w) = (t.x, t.w);
    // SAFETY (whole body): as in `avx2`.
    unsafe {
        let mut acc = [[_mm512_setzero_ps(); B]; R];
        for r in 0..R {
            for b in 0..B {
                acc[r][b] = _mm512_loadu_ps(at(t.bias, b * NB, 16));
            }
        }
        for j in 0..t.ntaps {
            let mut xi = [0usize; R];
            for r in 0..R {
                xi[r] = t.idx[r][j] as usize;
            }
            let (off, n) = group(&t.taps[j], t.wstride);
            let mut we = 0usize;
            // The group size is fixed over the channel loop: one loop per size, unrolled.
            macro_rules! channels {
                ($n:expr) => {
                    for _ in 0..t.cin {
                        let mut wv = [_mm512_setzero_ps(); B];
                        for b in 0..B {
                            let wb = we + b * t.bstride;
                            wv[b] = ld16::<F>(w, wb + off[0]);
                            for &o in &off[1..$n] {
                                wv[b] = _mm512_add_ps(wv[b], ld16::<F>(w, wb + o));
                            }
                        }
                        for r in 0..R {
                            let xv = _mm512_set1_ps(*at(x, xi[r], 1));
                            for b in 0..B {
                                acc[r][b] = _mm512_fmadd_ps(xv, wv[b], acc[r][b]);
                            }
                            xi[r] += t.len;
                        }
                        we += NB;
                    }
                };
            }
            match n {
                1 => channels!(1),
                2 => channels!(2),
                _ => channels!(n),
            }
        }
        if let Some(s) = t.slope {
            let (sv, zero) = (_mm512_set1_ps(s), _mm512_setzero_ps());
            for r in 0..R {
                for b in 0..B {
                    let neg = _mm512_cmp_ps_mask::<_CMP_LT_OQ>(acc[r][b], zero);
                    acc[r][b] = _mm512_mask_mul_ps(acc[r][b], neg, acc[r][b], sv);
                }
            }
        }
        for r in 0..R {
            for b in 0..B {
                _mm512_storeu_ps(out[b][r].as_mut_ptr(), acc[r][b]);
            }
        }
    }
}

#[cfg(all(test, feature = "checked-kernels"))]
mod tests {
    /// The checker itself: an address one past the slice is refused when formed.
    #[test]
    #[should_panic(expected = "outside a slice")]
    fn checked_kernels_refuse_an_address_past_the_slice() {
        let x = [1f32, 2.0];
        // SAFETY: not upheld on purpose; the checked build panics before forming it.
        let _ = unsafe { super::super::contract::at(&x, 2, 1) };
    }

    #[test]
    fn checked_kernels_accept_the_last_element() {
        let x = [1f32, 2.0];
        // SAFETY: index 1 of 2.
        assert_eq!(unsafe { *super::super::contract::at(&x, 1, 1) }, 2.0);
    }
}
