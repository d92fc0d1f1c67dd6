//! Handles: the model and an encoded target, their `_new`/`_free` pairs and size queries.

use crate::boundary::{guard, handle, out, put, slice, workspace};
use crate::status::tm_status;
use crate::tm_options;
use std::ffi::{c_char, c_void};
use tm::{Model, Part};

/// A loaded model (opaque). Immutable after `tm_model_new()`: share one between threads.
pub struct tm_model {
    pub(crate) inner: Model<Storage>,
    /// Made by tm_model_init_static(): the bytes of the caller's memory it lives in (never
    /// freed here); 0 for tm_model_new().
    caller_bytes: usize,
}

impl crate::boundary::Lent for tm_model {
    fn lent_bytes(&self) -> usize {
        self.caller_bytes
    }
}

impl crate::boundary::Lent for tm_target {}

/// A model's weight storage: allocated by tm_model_new(), or the caller's memory.
pub(crate) enum Storage {
    Owned(Vec<f32>),
    Caller(&'static mut [f32]),
}

impl AsRef<[f32]> for Storage {
    fn as_ref(&self) -> &[f32] {
        match self {
            Storage::Owned(v) => v,
            Storage::Caller(s) => s,
        }
    }
}

impl AsMut<[f32]> for Storage {
    fn as_mut(&mut self) -> &mut [f32] {
        match self {
            Storage::Owned(v) => v,
            Storage::Caller(s) => s,
        }
    }
}

/// Moves `v` to the heap, or TM_ALLOCATION_FAILED (where `Box::new` would abort the host).
pub(crate) fn try_box<T>(v: T) -> Result<*mut T, tm_status> {
    let layout = std::alloc::Layout::new::<T>();
    if layout.size() == 0 {
        return Ok(Box::into_raw(Box::new(v)));
    }
    // SAFETY: a non-zero-sized layout; the pointer is checked, then initialised with `v`,
    // and has the layout `Box<T>` expects, so `Box::from_raw` may free it.
    unsafe {
        let p = std::alloc::alloc(layout).cast::<T>();
        if p.is_null() {
            return Err(tm_status::TM_ALLOCATION_FAILED);
        }
        p.write(v);
        Ok(p)
    }
}

/// A target performer encoded once (opaque): its body code, frame scale and first hip.
/// Immutable: share between threads; use only with the model that made it.
pub struct tm_target {
    pub(crate) body: Vec<f32>,
    pub(crate) info: tm::pipeline::TargetInfo,
}

/// Sizes of a model's codes and its length limits (`tm_model_get_info()`).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default)]
pub struct tm_model_info {
    /// Channels of the motion code `(B, Cm, L)`.
    pub motion_channels: usize,
    /// Channels of the pooled body code `(B, Cb)`.
    pub body_channels: usize,
    /// Channels of the pooled view code `(B, Cv)`.
    pub view_channels: usize,
    /// Fewest frames the motion encoder and decoder take in the learning-space calls
    /// (16 for the official model, whose motion lengths are multiples of 8).
    pub motion_min_frames: usize,
    /// Fewest frames the body encoder takes (22 for the official model).
    pub body_min_frames: usize,
    /// Fewest frames the view encoder takes (22 for the official model).
    pub view_min_frames: usize,
    /// Bytes of weights the model holds.
    pub storage_bytes: usize,
}

/// Which encoder a query or call is about.
pub const TM_PART_MOTION: u32 = 0;
/// The body encoder.
pub const TM_PART_BODY: u32 = 1;
/// The view encoder.
pub const TM_PART_VIEW: u32 = 2;

pub(crate) fn part(p: u32) -> Result<Part, tm_status> {
    match p {
        TM_PART_MOTION => Ok(Part::Motion),
        TM_PART_BODY => Ok(Part::Body),
        TM_PART_VIEW => Ok(Part::View),
        _ => Err(tm_status::TM_INVALID_ARGUMENT),
    }
}

/// `f32` count to bytes.
pub(crate) fn bytes(n: usize) -> usize {
    n * 4
}

/// Writes `msg` (formatted in place: nothing allocates) NUL-terminated into the caller's
/// buffer, cut to fit.
/// Records a message buffer with the call's buffers (it is written on failure).
fn claim_message(buf: *mut c_char, len: usize) -> crate::boundary::Res {
    if buf.is_null() {
        return Ok(());
    }
    crate::boundary::claim(buf as usize, len, true)
}

pub(crate) fn write_message(buf: *mut c_char, len: usize, msg: impl std::fmt::Display) {
    if buf.is_null() || len == 0 {
        return;
    }
    struct Cut<'a>(&'a mut [u8], usize);
    impl std::fmt::Write for Cut<'_> {
        fn write_str(&mut self, s: &str) -> std::fmt::Result {
            let room = self.0.len() - 1 - self.1;
            let n = s.len().min(room);
            self.0[self.1..self.1 + n].copy_from_slice(&s.as_bytes()[..n]);
            self.1 += n;
            Ok(())
        }
    }
    // SAFETY: the caller promises `len` writable bytes at `buf` (documented).
    let out = unsafe { std::slice::from_raw_parts_mut(buf.cast::<u8>(), len) };
    let mut w = Cut(out, 0);
    let _ = std::fmt::Write::write_fmt(&mut w, format_args!("{msg}"));
    let end = w.1;
    out[end] = 0;
}

