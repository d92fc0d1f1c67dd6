//! # transmomo
//!
//! A pure-Rust inference core for the TransMoMo motion-retargeting network (CVPR 2020):
//! 2D skeleton sequences of a source and a target performer in, the source's motion on the
//! target's body out, in 2D or as 3D joints seen from any view.
//!
//! ## Data layout
//!
//! Every tensor is a plain `f32` slice, channel-major, C order:
//! - raw skeleton sequences are `(15, 2, T)` pixels, y down (`raw[(joint·2 + c)·T + t]`);
//! - learning-space sequences (the network input) are `(B, 30, T)`, network outputs
//!   `(B, 45, T)` (rows × horizontal/depth/vertical), codes `(B, C, L)` or pooled `(B, C)`;
//! - conv weights are `(out, in, kernel)` as in PyTorch.
//!
//! ## Memory
//!
//! Nothing allocates on the forward pass. A [`Model`] lives in storage the caller sizes with
//! [`model::storage_len`]; every operation takes a workspace whose exact length (in `f32`s)
//! its `*_workspace_len` query gives; too small a buffer is an [`Error`], never a panic.
//!
//! ## Features
//!
//! - default `std`: implies `alloc`, adds `std::error::Error` and the `transmomo` tool.
//! - `alloc`: [`Model::from_safetensors`], which allocates the model storage once.
//! - none: `#![no_std]` without `alloc`; math through `libm`.
//!
//! ## Example
//!
//! ```no_run
//! use transmomo::{Model, pipeline::{Options, Units}};
//! let bytes = std::fs::read("model.safetensors").expect("model file");
//! // Size the model storage first; `Model::from_safetensors` does this with `alloc`.
//! let model = Model::load(&bytes, vec![0.0f32; transmomo::model::storage_len(&bytes)?])?;
//! let (ts, tt) = (64, 80);
//! let source = vec![0.0f32; 15 * 2 * ts]; // (15, 2, T) pixels
//! let target = vec![0.0f32; 15 * 2 * tt];
//! let opts = Options { source_height: 720.0, target_height: 1080.0, units: Units::Source, ..Options::default() };
//! let mut ws = vec![0.0f32; model.pipeline().pipeline_workspace_len(ts, tt, &opts)?];
//! let mut out = vec![0.0f32; 15 * 2 * ts];
//! model.pipeline().retarget_pixels(&source, ts, &target, tt, &opts, &mut out, &mut ws)?;
//! # Ok::<(), transmomo::Error>(())
//! ```

#![cfg_attr(not(feature = "std"), no_std)]
// Kernel-style signatures (slices, shapes, buffers) are long by design.
#![allow(clippy::too_many_arguments)]

#[cfg(feature = "alloc")]
extern crate alloc;

mod error;
pub mod geometry;
pub mod input;
pub mod joints;
pub mod kernels;
pub mod loader;
pub mod model;
pub mod pipeline;
pub mod reading;
pub mod skeleton;
pub mod stream;

pub use error::{Error, Name, Result};
pub use model::{Batch, Model, Part, Tasks};
pub use pipeline::Pipeline;

/// The crate version, as `major.minor.patch`.
pub const VERSION: &str = env!("CARGO_PKG_VERSION");

/// The README's Rust example, compiled as a doctest.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;
