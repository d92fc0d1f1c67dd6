/*
 * transmomo.h — the C API of libtransmomo, the TransMoMo motion-retargeting core.
 *
 * Introduction
 *   libtransmomo retargets 2D skeleton motion: given a source performer's joints and a
 *   target performer's joints it returns the source's motion on the target's body, in 2D
 *   or seen from any view (TransMoMo, CVPR 2020). Link libtransmomo.a (plus
 *   -lpthread -ldl -lm) or libtransmomo.so; nothing else is needed. The header is C99
 *   (and C++11 or later); its comments are `//`.
 *
 * Tiers
 *   1. Pixels to pixels:  tm_model_new(), tm_pipeline_workspace_size(),
 *      tm_retarget_pixels(). The official infer_pair.py, generalised. The same as 3D joints
 *      for a 3D character (right-handed, y up): tm_joints3d_workspace_size(),
 *      tm_retarget_joints3d(), tm_joints3d_to_metres().
 *   2. Encode a target once, retarget many sources onto it: tm_target_new(),
 *      tm_source_workspace_size(), tm_target_retarget() (3D: tm_target_retarget_joints3d()).
 *      Live, a frame at a time: tm_stream_init() (3D: tm_stream_init_joints3d()),
 *      tm_stream_push(), tm_stream_provisional() (low-latency preview), tm_stream_flush().
 *   3. A retarget cut into tasks for a job system: tm_retarget_task_plan(),
 *      tm_retarget_task_run() (stages in order, a stage's tasks on any threads).
 *      Experimental (may change): declared only with `#define TM_EXPERIMENTAL` before
 *      including this header, as are tm_retarget_grouped() and the stream groups,
 *      tm_stream_group_init() (many characters live: one push for all members, each
 *      bit-identical to its own stream; one shared source onto many bodies).
 *   4. The network in its learning space, batched: tm_encode_motion(), tm_encode_pooled(),
 *      tm_decode(), tm_cross3d(), tm_reconstruct3d(), tm_retarget(), and the geometry.
 *      Mind the names: tm_retarget() is this tier's op on preprocessed (B, 30, T) batches,
 *      not pixels; pixels go to tm_retarget_pixels() (tier 1). Geometry:
 *      tm_preprocess(), tm_postprocess(), tm_rotate_project(), tm_scale_limbs(),
 *      tm_limb_norm().
 *   5. The paper's rule-based baselines (no model needed): tm_limb_norm(),
 *      tm_global_norm(), and a variant robust to detector outliers, tm_median_filter() +
 *      tm_limb_norm_robust().
 *   6. Pose-detector tracks (no model needed): tm_fill_missing() (joints below a
 *      confidence filled in time), tm_smooth() (temporal Gaussian).
 *   A model may also live in caller memory: tm_model_storage_size() +
 *   tm_model_init_static() (nothing allocated). tm_model_isa() names the kernels it runs
 *   (AVX-512, AVX2 or portable, detected from the CPU at load).
 *
 * Layout
 *   Every array is float, C order, channel-major. Raw joint sequences are (15, 2, T)
 *   pixels, y down (the first 15 joints of OpenPose BODY_25): element [j][c][t] is at
 *   (j*2 + c)*T + t. Learning-space batches are (B, 30, T); network outputs (B, 45, T)
 *   (15 rows x horizontal/depth/vertical); codes (B, C, L) or pooled (B, C).
 *   Float buffers are sized in floats; workspaces in bytes.
 *
 * Conventions
 *   - Every fallible call returns tm_status (TM_OK == 0); tm_status_str() gives its text,
 *     and tm_model_new() / tm_model_init_static() write the core's message (naming the
 *     tensor at fault) into a caller buffer.
 *     Results go through out-parameters. On error, outputs are unspecified but nothing
 *     outside the buffers given is touched.
 *   - Size first, then run: each run has an exact *_workspace_size() query. A run uses only
 *     the caller's workspace and output buffers: it never allocates. Workspaces must be
 *     4-byte aligned (any malloc'd or float-array buffer is); 64 is recommended. A size
 *     depends on the lengths and on every option of the run (the view included): query it
 *     with the run's own options. A size query refuses what its run would refuse of them.
 *   - Output buffers are at least as long as the shapes imply (longer is accepted, the
 *     rest untouched); other lengths given with a buffer must be exact.
 *   - No buffer a call writes may overlap another buffer of the same call (the functions
 *     that update a buffer in place say so): an overlap is TM_INVALID_ARGUMENT, found
 *     before anything is read or written. Single-value outputs, options structs, message
 *     buffers, and the memory of a model or stream placed in caller memory are buffers of
 *     the call too; buffers of earlier calls are not (a frame may be read from where the
 *     previous push wrote).
 *   - Only tm_model_new() and tm_target_new() allocate (twice each: the handle and its
 *     storage; a failure is TM_ALLOCATION_FAILED, never an abort); free with the matching
 *     _free() (NULL accepted). tm_model_init_static() allocates nothing.
 *   - NULL pointers, short buffers, misaligned pointers, bad lengths, NaN/Inf inputs and
 *     malformed weight files return a status; a Rust panic is caught at the boundary and
 *     returned as TM_PANIC. The library never aborts the host. Finite inputs so large
 *     that a result would leave float's range are TM_NON_FINITE too, never a result with
 *     infinities. When several arguments are wrong, which of their statuses is returned
 *     is not specified.
 *   - Stack: a call uses at most 128 KiB of the calling thread's stack (release build on
 *     x86_64: tm_model_new() the most; streams 96 KiB, stream groups 112): a thread with
 *     less may overflow, which no status can report.
 *
 * Thread safety
 *   A tm_model and a tm_target are immutable after creation and may be shared by any
 *   number of threads. A workspace belongs to one running call at a time. There is no
 *   global mutable state (a call's record of its buffers, for the overlap check, lives on
 *   its own thread for that call only, with nothing to destroy): the library may be
 *   loaded, used and unloaded repeatedly (editor hot reload).
 *
 * Stability
 *   Status values and struct layouts are stable within an ABI version (TM_ABI_VERSION,
 *   tm_abi_version()); compare the header's macros with the runtime queries. Built and
 *   tested on 64-bit targets (x86_64, aarch64); the sizes and offsets this header states
 *   are theirs, and 32-bit targets are not tested.
 */


#ifndef TRANSMOMO_H
#define TRANSMOMO_H

/* Generated by cbindgen from ffi/src; do not edit: run tools/gen_header.sh. */

#include <stddef.h>
#include <stdint.h>

// Major version of the library this header belongs to.
#define TM_VERSION_MAJOR 0

// Minor version.
#define TM_VERSION_MINOR 1

// Patch version.
#define TM_VERSION_PATCH 0

// `MAJOR * 10000 + MINOR * 100 + PATCH`, what tm_version_number() returns (a literal, so
// that header parsers such as cffi read it; checked against the parts at compile time).
#define TM_VERSION_NUMBER 100

// ABI version: bumped whenever a signature, struct layout or status value changes meaning.
#define TM_ABI_VERSION 6

// Output in the source's 512-px-high units, as the official `infer_pair.py`.
#define TM_UNITS_OFFICIAL 0

// Output in source-frame pixels.
#define TM_UNITS_SOURCE 1

// Output in target-frame pixels: the result is scaled to the target's frame (divided by
// its `512 / target_height` unit) and shifted so that the hip of the first output frame
// sits where the target clip's hip is in its first frame; later frames keep their motion
// relative to that.
#define TM_UNITS_TARGET 2

// A reading flag (OR them into `tm_options.reading`; see `transmomo::reading`): average
// the source as given, mirrored left/right, played backwards and both (4 runs; 2, reversed
// only, with a given view code).
#define TM_READING_FLIPS 1

// A reading flag: hold the source's first and last poses still for one motion-code step
// (8 frames for the official model) around it while the network runs (`16/T` more work).
#define TM_READING_HELD_EDGES 2

// A reading flag: also read the source at half speed and average (3x the frames).
#define TM_READING_TWO_SPEEDS 4

// A reading flag: read at full, half and a third of the speed and, frame by frame, average
// as many as reconstruct the source best there (not with TM_READING_TWO_SPEEDS).
#define TM_READING_CHOSEN_SPEEDS 8

// The preset "plain": one run, the official computation (the default).
#define TM_READING_PLAIN 0

// The preset "recommended", the `transmomo` tool's default: flips, held edges and chosen
// speeds (about 30x one run's work; the README says what it buys).
#define TM_READING_RECOMMENDED 11

// Which encoder a query or call is about.
#define TM_PART_MOTION 0

// The body encoder.
#define TM_PART_BODY 1

// The view encoder.
#define TM_PART_VIEW 2

// Alignment (bytes) tm_model_init_static() needs of its memory.
#define TM_MODEL_ALIGN 16

// How tm_fill_missing() fills a missing joint between confident frames.
#define TM_FILL_LINEAR 0

// The nearest confident frame's position (the paper's rule).
#define TM_FILL_NEAREST 1

// OR into tm_retarget_tracks()'s `fill`: after filling, remove detector outliers
// (tm_despike() at its default threshold), as the `transmomo` tool does by default.
#define TM_FILL_DESPIKE 16

// Alignment (bytes) tm_stream_init() needs of its memory.
#define TM_STREAM_ALIGN 16

// Most stages of a plan.
#define TM_MAX_STAGES 16

// The result of every fallible call. `TM_OK` is 0; any other value is an error whose
// text `tm_status_str()` gives. Values are part of the ABI and never change meaning.
enum tm_status
#if defined(__cplusplus) || __STDC_VERSION__ >= 202311L
  : uint32_t
