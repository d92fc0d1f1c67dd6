//! One error type for every fallible call. It carries no heap data, so it works without
//! `alloc`; names of tensors are kept in a small inline buffer.
#![forbid(unsafe_code)]

use core::fmt;

/// A tensor or metadata name, kept inline (truncated to 63 bytes) so errors need no allocator.
#[derive(Clone, Copy, PartialEq, Eq)]
pub struct Name {
    buf: [u8; 63],
    len: u8,
}

impl Name {
    /// Copies (a prefix of) `s`; cut at a char boundary so the name stays valid UTF-8.
    pub fn new(s: &str) -> Name {
        let mut len = s.len().min(63);
        while !s.is_char_boundary(len) {
            len -= 1;
        }
        let mut buf = [0u8; 63];
        buf[..len].copy_from_slice(&s.as_bytes()[..len]);
        Name {
            buf,
            len: len as u8,
        }
    }

    /// The name as text.
    pub fn as_str(&self) -> &str {
        core::str::from_utf8(&self.buf[..self.len as usize]).unwrap_or("?")
    }
}

impl fmt::Debug for Name {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Debug::fmt(self.as_str(), f)
    }
}

impl fmt::Display for Name {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

/// Everything that can go wrong, each case with enough context to act on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Error {
    /// The bytes are not a well-formed safetensors file (truncated, bad header, bad offsets).
    InvalidFile(&'static str),
    /// The header entry of tensor `name` is malformed (dtype, shape, or data offsets that
    /// disagree with them): the file is invalid, and this says where.
    InvalidEntry { name: Name, reason: &'static str },
    /// A tensor the model needs is absent from the file.
    MissingTensor(Name),
    /// A tensor is present but has the wrong dtype, rank or shape for the architecture.
    BadTensor { name: Name, reason: &'static str },
    /// A `__metadata__` entry has a value the loader does not understand.
    BadMetadata { key: Name, reason: &'static str },
    /// A slice passed to an operation does not have the length its shape implies.
    InvalidShape(&'static str),
    /// The caller's workspace holds fewer `f32`s than the operation needs.
    WorkspaceTooSmall { needed: usize, got: usize },
    /// A caller's buffer (model storage, output) holds fewer elements than needed.
    BufferTooSmall { needed: usize, got: usize },
    /// An input contains NaN or infinity.
    NonFinite(&'static str),
    /// A sequence is shorter than the operation can take (`min` frames).
    SequenceTooShort { frames: usize, min: usize },
    /// A sequence length the operation cannot take as is (see the operation's docs).
    InvalidLength { frames: usize, reason: &'static str },
    /// Any other argument out of its range.
    InvalidArgument(&'static str),
    /// A joint is below the confidence threshold in every frame of a detector track
    /// (`joint` in [`crate::joints`] order): it cannot be filled from the clip.
    MissingJoint { joint: usize },
}

/// Shorthand used throughout the crate.
pub type Result<T> = core::result::Result<T, Error>;

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::InvalidFile(why) => write!(f, "invalid safetensors file: {why}"),
            Error::InvalidEntry { name, reason } => {
                write!(f, "invalid safetensors file: tensor `{name}`: {reason}")
            }
            Error::MissingTensor(name) => write!(f, "missing tensor `{name}`"),
            Error::BadTensor { name, reason } => write!(f, "tensor `{name}`: {reason}"),
            Error::BadMetadata { key, reason } => write!(f, "metadata `{key}`: {reason}"),
            Error::InvalidShape(why) => write!(f, "invalid shape: {why}"),
            Error::WorkspaceTooSmall { needed, got } => {
                write!(f, "workspace too small: {got} f32 given, {needed} needed")
            }
            Error::BufferTooSmall { needed, got } => {
                write!(f, "buffer too small: {got} elements given, {needed} needed")
            }
            Error::NonFinite(what) => write!(f, "{what} contains NaN or infinity"),
            Error::SequenceTooShort { frames, min } => {
                write!(
                    f,
                    "sequence of {frames} frames is too short (at least {min})"
                )
            }
            Error::InvalidLength { frames, reason } => {
                write!(f, "invalid sequence length {frames}: {reason}")
            }
            Error::InvalidArgument(why) => write!(f, "invalid argument: {why}"),
            Error::MissingJoint { joint } => write!(
                f,
                "joint {joint} ({}) is below the confidence threshold in every frame",
                crate::joints::JOINT_NAMES
                    .get(*joint)
                    .copied()
                    .unwrap_or("?")
            ),
        }
    }
}

#[cfg(feature = "std")]
impl std::error::Error for Error {}

/// Fails with [`Error::InvalidShape`] unless `slice_len == expected`.
pub(crate) fn check_len(slice_len: usize, expected: usize, what: &'static str) -> Result<()> {
    if slice_len == expected {
        Ok(())
    } else {
        Err(Error::InvalidShape(what))
    }
}

/// The element count of a shape, or [`Error::InvalidArgument`] where the product overflows
/// (a hostile batch or group size must not wrap into a plausible length).
pub(crate) fn elems(dims: &[usize]) -> Result<usize> {
    dims.iter()
        .try_fold(1usize, |a, &d| a.checked_mul(d))
        .filter(|&n| n <= isize::MAX as usize / 4)
        .ok_or(Error::InvalidArgument(
            "size overflows (batch or group too large)",
        ))
}

/// Fails with [`Error::NonFinite`] if any value is NaN or infinite.
pub(crate) fn check_finite(values: &[f32], what: &'static str) -> Result<()> {
    // A branch-free fold over chunks (vectorised), stopping at the first chunk that fails.
    let finite = |c: &[f32]| c.iter().fold(true, |ok, v| ok & v.is_finite());
    if values.chunks(256).all(finite) {
        Ok(())
    } else {
        Err(Error::NonFinite(what))
    }
}
