/* The header's smaller promises, each tried from C where no other program tries it (the list
 * and the test of every promise: PROMISES.md): lengths and limits pinned for the official
 * model, every helper's "0 frames" status, wrong learning-space lengths, statuses of the
 * stream and task calls, ignored and unused inputs that must change nothing, the untouched
 * tail of a longer output (every call with an output length), a model that pools in its motion
 * encoder refused a stream, and a target that outlives its model.
 * Usage: test_promises FIXTURES_DIR */
#define _POSIX_C_SOURCE 200112L
#include "transmomo.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "common.h"

enum { T = 64, TAIL = 16 };
#define SENTINEL 12345.5f

static tm_model *M;
static tm_model_info info;
static tm_target *TG;
static unsigned char *file_bytes;
static size_t file_len, file_data; /* the weight file, and its bytes after the header */
static float src[30 * T], tgt[30 * T], learn[30 * T], world[45 * T], view[512];

/* `n` floats then TAIL sentinels. */
static float *out_with_tail(size_t n) {
  float *o = (float *)malloc(sizeof(float) * (n + TAIL));
  size_t i;
  for (i = 0; i < n + TAIL; i++) o[i] = SENTINEL;
  return o;
}

static int tail_untouched(const float *o, size_t n) {
  size_t i;
  for (i = n; i < n + TAIL; i++)
    if (o[i] != SENTINEL) return 0;
  return 1;
}

static void frame_of(const float *clip, size_t j, float *f) {
  size_t i;
  for (i = 0; i < 30; i++) f[i] = clip[i * T + j];
}

static void setup(const char *dir) {
  size_t i, w, hdr = 0;
  void *ws;
  file_bytes = tt_official(dir, T, src, tgt, &file_len);
  for (i = 0; i < 8; i++) hdr |= (size_t)file_bytes[i] << (8 * i);
  file_data = file_len - 8 - hdr;
  tt_check(tm_model_new(file_bytes, file_len, NULL, 0, &M) == TM_OK, "setup: model");
  tm_model_get_info(M, &info);
  tt_check(tm_preprocess(M, src, T, 512, learn, 30 * T, NULL) == TM_OK, "setup: learning space");
  tm_target_workspace_size(M, T, &w);
  ws = tt_alloc16(w);
  tt_check(tm_target_new(M, tgt, T, 512, ws, w, &TG) == TM_OK, "setup: target");
  free(ws);
  tm_source_view_workspace_size(M, T, &w);
  ws = tt_alloc16(w);
  tt_check(tm_source_view_code(M, src, T, 512, view, info.view_channels, ws, w) == TM_OK, "setup: view code");
  free(ws);
  /* A 3D clip: the source's reconstruction. */
  tm_cross_workspace_size(M, T, T, T, &w);
  ws = tt_alloc16(w);
  tt_check(tm_reconstruct3d(M, learn, 1, T, world, 45 * T, ws, w) == TM_OK, "setup: 3D joints");
  free(ws);
}

/* tm_model_info's stated values, and tm_motion_frames()/tm_decoded_frames() on their edges. */
static void test_lengths(void) {
  size_t n = 0, L = 0, d = 0, f, msz = 0;
  int smallest = 1, maps = 1;
  tt_check(info.motion_min_frames == 16 && info.body_min_frames == 22 && info.view_min_frames == 22,
           "info: the official model's limits are 16, 22 and 22 frames");
  tt_check(tm_motion_frames(M, info.motion_min_frames, &n) == TM_OK && n == info.motion_min_frames &&
               tm_code_len(M, TM_PART_MOTION, info.motion_min_frames - 1, &L) == TM_SEQUENCE_TOO_SHORT,
           "info: motion_min_frames is a motion length and one fewer is too short");
  tt_check(tm_code_len(M, TM_PART_BODY, info.body_min_frames, &L) == TM_OK &&
               tm_code_len(M, TM_PART_BODY, info.body_min_frames - 1, &L) == TM_SEQUENCE_TOO_SHORT &&
               tm_code_len(M, TM_PART_VIEW, info.view_min_frames, &L) == TM_OK &&
               tm_code_len(M, TM_PART_VIEW, info.view_min_frames - 1, &L) == TM_SEQUENCE_TOO_SHORT,
           "info: body and view encoders take their minimum and refuse one fewer");
  /* storage_bytes: the weights the model holds, at least the file's (F16 stays 16-bit or
   * is widened) and within the memory a static model needs. */
  tt_check(tm_model_storage_size(file_bytes, file_len, &msz) == TM_OK && info.storage_bytes >= file_data &&
               info.storage_bytes <= msz,
           "info: storage_bytes holds the file's weights, within the static model's memory");
  /* The smallest length >= frames that encoder and decoder map onto itself. */
  for (f = 16; f <= 200; f++) {
    size_t g;
    if (tm_motion_frames(M, f, &n) != TM_OK) {
      smallest = 0;
      break;
    }
    maps &= tm_code_len(M, TM_PART_MOTION, n, &L) == TM_OK && tm_decoded_frames(M, L, &d) == TM_OK && d == n;
    for (g = f; g < n; g++)
      smallest &= !(tm_code_len(M, TM_PART_MOTION, g, &L) == TM_OK && tm_decoded_frames(M, L, &d) == TM_OK && d == g);
  }
  tt_check(maps, "motion frames: encoder then decoder give back the length");
  tt_check(smallest, "motion frames: no shorter length at or above `frames` maps onto itself");
  tt_check(tm_motion_frames(M, 60, &n) == TM_OK && n == 64, "motion frames: 64 for 60");
  tt_check(tm_motion_frames(M, (size_t)1 << 24, &n) == TM_OK && n == (size_t)1 << 24 &&
               tm_motion_frames(M, ((size_t)1 << 24) + 1, &n) == TM_INVALID_LENGTH,
           "motion frames: 2^24 is accepted, 2^24 + 1 is TM_INVALID_LENGTH");
  tt_check(tm_decoded_frames(M, 8, &n) == TM_OK && n == 64 && tm_decoded_frames(M, SIZE_MAX / 2, &n) == TM_INVALID_LENGTH,
           "decoded frames: 8 steps give 64 frames; a length that overflows is TM_INVALID_LENGTH");
  tt_check(tm_retarget_grouped_workspace_size(M, T, T, SIZE_MAX / 4, &n) == TM_INVALID_LENGTH,
           "grouped workspace: a group whose size overflows is TM_INVALID_LENGTH");
}