#endif // defined(__cplusplus) || __STDC_VERSION__ >= 202311L
 {
  // Success.
  TM_OK = 0,
  // A required pointer argument was NULL.
  TM_NULL_PARAMETER = 1,
  // The weight bytes are not a well-formed safetensors file (truncated, bad header).
  TM_INVALID_FILE = 2,
  // A tensor the model needs is missing from the weight file.
  TM_MISSING_TENSOR = 3,
  // A tensor has the wrong dtype, rank or shape, or contains NaN/Inf.
  TM_BAD_TENSOR = 4,
  // A `__metadata__` entry of the weight file could not be understood.
  TM_BAD_METADATA = 5,
  // A buffer length does not match the shape its arguments imply.
  TM_INVALID_SHAPE = 6,
  // The workspace is smaller than the matching `*_workspace_size` query says.
  TM_WORKSPACE_TOO_SMALL = 7,
  // An output buffer is too small.
  TM_BUFFER_TOO_SMALL = 8,
  // An input contains NaN or infinity.
  TM_NON_FINITE = 9,
  // A sequence is shorter than the operation can take.
  TM_SEQUENCE_TOO_SHORT = 10,
  // A sequence length the operation cannot take as is (learning-space motion paths
  // need a length the decoder maps onto itself: a multiple of 8 for the official model).
  TM_INVALID_LENGTH = 11,
  // Another argument is out of range (unknown enum value, zero batch, overflow).
  TM_INVALID_ARGUMENT = 12,
  // A pointer is not aligned for its element type (floats, and workspaces: 4 bytes).
  TM_MISALIGNED = 13,
  // The library panicked (a bug: please report it). As on any error, the call's outputs
  // are unspecified, a buffer it updates in place included; it wrote nothing else. A
  // stream whose push, provisional or flush panicked returns TM_PANIC from then on, until
  // tm_stream_init() starts it again.
  TM_PANIC = 14,
  // Memory for a handle could not be allocated (only `_new` functions allocate).
  TM_ALLOCATION_FAILED = 15,
  // A joint of a detector track is below the confidence threshold in every frame.
  TM_MISSING_JOINT = 16,
};
#ifndef __cplusplus
#if __STDC_VERSION__ >= 202311L
typedef enum tm_status tm_status;
#else
typedef uint32_t tm_status;
#endif // __STDC_VERSION__ >= 202311L
#endif // __cplusplus

// A loaded model (opaque). Immutable after `tm_model_new()`: share one between threads.
typedef struct tm_model tm_model;

// A live retarget (opaque), built by tm_stream_init() inside caller memory.
typedef struct tm_stream tm_stream;

// Many live retargets on one model (opaque), built by tm_stream_group_init() inside caller
// memory.
typedef struct tm_stream_group tm_stream_group;

// A target performer encoded once (opaque): its body code, frame scale and first hip.
// Immutable: share between threads; use only with the model that made it.
typedef struct tm_target tm_target;

// Options of the pixel pipeline (tm_retarget_pixels(), tm_target_retarget() and their size
// queries). Fill with tm_options_default() first (it sets `size`), then set what you need.
// The struct grows at its end without an ABI bump: the library reads the first `size`
// bytes, takes the defaults for fields past them (a program built against an older,
// shorter struct), and refuses non-zero bytes past the fields it knows (a newer program
// asking for an option this library lacks) with TM_INVALID_ARGUMENT. The pointer must be
// aligned for the struct (8 bytes on 64-bit targets): TM_MISALIGNED otherwise.
typedef struct tm_options {
  // `sizeof(tm_options)` as the caller was compiled; at least the bytes up to and
  // including `reading` (32 on 64-bit targets), else TM_INVALID_ARGUMENT.
  size_t size;
  // Height in pixels of the source's frame (scale `512 / height`). Default 512.
  double source_height;
  // Height in pixels of the target's frame. Default 512. Unused by tm_target_retarget().
  double target_height;
  // TM_UNITS_OFFICIAL (default), TM_UNITS_SOURCE or TM_UNITS_TARGET.
  uint32_t units;
  // How the network reads the source: TM_READING_PLAIN (default, one run),
  // TM_READING_RECOMMENDED, or TM_READING_* flags ORed; reserved bits, or both speed
  // flags, are TM_INVALID_ARGUMENT. The workspace sizes grow with it: query them with the
  // same options. tm_reading_parse() maps the names the CLI and bindings use.
  uint32_t reading;
  // Non-zero: output the view given by `angles`. Default 0.
  uint32_t use_angles;
  // Non-zero: cut both sequences to `8*(min(Ts, Tt, 120)/8)` frames as `infer_pair.py`
  // (so both need at least 8 frames: TM_SEQUENCE_TOO_SHORT below).
  uint32_t official_length;
  // Radians relative to the body basis (official `rotate_and_maybe_project_world`):
  // `angles[2]` turns about the vertical, `angles[0]` about the basis' first row,
  // `angles[1]` is ignored (any value, NaN included).
  double angles[3];
} tm_options;

// Options of a stream (tm_stream_init(), tm_stream_init_joints3d()): only what a live
// retarget can use. Fill with tm_stream_options_default() first; grows as tm_options
// does (the same `size` rules; at least the bytes up to and including `units`).
typedef struct tm_stream_options {
  // `sizeof(tm_stream_options)` as the caller was compiled.
  size_t size;
  // Height in pixels of the source's frame. Default 512.
  double source_height;
  // TM_UNITS_OFFICIAL (default), TM_UNITS_SOURCE or TM_UNITS_TARGET.
  uint32_t units;
} tm_stream_options;

// Sizes of a model's codes and its length limits (`tm_model_get_info()`).
typedef struct tm_model_info {
  // Channels of the motion code `(B, Cm, L)`.
  size_t motion_channels;
  // Channels of the pooled body code `(B, Cb)`.
  size_t body_channels;
  // Channels of the pooled view code `(B, Cv)`.
  size_t view_channels;
  // Fewest frames the motion encoder and decoder take in the learning-space calls
  // (16 for the official model, whose motion lengths are multiples of 8).
  size_t motion_min_frames;
  // Fewest frames the body encoder takes (22 for the official model).
  size_t body_min_frames;
  // Fewest frames the view encoder takes (22 for the official model).
  size_t view_min_frames;
  // Bytes of weights the model holds.
  size_t storage_bytes;
} tm_model_info;

// A retarget cut into tasks (tm_retarget_task_plan()). Stage `s` may start once every task
// of stage `s - 1` has returned; the tasks of one stage may run concurrently, in any order,
// on any threads, sharing one workspace (they touch disjoint parts of it). The result is
// bit-identical to tm_retarget() with batch 1.
typedef struct tm_task_plan {
  // Number of stages.
  size_t stages;
  // Tasks in each stage (the first `stages` entries).
  size_t tasks[TM_MAX_STAGES];
  // Bytes of the workspace all tasks share.
  size_t workspace_size;
  // What the plan was made for (checked again by tm_retarget_task_run()).
  size_t frames_src;
  size_t frames_tgt;
  size_t parts;
} tm_task_plan;

