//! Reading weight files: an allocation-free safetensors reader.

mod json;
pub mod safetensors;

pub use safetensors::{Dtype, SafeTensors, TensorView};
