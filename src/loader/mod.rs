//! Reading weight files: an allocation-free safetensors reader.
#![forbid(unsafe_code)]

mod json;
pub mod safetensors;

pub use safetensors::{Dtype, SafeTensors, TensorView};
