//! x86_64 microkernels (AVX2+FMA, AVX-512F) of the packed conv in [`super::packed`].
//!
//! One call computes a tile of `R` output times × 16 output channels:
//! `out[r][c] = bias[c] + Σ_i Σ_j w[i][wofs + j][c] · x[i·len + idx[r][j]]`, vectorised over
//! the 16 channels (two `ymm` or one `zmm`), broadcasting each input sample. The loop over
//! input channels is innermost, so each tap's `R` input pointers just step by `len`.
//! Reflection borders, strides and the upsample phases are all in the index table, which
//! the safe driver builds and [`tile`] checks before any unchecked load.

use core::arch::x86_64::*;

use super::packed::{Isa, Tile, MAX_R, MAX_TAPS, NB};

/// AVX2 and FMA present (runtime detection with `std`, compile-time target features without).
pub fn has_avx2_fma() -> bool {
    #[cfg(feature = "std")]
    {
        std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma")
    }
    #[cfg(not(feature = "std"))]
    {
        cfg!(all(target_feature = "avx2", target_feature = "fma"))
    }
}

/// AVX-512F present.
pub fn has_avx512f() -> bool {
    #[cfg(feature = "std")]
    {
        std::arch::is_x86_feature_detected!("avx512f")
    }
    #[cfg(not(feature = "std"))]
    {
        cfg!(target_feature = "avx512f")
    }
}

/// Runs one tile on `isa`. Returns `false` (doing nothing) when the ISA is not x86 SIMD.
/// Every index and length is checked here, so the unchecked loads below stay in bounds.
pub fn tile(isa: Isa, t: &Tile<'_>, out: &mut [[f32; NB]; MAX_R]) -> bool {
    assert!(t.nr >= 1 && t.nr <= MAX_R.min(isa.max_rows()) && t.ntaps >= 1 && t.ntaps <= MAX_TAPS);
    assert!(t.x.len() >= t.cin * t.len && t.bias.len() >= NB);
    assert!(t.wstride >= (t.wofs + t.ntaps) * NB && t.w.len() >= t.cin * t.wstride);
    for row in &t.idx[..t.nr] {
        assert!(row[..t.ntaps].iter().all(|&i| (i as usize) < t.len));
    }
    // SAFETY: the features were detected (Isa values are only handed out when present, see
    // `Isa::available`), and the asserts above bound every pointer offset the kernels form.
    unsafe {
        match (isa, t.nr) {
            (Isa::Avx2Fma, 1) => avx2::<1>(t, out),
            (Isa::Avx2Fma, 2) => avx2::<2>(t, out),
            (Isa::Avx2Fma, 3) => avx2::<3>(t, out),
            (Isa::Avx2Fma, 4) => avx2::<4>(t, out),
            (Isa::Avx2Fma, 5) => avx2::<5>(t, out),
            (Isa::Avx2Fma, _) => avx2::<6>(t, out),
            (Isa::Avx512, 1) => avx512::<1>(t, out),
            (Isa::Avx512, 2) => avx512::<2>(t, out),
            (Isa::Avx512, 3) => avx512::<3>(t, out),
            (Isa::Avx512, 4) => avx512::<4>(t, out),
            (Isa::Avx512, 5) => avx512::<5>(t, out),
            (Isa::Avx512, 6) => avx512::<6>(t, out),
            (Isa::Avx512, 7) => avx512::<7>(t, out),
            (Isa::Avx512, _) => avx512::<8>(t, out),
            (Isa::Generic, _) => return false,
        }
    }
    true
}

/// # Safety
/// AVX2 and FMA must be available; `t` must satisfy the asserts of [`tile`]; `R <= t.nr`
/// is not required (rows past `nr` repeat row 0's indices, checked as valid).
#[target_feature(enable = "avx2,fma")]
unsafe fn avx2<const R: usize>(t: &Tile<'_>, out: &mut [[f32; NB]; MAX_R]) {
    let (x, w) = (t.x.as_ptr(), t.w.as_ptr());
    // SAFETY (whole body): offsets are bounded by the checks in `tile`: i < cin,
    // idx < len, wofs + j < wstride / NB.
    unsafe {
        let mut acc0 = [_mm256_loadu_ps(t.bias.as_ptr()); R];
        let mut acc1 = [_mm256_loadu_ps(t.bias.as_ptr().add(8)); R];
        for j in 0..t.ntaps {
            let mut xp = [x; R];
            for r in 0..R {
                xp[r] = x.add(t.idx[r.min(t.nr - 1)][j] as usize);
            }
            let mut wp = w.add((t.wofs + j) * NB);
            for _ in 0..t.cin {
                let w0 = _mm256_loadu_ps(wp);
                let w1 = _mm256_loadu_ps(wp.add(8));
                for r in 0..R {
                    let xv = _mm256_set1_ps(*xp[r]);
                    acc0[r] = _mm256_fmadd_ps(xv, w0, acc0[r]);
                    acc1[r] = _mm256_fmadd_ps(xv, w1, acc1[r]);
                    xp[r] = xp[r].add(t.len);
                }
                wp = wp.add(t.wstride);
            }
        }
        for r in 0..R.min(t.nr) {
            _mm256_storeu_ps(out[r].as_mut_ptr(), acc0[r]);
            _mm256_storeu_ps(out[r].as_mut_ptr().add(8), acc1[r]);
        }
    }
}

/// # Safety
/// AVX-512F must be available; as [`avx2`] otherwise.
#[target_feature(enable = "avx512f")]
unsafe fn avx512<const R: usize>(t: &Tile<'_>, out: &mut [[f32; NB]; MAX_R]) {
    let (x, w) = (t.x.as_ptr(), t.w.as_ptr());
    // SAFETY (whole body): as in `avx2`.
    unsafe {
        let mut acc = [_mm512_loadu_ps(t.bias.as_ptr()); R];
        for j in 0..t.ntaps {
            let mut xp = [x; R];
            for r in 0..R {
                xp[r] = x.add(t.idx[r.min(t.nr - 1)][j] as usize);
            }
            let mut wp = w.add((t.wofs + j) * NB);
            for _ in 0..t.cin {
                let wv = _mm512_loadu_ps(wp);
                for r in 0..R {
                    acc[r] = _mm512_fmadd_ps(_mm512_set1_ps(*xp[r]), wv, acc[r]);
                    xp[r] = xp[r].add(t.len);
                }
                wp = wp.add(t.wstride);
            }
        }
        for r in 0..R.min(t.nr) {
            _mm512_storeu_ps(out[r].as_mut_ptr(), acc[r]);
        }
    }
}