/// ======================================================================================
/// Model (heap or caller memory), encoded targets, and the exact size of every workspace
/// ======================================================================================
///
/// tm_model_new() :
/// Loads a model from the bytes of a `.safetensors` weight file (official state-dict names
/// plus `meanpose`/`stdpose`; F32, F16, BF16 or F64). The weights are copied and repacked
/// (F16/BF16 weights stay 16-bit, exactly, and are widened in registers, except on CPUs
/// that widen them slowly, AMD's AVX-512, where they are widened once here: the same
/// values, so the same results; F64 becomes f32), so `bytes` may be freed as soon as this
/// returns. The file's rules: the safetensors layout exactly (no holes, overlaps or
/// trailing bytes: TM_INVALID_FILE); every weight and bias of the architecture its
/// metadata describes (TM_MISSING_TENSOR), of its shape and finite (TM_BAD_TENSOR);
/// `meanpose` and `stdpose` `(15, 3)`, or `(15, 2)` (columns x, y; x is repeated for the
/// depth), finite, every deviation positive (TM_BAD_TENSOR). Metadata keys it does not
/// know are ignored.
/// @param message     NULL, or a buffer of `message_len` bytes that receives a
///                    NUL-terminated explanation on failure (names the tensor at fault).
/// @param model_out   receives the new model on success; untouched on failure.
/// @return TM_OK, TM_NULL_PARAMETER, TM_INVALID_FILE, TM_MISSING_TENSOR, TM_BAD_TENSOR,
///         TM_BAD_METADATA or TM_ALLOCATION_FAILED.
/// Free with tm_model_free(). Allocates twice (the handle and its weight storage, each
/// checked: TM_ALLOCATION_FAILED, never an abort); besides tm_target_new(), no other call of
/// this library allocates. To allocate nothing, see tm_model_init_static().
///
/// Pointers: `bytes` must point to `len` readable bytes; `message` to `message_len` writable bytes.
#[no_mangle]
pub unsafe extern "C" fn tm_model_new(
    bytes: *const u8,
    len: usize,
    message: *mut c_char,
    message_len: usize,
    model_out: *mut *mut tm_model,
) -> tm_status {
    guard(|| {
        // SAFETY: forwarded contract.
        let mo = unsafe { out(model_out) }?;
        // NULL bytes are refused even with `len` 0 (no file is empty).
        if bytes.is_null() {
            return Err(tm_status::TM_NULL_PARAMETER);
        }
        claim_message(message, message_len)?;
        // SAFETY: forwarded contract.
        let data = unsafe { slice(bytes, len) }?;
        let fail = |e: tm::Error| {
            write_message(message, message_len, e);
            tm_status::from(e)
        };
        let n = tm::model::storage_len(data).map_err(fail)?;
        let mut storage = Vec::new();
        storage
            .try_reserve_exact(n)
            .map_err(|_| tm_status::TM_ALLOCATION_FAILED)?;
        storage.resize(n, 0.0f32);
        let inner = Model::load(data, Storage::Owned(storage)).map_err(fail)?;
        mo.set(try_box(tm_model {
            inner,
            caller_bytes: 0,
        })?);
        Ok(())
    })
}

