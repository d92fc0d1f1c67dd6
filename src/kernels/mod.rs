//! Compute kernels: plain slices in, plain slices out, `(C, L)` channel-major `f32`.
//!
//! `generic` holds the portable scalar reference of every op: the oracle every faster path
//! is tested against, and the path of [`Isa::GENERIC`]. `packed` holds the SIMD path's
//! weight layout and safe drivers; `x86_64` its AVX2+FMA and AVX-512 microkernels, chosen
//! once per model load ([`Isa::best`]), never per call.

// First: its `kernels!` macro serves the arch modules.
#[macro_use]
mod contract;
#[cfg(target_arch = "aarch64")]
mod aarch64;
pub mod generic;
pub mod isa;
pub mod packed;
#[cfg(target_arch = "x86_64")]
mod x86_64;

pub use generic::{conv_out_len, ConvShape, Pool, UpTaps};
pub use isa::Isa;