/* Every helper that takes frames: 0 of them is TM_SEQUENCE_TOO_SHORT. */
static void test_zero_frames(void) {
  float o[30 * T];
  double ang[3] = {0, 0, 0}, local[8] = {1, 1, 1, 1, 1, 1, 1, 1}, sc;
  size_t w = 0;
  void *ws;
  tm_limb_norm_robust_workspace_size(T, T, &w);
  ws = tt_alloc16(w);
  tt_check(tm_rotate_project(world, 0, ang, 1, o, 30 * T) == TM_SEQUENCE_TOO_SHORT, "0 frames: tm_rotate_project");
  tt_check(tm_scale_limbs(src, 2, 0, 1.0, local, o, 30 * T) == TM_SEQUENCE_TOO_SHORT, "0 frames: tm_scale_limbs");
  tt_check(tm_limb_norm(src, 0, tgt, T, o, 30 * T) == TM_SEQUENCE_TOO_SHORT &&
               tm_limb_norm(src, T, tgt, 0, o, 30 * T) == TM_SEQUENCE_TOO_SHORT,
           "0 frames: tm_limb_norm (either clip)");
  tt_check(tm_global_norm(src, 0, tgt, T, o, 30 * T) == TM_SEQUENCE_TOO_SHORT &&
               tm_global_norm(src, T, tgt, 0, o, 30 * T) == TM_SEQUENCE_TOO_SHORT,
           "0 frames: tm_global_norm (either clip)");
  tt_check(tm_median_filter(src, 2, 0, 2, o, 30 * T) == TM_SEQUENCE_TOO_SHORT, "0 frames: tm_median_filter");
  tt_check(tm_limb_norm_robust(src, 0, tgt, T, 4, 0.9, o, 30 * T, ws, w) == TM_SEQUENCE_TOO_SHORT &&
               tm_limb_norm_robust(src, T, tgt, 0, 4, 0.9, o, 30 * T, ws, w) == TM_SEQUENCE_TOO_SHORT,
           "0 frames: tm_limb_norm_robust (either clip)");
  tt_check(tm_joints3d_to_metres(world, 0, 1.75, o, 30 * T, &sc) == TM_SEQUENCE_TOO_SHORT,
           "0 frames: tm_joints3d_to_metres");
  tt_check(tm_joints3d_to_metres(world, SIZE_MAX / 45 + 1, 1.75, o, 30 * T, &sc) == TM_INVALID_ARGUMENT,
           "metres: `frames` too large is TM_INVALID_ARGUMENT");
  free(ws);
}

/* Learning-space runs given lengths the network cannot take. */
static void test_wrong_lengths(void) {
  float *o = (float *)malloc(sizeof(float) * 45 * T);
  size_t w = 0, w2 = 0;
  void *ws;
  tm_cross_workspace_size(M, T, T, T, &w);
  tm_retarget_workspace_size(M, T, T, &w2);
  if (w2 > w) w = w2;
  ws = tt_alloc16(4 * w);
  tt_check(tm_cross3d(M, learn, learn, learn, 1, 60, T, T, o, 45 * 60, ws, 4 * w) == TM_INVALID_LENGTH,
           "cross3d: frames_a not a motion length is TM_INVALID_LENGTH");
  tt_check(tm_retarget(M, learn, learn, 1, 60, T, o, 30 * 60, ws, 4 * w) == TM_INVALID_LENGTH,
           "retarget: frames_src not a motion length is TM_INVALID_LENGTH");
  tt_check(tm_retarget(M, learn, learn, 1, 16, T, o, 30 * 16, ws, 4 * w) == TM_SEQUENCE_TOO_SHORT,
           "retarget: a motion length shorter than view_min_frames (16) is TM_SEQUENCE_TOO_SHORT");
  tt_check(tm_retarget(M, learn, learn, 1, 24, T, o, 30 * 24, ws, 4 * w) == TM_OK,
           "retarget: 24, the official model's shortest, runs");
  tt_check(tm_retarget(M, learn, learn, 1, T, info.body_min_frames - 1, o, 30 * T, ws, 4 * w) == TM_SEQUENCE_TOO_SHORT,
           "retarget: frames_tgt below body_min_frames is TM_SEQUENCE_TOO_SHORT");
  free(ws);
  free(o);
}

/* Inputs the header calls ignored or unused change nothing, bit for bit. */
static void test_ignored(void) {
  float a[30 * T], b[30 * T], c[30 * T];
  double ang[3] = {0.3, 0.0, 1.1};
  tt_check(tm_rotate_project(world, T, ang, 1, a, 30 * T) == TM_OK, "rotate-project: runs");
  ang[1] = 2.5;
  tt_check(tm_rotate_project(world, T, ang, 1, b, 30 * T) == TM_OK, "rotate-project: another angles[1]");
  ang[1] = (double)NAN;
  tt_check(tm_rotate_project(world, T, ang, 1, c, 30 * T) == TM_OK, "rotate-project: angles[1] NaN is accepted");
  tt_check(memcmp(a, b, sizeof a) == 0 && memcmp(a, c, sizeof a) == 0, "rotate-project: angles[1] is ignored");
  {
    tm_options o;
    size_t w = 0, n1 = 0, n2 = 0;
    void *ws;
    tm_options_default(&o);
    tm_source_workspace_size(M, T, &o, &w);
    ws = tt_alloc16(w);
    o.target_height = 512;
    tt_check(tm_target_retarget(M, TG, src, T, &o, a, 30 * T, ws, w, &n1) == TM_OK, "target retarget: runs");
    o.target_height = 1234.5;
    tt_check(tm_target_retarget(M, TG, src, T, &o, b, 30 * T, ws, w, &n2) == TM_OK && n1 == n2 &&
                 memcmp(a, b, sizeof(float) * 30 * n1) == 0,
             "target retarget: target_height is unused");
    free(ws);
  }
  /* limb_norm's floor: a source limb shorter than 1e-3 counts as 1e-3, so below it the
   * output's limbs grow with the source's (twice the source, twice the limb), above it they
   * are the target's whatever the source's. */
  {
    static float s1[30 * T], s2[30 * T], s3[30 * T], s4[30 * T], o1[30 * T], o2[30 * T], o3[30 * T], o4[30 * T];
    size_t i;
    double l1, l2, l3, l4;
    for (i = 0; i < 30 * T; i++) {
      float joint = (float)(i / T / 2);
      s1[i] = 1e-5f * joint;
      s2[i] = 2e-5f * joint;
      s3[i] = 1e-2f * joint;
      s4[i] = 2e-2f * joint;
    }
    tt_check(tm_limb_norm(s1, T, tgt, T, o1, 30 * T) == TM_OK && tm_limb_norm(s2, T, tgt, T, o2, 30 * T) == TM_OK &&
                 tm_limb_norm(s3, T, tgt, T, o3, 30 * T) == TM_OK && tm_limb_norm(s4, T, tgt, T, o4, 30 * T) == TM_OK,
             "limb norm: sources with vanishing limbs run");
    /* The neck (joint 1) to right-shoulder (joint 2) limb of frame 0. */
#define LIMB(o) hypot((double)(o)[4 * T] - (o)[2 * T], (double)(o)[5 * T] - (o)[3 * T])
    l1 = LIMB(o1);
    l2 = LIMB(o2);
    l3 = LIMB(o3);
    l4 = LIMB(o4);
#undef LIMB
    tt_check(l1 > 0 && fabs(l2 / l1 - 2.0) < 1e-3, "limb norm: below the floor, twice the source limb gives twice the limb");
    tt_check(l3 > 0 && fabs(l4 / l3 - 1.0) < 1e-4 && l3 > l2,
             "limb norm: above the floor (1e-3), the limb is the target's whatever the source's");
  }
}

