//! The C ABI of libtransmomo. Builds `libtransmomo.a` and `libtransmomo.so`; the header
//! `include/transmomo.h` is generated from this crate by cbindgen (`ffi/cbindgen.toml`).
//!
//! Every exported body goes through [`boundary::guard`] (panics become `TM_PANIC`) and
//! every pointer through the checked conversions of [`boundary`]; this crate only converts
//! and calls the core.

#![allow(non_camel_case_types)]
// The header is read by C programmers: each unsafe function's contract is a "Pointers:"
// paragraph (what every pointer must be), not a Rust `# Safety` heading.
#![allow(clippy::missing_safety_doc)]
#![allow(clippy::too_many_arguments)]

mod boundary;
mod group;
mod model;
mod run;
mod skeleton;
mod status;
mod stream;
mod tasks;

pub use group::*;
pub use model::*;
pub use run::*;
pub use skeleton::*;
pub use status::*;
pub use stream::*;
pub use tasks::*;

use boundary::{guard, put};
use std::ffi::c_char;
use tm::pipeline::{Options, Units};
use tm::stream::StreamOptions;

/// Major version of the library this header belongs to.
pub const TM_VERSION_MAJOR: u32 = 0;
/// Minor version.
pub const TM_VERSION_MINOR: u32 = 1;
/// Patch version.
pub const TM_VERSION_PATCH: u32 = 0;
/// `MAJOR * 10000 + MINOR * 100 + PATCH`, what tm_version_number() returns (a literal, so
/// that header parsers such as cffi read it; checked against the parts at compile time).
pub const TM_VERSION_NUMBER: u32 = 100;
const _: () = assert!(
    TM_VERSION_NUMBER == TM_VERSION_MAJOR * 10000 + TM_VERSION_MINOR * 100 + TM_VERSION_PATCH
);
/// ABI version: bumped whenever a signature, struct layout or status value changes meaning.
pub const TM_ABI_VERSION: u32 = 6;

/// ======================================================================================
/// Version and options
/// ======================================================================================
///
/// tm_version_number() :
/// @return the runtime library's `TM_VERSION_NUMBER` (compare with the header's macro).
#[no_mangle]
pub extern "C" fn tm_version_number() -> u32 {
    TM_VERSION_NUMBER
}

/// tm_version_string() :
/// @return the runtime library's version as a static string, e.g. "0.1.0".
#[no_mangle]
pub extern "C" fn tm_version_string() -> *const c_char {
    concat!(env!("CARGO_PKG_VERSION"), "\0").as_ptr().cast()
}

/// tm_abi_version() :
/// @return the runtime library's `TM_ABI_VERSION`; refuse to run when it differs from the
///         header's macro.
#[no_mangle]
pub extern "C" fn tm_abi_version() -> u32 {
    TM_ABI_VERSION
}

/// Output in the source's 512-px-high units, as the official `infer_pair.py`.
pub const TM_UNITS_OFFICIAL: u32 = 0;
/// Output in source-frame pixels.
pub const TM_UNITS_SOURCE: u32 = 1;
/// Output in target-frame pixels: the result is scaled to the target's frame (divided by
/// its `512 / target_height` unit) and shifted so that the hip of the first output frame
/// sits where the target clip's hip is in its first frame; later frames keep their motion
/// relative to that.
pub const TM_UNITS_TARGET: u32 = 2;

/// A reading flag (OR them into `tm_options.reading`; see `transmomo::reading`): average
/// the source as given, mirrored left/right, played backwards and both (4 runs; 2, reversed
/// only, with a given view code).
pub const TM_READING_FLIPS: u32 = 1;
/// A reading flag: hold the source's first and last poses still for one motion-code step
/// (8 frames for the official model) around it while the network runs (`16/T` more work).
pub const TM_READING_HELD_EDGES: u32 = 2;
/// A reading flag: also read the source at half speed and average (3x the frames).
pub const TM_READING_TWO_SPEEDS: u32 = 4;
/// A reading flag: read at full, half and a third of the speed and, frame by frame, average
/// as many as reconstruct the source best there (not with TM_READING_TWO_SPEEDS).
pub const TM_READING_CHOSEN_SPEEDS: u32 = 8;
/// The preset "plain": one run, the official computation (the default).
pub const TM_READING_PLAIN: u32 = 0;
/// The preset "recommended", the `transmomo` tool's default: flips, held edges and chosen
/// speeds (about 30x one run's work; the README says what it buys).
pub const TM_READING_RECOMMENDED: u32 = 11;
const _: () = assert!(TM_READING_RECOMMENDED == tm::reading::Reading::recommended().bits());
const _: () = assert!(
    TM_READING_FLIPS == tm::reading::FLAG_FLIPS
        && TM_READING_HELD_EDGES == tm::reading::FLAG_HELD_EDGES
        && TM_READING_TWO_SPEEDS == tm::reading::FLAG_TWO_SPEEDS
        && TM_READING_CHOSEN_SPEEDS == tm::reading::FLAG_CHOSEN_SPEEDS
);

