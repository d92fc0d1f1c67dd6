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
mod model;
mod run;
mod skeleton;
mod status;
mod stream;
mod tasks;

pub use model::*;
pub use run::*;
pub use skeleton::*;
pub use status::*;
pub use stream::*;
pub use tasks::*;

use boundary::{guard, put};
use std::ffi::c_char;
use tm::pipeline::{Options, Units};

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
pub const TM_ABI_VERSION: u32 = 5;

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

/// Options of the pixel pipeline (tm_retarget_pixels(), tm_target_retarget()). Fill with
/// tm_options_default() first, then set what you need.
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct tm_options {
    /// Height in pixels of the source's frame (scale `512 / height`). Default 512.
    pub source_height: f64,
    /// Height in pixels of the target's frame. Default 512. Unused by tm_target_retarget().
    pub target_height: f64,
    /// TM_UNITS_OFFICIAL (default), TM_UNITS_SOURCE or TM_UNITS_TARGET.
    pub units: u32,
    /// Non-zero: output the view given by `angles`. Default 0.
    pub use_angles: u32,
    /// Radians relative to the body basis (official `rotate_and_maybe_project_world`):
    /// `angles[2]` turns about the vertical, `angles[0]` about the basis' first row,
    /// `angles[1]` is ignored (any value, NaN included).
    pub angles: [f64; 3],
    /// Non-zero: cut both sequences to `8*(min(Ts, Tt, 120)/8)` frames as `infer_pair.py`
    /// (so both need at least 8 frames: TM_SEQUENCE_TOO_SHORT below).
    pub official_length: u32,
    /// Non-zero: average 4 runs (the source as given, mirrored left/right, played backwards,
    /// both; 2, reversed only, with a given view code): lower error for 4x the work (README).
    /// Default 0 (one run, the official numbers). Refused by streams. The workspace sizes
    /// grow with it: query them with the same options.
    pub ensemble: u32,
    /// Non-zero: hold the source's first and last poses still for one motion-code step (8
    /// frames for the official model) before and after it while the network runs, then crop
    /// back: the clip's edges get a steady context, for lower error at `16/T` more work
    /// (README). Default 0 (the official numbers). Refused by streams. The workspace sizes
    /// grow with it: query them with the same options.
    pub hold_edges: u32,
    /// Non-zero: also read the source played at half speed (a frame interpolated halfway
    /// between each pair: `2*T - 1` frames) and average every other frame of that reading
    /// with the plain one (each `ensemble` run is read both ways): lower error on fast motion
    /// for 3x the frames through the network (README). Default 0 (the official numbers).
    /// Refused by streams. The workspace sizes grow with it: query them with the same
    /// options. (New in ABI version 4.)
    pub half_speed: u32,
    /// Non-zero: read the source at full, half and a third of its speed and, frame by frame,
    /// average the first one, two or three readings: as many as reconstruct the source best
    /// around that frame (each reading decoded once more with the source's own body code,
    /// compared with the source lightly smoothed over the 33 frames about it, near ties
    /// shared, the choice blended over 9). Supersedes `half_speed`; lower error than it
    /// (README) for about 3.5x its time. Default 0 (the official numbers). Refused by
    /// streams. The workspace sizes grow with it: query them with the same options. (New in
    /// ABI version 5, which made the struct 72 bytes on 64-bit targets.)
    pub adaptive_speed: u32,
}

/// tm_options_default() :
/// Writes the defaults (512-px frames, official units, no view, no cut, one run, no held
/// edges, one speed) into `*options`.
/// @return TM_OK or TM_NULL_PARAMETER.
///
/// Pointers: `options` must be NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn tm_options_default(options: *mut tm_options) -> tm_status {
    guard(|| {
        let d = tm_options {
            source_height: 512.0,
            target_height: 512.0,
            units: TM_UNITS_OFFICIAL,
            use_angles: 0,
            angles: [0.0; 3],
            official_length: 0,
            ensemble: 0,
            hold_edges: 0,
            half_speed: 0,
            adaptive_speed: 0,
        };
        // SAFETY: forwarded contract.
        unsafe { put(options, d) }
    })
}

/// Core options from C options (NULL: defaults).
///
/// Pointers: `o` must be NULL or readable.
pub(crate) unsafe fn options(o: *const tm_options) -> Result<Options, tm_status> {
    // SAFETY: forwarded contract.
    let Some(o) = (unsafe { o.as_ref() }) else {
        return Ok(Options::default());
    };
    let units = match o.units {
        TM_UNITS_OFFICIAL => Units::Official,
        TM_UNITS_SOURCE => Units::Source,
        TM_UNITS_TARGET => Units::Target,
        _ => return Err(tm_status::TM_INVALID_ARGUMENT),
    };
    Ok(Options {
        source_height: o.source_height,
        target_height: o.target_height,
        units,
        angles: (o.use_angles != 0).then_some(o.angles),
        official_length: o.official_length != 0,
        ensemble: o.ensemble != 0,
        hold_edges: o.hold_edges != 0,
        half_speed: o.half_speed != 0,
        adaptive_speed: o.adaptive_speed != 0,
    })
}