/* Statuses of the helpers, streams and tasks that no other program returns. */
static void test_statuses(void) {
  float mask[15 * T], *x = (float *)malloc(sizeof(float) * 30 * T), *o = (float *)malloc(sizeof(float) * 45 * (T + 64));
  size_t ssz = 0, lat = 0, n = 0, i, k;
  unsigned char *mem;
  tm_stream *s = NULL;
  float fr[30], conf[15], v[512];
  memcpy(x, src, sizeof(float) * 30 * T);
  tt_check(tm_despike(x, T, INFINITY, mask, 15 * T, NULL, NULL) == TM_INVALID_ARGUMENT &&
               tm_despike(x, T, (float)NAN, mask, 15 * T, NULL, NULL) == TM_INVALID_ARGUMENT &&
               tm_despike(x, T, -1.0f, mask, 15 * T, NULL, NULL) == TM_INVALID_ARGUMENT,
           "despike: an infinite, NaN or negative threshold is TM_INVALID_ARGUMENT");
  tm_stream_state_size(M, &ssz);
  tm_stream_latency(M, &lat);
  mem = (unsigned char *)tt_alloc16(ssz);
  memcpy(v, view, sizeof(float) * info.view_channels);
  v[info.view_channels - 1] = (float)NAN;
  tt_check(tm_stream_init(M, TG, v, info.view_channels, NULL, mem, ssz, &s) == TM_NON_FINITE &&
               tm_stream_init_joints3d(M, TG, v, info.view_channels, NULL, mem, ssz, &s) == TM_NON_FINITE,
           "stream init: a NaN in the view code is TM_NON_FINITE");
  tt_check(tm_stream_init(M, TG, view, info.view_channels - 1, NULL, mem, ssz, &s) == TM_INVALID_SHAPE &&
               tm_stream_init_joints3d(M, TG, view, info.view_channels + 1, NULL, mem, ssz, &s) == TM_INVALID_SHAPE,
           "stream init: a view_len one short or one long is TM_INVALID_SHAPE");
  {
    /* tm_stream_options longer than this library's: a zero tail is accepted, a non-zero
     * one (an option this library lacks) refused. */
    struct {
      tm_stream_options o;
      uint64_t more[2];
    } big;
    memset(&big, 0, sizeof big);
    tm_stream_options_default(&big.o);
    big.o.size = sizeof big;
    tt_check(tm_stream_init(M, TG, view, info.view_channels, &big.o, mem, ssz, &s) == TM_OK,
             "stream options: a longer struct with a zero tail is accepted");
    big.more[1] = 1;
    tt_check(tm_stream_init(M, TG, view, info.view_channels, &big.o, mem, ssz, &s) == TM_INVALID_ARGUMENT,
             "stream options: a longer struct with a non-zero tail is TM_INVALID_ARGUMENT");
  }
  /* A frame too large for f32 at the frame's scale (1 px high: 512 learning units a pixel). */
  {
    tm_stream_options so;
    tm_stream_options_default(&so);
    so.source_height = 1.0;
    tt_check(tm_stream_init(M, TG, view, info.view_channels, &so, mem, ssz, &s) == TM_OK, "stream: init at 1 px");
    frame_of(src, 0, fr);
    tt_check(tm_stream_push(s, fr, o, 30 * (lat + 1), &n) == TM_OK, "stream: first frame");
    for (i = 0; i < 30; i++) fr[i] = (i % 2) ? 1e37f : 0.0f;
    tt_check(tm_stream_push(s, fr, o, 30 * (lat + 1), &n) == TM_NON_FINITE,
             "stream push: a frame too large for f32 at this scale is TM_NON_FINITE");
    frame_of(src, 1, fr);
    tt_check(tm_stream_push(s, fr, o, 30 * (lat + 1), &n) == TM_OK, "stream push: refused, the next frame is taken");
  }
  tt_check(tm_stream_init(M, TG, view, info.view_channels, NULL, mem, ssz, &s) == TM_OK, "stream: init");
  for (k = 0; k < 15; k++) conf[k] = 1.0f;
  frame_of(src, 0, fr);
  tt_check(tm_stream_push_confidence(s, fr, conf, (float)NAN, o, 30 * (lat + 1), &n) == TM_NON_FINITE,
           "confidence push: a NaN min_conf is TM_NON_FINITE");
  fr[8] = INFINITY;
  tt_check(tm_stream_push_confidence(s, fr, conf, 0.5f, o, 30 * (lat + 1), &n) == TM_NON_FINITE,
           "confidence push: a confident joint that is not finite is TM_NON_FINITE");
  conf[4] = 0.0f;
  tt_check(tm_stream_push_confidence(s, fr, conf, 0.5f, o, 30 * (lat + 1), &n) == TM_MISSING_JOINT,
           "confidence push: the same joint missing before it was ever seen is TM_MISSING_JOINT");
  /* A frame finite after scaling whose outputs leave float's range: taken, then the frames
   * that depend on it are TM_NON_FINITE, from tm_stream_provisional() and from the push that
   * would return them (the stream cannot pass it: the header says to start a new one). */
  {
    int early = 1, blocked = 1, first_bad = -1;
    tm_status st;
    tt_check(tm_stream_init(M, TG, view, info.view_channels, NULL, mem, ssz, &s) == TM_OK, "stream: init again");
    for (i = 0; i < 2 * lat + 40; i++) {
      frame_of(src, i % T, fr);
      if (i == 10)
        for (k = 1; k < 30; k += 2) fr[k] = (float)(100 + 3 * k) * 1e36f;
      st = tm_stream_push(s, fr, o, 30 * (lat + 1), &n);
      if (first_bad < 0 && st == TM_NON_FINITE) first_bad = (int)i;
      if (first_bad < 0) early &= st == TM_OK;
      else blocked &= st == TM_NON_FINITE;
    }
    tt_check(early && first_bad > 10 && blocked, "stream: outputs out of range are TM_NON_FINITE from then on");
    tt_check(tm_stream_provisional(s, 0, o, 45 * (T + 64), &n) == TM_NON_FINITE,
             "provisional: a frame too large for f32 at this scale is TM_NON_FINITE");
  }
  /* The pooled encoder's two outputs and the target's body code, one float short. */
  {
    size_t lb = 0, w = 0;
    float *code = (float *)malloc(sizeof(float) * info.body_channels), *seq;
    void *ws;
    tm_code_len(M, TM_PART_BODY, T, &lb);
    seq = (float *)malloc(sizeof(float) * info.body_channels * lb);
    tm_encode_workspace_size(M, TM_PART_BODY, T, &w);
    ws = tt_alloc16(w);
    tt_check(tm_encode_pooled(M, TM_PART_BODY, learn, 1, T, code, info.body_channels, seq, info.body_channels * lb, ws,
                              w) == TM_OK,
             "pooled: runs");
    tt_check(tm_encode_pooled(M, TM_PART_BODY, learn, 1, T, code, info.body_channels - 1, seq, info.body_channels * lb,
                              ws, w) == TM_BUFFER_TOO_SMALL &&
                 tm_encode_pooled(M, TM_PART_BODY, learn, 1, T, code, info.body_channels, seq,
                                  info.body_channels * lb - 1, ws, w) == TM_BUFFER_TOO_SMALL,
             "pooled: the code or the sequence one float short is TM_BUFFER_TOO_SMALL");
    tt_check(tm_target_body_code(TG, code, info.body_channels - 1) == TM_BUFFER_TOO_SMALL,
             "target body code: one float short is TM_BUFFER_TOO_SMALL");
    free(ws);
    free(seq);
    free(code);
  }
  /* Tasks: the last stage into a short output; stage 0 given a NaN. */
  {
    tm_task_plan plan;
    void *ws;
    size_t st, tk;
    int ok = 1;
    float *bad = (float *)malloc(sizeof(float) * 30 * T);
    tt_check(tm_retarget_task_plan(M, T, T, 1, &plan) == TM_OK, "tasks: plan");
    ws = tt_alloc16(plan.workspace_size);
    memcpy(bad, learn, sizeof(float) * 30 * T);
    bad[5] = (float)NAN;
    tt_check(tm_retarget_task_run(M, &plan, 0, 0, bad, learn, NULL, 0, ws, plan.workspace_size) == TM_NON_FINITE,
             "task run: a NaN in stage 0's input is TM_NON_FINITE");
    for (st = 0; st + 1 < plan.stages; st++)
      for (tk = 0; tk < plan.tasks[st]; tk++)
        ok &= tm_retarget_task_run(M, &plan, st, tk, learn, learn, NULL, 0, ws, plan.workspace_size) == TM_OK;
    tt_check(ok, "task run: the stages before the last");
    tt_check(tm_retarget_task_run(M, &plan, plan.stages - 1, 0, learn, learn, o, 30 * T - 1, ws, plan.workspace_size) ==
                 TM_BUFFER_TOO_SMALL,
             "task run: the last stage's output one float short is TM_BUFFER_TOO_SMALL");
    free(bad);
    free(ws);
  }
  free(mem);
  free(x);
  free(o);
}

