//! Status codes. Values are stable: never renumbered or reused; retired ones stay listed.

use std::ffi::c_char;

/// The result of every fallible call. `TM_OK` is 0; any other value is an error whose
/// text `tm_status_str()` gives. Values are part of the ABI and never change meaning.
#[allow(non_camel_case_types)]
#[repr(u32)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum tm_status {
    /// Success.
    TM_OK = 0,
    /// A required pointer argument was NULL.
    TM_NULL_PARAMETER = 1,
    /// The weight bytes are not a well-formed safetensors file (truncated, bad header).
    TM_INVALID_FILE = 2,
    /// A tensor the model needs is missing from the weight file.
    TM_MISSING_TENSOR = 3,
    /// A tensor has the wrong dtype, rank or shape, or contains NaN/Inf.
    TM_BAD_TENSOR = 4,
    /// A `__metadata__` entry of the weight file could not be understood.
    TM_BAD_METADATA = 5,
    /// A buffer length does not match the shape its arguments imply.
    TM_INVALID_SHAPE = 6,
    /// The workspace is smaller than the matching `*_workspace_size` query says.
    TM_WORKSPACE_TOO_SMALL = 7,
    /// An output buffer is too small.
    TM_BUFFER_TOO_SMALL = 8,
    /// An input contains NaN or infinity.
    TM_NON_FINITE = 9,
    /// A sequence is shorter than the operation can take.
    TM_SEQUENCE_TOO_SHORT = 10,
    /// A sequence length the operation cannot take as is (learning-space motion paths
    /// need a length the decoder maps onto itself: a multiple of 8 for the official model).
    TM_INVALID_LENGTH = 11,
    /// Another argument is out of range (unknown enum value, zero batch, overflow).
    TM_INVALID_ARGUMENT = 12,
    /// A pointer is not aligned for its element type (floats, and workspaces: 4 bytes).
    TM_MISALIGNED = 13,
    /// The library panicked; the call had no effect on its inputs. Please report it.
    TM_PANIC = 14,
    /// Memory for a handle could not be allocated (only `_new` functions allocate).
    TM_ALLOCATION_FAILED = 15,
}

impl From<tm::Error> for tm_status {
    fn from(e: tm::Error) -> Self {
        use tm::Error as E;
        match e {
            E::InvalidFile(_) | E::InvalidEntry { .. } => tm_status::TM_INVALID_FILE,
            E::MissingTensor(_) => tm_status::TM_MISSING_TENSOR,
            E::BadTensor { .. } => tm_status::TM_BAD_TENSOR,
            E::BadMetadata { .. } => tm_status::TM_BAD_METADATA,
            E::InvalidShape(_) => tm_status::TM_INVALID_SHAPE,
            E::WorkspaceTooSmall { .. } => tm_status::TM_WORKSPACE_TOO_SMALL,
            E::BufferTooSmall { .. } => tm_status::TM_BUFFER_TOO_SMALL,
            E::NonFinite(_) => tm_status::TM_NON_FINITE,
            E::SequenceTooShort { .. } => tm_status::TM_SEQUENCE_TOO_SHORT,
            E::InvalidLength { .. } => tm_status::TM_INVALID_LENGTH,
            E::InvalidArgument(_) => tm_status::TM_INVALID_ARGUMENT,
        }
    }
}

/// tm_status_str() :
/// @return a static, NUL-terminated English description of `status` (any value: unknown
///         ones give "unknown status"). Never NULL; the caller must not free it.
#[no_mangle]
pub extern "C" fn tm_status_str(status: u32) -> *const c_char {
    let s: &'static [u8] = match status {
        0 => b"ok\0",
        1 => b"a required pointer argument is NULL\0",
        2 => b"invalid safetensors file\0",
        3 => b"a tensor is missing from the weight file\0",
        4 => b"a tensor has the wrong dtype or shape, or contains NaN/Inf\0",
        5 => b"invalid metadata in the weight file\0",
        6 => b"a buffer length does not match its shape\0",
        7 => b"workspace too small\0",
        8 => b"output buffer too small\0",
        9 => b"input contains NaN or infinity\0",
        10 => b"sequence too short\0",
        11 => b"sequence length not supported by this operation\0",
        12 => b"invalid argument\0",
        13 => b"misaligned pointer\0",
        14 => b"internal panic (please report)\0",
        15 => b"allocation failed\0",
        _ => b"unknown status\0",
    };
    s.as_ptr().cast()
}
