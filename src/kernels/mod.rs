//! Compute kernels: plain slices in, plain slices out, `(C, L)` channel-major `f32`.
//!
//! `generic` holds the portable scalar reference of every op; it is what the model calls
//! and what any faster path must match.

pub mod generic;

pub use generic::{conv_out_len, ConvShape, Pool, UpTaps};