/* Longer outputs: the rest untouched, the result as with the exact length. */
static void test_longer_outputs(void) {
  size_t w = 0, n1 = 0, n2 = 0, lat = 0, ssz = 0, i;
  float *a, *b;
  void *ws;
  tm_options o;
  tm_options_default(&o);
  /* tm_retarget_joints3d */
  tm_joints3d_workspace_size(M, T, T, &o, &w);
  ws = tt_alloc16(w);
  a = out_with_tail(45 * T);
  b = out_with_tail(45 * T + 7);
  tt_check(tm_retarget_joints3d(M, src, T, tgt, T, &o, a, 45 * T, ws, w, &n1) == TM_OK &&
               tm_retarget_joints3d(M, src, T, tgt, T, &o, b, 45 * T + 7, ws, w, &n2) == TM_OK && n1 == n2 &&
               memcmp(a, b, sizeof(float) * 45 * n1) == 0 && tail_untouched(b, 45 * T) && tail_untouched(a, 45 * T),
           "longer output: tm_retarget_joints3d, the rest untouched");
  free(ws);
  free(a);
  free(b);
  /* tm_target_retarget and its 3D form */
  tm_source_joints3d_workspace_size(M, T, &o, &w);
  tm_source_workspace_size(M, T, &o, &n1);
  if (n1 > w) w = n1;
  ws = tt_alloc16(w);
  a = out_with_tail(45 * T);
  b = out_with_tail(45 * T + 3);
  tt_check(tm_target_retarget(M, TG, src, T, &o, a, 30 * T, ws, w, &n1) == TM_OK &&
               tm_target_retarget(M, TG, src, T, &o, b, 30 * T + 3, ws, w, &n2) == TM_OK &&
               memcmp(a, b, sizeof(float) * 30 * n1) == 0 && tail_untouched(b, 30 * T),
           "longer output: tm_target_retarget, the rest untouched");
  tt_check(tm_target_retarget_joints3d(M, TG, src, T, &o, a, 45 * T, ws, w, &n1) == TM_OK &&
               tm_target_retarget_joints3d(M, TG, src, T, &o, b, 45 * T + 3, ws, w, &n2) == TM_OK &&
               memcmp(a, b, sizeof(float) * 45 * n1) == 0 && tail_untouched(b, 45 * T),
           "longer output: tm_target_retarget_joints3d, the rest untouched");
  free(ws);
  free(a);
  free(b);
  /* The target's body code, rotate-project, limb normalisation */
  a = out_with_tail(info.body_channels);
  tt_check(tm_target_body_code(TG, a, info.body_channels + 5) == TM_OK && tail_untouched(a, info.body_channels),
           "longer output: tm_target_body_code, the rest untouched");
  free(a);
  {
    double ang[3] = {0.1, 0, 0.7};
    a = out_with_tail(30 * T);
    b = out_with_tail(30 * T + 1);
    tt_check(tm_rotate_project(world, T, ang, 1, a, 30 * T) == TM_OK &&
                 tm_rotate_project(world, T, ang, 1, b, 30 * T + 1) == TM_OK && memcmp(a, b, sizeof(float) * 30 * T) == 0 &&
                 tail_untouched(b, 30 * T),
             "longer output: tm_rotate_project, the rest untouched");
    tt_check(tm_limb_norm(src, T, tgt, T, a, 30 * T) == TM_OK && tm_limb_norm(src, T, tgt, T, b, 30 * T + 1) == TM_OK &&
                 memcmp(a, b, sizeof(float) * 30 * T) == 0 && tail_untouched(b, 30 * T),
             "longer output: tm_limb_norm, the rest untouched");
    free(a);
    free(b);
  }
  /* A stream's push: room for more frames than come out. */
  {
    unsigned char *m1, *m2;
    tm_stream *s1 = NULL, *s2 = NULL;
    float fr[30];
    int same = 1, tails = 1;
    tm_stream_state_size(M, &ssz);
    tm_stream_latency(M, &lat);
    m1 = (unsigned char *)tt_alloc16(ssz);
    m2 = (unsigned char *)tt_alloc16(ssz);
    a = out_with_tail(30 * (lat + 1));
    b = out_with_tail(30 * (lat + 9));
    tm_stream_init(M, TG, view, info.view_channels, NULL, m1, ssz, &s1);
    tm_stream_init(M, TG, view, info.view_channels, NULL, m2, ssz, &s2);
    for (i = 0; i < T; i++) {
      size_t k;
      for (k = 0; k < 30; k++) fr[k] = src[k * T + i];
      for (k = 0; k < 30 * (lat + 9) + TAIL; k++) b[k] = SENTINEL;
      same &= tm_stream_push(s1, fr, a, 30 * (lat + 1), &n1) == TM_OK &&
              tm_stream_push(s2, fr, b, 30 * (lat + 9), &n2) == TM_OK && n1 == n2 &&
              memcmp(a, b, sizeof(float) * 30 * n1) == 0;
      for (k = 30 * n2; k < 30 * (lat + 9) + TAIL; k++) tails &= b[k] == SENTINEL;
    }
    tt_check(same && tails, "longer output: tm_stream_push, nothing past its frames written");
    /* The same with confidences (every joint confident but one hand, missing now and then). */
    {
      float cf[15];
      same = tails = 1;
      tm_stream_init(M, TG, view, info.view_channels, NULL, m1, ssz, &s1);
      tm_stream_init(M, TG, view, info.view_channels, NULL, m2, ssz, &s2);
      for (i = 0; i < T; i++) {
        size_t k;
        for (k = 0; k < 30; k++) fr[k] = src[k * T + i];
        for (k = 0; k < 15; k++) cf[k] = 0.9f;
        if (i % 7 == 3) cf[4] = 0.05f;
        for (k = 0; k < 30 * (lat + 9) + TAIL; k++) b[k] = SENTINEL;
        same &= tm_stream_push_confidence(s1, fr, cf, 0.3f, a, 30 * (lat + 1), &n1) == TM_OK &&
                tm_stream_push_confidence(s2, fr, cf, 0.3f, b, 30 * (lat + 9), &n2) == TM_OK && n1 == n2 &&
                memcmp(a, b, sizeof(float) * 30 * n1) == 0;
        for (k = 30 * n2; k < 30 * (lat + 9) + TAIL; k++) tails &= b[k] == SENTINEL;
      }
      tt_check(same && tails, "longer output: tm_stream_push_confidence, nothing past its frames written");
    }
    free(a);
    free(b);
    free(m1);
    free(m2);
  }
}