#ifdef __cplusplus
extern "C" {
#endif // __cplusplus

// ======================================================================================
// Version and options
// ======================================================================================
//
// tm_version_number() :
// @return the runtime library's `TM_VERSION_NUMBER` (compare with the header's macro).
uint32_t tm_version_number(void);

// tm_version_string() :
// @return the runtime library's version as a static string, e.g. "0.1.0".
const char *tm_version_string(void);

// tm_abi_version() :
// @return the runtime library's `TM_ABI_VERSION`; refuse to run when it differs from the
//         header's macro.
uint32_t tm_abi_version(void);

// tm_options_default() :
// Writes the defaults (512-px frames, official units, the plain reading, no view, no cut)
// and `size = sizeof(tm_options)` into `*options`.
// @return TM_OK, TM_NULL_PARAMETER or TM_MISALIGNED.
//
// Pointers: `options` must be NULL or writable.
tm_status tm_options_default(struct tm_options *options);

// tm_stream_options_default() :
// Writes the defaults (512-px frames, official units) and `size` into `*options`.
// @return TM_OK, TM_NULL_PARAMETER or TM_MISALIGNED.
//
// Pointers: `options` must be NULL or writable.
tm_status tm_stream_options_default(struct tm_stream_options *options);

// tm_reading_parse() :
// The flags of a reading named as the `transmomo` tool's `--reading` takes it: a preset
// (`plain`, `recommended`) or parts joined by `+` (`flips`, `held-edges`, `two-speeds`,
// `chosen-speeds`), NUL-terminated, into `*flags_out`.
// @return TM_OK, TM_NULL_PARAMETER or TM_INVALID_ARGUMENT (an unknown name).
//
// Pointers: `name` NULL or a NUL-terminated string; `flags_out` writable.
tm_status tm_reading_parse(const char *name, uint32_t *flags_out);

#if defined(TM_EXPERIMENTAL)
// ======================================================================================
// Stream groups (experimental): many characters live
// ======================================================================================
//
// tm_stream_group_state_size() :
// Bytes of caller memory tm_stream_group_init() needs for `members` slots (1 to 1024);
// `shared` 1: one source for every member (its motion encoder's state once), 0:
// independent members.
// @return TM_OK, TM_NULL_PARAMETER or TM_INVALID_ARGUMENT (members or `shared` out of
//         range, a model that cannot stream).
//
// Pointers: `model` live; `bytes_out` writable.
tm_status tm_stream_group_state_size(const struct tm_model *model,
                                     size_t members,
                                     uint32_t shared,
                                     size_t *bytes_out);
#endif

#if defined(TM_EXPERIMENTAL)
// tm_stream_group_init() :
// Starts a group of `members` free slots in `memory` (tm_stream_group_state_size() bytes,
// aligned to TM_STREAM_ALIGN). With `shared` 1 every member retargets the one source
// pushed, from frames `source_height` pixels high (ignored with `shared` 0: each member's
// tm_stream_options say). The group needs no freeing: it lives in `memory`, which must
// stay untouched, like `model`, while the group is used.
// @return TM_OK, TM_NULL_PARAMETER, TM_MISALIGNED, TM_WORKSPACE_TOO_SMALL or
//         TM_INVALID_ARGUMENT (members or `shared` out of range; for a shared source, a
//         height that is NaN or outside 1 to 1e6 pixels).
//
// Pointers: `model` live for the group's life; `memory` writable for `memory_size` bytes;
// `group_out` writable.
tm_status tm_stream_group_init(const struct tm_model *model,
                               size_t members,
                               uint32_t shared,
                               double source_height,
                               void *memory,
                               size_t memory_size,
                               struct tm_stream_group **group_out);
#endif

#if defined(TM_EXPERIMENTAL)
// tm_stream_group_join() :
// Puts a member in free slot `slot`: a stream onto `target` (tm_target_new(); it need not
// outlive the call) with the fixed view code `view` (`view_len` = view channels), as
// tm_stream_init() (`joints3d` 1: as tm_stream_init_joints3d()). Independent members
// join between any two pushes and start their clip at their next push; a shared source's
// members join before its first push (TM_INVALID_ARGUMENT after), and its
// `source_height` is the group's (`options->source_height` is not read).
// @return TM_OK, TM_NULL_PARAMETER, TM_INVALID_SHAPE, TM_NON_FINITE or TM_INVALID_ARGUMENT
//         (no such slot, a slot in use, `joints3d` not 0 or 1, too late for a shared source).
//
// Pointers: `group` from tm_stream_group_init(); `target` live; `view` readable for
// `view_len` floats; `options` NULL (defaults) or a tm_stream_options.
tm_status tm_stream_group_join(struct tm_stream_group *group,
                               size_t slot,
                               const struct tm_target *target,
                               const float *view,
                               size_t view_len,
                               const struct tm_stream_options *options,
                               uint32_t joints3d);
#endif

#if defined(TM_EXPERIMENTAL)
// tm_stream_group_leave() :
// Frees slot `slot` (its member's frames not yet returned are dropped).
// @return TM_OK, TM_NULL_PARAMETER or TM_INVALID_ARGUMENT (no member there).
//
// Pointers: `group` from tm_stream_group_init().
tm_status tm_stream_group_leave(struct tm_stream_group *group, size_t slot);
#endif

#if defined(TM_EXPERIMENTAL)
// tm_stream_group_push() :
// Pushes one frame to every member: `frames` holds 30 floats per slot, slot after slot
// (`frames_len` = 30 x members; free, flushed or failed slots' floats are not read), or
// for a shared source the one frame (`frames_len` = 30). Member `m`'s final frames go to
// `out + m * out_stride` (at most `out_stride` floats; room for tm_stream_latency() + 1
// frames is always enough; `out_len` at least members x `out_stride`) and their count to
// `counts[m]` (`counts_len` = members; 0 for free slots). Each member's frames are
// bit-identical to its own tm_stream_push() of the same frames.
// @return TM_OK, TM_NULL_PARAMETER, TM_INVALID_SHAPE (a length), TM_BUFFER_TOO_SMALL (some
//         member's frames do not fit its `out_stride`; nothing taken: push again with more
//         room), TM_NON_FINITE (a NaN/Inf frame: nothing taken; or after the push, a
//         member whose outputs left float's range: that member failed, see
//         tm_stream_group_failed(), the others' frames are written) or TM_INVALID_ARGUMENT
//         (a flushed shared source).
//
// Pointers: `group` from tm_stream_group_init(), one thread at a time; `frames` readable,
// `out` and `counts` writable for their lengths.
tm_status tm_stream_group_push(struct tm_stream_group *group,
                               const float *frames,
                               size_t frames_len,
                               float *out,
                               size_t out_len,
                               size_t out_stride,
                               size_t *counts,
                               size_t counts_len);
#endif

#if defined(TM_EXPERIMENTAL)
// tm_stream_group_push_confidence() :
// tm_stream_group_push() of detector frames with per-joint confidences `conf`: 15 floats
// per slot, slot after slot (`conf_len` = 15 x members), or 15 for a shared source; each
// member's frame is filled as tm_stream_push_confidence() fills it.
// @return as tm_stream_group_push(), and TM_MISSING_JOINT when a member's limb joint is
//         missing before it was ever confident (nothing is taken), TM_NON_FINITE for a
//         NaN `min_conf` or a confident joint that is not finite.
//
// Pointers: as tm_stream_group_push(); `conf` readable for `conf_len` floats.
tm_status tm_stream_group_push_confidence(struct tm_stream_group *group,
                                          const float *frames,
                                          size_t frames_len,
                                          const float *conf,
                                          size_t conf_len,
                                          float min_conf,
                                          float *out,
                                          size_t out_len,
                                          size_t out_stride,
                                          size_t *counts,
                                          size_t counts_len);
#endif

#if defined(TM_EXPERIMENTAL)
// tm_stream_group_flush_member() :
// Ends independent member `slot`'s clip as tm_stream_flush(): its frames not yet returned
// into `out`, their count into `*frames_out`. It takes no more frames: leave the slot to
// reuse it.
// @return TM_OK, TM_NULL_PARAMETER, TM_BUFFER_TOO_SMALL, TM_SEQUENCE_TOO_SHORT (no frame
//         pushed), TM_NON_FINITE or TM_INVALID_ARGUMENT (no member, flushed, a shared group).
//
// Pointers: `group` from tm_stream_group_init(); `out` writable for `out_len` floats;
// `frames_out` writable.
tm_status tm_stream_group_flush_member(struct tm_stream_group *group,
                                       size_t slot,
                                       float *out,
                                       size_t out_len,
                                       size_t *frames_out);
#endif

#if defined(TM_EXPERIMENTAL)
// tm_stream_group_flush() :
// Ends a shared source's clip: every member's frames not yet returned, laid out as
// tm_stream_group_push() writes them. The group takes no more frames.
// @return as tm_stream_group_push() (TM_SEQUENCE_TOO_SHORT: no frame pushed;
//         TM_INVALID_ARGUMENT: an independent group, or flushed already).
//
// Pointers: as tm_stream_group_push().
tm_status tm_stream_group_flush(struct tm_stream_group *group,
                                float *out,
                                size_t out_len,
                                size_t out_stride,
                                size_t *counts,
                                size_t counts_len);
#endif

#if defined(TM_EXPERIMENTAL)
// tm_stream_group_provisional_member() :
// Low-latency preview of independent member `slot`, as tm_stream_provisional(): its
// frames not yet final up to `lag` behind its input into `out`, their count into
// `*frames_out`. Changes nothing in the group.
// @return TM_OK, TM_NULL_PARAMETER, TM_BUFFER_TOO_SMALL, TM_NON_FINITE or
//         TM_INVALID_ARGUMENT (no member, flushed, a shared group).
//
// Pointers: as tm_stream_group_flush_member().
tm_status tm_stream_group_provisional_member(struct tm_stream_group *group,
                                             size_t slot,
                                             size_t lag,
                                             float *out,
                                             size_t out_len,
                                             size_t *frames_out);
#endif

#if defined(TM_EXPERIMENTAL)
// tm_stream_group_provisional() :
// Low-latency preview of a shared source's members: each member's frames not yet final up
// to `lag` behind the input, laid out as tm_stream_group_push() writes them. Changes
// nothing in the group.
// @return as tm_stream_group_flush() (no TM_SEQUENCE_TOO_SHORT: before any push, no frame).
//
// Pointers: as tm_stream_group_push().
tm_status tm_stream_group_provisional(struct tm_stream_group *group,
                                      size_t lag,
                                      float *out,
                                      size_t out_len,
                                      size_t out_stride,
                                      size_t *counts,
                                      size_t counts_len);
#endif

#if defined(TM_EXPERIMENTAL)
// tm_stream_group_failed() :
// `*failed_out` = 1 if member `slot`'s outputs left float's range (it takes no more
// frames: leave the slot), else 0 (a free slot included).
// @return TM_OK, TM_NULL_PARAMETER or TM_INVALID_ARGUMENT (no such slot).
//
// Pointers: `group` from tm_stream_group_init(); `failed_out` writable.
tm_status tm_stream_group_failed(struct tm_stream_group *group, size_t slot, uint32_t *failed_out);
#endif

// ======================================================================================
// Model (heap or caller memory), encoded targets, and the exact size of every workspace
// ======================================================================================
//
// tm_model_new() :
// Loads a model from the bytes of a `.safetensors` weight file (official state-dict names
// plus `meanpose`/`stdpose`; F32, F16, BF16 or F64). The weights are copied and repacked
// (F16/BF16 weights stay 16-bit, exactly, and are widened in registers, except on CPUs
// that widen them slowly, AMD's AVX-512, where they are widened once here: the same
// values, so the same results; F64 becomes f32), so `bytes` may be freed as soon as this
// returns. The file's rules: the safetensors layout exactly (no holes, overlaps or
// trailing bytes: TM_INVALID_FILE); every weight and bias of the architecture its
// metadata describes (TM_MISSING_TENSOR), of its shape and finite (TM_BAD_TENSOR);
// `meanpose` and `stdpose` `(15, 3)`, or `(15, 2)` (columns x, y; x is repeated for the
// depth), finite, every deviation positive (TM_BAD_TENSOR). Metadata keys it does not
// know are ignored.
// @param message     NULL, or a buffer of `message_len` bytes that receives a
//                    NUL-terminated explanation on failure (names the tensor at fault).
// @param model_out   receives the new model on success; untouched on failure.
// @return TM_OK, TM_NULL_PARAMETER, TM_INVALID_FILE, TM_MISSING_TENSOR, TM_BAD_TENSOR,
//         TM_BAD_METADATA or TM_ALLOCATION_FAILED.
// Free with tm_model_free(). Allocates twice (the handle and its weight storage, each
// checked: TM_ALLOCATION_FAILED, never an abort); besides tm_target_new(), no other call of
// this library allocates. To allocate nothing, see tm_model_init_static().
//
// Pointers: `bytes` must point to `len` readable bytes; `message` to `message_len` writable bytes.
tm_status tm_model_new(const uint8_t *bytes,
                       size_t len,
                       char *message,
                       size_t message_len,
                       struct tm_model **model_out);

// tm_model_storage_size() :
// Bytes of caller memory tm_model_init_static() needs for this weight file on this CPU
// (the handle and the weights, repacked as tm_model_new() says). The memory must start at
// a multiple of TM_MODEL_ALIGN; the size itself need not be one.
// @return TM_OK, TM_NULL_PARAMETER, or the status tm_model_new() gives a file it refuses
//         (its layout and its values are checked: finite weights and statistics, positive
//         deviations).
//
// Pointers: `bytes` must point to `len` readable bytes; `size_out` writable.
tm_status tm_model_storage_size(const uint8_t *bytes, size_t len, size_t *size_out);

// tm_model_init_static() :
// tm_model_new() in caller memory (zstd's initStatic): the model is built inside `memory`
// (`memory_size` >= tm_model_storage_size() bytes, aligned to TM_MODEL_ALIGN) and nothing
// is allocated, for engines with their own allocator and console builds. The model lives
// as long as `memory` does: keep it alive and unchanged, and stop using the model before
// reusing it. tm_model_free() on such a model frees nothing (it may be called or not).
// @param model_out receives the model (it points into `memory`); untouched on failure.
// @return TM_OK, TM_NULL_PARAMETER, TM_MISALIGNED, TM_BUFFER_TOO_SMALL or the statuses of
//         tm_model_new().
//
// Pointers: `bytes` readable for `len` bytes; `memory` writable for `memory_size` bytes and not
// used otherwise while the model is in use; `message` as in tm_model_new().
tm_status tm_model_init_static(const uint8_t *bytes,
                               size_t len,
                               void *memory,
                               size_t memory_size,
                               char *message,
                               size_t message_len,
                               struct tm_model **model_out);

// tm_model_free() :
// Frees a model from tm_model_new(). NULL is accepted and ignored. No call may be using the
// model (from any thread) when it is freed; targets made with it stay valid memory but
// must not be used with another model.
//
// Pointers: `model` must be NULL or a model from tm_model_new() not yet freed.
void tm_model_free(struct tm_model *model);

// tm_model_get_info() :
// Writes the model's code sizes and length limits into `*info`.
// @return TM_OK or TM_NULL_PARAMETER.
//
// Pointers: `model` must be a live model; `info` writable.
tm_status tm_model_get_info(const struct tm_model *model, struct tm_model_info *info);

// tm_model_isa() :
// Writes the name of the kernels the model runs into `*name`: `"avx512"`, `"avx2"` (AVX2 +
// FMA + F16C) or `"generic"` (portable scalar code, 7x to 30x slower than the SIMD kernels).
// Chosen once at load, from the CPU's features (CPUID and the OS's XSAVE state), the same
// choice the Rust crate makes. The string is static: never free it.
// @return TM_OK or TM_NULL_PARAMETER.
//
// Pointers: `model` must be a live model; `name` writable.
tm_status tm_model_isa(const struct tm_model *model, const char **name);

// tm_code_len() :
// Length `L` of the code sequence that encoder `part` (TM_PART_*) gives for `frames`
// input frames (motion: the code's time length; body/view: the per-window sequence).
// @return TM_OK, TM_NULL_PARAMETER, TM_INVALID_ARGUMENT or TM_SEQUENCE_TOO_SHORT.
//
// Pointers: `model` must be a live model; `len_out` writable.
tm_status tm_code_len(const struct tm_model *model, uint32_t part, size_t frames, size_t *len_out);

// tm_motion_frames() :
// The smallest length >= `frames` that the motion encoder and decoder map onto itself
// (learning-space tm_retarget()/tm_cross3d() need such a length; the pixel calls pad to it
// themselves); for 0 frames, the shortest (`tm_model_info.motion_min_frames`).
// @return TM_OK, TM_NULL_PARAMETER, or TM_INVALID_LENGTH (`frames` above 2^24).
//
// Pointers: `model` must be a live model; `frames_out` writable.
tm_status tm_motion_frames(const struct tm_model *model, size_t frames, size_t *frames_out);

// tm_decoded_frames() :
// Frames tm_decode() writes for a motion code of `code_len` steps: `code_len` times the
// decoder's upsampling (8 for the official model, 4 for the small test fixtures).
// @return TM_OK, TM_NULL_PARAMETER, TM_SEQUENCE_TOO_SHORT (a code too short for the
//         decoder) or TM_INVALID_LENGTH.
//
// Pointers: `model` must be a live model; `frames_out` writable.
tm_status tm_decoded_frames(const struct tm_model *model, size_t code_len, size_t *frames_out);

// tm_encode_workspace_size() :
// Bytes of workspace tm_encode_motion() / tm_encode_pooled() need for
// sequences of `frames` (any batch: items run one after another).
// @return TM_OK, TM_NULL_PARAMETER, TM_SEQUENCE_TOO_SHORT or TM_INVALID_LENGTH (a length
//         this model cannot take), TM_INVALID_ARGUMENT (an unknown enum value, overflow).
//
// Pointers: `model` must be a live model; `bytes_out` writable.
tm_status tm_encode_workspace_size(const struct tm_model *model,
                                   uint32_t part,
                                   size_t frames,
                                   size_t *bytes_out);

// tm_decode_workspace_size() :
// Bytes of workspace tm_decode() needs for a motion code of length `code_len`.
// @return TM_OK, TM_NULL_PARAMETER, TM_SEQUENCE_TOO_SHORT or TM_INVALID_LENGTH (a length
//         this model cannot take), TM_INVALID_ARGUMENT (an unknown enum value, overflow).
//
// Pointers: `model` must be a live model; `bytes_out` writable.
tm_status tm_decode_workspace_size(const struct tm_model *model,
                                   size_t code_len,
                                   size_t *bytes_out);

// tm_cross_workspace_size() :
// Bytes of workspace tm_cross3d() needs (motion from `frames_a`, body from `frames_b`, view
// from `frames_c` frames); tm_reconstruct3d() uses it with all three equal.
// @return TM_OK, TM_NULL_PARAMETER, TM_SEQUENCE_TOO_SHORT or TM_INVALID_LENGTH (a length
//         this model cannot take), TM_INVALID_ARGUMENT (an unknown enum value, overflow).
//
// Pointers: `model` must be a live model; `bytes_out` writable.
tm_status tm_cross_workspace_size(const struct tm_model *model,
                                  size_t frames_a,
                                  size_t frames_b,
                                  size_t frames_c,
                                  size_t *bytes_out);

// tm_retarget_workspace_size() :
// Bytes of workspace tm_retarget() needs for a source of `frames_src` and a target of
// `frames_tgt` frames.
// @return TM_OK, TM_NULL_PARAMETER, TM_SEQUENCE_TOO_SHORT or TM_INVALID_LENGTH (a length
//         this model cannot take), TM_INVALID_ARGUMENT (an unknown enum value, overflow).
//
// Pointers: `model` must be a live model; `bytes_out` writable.
tm_status tm_retarget_workspace_size(const struct tm_model *model,
                                     size_t frames_src,
                                     size_t frames_tgt,
                                     size_t *bytes_out);

#if defined(TM_EXPERIMENTAL)
// tm_retarget_grouped_workspace_size() :
// Bytes of workspace tm_retarget_grouped() needs with groups of `group` items (grows with
// `group`).
// @return TM_OK, TM_NULL_PARAMETER, TM_SEQUENCE_TOO_SHORT or TM_INVALID_LENGTH (a length
//         this model cannot take, or a `group` so large that the size overflows).
//
// Pointers: `model` must be a live model; `bytes_out` writable.
tm_status tm_retarget_grouped_workspace_size(const struct tm_model *model,
                                             size_t frames_src,
                                             size_t frames_tgt,
                                             size_t group,
                                             size_t *bytes_out);
#endif

// tm_pipeline_workspace_size() :
// Bytes of workspace tm_retarget_pixels() needs. `options` may be NULL (defaults).
// @return TM_OK, TM_NULL_PARAMETER, TM_SEQUENCE_TOO_SHORT or TM_INVALID_LENGTH (a length
//         this model cannot take), TM_INVALID_ARGUMENT (an unknown enum value, overflow).
//
// Pointers: `model` must be a live model; `options` NULL or readable; `bytes_out` writable.
tm_status tm_pipeline_workspace_size(const struct tm_model *model,
                                     size_t frames_src,
                                     size_t frames_tgt,
                                     const struct tm_options *options,
                                     size_t *bytes_out);

// tm_pipeline_output_frames() :
// Frames tm_retarget_pixels() writes: `frames_src`, or the official cut
// `8*(min(Ts, Tt, 120)/8)` with `official_length`. The output holds `15*2*frames` floats.
// @return TM_OK, TM_NULL_PARAMETER, TM_SEQUENCE_TOO_SHORT or TM_INVALID_LENGTH (a length
//         this model cannot take), TM_INVALID_ARGUMENT (an unknown enum value, overflow).
//
// Pointers: `model` must be a live model; `options` NULL or readable; `frames_out` writable.
tm_status tm_pipeline_output_frames(const struct tm_model *model,
                                    size_t frames_src,
                                    size_t frames_tgt,
                                    const struct tm_options *options,
                                    size_t *frames_out);

// tm_joints3d_workspace_size() :
// Bytes of workspace tm_retarget_joints3d() needs. `options` may be NULL (defaults).
// @return as tm_pipeline_workspace_size().
//
// Pointers: `model` must be a live model; `options` NULL or readable; `bytes_out` writable.
tm_status tm_joints3d_workspace_size(const struct tm_model *model,
                                     size_t frames_src,
                                     size_t frames_tgt,
                                     const struct tm_options *options,
                                     size_t *bytes_out);

// tm_target_workspace_size() :
// Bytes of workspace tm_target_new() needs for a target of `frames` frames.
// @return TM_OK, TM_NULL_PARAMETER, TM_SEQUENCE_TOO_SHORT or TM_INVALID_LENGTH (a length
//         this model cannot take), TM_INVALID_ARGUMENT (an unknown enum value, overflow).
//
// Pointers: `model` must be a live model; `bytes_out` writable.
tm_status tm_target_workspace_size(const struct tm_model *model, size_t frames, size_t *bytes_out);

// tm_source_workspace_size() :
// Bytes of workspace tm_target_retarget() needs for a source of `frames` frames.
// @return TM_OK, TM_NULL_PARAMETER, TM_SEQUENCE_TOO_SHORT or TM_INVALID_LENGTH (a length
//         this model cannot take), TM_INVALID_ARGUMENT (an unknown enum value, overflow).
//
// Pointers: `model` must be a live model; `options` NULL or readable; `bytes_out` writable.
tm_status tm_source_workspace_size(const struct tm_model *model,
                                   size_t frames,
                                   const struct tm_options *options,
                                   size_t *bytes_out);

// tm_source_joints3d_workspace_size() :
// Bytes of workspace tm_target_retarget_joints3d() needs for a source of `frames` frames.
// @return as tm_source_workspace_size().
//
// Pointers: `model` must be a live model; `options` NULL or readable; `bytes_out` writable.
tm_status tm_source_joints3d_workspace_size(const struct tm_model *model,
                                            size_t frames,
                                            const struct tm_options *options,
                                            size_t *bytes_out);

// tm_target_new() :
// Encodes a target performer once, for any number of tm_target_retarget() calls (the
// common case in an engine: one character, many motions). `target` is `(15, 2, frames)`
// pixels from a frame `height` pixels high; its body code is pooled over the whole clip.
// @param workspace   tm_target_workspace_size() bytes, 4-byte aligned.
// @param target_out  receives the new target on success.
// @return TM_OK or an error status. Allocates twice (the handle and its body code, each
// checked); free with tm_target_free().
//
// Pointers: `model` live; `target` readable for `30*frames` floats; `workspace` writable for
// `workspace_size` bytes; `target_out` writable.
tm_status tm_target_new(const struct tm_model *model,
                        const float *target,
                        size_t frames,
                        double height,
                        void *workspace,
                        size_t workspace_size,
                        struct tm_target **target_out);

// tm_target_free() :
// Frees a target from tm_target_new(). NULL is accepted and ignored.
//
// Pointers: `target` must be NULL or a live target, freed once, not in use by another thread.
void tm_target_free(struct tm_target *target);

// tm_target_body_code() :
// Copies the target's pooled body code (`tm_model_info.body_channels` floats) into `out`,
// for the learning-space tm_decode().
// @return TM_OK, TM_NULL_PARAMETER or TM_BUFFER_TOO_SMALL.
//
// Pointers: `target` live; `out` writable for `out_len` floats.
tm_status tm_target_body_code(const struct tm_target *target, float *out, size_t out_len);

// ======================================================================================
// Runs: the network in its learning space (batched), pixels to pixels, onto an encoded target
// ======================================================================================
//
// tm_encode_motion() :
// Motion codes `(batch, Cm, L)` (L from tm_code_len(TM_PART_MOTION)) of learning-space
// sequences `x` `(batch, 30, frames)`.
// @param workspace tm_encode_workspace_size(TM_PART_MOTION) bytes, 4-byte aligned.
// @return TM_OK or an error status (then `out` is unspecified; nothing past `out_len` or
//         `workspace_size` is ever touched). The same holds for every run below.
//
// Pointers: `model` live; `x` readable as shaped; `out` writable for `out_len` floats; `workspace`
// writable for `workspace_size` bytes and not shared with another running call.
tm_status tm_encode_motion(const struct tm_model *model,
                           const float *x,
                           size_t batch,
                           size_t frames,
                           float *out,
                           size_t out_len,
                           void *workspace,
                           size_t workspace_size);

// tm_encode_pooled() :
// Body (`part` = TM_PART_BODY) or view (TM_PART_VIEW) codes of `x` `(batch, 30, frames)`:
// the pooled code `(batch, C)` into `code` and the per-window sequence `(batch, C, L)` into
// `seq` (both required; `seq` doubles as scratch).
// @param workspace tm_encode_workspace_size(part) bytes.
// @return TM_OK, TM_NULL_PARAMETER, TM_INVALID_SHAPE or TM_BUFFER_TOO_SMALL (buffer lengths),
//         TM_WORKSPACE_TOO_SMALL, TM_MISALIGNED, TM_NON_FINITE (NaN/Inf input),
//         TM_SEQUENCE_TOO_SHORT, TM_INVALID_LENGTH or TM_INVALID_ARGUMENT.
//
// Pointers: As tm_encode_motion(); `code`/`seq` writable for `code_len`/`seq_len` floats.
tm_status tm_encode_pooled(const struct tm_model *model,
                           uint32_t part,
                           const float *x,
                           size_t batch,
                           size_t frames,
                           float *code,
                           size_t code_len,
                           float *seq,
                           size_t seq_len,
                           void *workspace,
                           size_t workspace_size);

// tm_decode() :
// Decodes `motion` `(batch, Cm, code_len)`, `body` `(batch, Cb)` and `view` `(batch, Cv)`
// into `(batch, 45, frames)` (frames: tm_decoded_frames(), `code_len * 8` for the
// official model); body and view are repeated along time.
// @param workspace tm_decode_workspace_size(code_len) bytes.
// @return TM_OK, TM_NULL_PARAMETER, TM_INVALID_SHAPE or TM_BUFFER_TOO_SMALL (buffer lengths),
//         TM_WORKSPACE_TOO_SMALL, TM_MISALIGNED, TM_NON_FINITE (NaN/Inf input),
//         TM_SEQUENCE_TOO_SHORT, TM_INVALID_LENGTH or TM_INVALID_ARGUMENT.
//
// Pointers: As tm_encode_motion(); the three codes readable as shaped.
tm_status tm_decode(const struct tm_model *model,
                    const float *motion,
                    const float *body,
                    const float *view,
                    size_t batch,
                    size_t code_len,
                    float *out,
                    size_t out_len,
                    void *workspace,
                    size_t workspace_size);

// tm_cross3d() :
// `decode(motion(a), body(b), view(c))`: `(batch, 45, frames_a)` from three learning-space
// batches `(batch, 30, frames_*)`. `frames_a` must be a motion length (tm_motion_frames()).
// @param workspace tm_cross_workspace_size(frames_a, frames_b, frames_c) bytes.
// @return TM_OK, TM_NULL_PARAMETER, TM_INVALID_SHAPE or TM_BUFFER_TOO_SMALL (buffer lengths),
//         TM_WORKSPACE_TOO_SMALL, TM_MISALIGNED, TM_NON_FINITE (NaN/Inf input),
//         TM_SEQUENCE_TOO_SHORT, TM_INVALID_LENGTH or TM_INVALID_ARGUMENT.
//
// Pointers: As tm_encode_motion(); `a`, `b`, `c` readable as shaped.
tm_status tm_cross3d(const struct tm_model *model,
                     const float *a,
                     const float *b,
                     const float *c,
                     size_t batch,
                     size_t frames_a,
                     size_t frames_b,
                     size_t frames_c,
                     float *out,
                     size_t out_len,
                     void *workspace,
                     size_t workspace_size);

// tm_reconstruct3d() :
// `cross3d(x, x, x)`: the network's 3D reading of `x`, `(batch, 45, frames)`.
// @param workspace tm_cross_workspace_size(frames, frames, frames) bytes.
// @return TM_OK, TM_NULL_PARAMETER, TM_INVALID_SHAPE or TM_BUFFER_TOO_SMALL (buffer lengths),
//         TM_WORKSPACE_TOO_SMALL, TM_MISALIGNED, TM_NON_FINITE (NaN/Inf input),
//         TM_SEQUENCE_TOO_SHORT, TM_INVALID_LENGTH or TM_INVALID_ARGUMENT.
//
// Pointers: As tm_encode_motion().
tm_status tm_reconstruct3d(const struct tm_model *model,
                           const float *x,
                           size_t batch,
                           size_t frames,
                           float *out,
                           size_t out_len,
                           void *workspace,
                           size_t workspace_size);

// tm_retarget() :
// The official retarget `cross2d(src, tgt, src)` in the learning space: motion and view
// from `src` `(batch, 30, frames_src)`, body from `tgt` `(batch, 30, frames_tgt)`, depth
// dropped: `(batch, 30, frames_src)`. `frames_src` must be a motion length
// (tm_motion_frames()) the view encoder can read too (at least `view_min_frames`: 24 is
// the official model's shortest), `frames_tgt` at least `body_min_frames`.
// @param workspace tm_retarget_workspace_size(frames_src, frames_tgt) bytes.
// @return TM_OK, TM_NULL_PARAMETER, TM_INVALID_SHAPE or TM_BUFFER_TOO_SMALL (buffer lengths),
//         TM_WORKSPACE_TOO_SMALL, TM_MISALIGNED, TM_NON_FINITE (NaN/Inf input),
//         TM_SEQUENCE_TOO_SHORT, TM_INVALID_LENGTH or TM_INVALID_ARGUMENT.
//
// Pointers: As tm_encode_motion().
tm_status tm_retarget(const struct tm_model *model,
                      const float *src,
                      const float *tgt,
                      size_t batch,
                      size_t frames_src,
                      size_t frames_tgt,
                      float *out,
                      size_t out_len,
                      void *workspace,
                      size_t workspace_size);

#if defined(TM_EXPERIMENTAL)
// tm_retarget_grouped() :
// tm_retarget() running `group` items through each layer together, so a batch streams each
// weight once per group instead of once per item (faster for batches; the workspace grows
// with `group`). Bit-identical to tm_retarget().
// @param workspace tm_retarget_grouped_workspace_size(frames_src, frames_tgt, group) bytes.
// @return TM_OK, TM_NULL_PARAMETER, TM_INVALID_SHAPE or TM_BUFFER_TOO_SMALL (buffer lengths),
//         TM_WORKSPACE_TOO_SMALL, TM_MISALIGNED, TM_NON_FINITE (NaN/Inf input),
//         TM_SEQUENCE_TOO_SHORT, TM_INVALID_LENGTH or TM_INVALID_ARGUMENT.
//
// Pointers: As tm_retarget().
tm_status tm_retarget_grouped(const struct tm_model *model,
                              const float *src,
                              const float *tgt,
                              size_t batch,
                              size_t frames_src,
                              size_t frames_tgt,
                              size_t group,
                              float *out,
                              size_t out_len,
                              void *workspace,
                              size_t workspace_size);
#endif

// tm_retarget_pixels() :
// Pixels to pixels, as the official `infer_pair.py` (generalised): `src` `(15, 2, frames_src)`
// and `tgt` `(15, 2, frames_tgt)` raw joints -> `(15, 2, frames)` in `options->units`, seen
// from `options->angles` if `use_angles`. Any lengths >= 1 (8 with `official_length`; short or odd clips are mirrored
// to a valid length and cropped back; see README). `options` may be NULL (defaults).
// @param workspace   tm_pipeline_workspace_size() bytes.
// @param frames_out  NULL, or receives the frames written (tm_pipeline_output_frames()).
// @return TM_OK, TM_NULL_PARAMETER, TM_INVALID_SHAPE or TM_BUFFER_TOO_SMALL (buffer lengths),
//         TM_WORKSPACE_TOO_SMALL, TM_MISALIGNED, TM_NON_FINITE (NaN/Inf input),
//         TM_SEQUENCE_TOO_SHORT, TM_INVALID_LENGTH or TM_INVALID_ARGUMENT.
//
// Pointers: `src`/`tgt` readable for `30*frames_*` floats; others as tm_encode_motion().
tm_status tm_retarget_pixels(const struct tm_model *model,
                             const float *src,
                             size_t frames_src,
                             const float *tgt,
                             size_t frames_tgt,
                             const struct tm_options *options,
                             float *out,
                             size_t out_len,
                             void *workspace,
                             size_t workspace_size,
                             size_t *frames_out);

// tm_retarget_joints3d() :
// tm_retarget_pixels() returning the decoder's 3D joints `(15, 3, frames)` instead of their
// projection, for a 3D character: right-handed, y up (x is the image's x, y the negated
// image y, z towards the camera), in `options->units`; the hip's x and y tracks are
// tm_retarget_pixels()'s (y negated). `options->use_angles` must be 0 (TM_INVALID_ARGUMENT:
// turn the joints instead). tm_joints3d_to_metres() rescales to metres.
// @param workspace   tm_joints3d_workspace_size() bytes.
// @param frames_out  NULL, or receives the frames written (tm_pipeline_output_frames()).
// @return as tm_retarget_pixels().
//
// Pointers: `out` writable for `out_len` floats (at least `45*frames`); others as
// tm_retarget_pixels().
tm_status tm_retarget_joints3d(const struct tm_model *model,
                               const float *src,
                               size_t frames_src,
                               const float *tgt,
                               size_t frames_tgt,
                               const struct tm_options *options,
                               float *out,
                               size_t out_len,
                               void *workspace,
                               size_t workspace_size,
                               size_t *frames_out);

// tm_track_workspace_size() :
// Bytes of workspace tm_retarget_tracks() needs: tm_pipeline_workspace_size() plus room
// for the cleaned copies of both tracks.
// @return as tm_pipeline_workspace_size().
//
// Pointers: `model` live; `options` NULL or readable; `bytes_out` writable.
tm_status tm_track_workspace_size(const struct tm_model *model,
                                  size_t frames_src,
                                  size_t frames_tgt,
                                  const struct tm_options *options,
                                  size_t *bytes_out);

// tm_retarget_tracks() :
// tm_retarget_pixels() for pose-detector tracks with per-joint confidences: `src_conf`
// `(15, frames_src)` and `tgt_conf` `(15, frames_tgt)` (either may be NULL: all
// confident). Joints below `min_confidence` are filled in time (tm_fill_missing(), `fill`
// TM_FILL_LINEAR or TM_FILL_NEAREST), with `| TM_FILL_DESPIKE` outliers are then removed
// (tm_despike() at its default threshold), and, if `sigma > 0`, both tracks are smoothed
// (tm_smooth(), frames), in the workspace; the caller's arrays are not changed.
// @param workspace tm_track_workspace_size() bytes.
// @return those of tm_retarget_pixels(), tm_fill_missing(), tm_despike() and tm_smooth().
//
// Pointers: as tm_retarget_pixels(); `src_conf`/`tgt_conf` NULL or readable for
// `15*frames_*` floats.
tm_status tm_retarget_tracks(const struct tm_model *model,
                             const float *src,
                             const float *src_conf,
                             size_t frames_src,
                             const float *tgt,
                             const float *tgt_conf,
                             size_t frames_tgt,
                             float min_confidence,
                             uint32_t fill,
                             double sigma,
                             const struct tm_options *options,
                             float *out,
                             size_t out_len,
                             void *workspace,
                             size_t workspace_size,
                             size_t *frames_out);

#if defined(TM_EXPERIMENTAL)
// tm_target_retarget_many() :
// tm_target_retarget() of one source onto `count` targets (`targets[i]` from
// tm_target_new() with this model), their `(15, 2, frames_src)` results one after another
// in `out` (`count * 30 * frames_src` floats), each bit-identical to its own
// tm_target_retarget(). With a plain or fast reading the source is encoded once (per 64
// targets) and only the decoder runs per target; other readings run each in turn.
// @param workspace tm_source_workspace_size(frames_src, options) bytes, whatever `count`.
// @return as tm_target_retarget(), and TM_INVALID_ARGUMENT for `count` 0.
//
// Pointers: `targets` readable for `count` pointers, each a live target of this model;
// others as tm_target_retarget().
tm_status tm_target_retarget_many(const struct tm_model *model,
                                  const struct tm_target *const *targets,
                                  size_t count,
                                  const float *src,
                                  size_t frames_src,
                                  const struct tm_options *options,
                                  float *out,
                                  size_t out_len,
                                  void *workspace,
                                  size_t workspace_size,
                                  size_t *frames_out);
#endif

// tm_target_retarget() :
// tm_retarget_pixels() onto a target encoded once by tm_target_new(): `src`
// `(15, 2, frames_src)` -> `(15, 2, frames_src)`. Gives the same numbers as
// tm_retarget_pixels() with that target. `options->official_length` is refused
// (TM_INVALID_ARGUMENT: the cut needs the target clip).
// @param workspace tm_source_workspace_size(frames_src, options) bytes.
// @return TM_OK, TM_NULL_PARAMETER, TM_INVALID_SHAPE or TM_BUFFER_TOO_SMALL (buffer lengths),
//         TM_WORKSPACE_TOO_SMALL, TM_MISALIGNED, TM_NON_FINITE (NaN/Inf input),
//         TM_SEQUENCE_TOO_SHORT, TM_INVALID_LENGTH or TM_INVALID_ARGUMENT.
//
// Pointers: `target` a live target of this model; others as tm_retarget_pixels().
tm_status tm_target_retarget(const struct tm_model *model,
                             const struct tm_target *target,
                             const float *src,
                             size_t frames_src,
                             const struct tm_options *options,
                             float *out,
                             size_t out_len,
                             void *workspace,
                             size_t workspace_size,
                             size_t *frames_out);

// tm_target_retarget_view() :
// tm_target_retarget() with a given view code (`view_len` = tm_model_info.view_channels
// floats) instead of the source's own: to hold a view fixed, or to interpolate views
// (tm_interpolate_codes()). With the code tm_source_view_code() gives for `src`, the
// result is tm_target_retarget()'s.
// @param workspace tm_source_workspace_size(frames_src, options) bytes.
// @return as tm_target_retarget().
//
// Pointers: `view` readable for `view_len` floats; others as tm_target_retarget().
tm_status tm_target_retarget_view(const struct tm_model *model,
                                  const struct tm_target *target,
                                  const float *view,
                                  size_t view_len,
                                  const float *src,
                                  size_t frames_src,
                                  const struct tm_options *options,
                                  float *out,
                                  size_t out_len,
                                  void *workspace,
                                  size_t workspace_size,
                                  size_t *frames_out);

// tm_target_retarget_joints3d() :
// tm_target_retarget() returning 3D joints `(15, 3, frames_src)` as tm_retarget_joints3d()
// does (the same numbers as tm_retarget_joints3d() with that target).
// @param workspace tm_source_joints3d_workspace_size(frames_src, options) bytes.
// @return as tm_target_retarget().
//
// Pointers: `out` writable for `out_len` floats (at least `45*frames_src`); others as
// tm_target_retarget().
tm_status tm_target_retarget_joints3d(const struct tm_model *model,
                                      const struct tm_target *target,
                                      const float *src,
                                      size_t frames_src,
                                      const struct tm_options *options,
                                      float *out,
                                      size_t out_len,
                                      void *workspace,
                                      size_t workspace_size,
                                      size_t *frames_out);

// tm_joints3d_to_metres() :
// Rescales 3D joints `(15, 3, frames)` (tm_retarget_joints3d()) to metres for a person
// `stature_m` tall: the clip's mean length of the chain nose-neck-mid-hip-knee-ankle
// (the two legs' hip-knee-ankle lengths averaged) becomes 0.9 * stature_m. The origin moves to the first frame's mid-hip in x and z and to
// the lowest ankle of the clip in y (the floor). `out` may not alias `x`.
// @param scale_out  NULL, or receives the factor applied (metres per input unit).
// @return TM_OK, TM_NULL_PARAMETER, TM_MISALIGNED, TM_BUFFER_TOO_SMALL, TM_NON_FINITE,
//         TM_SEQUENCE_TOO_SHORT (0 frames) or TM_INVALID_ARGUMENT (stature not positive, a
//         body of no extent, or `frames` too large).
//
// Pointers: `x` readable for `45*frames` floats; `out` writable for `out_len` floats.
tm_status tm_joints3d_to_metres(const float *x,
                                size_t frames,
                                double stature_m,
                                float *out,
                                size_t out_len,
                                double *scale_out);

// tm_interpolate_codes() :
// `out = (1 - alpha) * a + alpha * b` over `len` floats: a point between two body codes
// (tm_target_body_code()) or two view codes, for the paper's latent-space interpolation.
// @return TM_OK, TM_NULL_PARAMETER, TM_MISALIGNED or TM_NON_FINITE.
//
// Pointers: `a`, `b` readable and `out` writable for `len` floats.
tm_status tm_interpolate_codes(const float *a, const float *b, size_t len, float alpha, float *out);

// ======================================================================================
// Learning space, geometry, the rule-based baselines, pose-detector tracks
// ======================================================================================
//
// tm_preprocess() :
// Raw `(15, 2, frames)` pixels from a frame `height` pixels high -> the 2D learning space
// `(30, frames)` (unit scale 512/height, neck and mid-hip recomputed, localised with the
// velocity row, normalised with the model's statistics).
// @param start_out NULL, or receives the frame-0 hip (scaled units) tm_postprocess() needs.
// @return TM_OK, TM_NULL_PARAMETER, TM_INVALID_SHAPE or TM_BUFFER_TOO_SMALL (buffer lengths),
//         TM_WORKSPACE_TOO_SMALL, TM_MISALIGNED, TM_NON_FINITE (NaN/Inf input),
//         TM_SEQUENCE_TOO_SHORT, TM_INVALID_LENGTH or TM_INVALID_ARGUMENT.
//
// Pointers: `raw` readable for `30*frames` floats; `out` writable for `out_len`; `start_out` NULL or
// writable for 2 doubles.
tm_status tm_preprocess(const struct tm_model *model,
                        const float *raw,
                        size_t frames,
                        double height,
                        float *out,
                        size_t out_len,
                        double *start_out);

// tm_postprocess() :
// Learning space `(15*dims, frames)` -> joints `(15, dims, frames)`: un-normalise, rebuild
// the hip track `start + cumulative velocity` (in double), re-insert the hip, divide by
// `divisor`. `dims` 2: a tm_retarget() output (with `start` from tm_preprocess() and
// divisor 1, this is the official `postprocess`; divisor 512/height gives pixels). `dims`
// 3: a decoder output; `start` NULL and divisor 1 give the official 3D world space.
// @param start NULL (zeros) or `dims` doubles.
// @return TM_OK, TM_NULL_PARAMETER, TM_INVALID_SHAPE or TM_BUFFER_TOO_SMALL (buffer lengths),
//         TM_WORKSPACE_TOO_SMALL, TM_MISALIGNED, TM_NON_FINITE (NaN/Inf input),
//         TM_SEQUENCE_TOO_SHORT, TM_INVALID_LENGTH or TM_INVALID_ARGUMENT.
//
// Pointers: `learn` readable for `15*dims*frames` floats; `out` writable for `out_len`.
tm_status tm_postprocess(const struct tm_model *model,
                         const float *learn,
                         uint32_t dims,
                         size_t frames,
                         const double *start,
                         double divisor,
                         float *out,
                         size_t out_len);

// tm_rotate_project() :
// A 3D joint sequence `(15, 3, frames)` (horizontal, depth, vertical) seen from `angles`
// (3 doubles, radians, relative to the body basis; `angles[1]` ignored, as the official
// `rotate_and_maybe_project_world`). `project` non-zero: `(15, 2, frames)`; zero: the
// rotated `(15, 3, frames)`. Needs no model.
// @return TM_OK, TM_NULL_PARAMETER, TM_INVALID_SHAPE or TM_BUFFER_TOO_SMALL (buffer lengths),
//         TM_MISALIGNED, TM_NON_FINITE (NaN/Inf input), TM_SEQUENCE_TOO_SHORT (0 frames) or
//         TM_INVALID_ARGUMENT.
//
// Pointers: `world` readable for `45*frames` floats; `angles` for 3 doubles; `out` writable.
tm_status tm_rotate_project(const float *world,
                            size_t frames,
                            const double *angles,
                            uint32_t project,
                            float *out,
                            size_t out_len);

// tm_scale_limbs() :
// Structural perturbation (official `scale_limbs`) of `x` `(15, dims, frames)`, dims 2 or 3:
// each limb scaled by `global * local[coef]` (8 coefficients: neck, shoulders, arms,
// forearms, spine, pelvis, thighs, shins), the joints below it moved along. Needs no model.
// @return TM_OK, TM_NULL_PARAMETER, TM_INVALID_SHAPE or TM_BUFFER_TOO_SMALL (buffer lengths),
//         TM_MISALIGNED, TM_NON_FINITE (NaN/Inf input), TM_SEQUENCE_TOO_SHORT (0 frames) or
//         TM_INVALID_ARGUMENT.
//
// Pointers: `x` readable for `15*dims*frames` floats; `local` for 8 doubles; `out` writable.
tm_status tm_scale_limbs(const float *x,
                         uint32_t dims,
                         size_t frames,
                         double global,
                         const double *local,
                         float *out,
                         size_t out_len);

// tm_limb_norm() :
// The paper's "limb normalisation" baseline (official `limb_norm`): each limb of `src`
// `(15, 2, frames_src)` scaled to the target's length (longest over frames, left/right
// paired by max; a source limb shorter than 1e-3 counts as 1e-3). Output `(15, 2, frames_src)`. Needs no model.
// @return TM_OK, TM_NULL_PARAMETER, TM_INVALID_SHAPE or TM_BUFFER_TOO_SMALL (buffer lengths),
//         TM_MISALIGNED, TM_NON_FINITE (NaN/Inf input), TM_SEQUENCE_TOO_SHORT (0 frames) or
//         TM_INVALID_ARGUMENT.
//
// Pointers: `src`/`tgt` readable as shaped; `out` writable for `out_len` floats.
tm_status tm_limb_norm(const float *src,
                       size_t frames_src,
                       const float *tgt,
                       size_t frames_tgt,
                       float *out,
                       size_t out_len);

// tm_global_norm() :
// The Everybody-Dance-Now global transform (official `global_norm`): `src`
// `(15, 2, frames_src)` scaled vertically by the ratio of the target's to the source's
// nose-to-ankle heights of the mean poses, its base point moved onto the target's. Output
// `(15, 2, frames_src)`. Needs no model.
// @return TM_OK, TM_NULL_PARAMETER, TM_INVALID_SHAPE or TM_BUFFER_TOO_SMALL (buffer lengths),
//         TM_MISALIGNED, TM_NON_FINITE (NaN/Inf input), TM_SEQUENCE_TOO_SHORT (0 frames) or
//         TM_INVALID_ARGUMENT.
//
// Pointers: `src`/`tgt` readable as shaped; `out` writable for `out_len` floats.
tm_status tm_global_norm(const float *src,
                         size_t frames_src,
                         const float *tgt,
                         size_t frames_tgt,
                         float *out,
                         size_t out_len);

// tm_median_filter() :
// Temporal median of every coordinate of `x` `(15, dims, frames)` over windows of
// `2*radius + 1` frames (shrunk at the ends), `radius <= 8`: removes outlier joints that
// last at most `radius` frames. Output has the input's shape. Needs no model.
// @return TM_OK, TM_NULL_PARAMETER, TM_INVALID_SHAPE or TM_BUFFER_TOO_SMALL (buffer lengths),
//         TM_MISALIGNED, TM_NON_FINITE (NaN/Inf input), TM_SEQUENCE_TOO_SHORT (0 frames) or
//         TM_INVALID_ARGUMENT.
//
// Pointers: `x` readable as shaped; `out` writable for `out_len` floats.
tm_status tm_median_filter(const float *x,
                           uint32_t dims,
                           size_t frames,
                           uint32_t radius,
                           float *out,
                           size_t out_len);

// tm_limb_norm_robust_workspace_size() :
// Bytes of workspace tm_limb_norm_robust() needs.
// @return TM_OK, TM_NULL_PARAMETER, TM_SEQUENCE_TOO_SHORT (0 frames, which the run refuses
//         too) or TM_INVALID_ARGUMENT (a size that overflows).
//
// Pointers: `bytes_out` writable.
tm_status tm_limb_norm_robust_workspace_size(size_t frames_src,
                                             size_t frames_tgt,
                                             size_t *bytes_out);

// tm_limb_norm_robust() :
// Limb normalisation made robust to pose-detector outliers: both sequences are
// median-filtered (tm_median_filter(), `radius`), limb lengths are the `quantile`-th over
// frames (in (0, 1]; 1 = the longest, as tm_limb_norm()) and the filtered source's limbs
// are scaled to the target's. `radius = 0, quantile = 1` is tm_limb_norm(). Output
// `(15, 2, frames_src)`. Needs no model.
// @param workspace tm_limb_norm_robust_workspace_size() bytes, 4-byte aligned.
// @return TM_OK, TM_NULL_PARAMETER, TM_INVALID_SHAPE or TM_BUFFER_TOO_SMALL (buffer lengths),
//         TM_MISALIGNED, TM_NON_FINITE (NaN/Inf input), TM_SEQUENCE_TOO_SHORT (0 frames) or
//         TM_INVALID_ARGUMENT.
//
// Pointers: `src`/`tgt` readable as shaped; `out` writable for `out_len` floats; `workspace`
// writable for `workspace_size` bytes.
tm_status tm_limb_norm_robust(const float *src,
                              size_t frames_src,
                              const float *tgt,
                              size_t frames_tgt,
                              uint32_t radius,
                              double quantile,
                              float *out,
                              size_t out_len,
                              void *workspace,
                              size_t workspace_size);

// tm_fill_missing() :
// Pose-detector tracks: joints of `x` `(15, 2, frames)` whose confidence in `conf`
// `(15, frames)` is below `min_confidence` (or NaN) are missing and are filled in place
// from the same joint's confident frames: TM_FILL_LINEAR in time between the nearest ones
// before and after, or TM_FILL_NEAREST; at the clip's ends the nearest is copied. Their
// coordinates may hold anything (0 or NaN); confident ones must be finite. Neck and
// mid-hip missing are taken as the midpoints of the shoulders and hips. Needs no model.
// @param filled_out NULL, or 15 counts: frames filled per joint.
// @return TM_OK, TM_MISSING_JOINT (a joint below the threshold in every frame),
//         TM_NON_FINITE, TM_SEQUENCE_TOO_SHORT, TM_NULL_PARAMETER or TM_INVALID_ARGUMENT.
//
// Pointers: `x` readable and writable for `30*frames` floats, `conf` readable for `15*frames`;
// `filled_out` NULL or writable for 15 `size_t`.
tm_status tm_fill_missing(float *x,
                          const float *conf,
                          size_t frames,
                          float min_confidence,
                          uint32_t mode,
                          size_t *filled_out);

// tm_smooth() :
// Temporal Gaussian smoothing of `x` `(15, dims, frames)` into `out` (same shape), σ in
// frames within 0 to 16 (the paper smooths detector tracks with σ = 2; 0 copies). The
// ends are continued by point reflection, so motion through them is not pulled back.
// Needs no model.
// @return TM_OK, TM_NON_FINITE, TM_SEQUENCE_TOO_SHORT, TM_BUFFER_TOO_SMALL,
//         TM_NULL_PARAMETER or TM_INVALID_ARGUMENT.
//
// Pointers: `x` readable as shaped; `out` writable for `out_len` floats.
tm_status tm_smooth(const float *x,
                    uint32_t dims,
                    size_t frames,
                    double sigma,
                    float *out,
                    size_t out_len);

// tm_despike() :
// Cleans two kinds of pose-detector error in `x` `(15, 2, frames)`, in place (needs no
// model; `x` must be finite: fill missing joints first):
// 1. Left/right swaps: a detector often trades the left and right labels of the upper
//    body (shoulders, elbows, wrists) or the lower body (hips, knees, ankles) for a few
//    frames. For each, the labelling of least frame-to-frame motion, each change costing
//    one person size, is found over the whole clip (exactly: a Viterbi pass) and applied.
// 2. Outliers: a joint more than `threshold` person sizes (0: the default, 0.12, the
//    `transmomo` tool's) from its running median over 9 frames (4 either side, the ends
//    repeated) jumped away, as a detector's wrong match does, and is filled as
//    tm_fill_missing() fills missing joints (TM_FILL_LINEAR). Motion that keeps its
//    direction over the window is its own median and passes.
//
// The person size is the 90th percentile over frames of the larger side of each frame's
// bounding box in the running median (each joint's 9-frame median, as above).
// @param mask_out receives `(15, frames)` confidences: 0 where an outlier was filled, 1
//        elsewhere (also the function's scratch, so it is required).
// @param filled_out NULL, or 15 counts: frames filled per joint.
// @param swapped_out NULL, or 2 counts: frames whose upper and lower body were swapped back.
// @return TM_OK, TM_NON_FINITE, TM_SEQUENCE_TOO_SHORT, TM_BUFFER_TOO_SMALL (`mask_len`),
//         TM_NULL_PARAMETER or TM_INVALID_ARGUMENT (`threshold` negative, NaN or infinite).
//
// Pointers: `x` readable and writable for `30*frames` floats, `mask_out` writable for
// `mask_len` floats; `filled_out` NULL or writable for 15 `size_t`, `swapped_out` NULL or
// writable for 2.
tm_status tm_despike(float *x,
                     size_t frames,
                     float threshold,
                     float *mask_out,
                     size_t mask_len,
                     size_t *filled_out,
                     size_t *swapped_out);

// ======================================================================================
// Status and errors (every fallible call returns a tm_status)
// ======================================================================================
//
// tm_status_str() :
// @return a static, NUL-terminated English description of `status` (any value: unknown
//         ones give "unknown status"). Never NULL; the caller must not free it.
const char *tm_status_str(uint32_t status);

// ======================================================================================
// Live retargeting, a frame at a time
// ======================================================================================
//
// tm_stream_state_size() :
// Bytes of caller memory tm_stream_init() needs (the stream and each conv layer's ring of
// recent inputs: 68,048 bytes for the official model on 64-bit targets), for this model.
// @return TM_OK, TM_NULL_PARAMETER or TM_INVALID_ARGUMENT (a model whose motion encoder
//         pools cannot stream).
//
// Pointers: `model` live; `bytes_out` writable.
tm_status tm_stream_state_size(const struct tm_model *model, size_t *bytes_out);

// tm_stream_latency() :
// Most frames a pushed frame waits before tm_stream_push() returns it (49 for the
// official model: 42 to 49 by the frame's phase mod 8, at most 1.63 s at 30 fps, 0.82 s
// at 60 fps); tm_stream_flush() returns the rest.
// @return TM_OK, TM_NULL_PARAMETER or TM_INVALID_ARGUMENT.
//
// Pointers: `model` live; `frames_out` writable.
tm_status tm_stream_latency(const struct tm_model *model, size_t *frames_out);

// tm_source_view_workspace_size() :
// Bytes of workspace tm_source_view_code() needs for a clip of `frames`.
// @return TM_OK, TM_NULL_PARAMETER, TM_SEQUENCE_TOO_SHORT or TM_INVALID_LENGTH (a length
//         this model cannot take), TM_INVALID_ARGUMENT (an unknown enum value, overflow).
//
// Pointers: `model` live; `bytes_out` writable.
tm_status tm_source_view_workspace_size(const struct tm_model *model,
                                        size_t frames,
                                        size_t *bytes_out);

// tm_source_view_code() :
// The view code tm_retarget_pixels() pools over a source clip `src` `(15, 2, frames)` from
// a frame `height` pixels high (`tm_model_info.view_channels` floats into `view`): a
// stream's fixed view, from a calibration clip.
// @return TM_OK or an error status.
//
// Pointers: `src` readable for `30*frames` floats; `view` writable for `view_len`;
// `workspace` tm_source_view_workspace_size() bytes.
tm_status tm_source_view_code(const struct tm_model *model,
                              const float *src,
                              size_t frames,
                              double height,
                              float *view,
                              size_t view_len,
                              void *workspace,
                              size_t workspace_size);

// tm_stream_init() :
// Starts a live retarget onto `target` (tm_target_new()) with the fixed view code `view`
// (`view_len` = tm_model_info.view_channels floats, e.g. from tm_source_view_code()), in
// `memory` (tm_stream_state_size() bytes, aligned to TM_STREAM_ALIGN). Each frame pushed
// comes out once it is final, equal to tm_target_retarget() of the whole clip with that
// view. `options` (NULL: defaults): the source frame height and units. The stream needs
// no freeing: it lives in `memory`, which must stay untouched, like `model`, while the
// stream is used.
// @return TM_OK, TM_NULL_PARAMETER, TM_MISALIGNED, TM_WORKSPACE_TOO_SMALL, TM_INVALID_SHAPE,
//         TM_NON_FINITE or TM_INVALID_ARGUMENT.
//
// Pointers: `model`, `target` live; `view` readable; `memory` writable for `memory_size`
// bytes; `stream_out` writable.
tm_status tm_stream_init(const struct tm_model *model,
                         const struct tm_target *target,
                         const float *view,
                         size_t view_len,
                         const struct tm_stream_options *options,
                         void *memory,
                         size_t memory_size,
                         struct tm_stream **stream_out);

// tm_stream_init_joints3d() :
// tm_stream_init() for a stream whose output frames are the decoder's 3D joints, 45 floats
// `[x0, y0, z0, ..., x14, y14, z14]` (right-handed, y up, as tm_retarget_joints3d())
// instead of their projection. With the clip's own view code (tm_source_view_code() of
// the whole clip) the frames equal tm_target_retarget_joints3d() of the whole clip.
// @return as tm_stream_init().
//
// Pointers: as tm_stream_init().
tm_status tm_stream_init_joints3d(const struct tm_model *model,
                                  const struct tm_target *target,
                                  const float *view,
                                  size_t view_len,
                                  const struct tm_stream_options *options,
                                  void *memory,
                                  size_t memory_size,
                                  struct tm_stream **stream_out);

// tm_stream_push() :
// Pushes one source frame, 30 floats `[x0, y0, ..., x14, y14]` (pixels); writes the frames
// that became final into `out` (30 floats each, 45 for a tm_stream_init_joints3d() stream;
// room for tm_stream_latency() + 1 frames is always enough) and their count into
// `*frames_out`.
// @return TM_OK, TM_NULL_PARAMETER, TM_NON_FINITE (a NaN/Inf frame, or one too large for
//         f32 at this scale: not taken), TM_BUFFER_TOO_SMALL (the stream is left as it was,
//         the frame not taken: push it again with more room) or TM_INVALID_ARGUMENT (after
//         flush). A frame that is taken but whose outputs leave float's range (pixels near
//         1e38) makes this call and tm_stream_provisional() return TM_NON_FINITE from the
//         first output that depends on it, for every later frame: start a new stream.
//
// Pointers: `stream` from tm_stream_init(), used by one thread at a time; `frame` readable
// for 30 floats; `out` writable for `out_len` floats; `frames_out` writable.
tm_status tm_stream_push(struct tm_stream *stream,
                         const float *frame,
                         float *out,
                         size_t out_len,
                         size_t *frames_out);

// tm_stream_push_confidence() :
// tm_stream_push() of a detector frame with per-joint confidences `conf` (15 floats): a
// joint below `min_conf` (or NaN) is missing and filled causally with its last confident
// position (a missing neck or mid-hip: the midpoint of its shoulders or hips); missing
// joints' coordinates may hold anything, NaN included.
// @return as tm_stream_push(), and TM_MISSING_JOINT when a limb joint is missing before
//         it was ever confident (the frame is not taken: a stream starts at the first
//         frame in which every limb joint has been seen; every joint of a tm_stream_push()
//         frame counts as seen), TM_NON_FINITE for a NaN
//         `min_conf` or a confident joint that is not finite.
//
// Pointers: as tm_stream_push(); `conf` readable for 15 floats.
tm_status tm_stream_push_confidence(struct tm_stream *stream,
                                    const float *frame,
                                    const float *conf,
                                    float min_conf,
                                    float *out,
                                    size_t out_len,
                                    size_t *frames_out);

// tm_stream_flush() :
// Ends the clip: writes the frames not yet returned (at most tm_stream_latency() + 8) into
// `out` and their count into `*frames_out`. The stream takes no more frames.
// @return TM_OK, TM_NULL_PARAMETER, TM_SEQUENCE_TOO_SHORT (nothing pushed),
//         TM_BUFFER_TOO_SMALL or TM_INVALID_ARGUMENT (flushed already).
//
// Pointers: as tm_stream_push().
tm_status tm_stream_flush(struct tm_stream *stream, float *out, size_t out_len, size_t *frames_out);

// tm_stream_provisional() :
// Low-latency preview: writes provisional frames from the next final one up to the frame
// `lag` behind the newest pushed (the clip computed as if it ended now) into `out`, as
// tm_stream_push() lays frames out, and their count into `*frames_out` (0 when none is
// due). The newest is `lag` frames behind the input instead of up to tm_stream_latency();
// tm_stream_push() later returns the final frames that supersede them. Changes nothing in
// the stream. Their error against the final frames by `lag`: see the README.
// @return TM_OK, TM_NULL_PARAMETER, TM_BUFFER_TOO_SMALL, TM_NON_FINITE (a frame too large
//         for f32 at this scale) or TM_INVALID_ARGUMENT (after flush).
//
// Pointers: as tm_stream_push().
tm_status tm_stream_provisional(struct tm_stream *stream,
                                size_t lag,
                                float *out,
                                size_t out_len,
                                size_t *frames_out);

#if defined(TM_EXPERIMENTAL)
// ======================================================================================
// A retarget cut into tasks for a job system (experimental)
// ======================================================================================
//
// tm_retarget_task_plan() :
// Plans a learning-space retarget (as tm_retarget(), batch 1) of a source of `frames_src`
// onto a target of `frames_tgt`, the clip cut in time into at most `parts` chunks (e.g. the
// job system's worker count; at least 256 source frames a chunk, so clips under 512
// frames are one chunk). Four stages: 0, a task a chunk (its encoders, each with a halo of
// the clip around it); 1, one task (the codes gathered and pooled); 2, a task a chunk (its
// decoder); 3, one task (the output). `plan_out->tasks[s]` says how many each has.
// @return TM_OK, TM_NULL_PARAMETER, TM_INVALID_ARGUMENT (parts == 0), TM_INVALID_LENGTH or
//         TM_SEQUENCE_TOO_SHORT.
//
// Pointers: `model` live; `plan_out` writable.
tm_status tm_retarget_task_plan(const struct tm_model *model,
                                size_t frames_src,
                                size_t frames_tgt,
                                size_t parts,
                                struct tm_task_plan *plan_out);
#endif

#if defined(TM_EXPERIMENTAL)
// tm_retarget_task_run() :
// Runs task `task` of stage `stage`. `src` `(30, frames_src)` and `tgt` `(30, frames_tgt)`
// are read by stage 0, `out` `(30, frames_src)` written by the last stage; other stages
// ignore them (they may be NULL there). Never allocates.
// @param workspace `plan->workspace_size` bytes, 4-byte aligned, shared by all tasks.
// @return TM_OK, TM_NULL_PARAMETER, TM_INVALID_ARGUMENT (no such stage or task, or a plan
//         that differs from the one tm_retarget_task_plan() makes for this model with its
//         `frames_src`, `frames_tgt` and `parts`), TM_WORKSPACE_TOO_SMALL, TM_BUFFER_TOO_SMALL,
//         TM_MISALIGNED or TM_NON_FINITE.
//
// Pointers: `model` live; `plan` from tm_retarget_task_plan() for this model; the buffers valid for
// the sizes above; stages run in order (running a task before the previous stage has
// finished is a data race).
tm_status tm_retarget_task_run(const struct tm_model *model,
                               const struct tm_task_plan *plan,
                               size_t stage,
                               size_t task,
                               const float *src,
                               const float *tgt,
                               float *out,
                               size_t out_len,
                               void *workspace,
                               size_t workspace_size);
#endif

#ifdef __cplusplus
}  // extern "C"
#endif  // __cplusplus

#endif  /* TRANSMOMO_H */