/// Where a model placed in caller memory starts: the handle, then its weights.
fn static_layout(data: &[u8]) -> Result<(usize, usize), tm_status> {
    let n = tm::model::storage_len(data)?;
    let head = std::mem::size_of::<tm_model>().next_multiple_of(std::mem::align_of::<f32>());
    let total = n
        .checked_mul(4)
        .and_then(|b| b.checked_add(head))
        .ok_or(tm_status::TM_INVALID_FILE)?;
    Ok((head, total))
}

/// tm_model_storage_size() :
/// Bytes of caller memory tm_model_init_static() needs for this weight file on this CPU
/// (the handle and the weights, repacked as tm_model_new() says). The memory must start at
/// a multiple of TM_MODEL_ALIGN; the size itself need not be one.
/// @return TM_OK, TM_NULL_PARAMETER, or the status tm_model_new() gives a file it refuses
///         (its layout and its values are checked: finite weights and statistics, positive
///         deviations).
///
/// Pointers: `bytes` must point to `len` readable bytes; `size_out` writable.
#[no_mangle]
pub unsafe extern "C" fn tm_model_storage_size(
    bytes: *const u8,
    len: usize,
    size_out: *mut usize,
) -> tm_status {
    guard(|| {
        if bytes.is_null() {
            return Err(tm_status::TM_NULL_PARAMETER);
        }
        // SAFETY: forwarded contract.
        let data = unsafe { slice(bytes, len) }?;
        let (_, total) = static_layout(data)?;
        // SAFETY: forwarded contract.
        unsafe { put(size_out, total) }
    })
}

/// Alignment (bytes) tm_model_init_static() needs of its memory.
pub const TM_MODEL_ALIGN: usize = 16;

/// tm_model_init_static() :
/// tm_model_new() in caller memory (zstd's initStatic): the model is built inside `memory`
/// (`memory_size` >= tm_model_storage_size() bytes, aligned to TM_MODEL_ALIGN) and nothing
/// is allocated, for engines with their own allocator and console builds. The model lives
/// as long as `memory` does: keep it alive and unchanged, and stop using the model before
/// reusing it. tm_model_free() on such a model frees nothing (it may be called or not).
/// @param model_out receives the model (it points into `memory`); untouched on failure.
/// @return TM_OK, TM_NULL_PARAMETER, TM_MISALIGNED, TM_BUFFER_TOO_SMALL or the statuses of
///         tm_model_new().
///
/// Pointers: `bytes` readable for `len` bytes; `memory` writable for `memory_size` bytes and not
/// used otherwise while the model is in use; `message` as in tm_model_new().
#[no_mangle]
pub unsafe extern "C" fn tm_model_init_static(
    bytes: *const u8,
    len: usize,
    memory: *mut c_void,
    memory_size: usize,
    message: *mut c_char,
    message_len: usize,
    model_out: *mut *mut tm_model,
) -> tm_status {
    guard(|| {
        // SAFETY: forwarded contract.
        let mo = unsafe { out(model_out) }?;
        if memory.is_null() || bytes.is_null() {
            return Err(tm_status::TM_NULL_PARAMETER);
        }
        claim_message(message, message_len)?;
        if !(memory as usize).is_multiple_of(TM_MODEL_ALIGN.max(std::mem::align_of::<tm_model>())) {
            return Err(tm_status::TM_MISALIGNED);
        }
        // SAFETY: forwarded contract.
        let data = unsafe { slice(bytes, len) }?;
        let fail = |e: tm::Error| {
            write_message(message, message_len, e);
            tm_status::from(e)
        };
        let (head, total) = static_layout(data).inspect_err(|_| {
            if let Err(e) = tm::model::storage_len(data) {
                write_message(message, message_len, e);
            }
        })?;
        if memory_size < total {
            return Err(tm_status::TM_BUFFER_TOO_SMALL);
        }
        crate::boundary::claim(memory as usize, total, true)?;
        // SAFETY: `memory` holds `total` writable bytes (checked) that the caller lends for
        // the model's life; the weights start `head` bytes in, f32-aligned (`head` is a
        // multiple of 4 and `memory` is 16-aligned), and do not overlap the handle.
        let storage: &'static mut [f32] = unsafe {
            std::slice::from_raw_parts_mut(
                memory.cast::<u8>().add(head).cast::<f32>(),
                (total - head) / 4,
            )
        };
        storage.fill(0.0);
        let inner = Model::load(data, Storage::Caller(storage)).map_err(fail)?;
        let p = memory.cast::<tm_model>();
        // SAFETY: aligned for tm_model (checked) and `head >= size_of::<tm_model>()` bytes.
        unsafe {
            p.write(tm_model {
                inner,
                caller_bytes: total,
            });
        }
        mo.set(p);
        Ok(())
    })
}