/* Runs EXPR writing into (o_, len_): once with `len_` = n into `a`, once with n + 5 into `b`.
 * Both must be TM_OK with the same n floats and nothing past them written. */
#define LONGER(name, n, EXPR)                                                                    \
  do {                                                                                           \
    size_t n_ = (n), len_;                                                                       \
    float *a_ = out_with_tail(n_), *b_ = out_with_tail(n_ + 5), *o_;                             \
    tm_status s1_, s2_;                                                                          \
    o_ = a_;                                                                                     \
    len_ = n_;                                                                                   \
    s1_ = (EXPR);                                                                                \
    o_ = b_;                                                                                     \
    len_ = n_ + 5;                                                                               \
    s2_ = (EXPR);                                                                                \
    tt_check(s1_ == TM_OK && s2_ == TM_OK && memcmp(a_, b_, sizeof(float) * n_) == 0 &&          \
                 tail_untouched(a_, n_) && tail_untouched(b_, n_),                               \
             "longer output: " name ", the same, the rest untouched");                           \
    free(a_);                                                                                    \
    free(b_);                                                                                    \
  } while (0)

/* Longer outputs of the learning-space runs and the helpers. */
static void test_longer_learning(void) {
  size_t w = 0, q = 0, Lm = 0, Lb = 0, Lv = 0, d = 0, fo = 0;
  size_t Cm = info.motion_channels, Cb = info.body_channels, Cv = info.view_channels;
  float *ws, *ltgt, *motion, *body, *bseq, *vcode, *vseq, *xc;
  double start[2], local[8] = {1.1, 0.9, 1, 1.2, 0.8, 1, 1.05, 0.95}, sc = 0;
  tm_options o;
  tm_options_default(&o);
  /* One workspace large enough for every run below. */
#define NEED(call)                \
  do {                            \
    q = 0;                        \
    (void)(call);                 \
    if (q > w) w = q;             \
  } while (0)
  NEED(tm_encode_workspace_size(M, TM_PART_MOTION, T, &q));
  NEED(tm_encode_workspace_size(M, TM_PART_BODY, T, &q));
  NEED(tm_encode_workspace_size(M, TM_PART_VIEW, T, &q));
  NEED(tm_cross_workspace_size(M, T, T, T, &q));
  NEED(tm_retarget_workspace_size(M, T, T, &q));
  NEED(tm_source_workspace_size(M, T, &o, &q));
  NEED(tm_limb_norm_robust_workspace_size(T, T, &q));
  NEED(tm_source_view_workspace_size(M, T, &q));
  NEED(tm_track_workspace_size(M, T, T, &o, &q));
#undef NEED
  tm_code_len(M, TM_PART_MOTION, T, &Lm);
  tm_code_len(M, TM_PART_BODY, T, &Lb);
  tm_code_len(M, TM_PART_VIEW, T, &Lv);
  tm_decoded_frames(M, Lm, &d);
  ws = (float *)tt_alloc16(w);
  ltgt = (float *)tt_alloc16(sizeof(float) * 30 * T);
  motion = (float *)tt_alloc16(sizeof(float) * Cm * Lm);
  body = (float *)tt_alloc16(sizeof(float) * Cb);
  bseq = (float *)tt_alloc16(sizeof(float) * Cb * Lb);
  vcode = (float *)tt_alloc16(sizeof(float) * Cv);
  vseq = (float *)tt_alloc16(sizeof(float) * Cv * Lv);
  xc = (float *)tt_alloc16(sizeof(float) * 30 * T);
  tt_check(tm_preprocess(M, tgt, T, 512, ltgt, 30 * T, NULL) == TM_OK &&
               tm_encode_motion(M, learn, 1, T, motion, Cm * Lm, ws, w) == TM_OK &&
               tm_encode_pooled(M, TM_PART_BODY, ltgt, 1, T, body, Cb, bseq, Cb * Lb, ws, w) == TM_OK &&
               tm_encode_pooled(M, TM_PART_VIEW, learn, 1, T, vcode, Cv, vseq, Cv * Lv, ws, w) == TM_OK && d == T,
           "longer output: the codes to decode");

  LONGER("tm_encode_pooled's code", Cb,
         tm_encode_pooled(M, TM_PART_BODY, ltgt, 1, T, o_, len_, bseq, Cb * Lb, ws, w));
  LONGER("tm_encode_pooled's sequence", Cv * Lv,
         tm_encode_pooled(M, TM_PART_VIEW, learn, 1, T, vcode, Cv, o_, len_, ws, w));
  LONGER("tm_decode", 45 * d, tm_decode(M, motion, body, vcode, 1, Lm, o_, len_, ws, w));
  LONGER("tm_cross3d", 45 * T, tm_cross3d(M, learn, ltgt, learn, 1, T, T, T, o_, len_, ws, w));
  LONGER("tm_reconstruct3d", 45 * T, tm_reconstruct3d(M, learn, 1, T, o_, len_, ws, w));
  LONGER("tm_retarget", 30 * T, tm_retarget(M, learn, ltgt, 1, T, T, o_, len_, ws, w));
  LONGER("tm_target_retarget_view", 30 * T,
         tm_target_retarget_view(M, TG, view, Cv, src, T, &o, o_, len_, ws, w, &fo));
  LONGER("tm_source_view_code", Cv, tm_source_view_code(M, src, T, 512, o_, len_, ws, w));
  LONGER("tm_preprocess", 30 * T, tm_preprocess(M, src, T, 512, o_, len_, start));
  LONGER("tm_postprocess", 30 * T, tm_postprocess(M, learn, 2, T, start, 1.0, o_, len_));
  LONGER("tm_joints3d_to_metres", 45 * T, tm_joints3d_to_metres(world, T, 1.75, o_, len_, &sc));
  LONGER("tm_scale_limbs", 30 * T, tm_scale_limbs(src, 2, T, 1.1, local, o_, len_));
  LONGER("tm_global_norm", 30 * T, tm_global_norm(src, T, tgt, T, o_, len_));
  LONGER("tm_median_filter", 30 * T, tm_median_filter(src, 2, T, 3, o_, len_));
  LONGER("tm_limb_norm_robust", 30 * T, tm_limb_norm_robust(src, T, tgt, T, 3, 0.9, o_, len_, ws, w));
  LONGER("tm_retarget_tracks", 30 * T,
         tm_retarget_tracks(M, src, NULL, T, tgt, NULL, T, 0.3f, TM_FILL_LINEAR | TM_FILL_DESPIKE, 2.0, &o, o_, len_,
                            ws, w, &fo));
  /* The experimental batched calls: grouped (batch 2, groups of 1) and the tasks' last stage. */
  {
    size_t gw = 0;
    float *l2 = (float *)tt_alloc16(sizeof(float) * 60 * T), *t2 = (float *)tt_alloc16(sizeof(float) * 60 * T), *gws;
    tm_task_plan plan;
    void *tws;
    size_t st, tk;
    int ok = 1;
    memcpy(l2, learn, sizeof(float) * 30 * T);
    memcpy(l2 + 30 * T, ltgt, sizeof(float) * 30 * T);
    memcpy(t2, ltgt, sizeof(float) * 30 * T);
    memcpy(t2 + 30 * T, learn, sizeof(float) * 30 * T);
    tm_retarget_grouped_workspace_size(M, T, T, 1, &gw);
    gws = (float *)tt_alloc16(gw);
    LONGER("tm_retarget_grouped", 60 * T, tm_retarget_grouped(M, l2, t2, 2, T, T, 1, o_, len_, gws, gw));
    tt_check(tm_retarget_task_plan(M, T, T, 1, &plan) == TM_OK, "longer output: the task plan");
    tws = tt_alloc16(plan.workspace_size);
    for (st = 0; st + 1 < plan.stages; st++)
      for (tk = 0; tk < plan.tasks[st]; tk++)
        ok &= tm_retarget_task_run(M, &plan, st, tk, learn, ltgt, NULL, 0, tws, plan.workspace_size) == TM_OK;
    tt_check(ok, "longer output: the tasks' stages before the last");
    /* The last stage only reads what the earlier ones left: running it twice is the same. */
    LONGER("tm_retarget_task_run (last stage)", 30 * T,
           tm_retarget_task_run(M, &plan, plan.stages - 1, 0, learn, ltgt, o_, len_, tws, plan.workspace_size));
    free(l2);
    free(t2);
    free(gws);
    free(tws);
  }
  /* tm_despike works in place: every run starts from the same copy; its mask is the output. */
  LONGER("tm_despike's mask", 15 * T,
         (memcpy(xc, src, sizeof(float) * 30 * T), tm_despike(xc, T, 0, o_, len_, NULL, NULL)));
  free(ws);
  free(ltgt);
  free(motion);
  free(body);
  free(bseq);
  free(vcode);
  free(vseq);
  free(xc);
}