/// Options of the pixel pipeline (tm_retarget_pixels(), tm_target_retarget() and their size
/// queries). Fill with tm_options_default() first (it sets `size`), then set what you need.
/// The struct grows at its end without an ABI bump: the library reads the first `size`
/// bytes, takes the defaults for fields past them (a program built against an older,
/// shorter struct), and refuses non-zero bytes past the fields it knows (a newer program
/// asking for an option this library lacks) with TM_INVALID_ARGUMENT. The pointer must be
/// aligned for the struct (8 bytes on 64-bit targets): TM_MISALIGNED otherwise.
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct tm_options {
    /// `sizeof(tm_options)` as the caller was compiled; at least the bytes up to and
    /// including `reading` (32 on 64-bit targets), else TM_INVALID_ARGUMENT.
    pub size: usize,
    /// Height in pixels of the source's frame (scale `512 / height`). Default 512.
    pub source_height: f64,
    /// Height in pixels of the target's frame. Default 512. Unused by tm_target_retarget().
    pub target_height: f64,
    /// TM_UNITS_OFFICIAL (default), TM_UNITS_SOURCE or TM_UNITS_TARGET.
    pub units: u32,
    /// How the network reads the source: TM_READING_PLAIN (default, one run),
    /// TM_READING_RECOMMENDED, or TM_READING_* flags ORed; reserved bits, or both speed
    /// flags, are TM_INVALID_ARGUMENT. The workspace sizes grow with it: query them with the
    /// same options. tm_reading_parse() maps the names the CLI and bindings use.
    pub reading: u32,
    /// Non-zero: output the view given by `angles`. Default 0.
    pub use_angles: u32,
    /// Non-zero: cut both sequences to `8*(min(Ts, Tt, 120)/8)` frames as `infer_pair.py`
    /// (so both need at least 8 frames: TM_SEQUENCE_TOO_SHORT below).
    pub official_length: u32,
    /// Radians relative to the body basis (official `rotate_and_maybe_project_world`):
    /// `angles[2]` turns about the vertical, `angles[0]` about the basis' first row,
    /// `angles[1]` is ignored (any value, NaN included).
    pub angles: [f64; 3],
}

/// Fewest bytes a tm_options may declare in `size`: its fields up to and including
/// `reading` (32 on 64-bit targets).
const OPTIONS_SIZE_MIN: usize = std::mem::offset_of!(tm_options, reading) + 4;

/// Options of a stream (tm_stream_init(), tm_stream_init_joints3d()): only what a live
/// retarget can use. Fill with tm_stream_options_default() first; grows as tm_options
/// does (the same `size` rules; at least the bytes up to and including `units`).
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct tm_stream_options {
    /// `sizeof(tm_stream_options)` as the caller was compiled.
    pub size: usize,
    /// Height in pixels of the source's frame. Default 512.
    pub source_height: f64,
    /// TM_UNITS_OFFICIAL (default), TM_UNITS_SOURCE or TM_UNITS_TARGET.
    pub units: u32,
}

/// Fewest bytes a tm_stream_options may declare in `size`: all of its first version (20 on
/// 64-bit targets).
const STREAM_OPTIONS_SIZE_MIN: usize = std::mem::offset_of!(tm_stream_options, units) + 4;

/// tm_options_default() :
/// Writes the defaults (512-px frames, official units, the plain reading, no view, no cut)
/// and `size = sizeof(tm_options)` into `*options`.
/// @return TM_OK, TM_NULL_PARAMETER or TM_MISALIGNED.
///
/// Pointers: `options` must be NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn tm_options_default(options: *mut tm_options) -> tm_status {
    // SAFETY: forwarded contract.
    guard(|| unsafe { put(options, c_options(&Options::default())) })
}

/// tm_stream_options_default() :
/// Writes the defaults (512-px frames, official units) and `size` into `*options`.
/// @return TM_OK, TM_NULL_PARAMETER or TM_MISALIGNED.
///
/// Pointers: `options` must be NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn tm_stream_options_default(options: *mut tm_stream_options) -> tm_status {
    // SAFETY: forwarded contract.
    guard(|| unsafe { put(options, c_stream_options(&StreamOptions::default())) })
}

/// tm_reading_parse() :
/// The flags of a reading named as the `transmomo` tool's `--reading` takes it: a preset
/// (`plain`, `recommended`) or parts joined by `+` (`flips`, `held-edges`, `two-speeds`,
/// `chosen-speeds`), NUL-terminated, into `*flags_out`.
/// @return TM_OK, TM_NULL_PARAMETER or TM_INVALID_ARGUMENT (an unknown name).
///
/// Pointers: `name` NULL or a NUL-terminated string; `flags_out` writable.
#[no_mangle]
pub unsafe extern "C" fn tm_reading_parse(name: *const c_char, flags_out: *mut u32) -> tm_status {
    guard(|| {
        if name.is_null() {
            return Err(tm_status::TM_NULL_PARAMETER);
        }
        // SAFETY: the caller promises a NUL-terminated string.
        let s = unsafe { std::ffi::CStr::from_ptr(name) };
        boundary::claim(name as usize, s.to_bytes_with_nul().len(), false)?;
        let s = s.to_str().map_err(|_| tm_status::TM_INVALID_ARGUMENT)?;
        let r: tm::reading::Reading = s.parse()?;
        // SAFETY: forwarded contract.
        unsafe { put(flags_out, r.bits()) }
    })
}