/// tm_model_free() :
/// Frees a model from tm_model_new(). NULL is accepted and ignored. No call may be using the
/// model (from any thread) when it is freed; targets made with it stay valid memory but
/// must not be used with another model.
///
/// Pointers: `model` must be NULL or a model from tm_model_new() not yet freed.
#[no_mangle]
pub unsafe extern "C" fn tm_model_free(model: *mut tm_model) {
    if !model.is_null() {
        // SAFETY: the caller passes a live model from tm_model_new() (freed once) or from
        // tm_model_init_static() (whose memory is the caller's: nothing to free or drop,
        // as its storage borrows that memory).
        let _ = std::panic::catch_unwind(|| unsafe {
            if (*model).caller_bytes == 0 {
                drop(Box::from_raw(model))
            }
        });
    }
}

/// tm_model_get_info() :
/// Writes the model's code sizes and length limits into `*info`.
/// @return TM_OK or TM_NULL_PARAMETER.
///
/// Pointers: `model` must be a live model; `info` writable.
#[no_mangle]
pub unsafe extern "C" fn tm_model_get_info(
    model: *const tm_model,
    info: *mut tm_model_info,
) -> tm_status {
    guard(|| {
        // SAFETY: forwarded contract.
        let m = &unsafe { handle(model) }?.inner;
        let a = m.arch();
        let i = tm_model_info {
            motion_channels: m.arch().code_channels(Part::Motion),
            body_channels: m.arch().code_channels(Part::Body),
            view_channels: m.arch().code_channels(Part::View),
            motion_min_frames: m.arch().motion_frames_at_least(1)?,
            body_min_frames: a.body.min_frames(),
            view_min_frames: a.view.min_frames(),
            storage_bytes: bytes(a.storage_len),
        };
        // SAFETY: forwarded contract.
        unsafe { put(info, i) }
    })
}

/// tm_model_isa() :
/// Writes the name of the kernels the model runs into `*name`: `"avx512"`, `"avx2"` (AVX2 +
/// FMA + F16C) or `"generic"` (portable scalar code, 7x to 30x slower than the SIMD kernels).
/// Chosen once at load, from the CPU's features (CPUID and the OS's XSAVE state), the same
/// choice the Rust crate makes. The string is static: never free it.
/// @return TM_OK or TM_NULL_PARAMETER.
///
/// Pointers: `model` must be a live model; `name` writable.
#[no_mangle]
pub unsafe extern "C" fn tm_model_isa(
    model: *const tm_model,
    name: *mut *const c_char,
) -> tm_status {
    guard(|| {
        // SAFETY: forwarded contract.
        let m = &unsafe { handle(model) }?.inner;
        let c: &'static std::ffi::CStr = match m.isa().name() {
            "avx512" => c"avx512",
            "avx2" => c"avx2",
            _ => c"generic",
        };
        // SAFETY: forwarded contract.
        unsafe { put(name, c.as_ptr()) }
    })
}