/* Sentinels in all of `a` (`na` + TAIL floats) and `b`. */
static void reset(float *a, size_t na, float *b, size_t nb) {
  size_t k;
  for (k = 0; k < na + TAIL; k++) a[k] = SENTINEL;
  for (k = 0; k < nb + TAIL; k++) b[k] = SENTINEL;
}

/* A stream's flush and provisional frames: more room than frames, nothing past them written. */
static void test_longer_stream(void) {
  size_t ssz = 0, lat = 0, i, k, n1 = 0, n2 = 0, room;
  unsigned char *m1, *m2;
  tm_stream *s1 = NULL, *s2 = NULL;
  float fr[30], *a, *b;
  int ok = 1, prov = 1, flush;
  tm_stream_state_size(M, &ssz);
  tm_stream_latency(M, &lat);
  room = 30 * (lat + 8);
  m1 = (unsigned char *)tt_alloc16(ssz);
  m2 = (unsigned char *)tt_alloc16(ssz);
  a = out_with_tail(room);
  b = out_with_tail(room + 35);
  ok &= tm_stream_init(M, TG, view, info.view_channels, NULL, m1, ssz, &s1) == TM_OK;
  ok &= tm_stream_init(M, TG, view, info.view_channels, NULL, m2, ssz, &s2) == TM_OK;
  for (i = 0; ok && i < T; i++) {
    frame_of(src, i, fr);
    ok &= tm_stream_push(s1, fr, a, room, &n1) == TM_OK && tm_stream_push(s2, fr, b, room, &n2) == TM_OK;
    if (i % 7 == 3) {
      reset(a, room, b, room + 35);
      prov &= tm_stream_provisional(s1, 2, a, room, &n1) == TM_OK &&
              tm_stream_provisional(s2, 2, b, room + 35, &n2) == TM_OK && n1 == n2 && n1 > 0 &&
              memcmp(a, b, sizeof(float) * 30 * n1) == 0;
      for (k = 30 * n1; k < room + TAIL; k++) prov &= a[k] == SENTINEL;
      for (k = 30 * n2; k < room + 35 + TAIL; k++) prov &= b[k] == SENTINEL;
    }
  }
  tt_check(ok && prov, "longer output: tm_stream_provisional, nothing past its frames written");
  reset(a, room, b, room + 35);
  flush = tm_stream_flush(s1, a, room, &n1) == TM_OK && tm_stream_flush(s2, b, room + 35, &n2) == TM_OK &&
          n1 == n2 && n1 > 0 && memcmp(a, b, sizeof(float) * 30 * n1) == 0;
  for (k = 30 * n1; k < room + TAIL; k++) flush &= a[k] == SENTINEL;
  for (k = 30 * n2; k < room + 35 + TAIL; k++) flush &= b[k] == SENTINEL;
  tt_check(flush, "longer output: tm_stream_flush, nothing past its frames written");
  free(a);
  free(b);
  free(m1);
  free(m2);
}