/// C options from core options, `size` set: the one place the defaults cross over.
fn c_options(o: &Options) -> tm_options {
    tm_options {
        size: std::mem::size_of::<tm_options>(),
        source_height: o.source_height,
        target_height: o.target_height,
        units: c_units(o.units),
        reading: o.reading.bits(),
        use_angles: u32::from(o.angles.is_some()),
        official_length: u32::from(o.official_length),
        angles: o.angles.unwrap_or([0.0; 3]),
    }
}

fn c_stream_options(o: &StreamOptions) -> tm_stream_options {
    tm_stream_options {
        size: std::mem::size_of::<tm_stream_options>(),
        source_height: o.source_height,
        units: c_units(o.units),
    }
}

fn c_units(u: Units) -> u32 {
    match u {
        Units::Official => TM_UNITS_OFFICIAL,
        Units::Source => TM_UNITS_SOURCE,
        Units::Target => TM_UNITS_TARGET,
    }
}

fn units(u: u32) -> Result<Units, tm_status> {
    match u {
        TM_UNITS_OFFICIAL => Ok(Units::Official),
        TM_UNITS_SOURCE => Ok(Units::Source),
        TM_UNITS_TARGET => Ok(Units::Target),
        _ => Err(tm_status::TM_INVALID_ARGUMENT),
    }
}

/// Core options from C options (NULL: defaults), read by the struct's `size` rules.
///
/// Pointers: `o` must be NULL or readable for its declared `size` bytes.
pub(crate) unsafe fn options(o: *const tm_options) -> Result<Options, tm_status> {
    // SAFETY: forwarded contract.
    let Some(o) = (unsafe { sized(o, c_options(&Options::default()), OPTIONS_SIZE_MIN) })? else {
        return Ok(Options::default());
    };
    Ok(Options {
        source_height: o.source_height,
        target_height: o.target_height,
        units: units(o.units)?,
        angles: (o.use_angles != 0).then_some(o.angles),
        official_length: o.official_length != 0,
        reading: tm::reading::Reading::from_bits(o.reading)?,
    })
}

/// Core stream options from C ones (NULL: defaults).
///
/// Pointers: `o` must be NULL or readable for its declared `size` bytes.
pub(crate) unsafe fn stream_options(
    o: *const tm_stream_options,
) -> Result<StreamOptions, tm_status> {
    let d = c_stream_options(&StreamOptions::default());
    // SAFETY: forwarded contract.
    let Some(o) = (unsafe { sized(o, d, STREAM_OPTIONS_SIZE_MIN) })? else {
        return Ok(StreamOptions::default());
    };
    Ok(StreamOptions {
        source_height: o.source_height,
        units: units(o.units)?,
    })
}

/// A size-prefixed struct (its first field a `usize` byte count) read from the caller: the
/// defaults `d` overlaid with the first `size` bytes; bytes past `T` must be zero. `None`
/// for a NULL pointer.
///
/// # Safety
/// `p` must be NULL or readable for the `size` bytes it declares.
unsafe fn sized<T: Copy>(p: *const T, d: T, min: usize) -> Result<Option<T>, tm_status> {
    if p.is_null() {
        return Ok(None);
    }
    if !(p as usize).is_multiple_of(std::mem::align_of::<T>()) {
        return Err(tm_status::TM_MISALIGNED);
    }
    // SAFETY: non-null and aligned; every such struct starts with its size.
    let size = unsafe { p.cast::<usize>().read() };
    if size < min || size > isize::MAX as usize / 2 {
        return Err(tm_status::TM_INVALID_ARGUMENT);
    }
    // SAFETY: the caller promises `size` readable bytes.
    let bytes: &[u8] = unsafe { boundary::slice(p.cast::<u8>(), size) }?;
    let known = std::mem::size_of::<T>();
    if bytes.len() > known && bytes[known..].iter().any(|&b| b != 0) {
        return Err(tm_status::TM_INVALID_ARGUMENT);
    }
    let mut out = d;
    let n = bytes.len().min(known);
    // SAFETY: `out` is a plain-old-data `T` (floats and integers; any bytes are a value),
    // `n` ≤ its size; the size field itself is overwritten with the caller's.
    unsafe {
        std::ptr::copy_nonoverlapping(bytes.as_ptr(), (&mut out as *mut T).cast::<u8>(), n);
    }
    Ok(Some(out))
}