/// Shorthand: evaluates a core size query on a live model and writes it to `out`.
fn query(
    model: *const tm_model,
    out: *mut usize,
    f: impl FnOnce(&Model<Storage>) -> tm::Result<usize>,
) -> tm_status {
    guard(|| {
        // SAFETY: the exported callers document a live model and a writable `out`.
        let m = &unsafe { handle(model) }?.inner;
        let v = f(m)?;
        // SAFETY: as above.
        unsafe { put(out, v) }
    })
}

/// [`query`] of a size that depends on the options (NULL: the defaults).
///
/// # Safety
/// As [`query`], and `options` NULL or readable.
unsafe fn query_with(
    model: *const tm_model,
    options: *const crate::tm_options,
    out: *mut usize,
    f: impl FnOnce(&Model<Storage>, &tm::pipeline::Options) -> tm::Result<usize>,
) -> tm_status {
    guard(|| {
        // SAFETY: forwarded contracts.
        let o = unsafe { crate::options(options) }?;
        // SAFETY: as [`query`].
        let m = &unsafe { handle(model) }?.inner;
        let v = f(m, &o)?;
        // SAFETY: as [`query`].
        unsafe { put(out, v) }
    })
}

/// tm_code_len() :
/// Length `L` of the code sequence that encoder `part` (TM_PART_*) gives for `frames`
/// input frames (motion: the code's time length; body/view: the per-window sequence).
/// @return TM_OK, TM_NULL_PARAMETER, TM_INVALID_ARGUMENT or TM_SEQUENCE_TOO_SHORT.
///
/// Pointers: `model` must be a live model; `len_out` writable.
#[no_mangle]
pub unsafe extern "C" fn tm_code_len(
    model: *const tm_model,
    part: u32,
    frames: usize,
    len_out: *mut usize,
) -> tm_status {
    match self::part(part) {
        Ok(p) => query(model, len_out, |m| m.arch().code_len(p, frames)),
        Err(s) => s,
    }
}

/// tm_motion_frames() :
/// The smallest length >= `frames` that the motion encoder and decoder map onto itself
/// (learning-space tm_retarget()/tm_cross3d() need such a length; the pixel calls pad to it
/// themselves); for 0 frames, the shortest (`tm_model_info.motion_min_frames`).
/// @return TM_OK, TM_NULL_PARAMETER, or TM_INVALID_LENGTH (`frames` above 2^24).
///
/// Pointers: `model` must be a live model; `frames_out` writable.
#[no_mangle]
pub unsafe extern "C" fn tm_motion_frames(
    model: *const tm_model,
    frames: usize,
    frames_out: *mut usize,
) -> tm_status {
    query(model, frames_out, |m| {
        m.arch().motion_frames_at_least(frames)
    })
}

/// tm_decoded_frames() :
/// Frames tm_decode() writes for a motion code of `code_len` steps: `code_len` times the
/// decoder's upsampling (8 for the official model, 4 for the small test fixtures).
/// @return TM_OK, TM_NULL_PARAMETER, TM_SEQUENCE_TOO_SHORT (a code too short for the
///         decoder) or TM_INVALID_LENGTH.
///
/// Pointers: `model` must be a live model; `frames_out` writable.
#[no_mangle]
pub unsafe extern "C" fn tm_decoded_frames(
    model: *const tm_model,
    code_len: usize,
    frames_out: *mut usize,
) -> tm_status {
    query(model, frames_out, |m| m.arch().decoded_len(code_len))
}

/// tm_encode_workspace_size() :
/// Bytes of workspace tm_encode_motion() / tm_encode_pooled() need for
/// sequences of `frames` (any batch: items run one after another).
/// @return TM_OK, TM_NULL_PARAMETER, TM_SEQUENCE_TOO_SHORT or TM_INVALID_LENGTH (a length
///         this model cannot take), TM_INVALID_ARGUMENT (an unknown enum value, overflow).
///
/// Pointers: `model` must be a live model; `bytes_out` writable.
#[no_mangle]
pub unsafe extern "C" fn tm_encode_workspace_size(
    model: *const tm_model,
    part: u32,
    frames: usize,
    bytes_out: *mut usize,
) -> tm_status {
    match self::part(part) {
        Ok(p) => query(model, bytes_out, |m| {
            m.encode_workspace_len(p, frames).map(bytes)
        }),
        Err(s) => s,
    }
}