/* "A model whose motion encoder pools cannot stream": small_f32 with its motion encoder
 * declared pooled (`motion_encoder.conv_pool` in the metadata: it pools after each conv; the same weights). */
static void test_pooled_stream(const char *dir) {
  static const char key[] = "{\"__metadata__\":{", ins[] = "\"motion_encoder.conv_pool\":\"avg\",",
                    layer4[] = "\"motion_encoder.model.4.";
  char path[640];
  unsigned char *b, *nb;
  size_t len = 0, h = 0, nh, i, s = 0, l = 0, renamed = 0;
  tm_model *plain = NULL, *pooled = NULL;
  snprintf(path, sizeof path, "%s/small_f32.safetensors", dir);
  b = tt_read_file(path, &len);
  if (!b || len < 8) {
    tt_check(0, "pooled stream: small_f32.safetensors read");
    return;
  }
  for (i = 0; i < 8; i++) h |= (size_t)b[i] << (8 * i);
  if (h + 8 > len || h < sizeof key || memcmp(b + 8, key, sizeof key - 1) != 0) {
    tt_check(0, "pooled stream: small_f32's header starts with its metadata");
    free(b);
    return;
  }
  nh = (h + sizeof ins - 1 + 7) / 8 * 8;
  nb = (unsigned char *)malloc(len - h + nh);
  for (i = 0; i < 8; i++) nb[i] = (unsigned char)(nh >> (8 * i));
  memcpy(nb + 8, key, sizeof key - 1);
  memcpy(nb + 8 + sizeof key - 1, ins, sizeof ins - 1);
  memcpy(nb + 8 + sizeof key - 1 + sizeof ins - 1, b + 8 + sizeof key - 1, h - (sizeof key - 1));
  memset(nb + 8 + h + sizeof ins - 1, ' ', nh - h - (sizeof ins - 1));
  memcpy(nb + 8 + nh, b + 8 + h, len - 8 - h);
  /* With a pool after each conv the second conv is layer 5 of the motion encoder, not 4. */
  for (i = 8; i + sizeof layer4 - 1 <= 8 + nh; i++)
    if (memcmp(nb + i, layer4, sizeof layer4 - 1) == 0) {
      nb[i + sizeof layer4 - 3] = '5';
      renamed++;
    }
  tt_check(renamed == 2, "pooled stream: small_f32's second motion conv (weight and bias) renumbered");
  tt_check(tm_model_new(b, len, NULL, 0, &plain) == TM_OK && tm_stream_state_size(plain, &s) == TM_OK &&
               tm_stream_latency(plain, &l) == TM_OK,
           "pooled stream: small_f32 itself streams");
  tt_check(tm_model_new(nb, len - h + nh, NULL, 0, &pooled) == TM_OK, "pooled stream: the pooled model loads");
  tt_check(pooled && tm_stream_state_size(pooled, &s) == TM_INVALID_ARGUMENT &&
               tm_stream_latency(pooled, &l) == TM_INVALID_ARGUMENT,
           "pooled stream: tm_stream_state_size and tm_stream_latency are TM_INVALID_ARGUMENT");
  tm_model_free(plain);
  tm_model_free(pooled);
  free(b);
  free(nb);
}

/* "Targets made with it stay valid memory": the target outlives the model (ASan and
 * valgrind see a use after free); its body code reads back unchanged. */
