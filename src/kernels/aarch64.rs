#![allow(clippy::needless_range_loop)]
//! aarch64 NEON microkernels of the packed conv in [`super::packed`], the contract of
//! [`super::contract`] (the same as the x86_64 ones): a tile of `R` output times × `B`
//! blocks of 16 output channels (four `float32x4` each), broadcasting each input sample,
//! FMA over the input channels, leaky ReLU in registers. F16 weights are widened with
//! integer NEON (exact, subnormals included: Rust's `float16x4_t` is not stable), BF16 by a
//! 16-bit shift.

use core::arch::aarch64::*;

use super::contract::{at, check, group, halves, Acc, Budget, Tile, WFormat, BF16, F16, F32, NB};
use super::isa::{Isa, Kind};

/// Runs one tile on `isa`. Returns `false` (doing nothing) when the ISA is not NEON.
pub fn tile(isa: Isa, t: &Tile<'_>, out: &mut Acc) -> bool {
    if isa.kind() != Kind::Neon {
        return false;
    }
    check(&NEON, t);
    // SAFETY: NEON is part of every aarch64 CPU (the `Isa` token exists only there), and
    // `check` bounds every offset the kernel forms and admits only the table's shapes.
    unsafe { run_neon(t, out) }
    true
}

// 32 q registers, four a block: the AVX2 shapes.
kernels!(NEON, run_neon, neon; 1,1; 2,1; 3,1; 4,1; 5,1; 6,1; 1,2; 2,2; 1,3);

/// Four weights from element `e` of `w` stored as format `F`.
///
/// # Safety
/// `w` must hold `e + 4` weights.
#[inline(always)]
unsafe fn ld4<const F: u8>(w: &[f32], e: usize) -> float32x4_t {
    // SAFETY: forwarded contract; 16-bit formats pack two weights per f32 slot.
    unsafe {
        match F {
            F32 => vld1q_f32(at(w, e, 4)),
            F16 => {
                // IEEE half → single: magnitude bits moved into place and rescaled by 2^112
                // (exact for normal and subnormal halves), then the sign.
                let h = vmovl_u16(vld1_u16(at(halves(w), e, 4)));
                let sign = vshlq_n_u32::<16>(vandq_u32(h, vdupq_n_u32(0x8000)));
                let mag = vshlq_n_u32::<13>(vandq_u32(h, vdupq_n_u32(0x7fff)));
                let v = vmulq_f32(
                    vreinterpretq_f32_u32(mag),
                    vdupq_n_f32(f32::from_bits(0x7780_0000)),
                );
                vreinterpretq_f32_u32(vorrq_u32(vreinterpretq_u32_f32(v), sign))
            }
            _ => vreinterpretq_f32_u32(vshll_n_u16::<16>(vld1_u16(at(halves(w), e, 4)))),
        }
    }
}

/// # Safety
/// NEON must be available and `t` must satisfy [`check`], with `R == t.nr`, `B == t.nblk`.
#[target_feature(enable = "neon")]
unsafe fn neon<const R: usize, const B: usize, const F: u8>(t: &Tile<'_>, out: &mut Acc) {
    let (x, w) = (t.x, t.w);
    // SAFETY (whole body): every address is formed by `at` from an index that `check`
    // bounds; the stores go to the fixed-size `out` with r < R <= MAX_R, b < B <= MAX_B.
    unsafe {
        let mut acc = [[[vdupq_n_f32(0.0); 4]; B]; R];
        for r in 0..R {
            for b in 0..B {
                for q in 0..4 {
                    acc[r][b][q] = vld1q_f32(at(t.bias, b * NB + 4 * q, 4));
                }
            }
        }
        for j in 0..t.ntaps {
            let mut xi = [0usize; R];
            for r in 0..R {
                xi[r] = t.idx[r][j] as usize;
            }
            let (off, n) = group(&t.taps[j], t.wstride);
            let mut we = 0usize;
            for _ in 0..t.cin {
                let mut wv = [[vdupq_n_f32(0.0); 4]; B];
                for b in 0..B {
                    let wb = we + b * t.bstride;
                    for q in 0..4 {
                        wv[b][q] = ld4::<F>(w, wb + off[0] + 4 * q);
                        for &o in &off[1..n] {
                            wv[b][q] = vaddq_f32(wv[b][q], ld4::<F>(w, wb + o + 4 * q));
                        }
                    }
                }
                for r in 0..R {
                    let xv = vdupq_n_f32(*at(x, xi[r], 1));
                    for b in 0..B {
                        for q in 0..4 {
                            acc[r][b][q] = vfmaq_f32(acc[r][b][q], xv, wv[b][q]);
                        }
                    }
                    // An index, not a pointer: after the last channel it is past the input.
                    xi[r] += t.len;
                }
                we += NB;
            }
        }
        if let Some(s) = t.slope {
            let (sv, zero) = (vdupq_n_f32(s), vdupq_n_f32(0.0));
            for r in 0..R {
                for b in 0..B {
                    for q in 0..4 {
                        let v = acc[r][b][q];
                        acc[r][b][q] = vbslq_f32(vcltq_f32(v, zero), vmulq_f32(v, sv), v);
                    }
                }
            }
        }
        for r in 0..R {
            for b in 0..B {
                for q in 0..4 {
                    vst1q_f32(out[b][r].as_mut_ptr().add(4 * q), acc[r][b][q]);
                }
            }
        }
    }
}