/// tm_decode_workspace_size() :
/// Bytes of workspace tm_decode() needs for a motion code of length `code_len`.
/// @return TM_OK, TM_NULL_PARAMETER, TM_SEQUENCE_TOO_SHORT or TM_INVALID_LENGTH (a length
///         this model cannot take), TM_INVALID_ARGUMENT (an unknown enum value, overflow).
///
/// Pointers: `model` must be a live model; `bytes_out` writable.
#[no_mangle]
pub unsafe extern "C" fn tm_decode_workspace_size(
    model: *const tm_model,
    code_len: usize,
    bytes_out: *mut usize,
) -> tm_status {
    query(model, bytes_out, |m| {
        m.decode_workspace_len(code_len).map(bytes)
    })
}

/// tm_cross_workspace_size() :
/// Bytes of workspace tm_cross3d() needs (motion from `frames_a`, body from `frames_b`, view
/// from `frames_c` frames); tm_reconstruct3d() uses it with all three equal.
/// @return TM_OK, TM_NULL_PARAMETER, TM_SEQUENCE_TOO_SHORT or TM_INVALID_LENGTH (a length
///         this model cannot take), TM_INVALID_ARGUMENT (an unknown enum value, overflow).
///
/// Pointers: `model` must be a live model; `bytes_out` writable.
#[no_mangle]
pub unsafe extern "C" fn tm_cross_workspace_size(
    model: *const tm_model,
    frames_a: usize,
    frames_b: usize,
    frames_c: usize,
    bytes_out: *mut usize,
) -> tm_status {
    query(model, bytes_out, |m| {
        m.cross_workspace_len(frames_a, frames_b, frames_c)
            .map(bytes)
    })
}

/// tm_retarget_workspace_size() :
/// Bytes of workspace tm_retarget() needs for a source of `frames_src` and a target of
/// `frames_tgt` frames.
/// @return TM_OK, TM_NULL_PARAMETER, TM_SEQUENCE_TOO_SHORT or TM_INVALID_LENGTH (a length
///         this model cannot take), TM_INVALID_ARGUMENT (an unknown enum value, overflow).
///
/// Pointers: `model` must be a live model; `bytes_out` writable.
#[no_mangle]
pub unsafe extern "C" fn tm_retarget_workspace_size(
    model: *const tm_model,
    frames_src: usize,
    frames_tgt: usize,
    bytes_out: *mut usize,
) -> tm_status {
    query(model, bytes_out, |m| {
        m.retarget_workspace_len(frames_src, frames_tgt).map(bytes)
    })
}

/// tm_retarget_grouped_workspace_size() :
/// Bytes of workspace tm_retarget_grouped() needs with groups of `group` items (grows with
/// `group`).
/// @return TM_OK, TM_NULL_PARAMETER, TM_SEQUENCE_TOO_SHORT or TM_INVALID_LENGTH (a length
///         this model cannot take, or a `group` so large that the size overflows).
///
/// Pointers: `model` must be a live model; `bytes_out` writable.
#[cfg(feature = "experimental")]
#[no_mangle]
pub unsafe extern "C" fn tm_retarget_grouped_workspace_size(
    model: *const tm_model,
    frames_src: usize,
    frames_tgt: usize,
    group: usize,
    bytes_out: *mut usize,
) -> tm_status {
    query(model, bytes_out, |m| {
        m.batch()
            .retarget_grouped_workspace_len(frames_src, frames_tgt, group)
            .map(bytes)
    })
}