static void test_target_outlives_model(const char *dir) {
  char path[640];
  size_t len, w;
  unsigned char *bytes;
  tm_model *m = NULL;
  tm_target *t = NULL;
  float *before = (float *)malloc(sizeof(float) * info.body_channels),
        *after = (float *)malloc(sizeof(float) * info.body_channels);
  void *ws;
  snprintf(path, sizeof path, "%s/official_f16.safetensors", dir);
  bytes = tt_read_file(path, &len);
  tt_check(bytes && tm_model_new(bytes, len, NULL, 0, &m) == TM_OK, "outlive: a second model");
  free(bytes);
  tm_target_workspace_size(m, T, &w);
  ws = tt_alloc16(w);
  tt_check(tm_target_new(m, tgt, T, 512, ws, w, &t) == TM_OK && tm_target_body_code(t, before, info.body_channels) == TM_OK,
           "outlive: a target of it");
  tm_model_free(m);
  tt_check(tm_target_body_code(t, after, info.body_channels) == TM_OK &&
               memcmp(before, after, sizeof(float) * info.body_channels) == 0,
           "outlive: the target is valid memory after its model is freed");
  tm_target_free(t);
  free(ws);
  free(before);
  free(after);
}

/* An F32 weight file rewritten as F64 (every "F32" tensor widened, its offsets doubled, the
 * header padded to 8 bytes); NULL if the file holds another dtype. */
static unsigned char *as_f64(const unsigned char *b, size_t len, size_t *out_len) {
  size_t hl = 0, i, o = 0, nh, data, cap;
  const char *h;
  char *nhdr;
  unsigned char *out;
  for (i = 0; i < 8; i++) hl |= (size_t)b[i] << (8 * i);
  h = (const char *)b + 8;
  data = len - 8 - hl;
  cap = 2 * hl + 64;
  nhdr = (char *)malloc(cap);
  for (i = 0; i < hl;) {
    if (strncmp(h + i, "\"F32\"", 5) == 0) {
      memcpy(nhdr + o, "\"F64\"", 5);
      o += 5;
      i += 5;
    } else if (strncmp(h + i, "\"F16\"", 5) == 0 || strncmp(h + i, "\"BF16\"", 6) == 0) {
      free(nhdr);
      return NULL;
    } else if (strncmp(h + i, "\"data_offsets\":[", 16) == 0) {
      char *end;
      unsigned long long a, z;
      a = strtoull(h + i + 16, &end, 10);
      z = strtoull(end + 1, &end, 10);
      o += (size_t)sprintf(nhdr + o, "\"data_offsets\":[%llu,%llu", 2 * a, 2 * z);
      i = (size_t)(end - h);
    } else {
      nhdr[o++] = h[i++];
    }
  }
  while (o > 0 && nhdr[o - 1] == ' ') o--;
  while ((8 + o) % 8) nhdr[o++] = ' ';
  nh = o;
  *out_len = 8 + nh + 2 * data;
  out = (unsigned char *)malloc(*out_len);
  for (i = 0; i < 8; i++) out[i] = (unsigned char)(nh >> (8 * i));
  memcpy(out + 8, nhdr, nh);
  for (i = 0; i < data / 4; i++) {
    float f;
    double d;
    memcpy(&f, b + 8 + hl + 4 * i, 4);
    d = f;
    memcpy(out + 8 + nh + 8 * i, &d, 8);
  }
  free(nhdr);
  return out;
}

/* "F64 becomes f32": the F32 file's model, bit for bit. */
static void test_f64(const char *dir) {
  char path[640];
  size_t len = 0, len64 = 0, f = 0, w = 0, w2 = 0;
  unsigned char *b = NULL, *b64 = NULL;
  tm_model *m32 = NULL, *m64 = NULL;
  tm_model_info i32, i64;
  snprintf(path, sizeof path, "%s/small_f32.safetensors", dir);
  b = tt_read_file(path, &len);
  b64 = b ? as_f64(b, len, &len64) : NULL;
  tt_check(b64 && tm_model_new(b, len, NULL, 0, &m32) == TM_OK, "F64: the F32 file loads");
  {
    char msg[256] = "";
    tm_status st = b64 ? tm_model_new(b64, len64, msg, sizeof msg, &m64) : TM_INVALID_FILE;
    if (st != TM_OK) printf("F64 load: %s: %s\n", tm_status_str(st), msg);
    tt_check(st == TM_OK, "F64: the same file as F64 loads");
  }
  if (m32 && m64) {
    tm_model_get_info(m32, &i32);
    tm_model_get_info(m64, &i64);
    tt_check(i32.motion_channels == i64.motion_channels && i32.body_channels == i64.body_channels &&
                 i32.view_channels == i64.view_channels && i32.storage_bytes == i64.storage_bytes,
             "F64: the same sizes as the F32 model (stored as f32)");
    tm_motion_frames(m32, T, &f);
    if (f <= T) {
      float *a = (float *)malloc(sizeof(float) * 30 * T), *c = (float *)malloc(sizeof(float) * 30 * T);
      void *ws;
      tm_retarget_workspace_size(m32, f, T, &w);
      tm_retarget_workspace_size(m64, f, T, &w2);
      ws = tt_alloc16(w);
      tt_check(w == w2 && tm_retarget(m32, learn, learn, 1, f, T, a, 30 * f, ws, w) == TM_OK &&
                   tm_retarget(m64, learn, learn, 1, f, T, c, 30 * f, ws, w) == TM_OK &&
                   memcmp(a, c, sizeof(float) * 30 * f) == 0,
               "F64: a retarget bit-identical to the F32 model's");
      free(ws);
      free(a);
      free(c);
    }
  }
  tm_model_free(m32);
  tm_model_free(m64);
  free(b);
  free(b64);
}

int main(int argc, char **argv) {
  if (argc < 2) {
    fprintf(stderr, "usage: %s FIXTURES_DIR\n", argv[0]);
    return 2;
  }
  setup(argv[1]);
  test_lengths();
  test_zero_frames();
  test_wrong_lengths();
  test_ignored();
  test_statuses();
  test_longer_outputs();
  test_longer_learning();
  test_longer_stream();
  test_pooled_stream(argv[1]);
  test_target_outlives_model(argv[1]);
  test_f64(argv[1]);
  tm_target_free(TG);
  tm_model_free(M);
  free(file_bytes);
  return tt_summary(argv[0]);
}
