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
    /// The library panicked (a bug: please report it). As on any error, the call's outputs
    /// are unspecified, a buffer it updates in place included; it wrote nothing else. A
    /// stream whose push, provisional or flush panicked returns TM_PANIC from then on, until
    /// tm_stream_init() starts it again.
    TM_PANIC = 14,
    /// Memory for a handle could not be allocated (only `_new` functions allocate).
    TM_ALLOCATION_FAILED = 15,
    /// A joint of a detector track is below the confidence threshold in every frame.
    TM_MISSING_JOINT = 16,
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
            E::MissingJoint { .. } => tm_status::TM_MISSING_JOINT,
        }
    }
}

/// ======================================================================================
/// Status and errors (every fallible call returns a tm_status)
/// ======================================================================================
///
/// tm_status_str() :
/// @return a static, NUL-terminated English description of `status` (any value: unknown
///         ones give "unknown status"). Never NULL; the caller must not free it.
#[no_mangle]
pub extern "C" fn tm_status_str(status: u32) -> *const c_char {
    tm_status::ALL
        .iter()
        .find(|&&s| s as u32 == status)
        .map_or(c"unknown status", |s| s.message())
        .as_ptr()
}

impl tm_status {
    /// Every status, so that tm_status_str() maps numbers through the enum itself.
    pub(crate) const ALL: [tm_status; 17] = [
        tm_status::TM_OK,
        tm_status::TM_NULL_PARAMETER,
        tm_status::TM_INVALID_FILE,
        tm_status::TM_MISSING_TENSOR,
        tm_status::TM_BAD_TENSOR,
        tm_status::TM_BAD_METADATA,
        tm_status::TM_INVALID_SHAPE,
        tm_status::TM_WORKSPACE_TOO_SMALL,
        tm_status::TM_BUFFER_TOO_SMALL,
        tm_status::TM_NON_FINITE,
        tm_status::TM_SEQUENCE_TOO_SHORT,
        tm_status::TM_INVALID_LENGTH,
        tm_status::TM_INVALID_ARGUMENT,
        tm_status::TM_MISALIGNED,
        tm_status::TM_PANIC,
        tm_status::TM_ALLOCATION_FAILED,
        tm_status::TM_MISSING_JOINT,
    ];

    fn message(self) -> &'static std::ffi::CStr {
        match self {
            tm_status::TM_OK => c"ok",
            tm_status::TM_NULL_PARAMETER => c"a required pointer argument is NULL",
            tm_status::TM_INVALID_FILE => c"invalid safetensors file",
            tm_status::TM_MISSING_TENSOR => c"a tensor is missing from the weight file",
            tm_status::TM_BAD_TENSOR => {
                c"a tensor has the wrong dtype or shape, or contains NaN/Inf"
            }
            tm_status::TM_BAD_METADATA => c"invalid metadata in the weight file",
            tm_status::TM_INVALID_SHAPE => c"a buffer length does not match its shape",
            tm_status::TM_WORKSPACE_TOO_SMALL => c"workspace too small",
            tm_status::TM_BUFFER_TOO_SMALL => c"output buffer too small",
            tm_status::TM_NON_FINITE => c"input contains NaN or infinity",
            tm_status::TM_SEQUENCE_TOO_SHORT => c"sequence too short",
            tm_status::TM_INVALID_LENGTH => c"sequence length not supported by this operation",
            tm_status::TM_INVALID_ARGUMENT => c"invalid argument",
            tm_status::TM_MISALIGNED => c"misaligned pointer",
            tm_status::TM_PANIC => c"internal panic (please report)",
            tm_status::TM_ALLOCATION_FAILED => c"allocation failed",
            tm_status::TM_MISSING_JOINT => c"a joint is missing in every frame of the track",
        }
    }
}