/// tm_pipeline_workspace_size() :
/// Bytes of workspace tm_retarget_pixels() needs. `options` may be NULL (defaults).
/// @return TM_OK, TM_NULL_PARAMETER, TM_SEQUENCE_TOO_SHORT or TM_INVALID_LENGTH (a length
///         this model cannot take), TM_INVALID_ARGUMENT (an unknown enum value, overflow).
///
/// Pointers: `model` must be a live model; `options` NULL or readable; `bytes_out` writable.
#[no_mangle]
pub unsafe extern "C" fn tm_pipeline_workspace_size(
    model: *const tm_model,
    frames_src: usize,
    frames_tgt: usize,
    options: *const tm_options,
    bytes_out: *mut usize,
) -> tm_status {
    // SAFETY: forwarded contract.
    unsafe {
        query_with(model, options, bytes_out, |m, o| {
            m.pipeline()
                .pipeline_workspace_len(frames_src, frames_tgt, o)
                .map(bytes)
        })
    }
}

/// tm_pipeline_output_frames() :
/// Frames tm_retarget_pixels() writes: `frames_src`, or the official cut
/// `8*(min(Ts, Tt, 120)/8)` with `official_length`. The output holds `15*2*frames` floats.
/// @return TM_OK, TM_NULL_PARAMETER, TM_SEQUENCE_TOO_SHORT or TM_INVALID_LENGTH (a length
///         this model cannot take), TM_INVALID_ARGUMENT (an unknown enum value, overflow).
///
/// Pointers: `model` must be a live model; `options` NULL or readable; `frames_out` writable.
#[no_mangle]
pub unsafe extern "C" fn tm_pipeline_output_frames(
    model: *const tm_model,
    frames_src: usize,
    frames_tgt: usize,
    options: *const tm_options,
    frames_out: *mut usize,
) -> tm_status {
    // SAFETY: forwarded contract.
    unsafe {
        query_with(model, options, frames_out, |m, o| {
            m.pipeline()
                .plan(frames_src, frames_tgt, o)
                .map(|p| p.source)
        })
    }
}

/// tm_joints3d_workspace_size() :
/// Bytes of workspace tm_retarget_joints3d() needs. `options` may be NULL (defaults).
/// @return as tm_pipeline_workspace_size().
///
/// Pointers: `model` must be a live model; `options` NULL or readable; `bytes_out` writable.
#[no_mangle]
pub unsafe extern "C" fn tm_joints3d_workspace_size(
    model: *const tm_model,
    frames_src: usize,
    frames_tgt: usize,
    options: *const tm_options,
    bytes_out: *mut usize,
) -> tm_status {
    // SAFETY: forwarded contract.
    unsafe {
        query_with(model, options, bytes_out, |m, o| {
            m.pipeline()
                .joints3d_workspace_len(frames_src, frames_tgt, o)
                .map(bytes)
        })
    }
}

/// tm_target_workspace_size() :
/// Bytes of workspace tm_target_new() needs for a target of `frames` frames.
/// @return TM_OK, TM_NULL_PARAMETER, TM_SEQUENCE_TOO_SHORT or TM_INVALID_LENGTH (a length
///         this model cannot take), TM_INVALID_ARGUMENT (an unknown enum value, overflow).
///
/// Pointers: `model` must be a live model; `bytes_out` writable.
#[no_mangle]
pub unsafe extern "C" fn tm_target_workspace_size(
    model: *const tm_model,
    frames: usize,
    bytes_out: *mut usize,
) -> tm_status {
    query(model, bytes_out, |m| {
        m.pipeline().target_workspace_len(frames).map(bytes)
    })
}

/// tm_source_workspace_size() :
/// Bytes of workspace tm_target_retarget() needs for a source of `frames` frames.
/// @return TM_OK, TM_NULL_PARAMETER, TM_SEQUENCE_TOO_SHORT or TM_INVALID_LENGTH (a length
///         this model cannot take), TM_INVALID_ARGUMENT (an unknown enum value, overflow).
///
/// Pointers: `model` must be a live model; `options` NULL or readable; `bytes_out` writable.
#[no_mangle]
pub unsafe extern "C" fn tm_source_workspace_size(
    model: *const tm_model,
    frames: usize,
    options: *const tm_options,
    bytes_out: *mut usize,
) -> tm_status {
    // SAFETY: forwarded contract.
    unsafe {
        query_with(model, options, bytes_out, |m, o| {
            m.pipeline().source_workspace_len(frames, o).map(bytes)
        })
    }
}

/// tm_source_joints3d_workspace_size() :
/// Bytes of workspace tm_target_retarget_joints3d() needs for a source of `frames` frames.
/// @return as tm_source_workspace_size().
///
/// Pointers: `model` must be a live model; `options` NULL or readable; `bytes_out` writable.
#[no_mangle]
pub unsafe extern "C" fn tm_source_joints3d_workspace_size(
    model: *const tm_model,
    frames: usize,
    options: *const tm_options,
    bytes_out: *mut usize,
) -> tm_status {
    // SAFETY: forwarded contract.
    unsafe {
        query_with(model, options, bytes_out, |m, o| {
            m.pipeline()
                .source_joints3d_workspace_len(frames, o)
                .map(bytes)
        })
    }
}

/// tm_target_new() :
/// Encodes a target performer once, for any number of tm_target_retarget() calls (the
/// common case in an engine: one character, many motions). `target` is `(15, 2, frames)`
/// pixels from a frame `height` pixels high; its body code is pooled over the whole clip.
/// @param workspace   tm_target_workspace_size() bytes, 4-byte aligned.
/// @param target_out  receives the new target on success.
/// @return TM_OK or an error status. Allocates twice (the handle and its body code, each
/// checked); free with tm_target_free().
///
/// Pointers: `model` live; `target` readable for `30*frames` floats; `workspace` writable for
/// `workspace_size` bytes; `target_out` writable.
#[no_mangle]
pub unsafe extern "C" fn tm_target_new(
    model: *const tm_model,
    target: *const f32,
    frames: usize,
    height: f64,
    workspace: *mut c_void,
    workspace_size: usize,
    target_out: *mut *mut tm_target,
) -> tm_status {
    guard(|| {
        // SAFETY: forwarded contract.
        let m = &unsafe { handle(model) }?.inner;
        // SAFETY: forwarded contract.
        let to = unsafe { out(target_out) }?;
        // SAFETY: forwarded contract.
        let x = unsafe { slice(target, crate::boundary::count(&[30, frames])?) }?;
        // SAFETY: forwarded contract.
        let ws = unsafe { self::workspace(workspace, workspace_size) }?;
        let mut body = Vec::new();
        let cb = m.arch().code_channels(Part::Body);
        body.try_reserve_exact(cb)
            .map_err(|_| tm_status::TM_ALLOCATION_FAILED)?;
        body.resize(cb, 0.0);
        let info = m
            .pipeline()
            .encode_target(x, frames, height, &mut body, ws)?;
        // SAFETY: checked non-null above.
        to.set(try_box(tm_target { body, info })?);
        Ok(())
    })
}

/// tm_target_free() :
/// Frees a target from tm_target_new(). NULL is accepted and ignored.
///
/// Pointers: `target` must be NULL or a live target, freed once, not in use by another thread.
#[no_mangle]
pub unsafe extern "C" fn tm_target_free(target: *mut tm_target) {
    if !target.is_null() {
        // SAFETY: the caller passes a live target from tm_target_new(), freed once.
        let _ = std::panic::catch_unwind(|| drop(unsafe { Box::from_raw(target) }));
    }
}

/// tm_target_body_code() :
/// Copies the target's pooled body code (`tm_model_info.body_channels` floats) into `out`,
/// for the learning-space tm_decode().
/// @return TM_OK, TM_NULL_PARAMETER or TM_BUFFER_TOO_SMALL.
///
/// Pointers: `target` live; `out` writable for `out_len` floats.
#[no_mangle]
pub unsafe extern "C" fn tm_target_body_code(
    target: *const tm_target,
    out: *mut f32,
    out_len: usize,
) -> tm_status {
    guard(|| {
        // SAFETY: forwarded contract.
        let t = unsafe { handle(target) }?;
        if out_len < t.body.len() {
            return Err(tm_status::TM_BUFFER_TOO_SMALL);
        }
        // SAFETY: forwarded contract.
        let o = unsafe { crate::boundary::slice_mut(out, t.body.len()) }?;
        o.copy_from_slice(&t.body);
        Ok(())
    })
}
