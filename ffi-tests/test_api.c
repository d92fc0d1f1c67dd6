/* The C API against the PyTorch fixtures, every error path, target reuse, threads sharing
 * one model, and (static build with -DTT_COUNT_ALLOC) no heap allocation during runs.
 * Usage: test_api FIXTURES_DIR */
#include "transmomo.h"

#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "common.h"

#ifdef TT_COUNT_ALLOC
/* Linked with -Wl,--wrap=malloc,... so calls from libtransmomo.a come here. */
static volatile long tt_allocs = 0;
/* Blocks the library holds: successful allocations less frees. */
static volatile long tt_live = 0;
/* Non-zero: every allocation from here on fails (the library must return a status)... */
static volatile int tt_fail_allocs = 0;
/* ...once this many more have succeeded (-1: no limit; the single-threaded test sets it). */
static volatile long tt_allow = -1;
static int tt_fails(void) {
  if (!tt_fail_allocs) return 0;
  if (tt_allow > 0) {
    tt_allow--;
    return 0;
  }
  return 1;
}
void *__real_malloc(size_t n);
void *__real_calloc(size_t a, size_t b);
void *__real_realloc(void *p, size_t n);
int __real_posix_memalign(void **p, size_t a, size_t n);
void __real_free(void *p);
void *__wrap_malloc(size_t n) {
  void *p;
  __sync_fetch_and_add(&tt_allocs, 1);
  p = tt_fails() ? NULL : __real_malloc(n);
  if (p) __sync_fetch_and_add(&tt_live, 1);
  return p;
}
void *__wrap_calloc(size_t a, size_t b) {
  void *p;
  __sync_fetch_and_add(&tt_allocs, 1);
  p = tt_fails() ? NULL : __real_calloc(a, b);
  if (p) __sync_fetch_and_add(&tt_live, 1);
  return p;
}
void *__wrap_realloc(void *p, size_t n) {
  void *q;
  __sync_fetch_and_add(&tt_allocs, 1);
  q = tt_fails() ? NULL : __real_realloc(p, n);
  if (q && !p) __sync_fetch_and_add(&tt_live, 1);
  return q;
}
int __wrap_posix_memalign(void **p, size_t a, size_t n) {
  int r;
  __sync_fetch_and_add(&tt_allocs, 1);
  r = tt_fails() ? 12 /* ENOMEM */ : __real_posix_memalign(p, a, n);
  if (r == 0) __sync_fetch_and_add(&tt_live, 1);
  return r;
}
void __wrap_free(void *p) {
  if (p) __sync_fetch_and_sub(&tt_live, 1);
  __real_free(p);
}
#define ALLOCS() (tt_allocs)
#else
#define ALLOCS() 0L
#endif

/* Every library call after loading goes through RUN(): allocations inside are counted. */
static long tt_before, tt_run_allocs = 0;
static void tt_mark(void) { tt_before = ALLOCS(); }
static tm_status tt_end(tm_status s) {
  tt_run_allocs += ALLOCS() - tt_before;
  return s;
}
#define RUN(expr) (tt_mark(), tt_end(expr))

static char dir[512];
/* TT_QUICK (set for valgrind runs): fewer repetitions of the slow loops. */
static int quick = 0;

static tm_model *load(const char *name) {
  char path[640], msg[256];
  size_t len;
  unsigned char *bytes;
  tm_model *m = NULL;
  tm_status s;
  snprintf(path, sizeof path, "%s/%s.safetensors", dir, name);
  bytes = tt_read_file(path, &len);
  if (!bytes) {
    fprintf(stderr, "cannot read %s\n", path);
    exit(2);
  }
  {
    long before = ALLOCS();
    s = tm_model_new(bytes, len, msg, sizeof msg, &m);
#ifdef TT_COUNT_ALLOC
    /* The counter sees the library's own allocations (so zero inside runs means zero). */
    tt_check(ALLOCS() > before, "allocation counter sees tm_model_new");
#else
    (void)before;
#endif
  }
  free(bytes); /* the model copies what it needs */
  if (s != TM_OK) {
    fprintf(stderr, "%s: %s (%s)\n", name, tm_status_str(s), msg);
    exit(2);
  }
  return m;
}

static void open_cases(tt_cases *c, const char *name) {
  char path[640];
  snprintf(path, sizeof path, "%s/%s_cases.safetensors", dir, name);
  if (!tt_cases_open(c, path)) {
    fprintf(stderr, "cannot read %s\n", path);
    exit(2);
  }
}

static float *get(const tt_cases *c, const char *key, size_t *n) {
  size_t dummy;
  float *v = tt_get(c, key, n ? n : &dummy);
  if (!v) {
    fprintf(stderr, "fixture tensor %s missing\n", key);
    exit(2);
  }
  return v;
}

/* Case k's tensor `name` of a numbered family: "<family>_<k>_<name>". */
static float *get_k(const tt_cases *c, const char *family, int k, const char *name, size_t *n) {
  char key[64];
  snprintf(key, sizeof key, "%s_%d_%s", family, k, name);
  return get(c, key, n);
}

static void *ws_alloc(size_t bytes) { return malloc(bytes ? bytes : 1); }

static void options_from(const float *o, tm_options *opt) {
  tm_options_default(opt);
  opt->source_height = o[0];
  opt->target_height = o[1];
  opt->units = (uint32_t)o[2];
  opt->official_length = o[3] != 0.0f;
  opt->use_angles = o[4] != 0.0f;
  opt->angles[0] = o[5];
  opt->angles[1] = o[6];
  opt->angles[2] = o[7];
}

static const char *PIPELINE_KEYS[] = {"eq64", "eq24", "eq120", "neq_official", "neq", "short",
                                      "one", "long", "units_source", "units_target", "view",
                                      "view_neq_target"};

/* Learning-space operations, geometry and the pixel pipeline against PyTorch. */
static void test_numbers(const char *name) {
  tm_model *m = load(name);
  tt_cases c;
  tm_model_info info;
  size_t n, ws_size, lm, lb, lv, i, k;
  float *x, *xb, *xc, *out, *code, *seq, *want;
  void *ws;
  char what[160];
  open_cases(&c, name);
  tt_check(RUN(tm_model_get_info(m, &info)) == TM_OK, "model info");
  x = get(&c, "x", NULL);
  xb = get(&c, "x_body", NULL);
  xc = get(&c, "x_view", NULL);
  out = (float *)malloc(sizeof(float) * 3 * 45 * 200);
  code = (float *)malloc(sizeof(float) * 3 * 512);
  seq = (float *)malloc(sizeof(float) * 3 * 512 * 64);
  tt_check(RUN(tm_code_len(m, TM_PART_MOTION, 64, &lm)) == TM_OK, "code len motion");
  tt_check(RUN(tm_code_len(m, TM_PART_BODY, 64, &lb)) == TM_OK, "code len body");
  tt_check(RUN(tm_code_len(m, TM_PART_VIEW, 64, &lv)) == TM_OK, "code len view");

  tm_encode_workspace_size(m, TM_PART_MOTION, 64, &ws_size);
  ws = ws_alloc(ws_size);
  n = 3 * info.motion_channels * lm;
  tt_check(RUN(tm_encode_motion(m, x, 3, 64, out, n, ws, ws_size)) == TM_OK, "encode_motion");
  want = get(&c, "motion", NULL);
  snprintf(what, sizeof what, "%s motion", name);
  tt_close(what, out, want, n, 1e-4);
  free(want);
  free(ws);

  for (k = 0; k < 2; k++) {
    uint32_t part = k == 0 ? TM_PART_BODY : TM_PART_VIEW;
    size_t ch = k == 0 ? info.body_channels : info.view_channels, len = k == 0 ? lb : lv;
    const char *key = k == 0 ? "body" : "view";
    char kc[32], ks[32];
    tm_encode_workspace_size(m, part, 64, &ws_size);
    ws = ws_alloc(ws_size);
    tt_check(RUN(tm_encode_pooled(m, part, x, 3, 64, code, 3 * ch, seq, 3 * ch * len, ws, ws_size)) == TM_OK,
             "encode_pooled");
    snprintf(kc, sizeof kc, "%s_code", key);
    snprintf(ks, sizeof ks, "%s_seq", key);
    want = get(&c, kc, NULL);
    snprintf(what, sizeof what, "%s %s", name, kc);
    tt_close(what, code, want, 3 * ch, 1e-4);
    free(want);
    want = get(&c, ks, NULL);
    snprintf(what, sizeof what, "%s %s", name, ks);
    tt_close(what, seq, want, 3 * ch * len, 1e-4);
    free(want);
    free(ws);
  }

  { /* decode(motion, body rolled by 1, view rolled by 2) */
    float *mo = get(&c, "motion", NULL), *bo = get(&c, "body_code", NULL), *vo = get(&c, "view_code", NULL);
    float *br = (float *)malloc(sizeof(float) * 3 * info.body_channels);
    float *vr = (float *)malloc(sizeof(float) * 3 * info.view_channels);
    for (i = 0; i < 3; i++) {
      memcpy(br + i * info.body_channels, bo + ((i + 2) % 3) * info.body_channels, sizeof(float) * info.body_channels);
      memcpy(vr + i * info.view_channels, vo + ((i + 1) % 3) * info.view_channels, sizeof(float) * info.view_channels);
    }
    tm_decode_workspace_size(m, lm, &ws_size);
    ws = ws_alloc(ws_size);
    tt_check(RUN(tm_decode(m, mo, br, vr, 3, lm, out, 3 * 45 * 64, ws, ws_size)) == TM_OK, "decode");
    want = get(&c, "decode", NULL);
    snprintf(what, sizeof what, "%s decode", name);
    tt_close(what, out, want, 3 * 45 * 64, 1e-4);
    free(want);
    free(ws);
    free(mo);
    free(bo);
    free(vo);
    free(br);
    free(vr);
  }

  tm_cross_workspace_size(m, 64, 40, 56, &ws_size);
  ws = ws_alloc(ws_size);
  tt_check(RUN(tm_cross3d(m, x, xb, xc, 3, 64, 40, 56, out, 3 * 45 * 64, ws, ws_size)) == TM_OK, "cross3d");
  want = get(&c, "cross3d", NULL);
  snprintf(what, sizeof what, "%s cross3d", name);
  tt_close(what, out, want, 3 * 45 * 64, 1e-4);
  free(want);
  free(ws);

  tm_cross_workspace_size(m, 64, 64, 64, &ws_size);
  ws = ws_alloc(ws_size);
  tt_check(RUN(tm_reconstruct3d(m, x, 3, 64, out, 3 * 45 * 64, ws, ws_size)) == TM_OK, "reconstruct3d");
  want = get(&c, "reconstruct3d", NULL);
  snprintf(what, sizeof what, "%s reconstruct3d", name);
  tt_close(what, out, want, 3 * 45 * 64, 1e-4);
  free(ws);

  { /* world space and novel views, per sequence of a batch of three */
    float *world = get(&c, "world", NULL), *proj = get(&c, "projected", NULL), *rot = get(&c, "rotated", NULL);
    float *ang = get(&c, "angles", NULL);
    double a[3];
    float w[45 * 64], p[45 * 64];
    a[0] = ang[0];
    a[1] = ang[1];
    a[2] = ang[2];
    for (i = 0; i < 3; i++) {
      tt_check(RUN(tm_postprocess(m, want + i * 45 * 64, 3, 64, NULL, 1.0, w, 45 * 64)) == TM_OK, "postprocess 3d");
      snprintf(what, sizeof what, "%s world %zu", name, i);
      tt_close(what, w, world + i * 45 * 64, 45 * 64, 1e-3);
      tt_check(RUN(tm_rotate_project(world + i * 45 * 64, 64, a, 1, p, 30 * 64)) == TM_OK, "project");
      snprintf(what, sizeof what, "%s projected %zu", name, i);
      tt_close(what, p, proj + i * 30 * 64, 30 * 64, 1e-3);
      tt_check(RUN(tm_rotate_project(world + i * 45 * 64, 64, a, 0, p, 45 * 64)) == TM_OK, "rotate");
      snprintf(what, sizeof what, "%s rotated %zu", name, i);
      tt_close(what, p, rot + i * 45 * 64, 45 * 64, 1e-3);
    }
    free(world);
    free(proj);
    free(rot);
    free(ang);
  }
  free(want);

  tm_retarget_workspace_size(m, 64, 40, &ws_size);
  ws = ws_alloc(ws_size);
  tt_check(RUN(tm_retarget(m, x, xb, 3, 64, 40, out, 3 * 30 * 64, ws, ws_size)) == TM_OK, "retarget");
  want = get(&c, "retarget", NULL);
  snprintf(what, sizeof what, "%s retarget", name);
  tt_close(what, out, want, 3 * 30 * 64, 1e-4);
  free(ws);
  for (k = 1; k <= 3; k++) { /* groups of 1, 2, 3 items: bit-identical to tm_retarget */
    float *g = (float *)malloc(sizeof(float) * 3 * 30 * 64);
    tt_check(RUN(tm_retarget_grouped_workspace_size(m, 64, 40, k, &ws_size)) == TM_OK, "grouped size");
    ws = ws_alloc(ws_size);
    tt_check(RUN(tm_retarget_grouped(m, x, xb, 3, 64, 40, k, g, 3 * 30 * 64, ws, ws_size)) == TM_OK, "grouped");
    tt_check(memcmp(g, out, sizeof(float) * 3 * 30 * 64) == 0, "grouped identical");
    tt_check(tm_retarget_grouped(m, x, xb, 3, 64, 40, k, g, 3 * 30 * 64, ws, ws_size - 4) == TM_WORKSPACE_TOO_SMALL,
             "grouped workspace too small");
    free(ws);
    free(g);
  }
  free(want);

  for (k = 0; k < sizeof PIPELINE_KEYS / sizeof *PIPELINE_KEYS; k++) {
    char ks[64], kt[64], ko[64], kopt[64];
    float *src, *tgt, *o;
    size_t ns, nt, nw, frames = 0, expect;
    tm_options opt;
    snprintf(ks, sizeof ks, "p_%s_src", PIPELINE_KEYS[k]);
    snprintf(kt, sizeof kt, "p_%s_tgt", PIPELINE_KEYS[k]);
    snprintf(ko, sizeof ko, "p_%s_out", PIPELINE_KEYS[k]);
    snprintf(kopt, sizeof kopt, "p_%s_opts", PIPELINE_KEYS[k]);
    src = tt_get(&c, ks, &ns);
    if (!src) continue; /* the bf16 model carries a subset */
    tgt = get(&c, kt, &nt);
    want = get(&c, ko, &nw);
    o = get(&c, kopt, NULL);
    options_from(o, &opt);
    tt_check(RUN(tm_pipeline_output_frames(m, ns / 30, nt / 30, &opt, &expect)) == TM_OK && expect * 30 == nw,
             "output frames");
    tm_pipeline_workspace_size(m, ns / 30, nt / 30, &opt, &ws_size);
    ws = ws_alloc(ws_size);
    tt_check(RUN(tm_retarget_pixels(m, src, ns / 30, tgt, nt / 30, &opt, out, nw, ws, ws_size, &frames)) == TM_OK,
             "retarget_pixels");
    tt_check(frames * 30 == nw, "frames written");
    snprintf(what, sizeof what, "%s pipeline %s", name, PIPELINE_KEYS[k]);
    tt_close(what, out, want, nw, 1e-2);
    free(ws);
    snprintf(ko, sizeof ko, "p_%s_out3d", PIPELINE_KEYS[k]);
    if (!opt.use_angles) { /* 3D joints: every case without a novel view */
      size_t n3;
      float *want3 = get(&c, ko, &n3);
      tt_check(RUN(tm_joints3d_workspace_size(m, ns / 30, nt / 30, &opt, &ws_size)) == TM_OK, "joints3d size");
      ws = ws_alloc(ws_size);
      frames = 0;
      tt_check(RUN(tm_retarget_joints3d(m, src, ns / 30, tgt, nt / 30, &opt, out, n3, ws, ws_size, &frames)) ==
                       TM_OK &&
                   frames * 45 == n3,
               "retarget_joints3d");
      snprintf(what, sizeof what, "%s joints3d %s", name, PIPELINE_KEYS[k]);
      tt_close(what, out, want3, n3, 1e-2);
      tt_check(tm_retarget_joints3d(m, src, ns / 30, tgt, nt / 30, &opt, out, n3 - 1, ws, ws_size, NULL) ==
                   TM_BUFFER_TOO_SMALL,
               "joints3d output too small");
      free(ws);
      free(want3);
    } else {
      tm_joints3d_workspace_size(m, ns / 30, nt / 30, &opt, &ws_size);
      ws = ws_alloc(ws_size);
      tt_check(tm_retarget_joints3d(m, src, ns / 30, tgt, nt / 30, &opt, out, 45 * 200, ws, ws_size, NULL) ==
                   TM_INVALID_ARGUMENT,
               "joints3d refuses angles");
      free(ws);
    }
    free(src);
    free(tgt);
    free(want);
    free(o);
  }

  { /* preprocessing, limb scaling, limb normalisation */
    float *raw = get(&c, "pre_raw", &n), *learn = get(&c, "pre_learn", NULL), *st = get(&c, "pre_start", NULL);
    float *s8 = get(&c, "limb_s", NULL), *g = get(&c, "limb_g", NULL), *lo = get(&c, "limb_out", NULL);
    size_t nlt;
    float *lt = get(&c, "limbnorm_tgt", &nlt), *ln = get(&c, "limbnorm_out", NULL);
    double start[2], local[8];
    float start_f[2];
    tt_check(RUN(tm_preprocess(m, raw, n / 30, 720.0, out, n, start)) == TM_OK, "preprocess");
    snprintf(what, sizeof what, "%s preprocess", name);
    tt_close(what, out, learn, n, 1e-5);
    start_f[0] = (float)start[0];
    start_f[1] = (float)start[1];
    tt_close("preprocess start", start_f, st, 2, 1e-3);
    for (i = 0; i < 8; i++) local[i] = s8[i];
    tt_check(RUN(tm_scale_limbs(raw, 2, n / 30, g[0], local, out, n)) == TM_OK, "scale_limbs");
    tt_close("scale_limbs", out, lo, n, 1e-3);
    tt_check(RUN(tm_limb_norm(raw, n / 30, lt, nlt / 30, out, n)) == TM_OK, "limb_norm");
    tt_close("limb_norm", out, ln, n, 1e-3);
    {
      float *gn = get(&c, "globalnorm_out", NULL);
      tt_check(RUN(tm_global_norm(raw, n / 30, lt, nlt / 30, out, n)) == TM_OK, "global_norm");
      tt_close("global_norm", out, gn, n, 1e-3);
      free(gn);
    }
    free(raw);
    free(learn);
    free(st);
    free(s8);
    free(g);
    free(lo);
    free(lt);
    free(ln);
  }
  free(x);
  free(xb);
  free(xc);
  free(out);
  free(code);
  free(seq);
  tt_cases_close(&c);
  tm_model_free(m);
}

/* Every error path returns its status; nothing crashes. */
/* The robust limb-normalisation baseline against numpy, and its error paths. */
/* Detector input: tm_fill_missing, tm_smooth and tm_despike against the numpy reference. */
static void test_input(void) {
  tt_cases c;
  size_t n, nc, frames, i, filled[15];
  float *x, *conf, *min, *want, *fl, *out;
  char key[40];
  int k;
  const char *modes[2] = {"linear", "nearest"};
  unsigned mode;
  open_cases(&c, "input");
  for (k = 0; k < 3; k++) {
    conf = get_k(&c, "fill", k, "conf", &nc);
    frames = nc / 15;
    min = get_k(&c, "fill", k, "min", NULL);
    fl = get_k(&c, "fill", k, "filled", NULL);
    for (mode = TM_FILL_LINEAR; mode <= TM_FILL_NEAREST; mode++) {
      x = get_k(&c, "fill", k, "x", &n);
      tt_check(RUN(tm_fill_missing(x, conf, frames, min[0], mode, filled)) == TM_OK, "fill_missing");
      snprintf(key, sizeof key, "fill_%d_%s", k, modes[mode]);
      want = get(&c, key, NULL);
      tt_close(key, x, want, n, 1e-4);
      for (i = 0; i < 15; i++) tt_check(filled[i] == (size_t)fl[i], "frames filled per joint");
      free(x);
      free(want);
    }
    free(conf);
    free(min);
    free(fl);
  }
  for (k = 0; k < 5; k++) {
    float *sig;
    x = get_k(&c, "smooth", k, "x", &n);
    sig = get_k(&c, "smooth", k, "sigma", NULL);
    snprintf(key, sizeof key, "smooth_%d_out", k);
    want = get(&c, key, NULL);
    out = (float *)malloc(n * sizeof(float));
    /* Shape from the reference: the dims-3 case is case 1. */
    tt_check(RUN(tm_smooth(x, k == 1 ? 3 : 2, n / (15 * (k == 1 ? 3 : 2)), sig[0], out, n)) == TM_OK, "smooth");
    tt_close(key, out, want, n, 1e-3);
    tt_check(tm_smooth(x, 2, n / 30, sig[0], out, n - 1) != TM_OK || k == 1, "smooth: short output");
    free(x);
    free(sig);
    free(want);
    free(out);
  }
  for (k = 0; k < 9; k++) {
    float *th, *mask_want, *mask, *sw;
    size_t swapped[2];
    x = get_k(&c, "despike", k, "x", &n);
    frames = n / 30;
    th = get_k(&c, "despike", k, "threshold", NULL);
    mask_want = get_k(&c, "despike", k, "mask", NULL);
    snprintf(key, sizeof key, "despike_%d_out", k);
    want = get(&c, key, NULL);
    mask = (float *)malloc(15 * frames * sizeof(float));
    tt_check(tm_despike(x, frames, th[0], mask, 15 * frames - 1, NULL, NULL) == TM_BUFFER_TOO_SMALL, "despike: short mask");
    tt_check(RUN(tm_despike(x, frames, th[0], mask, 15 * frames, filled, swapped)) == TM_OK, "despike");
    sw = get_k(&c, "despike", k, "swapped", NULL);
    tt_check(swapped[0] == (size_t)sw[0] && swapped[1] == (size_t)sw[1], "despike: frames swapped back");
    free(sw);
    tt_check(memcmp(mask, mask_want, 15 * frames * sizeof(float)) == 0, "despike: outliers found");
    tt_close(key, x, want, n, 1e-3);
    if (th[0] == 0.12f) {
      float *again;
      again = get_k(&c, "despike", k, "x", NULL);
      tt_check(tm_despike(again, frames, 0.0f, mask, 15 * frames, NULL, NULL) == TM_OK &&
                   memcmp(again, x, n * sizeof(float)) == 0,
               "despike: threshold 0 is the default, 0.12");
      free(again);
    }
    for (i = 0; i < 15; i++) {
      size_t t, zeros = 0;
      for (t = 0; t < frames; t++) zeros += mask_want[i * frames + t] == 0.0f;
      tt_check(filled[i] == zeros, "despike: frames filled per joint");
    }
    free(x);
    free(th);
    free(mask_want);
    free(want);
    free(mask);
  }
  {
    float xs[30], cs[15];
    for (i = 0; i < 30; i++) xs[i] = 1.0f;
    for (i = 0; i < 15; i++) cs[i] = 1.0f;
    cs[7] = 0.0f;
    tt_check(tm_fill_missing(xs, cs, 1, 0.5f, TM_FILL_LINEAR, NULL) == TM_MISSING_JOINT, "joint never seen");
    tt_check(tm_fill_missing(xs, cs, 1, 0.5f, 7, NULL) == TM_INVALID_ARGUMENT, "unknown fill mode");
    tt_check(tm_fill_missing(NULL, cs, 1, 0.5f, TM_FILL_LINEAR, NULL) == TM_NULL_PARAMETER, "null joints");
    tt_check(tm_fill_missing(xs, cs, 0, 0.5f, TM_FILL_LINEAR, NULL) == TM_SEQUENCE_TOO_SHORT, "zero frames");
    tt_check(tm_smooth(xs, 2, 1, 99.0, xs, 30) == TM_INVALID_ARGUMENT, "sigma out of range");
    tt_check(tm_smooth(xs, 2, 0, 2.0, xs, 30) == TM_SEQUENCE_TOO_SHORT, "smooth zero frames");
    tt_check(tm_fill_missing(xs, cs, 1, 0.5f, TM_FILL_LINEAR | TM_FILL_DESPIKE, NULL) == TM_INVALID_ARGUMENT,
             "despike is tm_retarget_tracks' flag");
    for (i = 0; i < 15; i++) cs[i] = 1.0f;
    tt_check(tm_despike(xs, 1, 0.0f, cs, 15, NULL, NULL) == TM_OK, "despike one frame, default threshold");
    tt_check(tm_despike(xs, 1, -1.0f, cs, 15, NULL, NULL) == TM_INVALID_ARGUMENT, "despike threshold < 0");
    tt_check(tm_despike(xs, 1, (float)NAN, cs, 15, NULL, NULL) == TM_INVALID_ARGUMENT, "despike threshold NaN");
    tt_check(tm_despike(xs, 0, 0.12f, cs, 15, NULL, NULL) == TM_SEQUENCE_TOO_SHORT, "despike zero frames");
    tt_check(tm_despike(NULL, 1, 0.12f, cs, 15, NULL, NULL) == TM_NULL_PARAMETER, "despike null joints");
    tt_check(tm_despike(xs, 1, 0.12f, NULL, 15, NULL, NULL) == TM_NULL_PARAMETER, "despike null mask");
    xs[5] = (float)INFINITY;
    tt_check(tm_despike(xs, 1, 0.12f, cs, 15, NULL, NULL) == TM_NON_FINITE, "despike infinite joint");
  }
  tt_cases_close(&c);
}

/* tm_retarget_tracks: confidences travel through; equal to fill + smooth + retarget. */
static void test_tracks(void) {
  tm_model *m = load("official_f16");
  tt_cases c;
  size_t ns, nt, ts, tt, wsz = 0, psz = 0, i;
  float *src, *tgt, *conf, *clean, *sm, *a, *b;
  void *ws;
  tm_options opt;
  open_cases(&c, "official_f16");
  src = get(&c, "p_long_src", &ns);
  tgt = get(&c, "p_long_tgt", &nt);
  ts = ns / 30;
  tt = nt / 30;
  conf = (float *)malloc(sizeof(float) * 15 * ts);
  for (i = 0; i < 15 * ts; i++) conf[i] = 0.9f;
  for (i = 10; i < 16; i++) {
    conf[4 * ts + i] = 0.0f;
    src[(2 * 4) * ts + i] = 12345.0f; /* what the detector wrote there: garbage */
  }
  tm_options_default(&opt);
  opt.source_height = 1080;
  opt.target_height = 720;
  tt_check(tm_track_workspace_size(m, ts, tt, &opt, &wsz) == TM_OK &&
               tm_pipeline_workspace_size(m, ts, tt, &opt, &psz) == TM_OK && wsz > psz,
           "tracks: workspace");
  ws = ws_alloc(wsz);
  a = (float *)malloc(sizeof(float) * ns);
  b = (float *)malloc(sizeof(float) * ns);
  clean = (float *)malloc(sizeof(float) * ns);
  sm = (float *)malloc(sizeof(float) * ns);
  tt_check(RUN(tm_retarget_tracks(m, src, conf, ts, tgt, NULL, tt, 0.3f, TM_FILL_LINEAR, 2.0, &opt, a, ns, ws, wsz,
                                  NULL)) == TM_OK,
           "tracks: run");
  memcpy(clean, src, sizeof(float) * ns);
  tt_check(tm_fill_missing(clean, conf, ts, 0.3f, TM_FILL_LINEAR, NULL) == TM_OK, "tracks: fill");
  tt_check(tm_smooth(clean, 2, ts, 2.0, sm, ns) == TM_OK, "tracks: smooth");
  {
    float *tsm = (float *)malloc(sizeof(float) * nt);
    tt_check(tm_smooth(tgt, 2, tt, 2.0, tsm, nt) == TM_OK, "tracks: smooth target");
    tt_check(tm_retarget_pixels(m, sm, ts, tsm, tt, &opt, b, ns, ws, psz, NULL) == TM_OK, "tracks: by hand");
    free(tsm);
  }
  tt_check(memcmp(a, b, sizeof(float) * ns) == 0, "tracks: equal to fill + smooth + retarget");
  {
    /* | TM_FILL_DESPIKE: a 3-frame jump of the left elbow is found and filled after the
       missing wrist is, before smoothing. */
    size_t mlen = 15 * (ts > tt ? ts : tt);
    float *mask = (float *)malloc(sizeof(float) * mlen), *tsm = (float *)malloc(sizeof(float) * nt);
    float *tc = (float *)malloc(sizeof(float) * nt);
    size_t filled[15];
    for (i = 30; i < 33; i++) src[(2 * 6) * ts + i] += 400.0f;
    tt_check(RUN(tm_retarget_tracks(m, src, conf, ts, tgt, NULL, tt, 0.3f, TM_FILL_LINEAR | TM_FILL_DESPIKE, 2.0,
                                    &opt, a, ns, ws, wsz, NULL)) == TM_OK,
             "tracks despiked: run");
    memcpy(clean, src, sizeof(float) * ns);
    memcpy(tc, tgt, sizeof(float) * nt);
    tt_check(tm_fill_missing(clean, conf, ts, 0.3f, TM_FILL_LINEAR, NULL) == TM_OK, "tracks despiked: fill");
    tt_check(tm_despike(clean, ts, 0.12f, mask, mlen, filled, NULL) == TM_OK && filled[6] == 3,
             "tracks despiked: the jump found");
    tt_check(tm_despike(tc, tt, 0.0f, mask, mlen, NULL, NULL) == TM_OK,
             "tracks despiked: target");
    tt_check(tm_smooth(clean, 2, ts, 2.0, sm, ns) == TM_OK && tm_smooth(tc, 2, tt, 2.0, tsm, nt) == TM_OK,
             "tracks despiked: smooth");
    tt_check(tm_retarget_pixels(m, sm, ts, tsm, tt, &opt, b, ns, ws, psz, NULL) == TM_OK, "tracks despiked: by hand");
    tt_check(memcmp(a, b, sizeof(float) * ns) == 0, "tracks: equal to fill + despike + smooth + retarget");
    for (i = 30; i < 33; i++) src[(2 * 6) * ts + i] -= 400.0f;
    free(mask);
    free(tsm);
    free(tc);
  }
  tt_check(tm_retarget_tracks(m, src, conf, ts, tgt, NULL, tt, 0.3f, 9, 0.0, &opt, a, ns, ws, wsz, NULL) ==
               TM_INVALID_ARGUMENT,
           "tracks: bad fill mode");
  tt_check(tm_retarget_tracks(m, src, conf, ts, tgt, NULL, tt, 0.3f, TM_FILL_LINEAR, 0.0, &opt, a, ns, ws, psz, NULL) ==
               TM_WORKSPACE_TOO_SMALL,
           "tracks: the pipeline's workspace is not enough");
  for (i = 0; i < ts; i++) conf[4 * ts + i] = 0.0f;
  tt_check(tm_retarget_tracks(m, src, conf, ts, tgt, NULL, tt, 0.3f, TM_FILL_LINEAR, 0.0, &opt, a, ns, ws, wsz, NULL) ==
               TM_MISSING_JOINT,
           "tracks: a joint never seen");
  free(a);
  free(b);
  free(clean);
  free(sm);
  free(conf);
  free(ws);
  free(src);
  free(tgt);
  tt_cases_close(&c);
  tm_model_free(m);
}

static void test_baselines(void) {
  tt_cases c;
  size_t ns, nt, n, ws_bytes = 0;
  float *src, *tgt, *want, *out;
  void *ws;
  char key[32];
  unsigned r;
  open_cases(&c, "baselines");
  src = get(&c, "src", &ns);
  tgt = get(&c, "tgt", &nt);
  out = (float *)malloc(ns * sizeof(float));
  for (r = 0; r <= 8; r++) {
    if (r != 0 && r != 1 && r != 2 && r != 8) continue;
    snprintf(key, sizeof key, "median_r%u", r);
    want = get(&c, key, &n);
    tt_check(RUN(tm_median_filter(src, 2, ns / 30, r, out, ns)) == TM_OK, "median_filter");
    tt_close(key, out, want, n, 1e-4);
    free(want);
  }
  tt_check(tm_limb_norm_robust_workspace_size(ns / 30, nt / 30, &ws_bytes) == TM_OK, "robust size");
  tt_check(ws_bytes == (ns > nt ? ns : nt) * sizeof(float), "robust size is exact");
  ws = ws_alloc(ws_bytes);
  want = get(&c, "robust_r2_q0.9", NULL);
  tt_check(RUN(tm_limb_norm_robust(src, ns / 30, tgt, nt / 30, 2, 0.9, out, ns, ws, ws_bytes)) == TM_OK,
           "limb_norm_robust");
  tt_close("limb_norm_robust", out, want, ns, 1e-3);
  free(want);
  want = get(&c, "limbnorm", NULL);
  tt_check(RUN(tm_limb_norm_robust(src, ns / 30, tgt, nt / 30, 0, 1.0, out, ns, ws, ws_bytes)) == TM_OK,
           "limb_norm_robust(0, 1)");
  tt_close("limb_norm_robust(0, 1) = limb_norm", out, want, ns, 1e-3);
  free(want);
  tt_check(tm_limb_norm_robust(src, ns / 30, tgt, nt / 30, 2, 0.9, out, ns, ws, ws_bytes - 4) ==
               TM_WORKSPACE_TOO_SMALL, "robust: workspace one float short");
  tt_check(tm_limb_norm_robust(src, ns / 30, tgt, nt / 30, 2, 0.9, out, ns - 1, ws, ws_bytes) ==
               TM_BUFFER_TOO_SMALL, "robust: output one float short");
  tt_check(tm_limb_norm_robust(NULL, ns / 30, tgt, nt / 30, 2, 0.9, out, ns, ws, ws_bytes) == TM_NULL_PARAMETER,
           "robust: NULL source");
  tt_check(tm_limb_norm_robust(src, ns / 30, tgt, nt / 30, 9, 0.9, out, ns, ws, ws_bytes) == TM_INVALID_ARGUMENT,
           "robust: radius 9");
  tt_check(tm_limb_norm_robust(src, ns / 30, tgt, nt / 30, 2, 0.0, out, ns, ws, ws_bytes) == TM_INVALID_ARGUMENT,
           "robust: quantile 0");
  tt_check(tm_median_filter(src, 4, ns / 30, 2, out, ns) == TM_INVALID_ARGUMENT, "median: dims 4");
  tt_check(tm_median_filter(src, 2, ns / 30, 2, NULL, ns) == TM_NULL_PARAMETER, "median: NULL out");
  tt_check(tm_limb_norm_robust_workspace_size(SIZE_MAX / 8, 1, &ws_bytes) != TM_OK, "robust size: overflow is an error");
  src[3] = (float)NAN;
  tt_check(tm_limb_norm_robust(src, ns / 30, tgt, nt / 30, 2, 0.9, out, ns, ws, ws_bytes) == TM_NON_FINITE,
           "robust: NaN source");
  free(ws);
  free(out);
  free(src);
  free(tgt);
  tt_cases_close(&c);
}

static void test_errors(void) {
  tm_model *m = load("small_f32"), *none = NULL;
  tt_cases c;
  size_t n, ws_size, frames, len;
  float *src, *tgt, out[30 * 64], bad[30 * 64];
  float ws_buf[1];
  unsigned char *bytes, *cut;
  char msg[128];
  tm_options opt;
  tm_status s;
  size_t i;
  char *ws;
  char path[640];
  uint32_t k;
  open_cases(&c, "small_f32");
  src = get(&c, "p_eq64_src", &n);
  tgt = get(&c, "p_eq64_tgt", NULL);
  tm_options_default(&opt);
  tt_check(RUN(tm_pipeline_workspace_size(m, 64, 64, &opt, &ws_size)) == TM_OK, "ws size");
  ws = (char *)malloc(ws_size + 8);

  /* NULL handles, NULL buffers, NULL out-parameters */
  tt_check(tm_pipeline_workspace_size(NULL, 64, 64, &opt, &ws_size) == TM_NULL_PARAMETER, "null model");
  tt_check(tm_pipeline_workspace_size(m, 64, 64, &opt, NULL) == TM_NULL_PARAMETER, "null out");
  tt_check(tm_retarget_pixels(m, NULL, 64, tgt, 64, &opt, out, 1920, ws, ws_size, NULL) == TM_NULL_PARAMETER,
           "null source");
  tt_check(tm_retarget_pixels(m, src, 64, tgt, 64, &opt, NULL, 1920, ws, ws_size, NULL) == TM_NULL_PARAMETER,
           "null output");
  tt_check(tm_retarget_pixels(m, src, 64, tgt, 64, &opt, out, 1920, NULL, ws_size, NULL) == TM_NULL_PARAMETER,
           "null workspace");
  tt_check(tm_model_new(NULL, 10, NULL, 0, &none) == TM_NULL_PARAMETER && none == NULL, "null bytes");
  tt_check(tm_model_get_info(m, NULL) == TM_NULL_PARAMETER, "null info");
  {
    const char *isa = NULL;
    tt_check(tm_model_isa(m, &isa) == TM_OK && isa &&
                 (!strcmp(isa, "avx512") || !strcmp(isa, "avx2") || !strcmp(isa, "generic")),
             "model isa names its kernels");
    tt_check(tm_model_isa(NULL, &isa) == TM_NULL_PARAMETER, "null model for isa");
    tt_check(tm_model_isa(m, NULL) == TM_NULL_PARAMETER, "null isa out");
  }
  tt_check(tm_options_default(NULL) == TM_NULL_PARAMETER, "null options");
  /* short and misaligned buffers */
  tt_check(tm_retarget_pixels(m, src, 64, tgt, 64, &opt, out, 1919, ws, ws_size, NULL) == TM_BUFFER_TOO_SMALL,
           "short output");
  tt_check(tm_retarget_pixels(m, src, 64, tgt, 64, &opt, out, 1920, ws, ws_size - 4, NULL) ==
               TM_WORKSPACE_TOO_SMALL,
           "short workspace");
  tt_check(tm_retarget_pixels(m, src, 64, tgt, 64, &opt, out, 1920, ws + 1, ws_size, NULL) == TM_MISALIGNED,
           "misaligned workspace");
  tt_check(tm_retarget_pixels(m, (const float *)((const char *)src + 2), 64, tgt, 64, &opt, out, 1920, ws,
                              ws_size, NULL) == TM_MISALIGNED,
           "misaligned input");
  tt_check(tm_retarget_pixels(m, src, 64, tgt, 64, &opt, out, 1920, ws_buf, sizeof ws_buf, NULL) ==
               TM_WORKSPACE_TOO_SMALL,
           "tiny workspace");
  /* NaN/Inf, bad lengths, bad enums, bad heights */
  memcpy(bad, src, sizeof bad);
  bad[77] = (float)NAN;
  tt_check(tm_retarget_pixels(m, bad, 64, tgt, 64, &opt, out, 1920, ws, ws_size, NULL) == TM_NON_FINITE, "NaN");
  bad[77] = (float)INFINITY;
  tt_check(tm_retarget_pixels(m, src, 64, bad, 64, &opt, out, 1920, ws, ws_size, NULL) == TM_NON_FINITE, "Inf");
  tt_check(tm_retarget_pixels(m, src, 0, tgt, 64, &opt, out, 1920, ws, ws_size, NULL) == TM_SEQUENCE_TOO_SHORT,
           "zero frames");
  tt_check(tm_retarget_pixels(m, src, (size_t)-1, tgt, 64, &opt, out, 1920, ws, ws_size, NULL) ==
               TM_INVALID_ARGUMENT,
           "overflowing length");
  opt.units = 7;
  tt_check(tm_retarget_pixels(m, src, 64, tgt, 64, &opt, out, 1920, ws, ws_size, NULL) == TM_INVALID_ARGUMENT,
           "bad units");
  tm_options_default(&opt);
  opt.source_height = -1;
  tt_check(tm_retarget_pixels(m, src, 64, tgt, 64, &opt, out, 1920, ws, ws_size, NULL) == TM_INVALID_ARGUMENT,
           "bad height");
  tm_options_default(&opt);
  opt.use_angles = 1;
  opt.angles[0] = NAN;
  s = tm_retarget_pixels(m, src, 64, tgt, 64, &opt, out, 1920, ws, ws_size, NULL);
  tt_check(s == TM_NON_FINITE || s == TM_WORKSPACE_TOO_SMALL, "NaN angle");
  tt_check(tm_code_len(m, 9, 64, &len) == TM_INVALID_ARGUMENT, "bad part");
  tt_check(tm_code_len(m, TM_PART_BODY, 3, &len) == TM_SEQUENCE_TOO_SHORT, "short body");
  tt_check(tm_retarget_workspace_size(m, 62, 64, &len) == TM_INVALID_LENGTH, "odd motion length");
  tt_check(tm_encode_pooled(m, TM_PART_MOTION, src, 1, 64, out, 1, out, 1, ws, ws_size) == TM_INVALID_ARGUMENT,
           "motion is not pooled");
  tt_check(tm_encode_motion(m, src, 0, 64, out, 1920, ws, ws_size) == TM_INVALID_ARGUMENT, "zero batch");
  tt_check(tm_postprocess(m, src, 4, 64, NULL, 1.0, out, 1920) == TM_INVALID_ARGUMENT, "bad dims");
  tt_check(tm_scale_limbs(src, 2, 64, 1.0, NULL, out, 1920) == TM_NULL_PARAMETER, "null scales");
  /* Malformed weight files: truncated at many points, garbage, a wrong header length. */
  snprintf(path, sizeof path, "%s/small_f32.safetensors", dir);
  bytes = tt_read_file(path, &len);
  cut = (unsigned char *)malloc(len);
  for (i = 0; i < len; i += (i < 4096 ? (quick ? 97 : 7) : 4093)) {
    memcpy(cut, bytes, i);
    none = NULL;
    s = tm_model_new(cut, i, msg, sizeof msg, &none);
    tt_check(s != TM_OK && none == NULL && strlen(msg) > 0, "truncated file refused");
  }
  memcpy(cut, bytes, len);
  for (i = 8; i < 400; i += 13) {
    cut[i] = (unsigned char)'{';
    none = NULL;
    s = tm_model_new(cut, len, NULL, 0, &none);
    /* A '{' inside a string value still parses; anything else must be refused cleanly. */
    tt_check(s == TM_OK ? none != NULL : (s <= TM_ALLOCATION_FAILED && s != TM_PANIC && none == NULL),
             "corrupt header handled");
    tm_model_free(none);
  }
  memcpy(cut, bytes, len);
  memset(cut, 0xff, 8);
  tt_check(tm_model_new(cut, len, msg, 4, &none) == TM_INVALID_FILE && strlen(msg) == 3, "bad header length");
  free(cut);
  free(bytes);
  /* status strings for every value, known or not */
  for (k = 0; k < 40; k++) tt_check(tm_status_str(k) != NULL && strlen(tm_status_str(k)) > 0, "status str");
  tt_check(strcmp(tm_status_str(TM_OK), "ok") == 0, "ok string");
  tt_check(strcmp(tm_status_str(1000), "unknown status") == 0, "unknown string");
  /* Every status the header declares has its own message (none falls to "unknown"). */
  for (k = TM_OK; k <= TM_MISSING_JOINT; k++)
    tt_check(strcmp(tm_status_str(k), "unknown status") != 0, "every declared status has a message");
  tt_check(strcmp(tm_status_str(TM_MISSING_JOINT + 1), "unknown status") == 0, "past the last status");
  /* freeing NULL is fine */
  tm_model_free(NULL);
  tm_target_free(NULL);
  (void)frames;
  free(ws);
  free(src);
  free(tgt);
  tt_cases_close(&c);
  tm_model_free(m);
}

/* The header's general promises: a buffer a call writes may not overlap another of its
 * buffers; finite inputs too large for float are TM_NON_FINITE, never infinities; a size
 * query refuses what its run refuses; a task plan of another model (or edited) is refused;
 * the size query of a static model checks the file as tm_model_new() does. */
static void test_promises(void) {
  tm_model *m = load("small_f32"), *off = load("official_f16"), *none = NULL;
  tt_cases c;
  size_t n, wsz, sz, len, i, code_len, frames;
  float *src, *tgt, *buf, *out;
  double start[2], ones[8];
  tm_options opt;
  tm_task_plan plan, edited;
  unsigned char *bytes;
  char path[640], msg[128];
  tm_status s, s2;
  void *ws;
  open_cases(&c, "small_f32");
  src = get(&c, "p_eq64_src", &n);
  tgt = get(&c, "p_eq64_tgt", NULL);
  buf = (float *)malloc(sizeof(float) * 2 * n);
  out = (float *)malloc(sizeof(float) * n);
  for (i = 0; i < 8; i++) ones[i] = 1.0;
  memcpy(buf, src, sizeof(float) * n);
  /* Overlaps: in place, partly, the output inside the workspace; adjacent is fine. */
  tt_check(tm_smooth(buf, 2, 64, 2.0, buf, n) == TM_INVALID_ARGUMENT, "overlap: smooth in place refused");
  tt_check(tm_smooth(buf, 2, 64, 2.0, buf + 30, n) == TM_INVALID_ARGUMENT, "overlap: partial overlap refused");
  tt_check(tm_smooth(buf, 2, 64, 2.0, buf + n, n) == TM_OK, "overlap: adjacent buffers run");
  tt_check(tm_scale_limbs(buf, 2, 64, 1.0, ones, buf, n) == TM_INVALID_ARGUMENT, "overlap: scale_limbs in place");
  tt_check(memcmp(buf, src, sizeof(float) * n) == 0, "overlap: nothing written when refused");
  tm_options_default(&opt);
  tm_pipeline_workspace_size(m, 64, 64, &opt, &wsz);
  ws = ws_alloc(wsz);
  tt_check(tm_retarget_pixels(m, src, 64, tgt, 64, &opt, (float *)ws, n, ws, wsz, NULL) == TM_INVALID_ARGUMENT,
           "overlap: output inside the workspace refused");
  tt_check(tm_retarget_pixels(m, src, 64, src, 64, &opt, out, n, ws, wsz, NULL) == TM_OK,
           "overlap: one buffer read twice runs");
  /* Finite but too large for float at this scale. */
  memcpy(buf, src, sizeof(float) * n);
  buf[3] = 3e38f;
  s = tm_preprocess(m, buf, 64, 1.0, out, n, start);
  tt_check(s == TM_NON_FINITE, "too large: preprocess refused");
  tt_check(tm_scale_limbs(src, 2, 64, 1e300, ones, out, n) == TM_NON_FINITE, "too large: scale_limbs refused");
  for (i = 0; i < n; i++) buf[i] = 3e38f;
  tm_encode_workspace_size(m, TM_PART_MOTION, 64, &sz);
  tm_code_len(m, TM_PART_MOTION, 64, &code_len);
  {
    tm_model_info info;
    float *codes;
    void *ews = ws_alloc(sz);
    tm_model_get_info(m, &info);
    codes = (float *)malloc(sizeof(float) * info.motion_channels * code_len);
    tt_check(tm_encode_motion(m, buf, 1, 64, codes, info.motion_channels * code_len, ews, sz) == TM_NON_FINITE,
             "too large: encode_motion refused");
    free(codes);
    free(ews);
  }
  /* Size queries refuse what their runs refuse. */
  opt.use_angles = 1;
  tt_check(tm_joints3d_workspace_size(m, 64, 64, &opt, &sz) == TM_INVALID_ARGUMENT, "query: 3D with a view");
  tm_options_default(&opt);
  opt.official_length = 1;
  tt_check(tm_source_workspace_size(m, 64, &opt, &sz) == TM_INVALID_ARGUMENT, "query: onto a target, cut");
  tt_check(tm_source_joints3d_workspace_size(m, 64, &opt, &sz) == TM_INVALID_ARGUMENT, "query: 3D onto a target, cut");
  tt_check(tm_limb_norm_robust_workspace_size(0, 64, &sz) == TM_SEQUENCE_TOO_SHORT, "query: robust, 0 frames");
  /* Decoded lengths: 4 frames a code step for the small model, 8 for the official one. */
  tt_check(tm_decoded_frames(m, code_len, &frames) == TM_OK && frames == 64, "decoded frames (small)");
  tt_check(tm_decoded_frames(off, 8, &frames) == TM_OK && frames == 64, "decoded frames (official)");
  tt_check(tm_decoded_frames(NULL, 8, &frames) == TM_NULL_PARAMETER, "decoded frames: null model");
  /* Task plans: another model's, or edited. */
  tt_check(tm_retarget_task_plan(off, 64, 40, 1, &plan) == TM_OK, "plan (official)");
  {
    size_t tws;
    void *w;
    tm_retarget_workspace_size(m, 64, 40, &tws);
    if (plan.workspace_size > tws) tws = plan.workspace_size;
    w = ws_alloc(tws);
    tt_check(tm_retarget_task_run(m, &plan, 0, 0, src, tgt, out, n, w, tws) == TM_INVALID_ARGUMENT,
             "plan of another model refused");
    edited = plan;
    edited.stages = 99;
    tt_check(tm_retarget_task_run(off, &edited, 0, 0, src, tgt, out, n, w, tws) == TM_INVALID_ARGUMENT,
             "edited plan refused");
    edited = plan;
    edited.workspace_size += 64;
    tt_check(tm_retarget_task_run(off, &edited, 0, 0, src, tgt, out, n, w, tws) == TM_INVALID_ARGUMENT,
             "plan with another workspace size refused");
    free(w);
  }
  /* The loader's rules, the static size query's too: NULL bytes; a NaN weight. */
  tt_check(tm_model_new(NULL, 0, NULL, 0, &none) == TM_NULL_PARAMETER && none == NULL, "null bytes, length 0");
  tt_check(tm_model_storage_size(NULL, 0, &sz) == TM_NULL_PARAMETER, "storage size: null bytes");
  snprintf(path, sizeof path, "%s/small_f32.safetensors", dir);
  bytes = tt_read_file(path, &len);
  {
    float nan = (float)NAN;
    memcpy(bytes + len - 4, &nan, 4); /* the last value of the data: a weight */
  }
  s = tm_model_new(bytes, len, msg, sizeof msg, &none);
  s2 = tm_model_storage_size(bytes, len, &sz);
  tt_check(s == TM_BAD_TENSOR && s2 == s && none == NULL, "a NaN weight: refused by new and by the size query");
  free(bytes);
  free(ws);
  free(buf);
  free(out);
  free(src);
  free(tgt);
  tt_cases_close(&c);
  tm_model_free(off);
  tm_model_free(m);
}

/* One target encoded once, many sources: the same numbers as the all-in-one call. */
static void test_target_reuse(void) {
  tm_model *m = load("official_f16");
  tt_cases c;
  tm_target *t = NULL;
  tm_options opt;
  tm_model_info info;
  size_t n, nt, ws_size, frames, k;
  float *tgt, *src, *a, *b, *want, *body;
  void *ws;
  const char *keys[] = {"eq64", "neq", "short", "long"};
  open_cases(&c, "official_f16");
  tgt = get(&c, "p_eq64_tgt", &nt);
  RUN(tm_model_get_info(m, &info));
  tm_target_workspace_size(m, nt / 30, &ws_size);
  ws = ws_alloc(ws_size);
  tt_check(tm_target_new(m, tgt, nt / 30, 1080.0, ws, ws_size, &t) == TM_OK && t != NULL, "target_new");
  free(ws);
  body = (float *)malloc(sizeof(float) * info.body_channels);
  tt_check(tm_target_body_code(t, body, info.body_channels) == TM_OK, "body code");
  tt_check(tm_target_body_code(t, body, info.body_channels - 1) == TM_BUFFER_TOO_SMALL, "short body code");
  for (k = 0; k < 4; k++) {
    char key[64];
    snprintf(key, sizeof key, "p_%s_src", keys[k]);
    src = get(&c, key, &n);
    a = (float *)malloc(sizeof(float) * n);
    b = (float *)malloc(sizeof(float) * n);
    tm_options_default(&opt);
    opt.source_height = 720;
    opt.target_height = 1080;
    opt.units = k % 2 ? TM_UNITS_TARGET : TM_UNITS_SOURCE;
    tm_source_workspace_size(m, n / 30, &opt, &ws_size);
    ws = ws_alloc(ws_size);
    tt_check(RUN(tm_target_retarget(m, t, src, n / 30, &opt, a, n, ws, ws_size, &frames)) == TM_OK &&
                 frames * 30 == n,
             "target_retarget");
    free(ws);
    tm_pipeline_workspace_size(m, n / 30, nt / 30, &opt, &ws_size);
    ws = ws_alloc(ws_size);
    tt_check(RUN(tm_retarget_pixels(m, src, n / 30, tgt, nt / 30, &opt, b, n, ws, ws_size, NULL)) == TM_OK,
             "retarget_pixels");
    tt_check(memcmp(a, b, sizeof(float) * n) == 0, "reused target gives identical numbers");
    free(ws);
    free(a);
    free(b);
    free(src);
  }
  { /* 3D joints onto the encoded target: tm_retarget_joints3d()'s numbers; to metres */
    size_t n3, sz2;
    float *j3, *j3b, *metres;
    double scale = 0;
    src = get(&c, "p_neq_src", &n);
    n3 = 45 * (n / 30);
    j3 = (float *)malloc(sizeof(float) * n3);
    j3b = (float *)malloc(sizeof(float) * n3);
    metres = (float *)malloc(sizeof(float) * n3);
    tm_options_default(&opt);
    opt.source_height = 720;
    opt.units = TM_UNITS_TARGET;
    tt_check(RUN(tm_source_joints3d_workspace_size(m, n / 30, &opt, &ws_size)) == TM_OK, "source joints3d size");
    ws = ws_alloc(ws_size);
    tt_check(RUN(tm_target_retarget_joints3d(m, t, src, n / 30, &opt, j3, n3, ws, ws_size, &frames)) == TM_OK &&
                 frames == n / 30,
             "target_retarget_joints3d");
    free(ws);
    opt.target_height = 1080;
    tm_joints3d_workspace_size(m, n / 30, nt / 30, &opt, &sz2);
    ws = ws_alloc(sz2);
    tt_check(RUN(tm_retarget_joints3d(m, src, n / 30, tgt, nt / 30, &opt, j3b, n3, ws, sz2, NULL)) == TM_OK,
             "joints3d one-shot");
    tt_check(memcmp(j3, j3b, sizeof(float) * n3) == 0, "joints3d: encoded target gives identical numbers");
    free(ws);
    tt_check(RUN(tm_joints3d_to_metres(j3, n / 30, 1.75, metres, n3, &scale)) == TM_OK && scale > 0, "to metres");
    tt_check(fabs(metres[(8 * 3) * (n / 30)]) < 1e-5 && fabs(metres[(8 * 3 + 2) * (n / 30)]) < 1e-5,
             "metres: first mid-hip is the origin in x and z");
    tt_check(tm_joints3d_to_metres(j3, n / 30, -1.0, metres, n3, NULL) == TM_INVALID_ARGUMENT, "metres: bad stature");
    tt_check(tm_joints3d_to_metres(NULL, n / 30, 1.75, metres, n3, NULL) == TM_NULL_PARAMETER, "metres: null");
    tt_check(tm_joints3d_to_metres(j3, n / 30, 1.75, metres, n3 - 1, NULL) == TM_BUFFER_TOO_SMALL,
             "metres: short output");
    tt_check(tm_joints3d_to_metres(j3, 0, 1.75, metres, n3, NULL) == TM_SEQUENCE_TOO_SHORT, "metres: 0 frames");
    free(j3);
    free(j3b);
    free(metres);
    free(src);
  }
  /* and against PyTorch for the equal-length case */
  src = get(&c, "p_eq64_src", &n);
  want = get(&c, "p_eq64_out", NULL);
  a = (float *)malloc(sizeof(float) * n);
  tm_options_default(&opt);
  opt.source_height = 720;
  tm_source_workspace_size(m, 64, &opt, &ws_size);
  ws = ws_alloc(ws_size);
  tt_check(RUN(tm_target_retarget(m, t, src, 64, &opt, a, n, ws, ws_size, NULL)) == TM_OK, "eq64 via target");
  tt_close("reused target vs PyTorch", a, want, n, 1e-2);
  opt.official_length = 1;
  tt_check(tm_target_retarget(m, t, src, 64, &opt, a, n, ws, ws_size, NULL) == TM_INVALID_ARGUMENT,
           "official length refused with a target");
  tt_check(tm_target_retarget(m, NULL, src, 64, &opt, a, n, ws, ws_size, NULL) == TM_NULL_PARAMETER, "null target");
  free(ws);
  free(a);
  free(src);
  free(want);
  free(body);
  free(tgt);
  tm_target_free(t);
  tt_cases_close(&c);
  tm_model_free(m);
}

/* Threads sharing one model, each with its own workspace, give identical numbers. */
typedef struct job {
  const tm_model *m;
  const float *src, *tgt;
  size_t ts, tt, ws_size;
  const float *expect;
  int ok;
} job;

static void *worker(void *arg) {
  job *j = (job *)arg;
  void *ws = ws_alloc(j->ws_size);
  float *out = (float *)malloc(sizeof(float) * 30 * j->ts);
  tm_options opt;
  int r;
  tm_options_default(&opt);
  opt.units = TM_UNITS_TARGET;
  j->ok = 1;
  for (r = 0; r < (quick ? 2 : 20); r++) {
    if (tm_retarget_pixels(j->m, j->src, j->ts, j->tgt, j->tt, &opt, out, 30 * j->ts, ws, j->ws_size, NULL) !=
            TM_OK ||
        memcmp(out, j->expect, sizeof(float) * 30 * j->ts) != 0)
      j->ok = 0;
  }
  free(ws);
  free(out);
  return NULL;
}

/* Stress: 8 threads x M calls on one shared model and one shared target, rotating over six
 * entry points (pixels, encoded target, 3D joints both ways, learning space, a baseline),
 * each result compared bit for bit with the single-threaded one. Run under ASan+UBSan and
 * valgrind too (fewer calls there: TT_QUICK). */
#define STRESS_KINDS 6
typedef struct stress {
  const tm_model *m;
  const tm_target *t;
  const float *src, *tgt, *x, *xb;
  size_t ts, tt, ws_size, out_len;
  const float *expect[STRESS_KINDS];
  size_t expect_len[STRESS_KINDS];
  int id, calls, ok;
} stress;

static tm_status stress_call(const stress *s, int kind, float *out, void *ws) {
  tm_options opt;
  tm_options_default(&opt);
  opt.source_height = 1080;
  opt.target_height = 720;
  opt.units = TM_UNITS_TARGET;
  switch (kind) {
    case 0: return tm_retarget_pixels(s->m, s->src, s->ts, s->tgt, s->tt, &opt, out, s->out_len, ws, s->ws_size, NULL);
    case 1: return tm_target_retarget(s->m, s->t, s->src, s->ts, &opt, out, s->out_len, ws, s->ws_size, NULL);
    case 2: return tm_retarget_joints3d(s->m, s->src, s->ts, s->tgt, s->tt, &opt, out, s->out_len, ws, s->ws_size, NULL);
    case 3: return tm_target_retarget_joints3d(s->m, s->t, s->src, s->ts, &opt, out, s->out_len, ws, s->ws_size, NULL);
    case 4: return tm_retarget(s->m, s->x, s->xb, 1, 64, 40, out, s->out_len, ws, s->ws_size);
    default: return tm_limb_norm_robust(s->src, s->ts, s->tgt, s->tt, 2, 0.9, out, s->out_len, ws, s->ws_size);
  }
}

static void *stress_worker(void *arg) {
  stress *s = (stress *)arg;
  void *ws = ws_alloc(s->ws_size);
  float *out = (float *)malloc(sizeof(float) * s->out_len);
  int r;
  s->ok = 1;
  for (r = 0; r < s->calls; r++) {
    int kind = (s->id + r) % STRESS_KINDS;
    if (stress_call(s, kind, out, ws) != TM_OK ||
        memcmp(out, s->expect[kind], sizeof(float) * s->expect_len[kind]) != 0)
      s->ok = 0;
  }
  free(ws);
  free(out);
  return NULL;
}

static void test_stress(void) {
  tm_model *m = load("official_f16");
  tt_cases c;
  tm_target *t = NULL;
  tm_options opt;
  size_t ns, nt, sz, i, k;
  float *expect[STRESS_KINDS];
  pthread_t th[8];
  stress base, jobs[8];
  void *ws;
  open_cases(&c, "official_f16");
  memset(&base, 0, sizeof base);
  base.m = m;
  base.src = get(&c, "p_long_src", &ns);
  base.tgt = get(&c, "p_long_tgt", &nt);
  base.x = get(&c, "x", NULL);
  base.xb = get(&c, "x_body", NULL);
  base.ts = ns / 30;
  base.tt = nt / 30;
  base.out_len = 45 * base.ts;
  tm_options_default(&opt);
  opt.source_height = 1080;
  opt.target_height = 720;
  opt.units = TM_UNITS_TARGET;
  /* one workspace size that fits every entry point */
  base.ws_size = 0;
  tm_pipeline_workspace_size(m, base.ts, base.tt, &opt, &sz);
  if (sz > base.ws_size) base.ws_size = sz;
  tm_joints3d_workspace_size(m, base.ts, base.tt, &opt, &sz);
  if (sz > base.ws_size) base.ws_size = sz;
  tm_target_workspace_size(m, base.tt, &sz);
  if (sz > base.ws_size) base.ws_size = sz;
  tm_retarget_workspace_size(m, 64, 40, &sz);
  if (sz > base.ws_size) base.ws_size = sz;
  tm_limb_norm_robust_workspace_size(base.ts, base.tt, &sz);
  if (sz > base.ws_size) base.ws_size = sz;
  ws = ws_alloc(base.ws_size);
  tt_check(tm_target_new(m, base.tgt, base.tt, 720, ws, base.ws_size, &t) == TM_OK, "stress: target");
  base.t = t;
  for (k = 0; k < STRESS_KINDS; k++) {
    expect[k] = (float *)malloc(sizeof(float) * base.out_len);
    tt_check(stress_call(&base, (int)k, expect[k], ws) == TM_OK, "stress: single-threaded run");
    base.expect[k] = expect[k];
    base.expect_len[k] = k == 2 || k == 3 ? 45 * base.ts : (k == 4 ? 30 * 64 : 30 * base.ts);
  }
  free(ws);
  for (i = 0; i < 8; i++) {
    jobs[i] = base;
    jobs[i].id = (int)i;
    jobs[i].calls = quick ? 6 : 24;
    pthread_create(&th[i], NULL, stress_worker, &jobs[i]);
  }
  for (i = 0; i < 8; i++) {
    pthread_join(th[i], NULL);
    tt_check(jobs[i].ok, "stress: every call of every thread equals the single-threaded result");
  }
  for (k = 0; k < STRESS_KINDS; k++) free(expect[k]);
  free((void *)base.src);
  free((void *)base.tgt);
  free((void *)base.x);
  free((void *)base.xb);
  tm_target_free(t);
  tt_cases_close(&c);
  tm_model_free(m);
}

/* A batch on N threads from C (the README's pattern): the items cut into contiguous
 * chunks, each thread running tm_retarget_grouped on its chunk with its own workspace. */
typedef struct chunk {
  const tm_model *m;
  const float *src, *tgt;
  size_t items, ts, tt, group;
  float *out;
  tm_status status;
} chunk;

static void *run_chunk(void *arg) {
  chunk *c = (chunk *)arg;
  size_t ws_size = 0;
  void *ws;
  c->status = tm_retarget_grouped_workspace_size(c->m, c->ts, c->tt, c->group, &ws_size);
  if (c->status != TM_OK) return NULL;
  ws = ws_alloc(ws_size);
  c->status = tm_retarget_grouped(c->m, c->src, c->tgt, c->items, c->ts, c->tt, c->group, c->out,
                                  c->items * 30 * c->ts, ws, ws_size);
  free(ws);
  return NULL;
}

static void test_batch_threads(void) {
  tm_model *m = load("official_f16");
  tt_cases c;
  size_t nx, nb, ws_size, batch, threads, t;
  float *x, *xb, *one, *par, *want;
  void *ws;
  open_cases(&c, "official_f16");
  x = get(&c, "x", &nx);
  xb = get(&c, "x_body", &nb);
  want = get(&c, "retarget", NULL);
  batch = nx / (30 * 64);
  one = (float *)malloc(sizeof(float) * nx);
  par = (float *)malloc(sizeof(float) * nx);
  tm_retarget_workspace_size(m, 64, 40, &ws_size);
  ws = ws_alloc(ws_size);
  tt_check(tm_retarget(m, x, xb, batch, 64, 40, one, nx, ws, ws_size) == TM_OK, "batch: one thread");
  tt_close("batch: one thread vs PyTorch", one, want, nx, 1e-4);
  for (threads = 1; threads <= 3; threads++) {
    pthread_t th[3];
    chunk ch[3];
    size_t per = (batch + threads - 1) / threads;
    for (t = 0; t < threads; t++) {
      size_t a = t * per < batch ? t * per : batch, b = (t + 1) * per < batch ? (t + 1) * per : batch;
      ch[t].m = m;
      ch[t].src = x + a * 30 * 64;
      ch[t].tgt = xb + a * 30 * 40;
      ch[t].items = b - a;
      ch[t].ts = 64;
      ch[t].tt = 40;
      ch[t].group = 2;
      ch[t].out = par + a * 30 * 64;
      ch[t].status = TM_OK;
      if (b > a) pthread_create(&th[t], NULL, run_chunk, &ch[t]);
    }
    for (t = 0; t < threads; t++) {
      if (ch[t].items > 0) {
        pthread_join(th[t], NULL);
        tt_check(ch[t].status == TM_OK, "batch chunk ran");
      }
    }
    tt_check(memcmp(one, par, sizeof(float) * nx) == 0, "batch on threads is bit-identical to one thread");
  }
  free(ws);
  free(x);
  free(xb);
  free(one);
  free(par);
  free(want);
  tt_cases_close(&c);
  tm_model_free(m);
}

/* A live stream equals tm_target_retarget() of the whole clip with the same view code. */
static void test_stream(void) {
  tm_model *m = load("official_f16");
  tt_cases c;
  tm_model_info info;
  tm_target *t = NULL;
  tm_stream *st = NULL;
  tm_options opt;
  tm_stream_options sopt;
  size_t ns, nt, ts, tsz, vsz, ssz, psz, lat = 0, n, got = 0, i, j;
  float *src, *tgt, *want, *out, *buf, *view, frame[30];
  unsigned char *raw, *mem;
  void *ws;
  double worst = 0;
  open_cases(&c, "official_f16");
  src = get(&c, "p_long_src", &ns);
  tgt = get(&c, "p_long_tgt", &nt);
  ts = ns / 30;
  tm_model_get_info(m, &info);
  tm_options_default(&opt);
  opt.source_height = 1080;
  opt.target_height = 720;
  opt.units = TM_UNITS_SOURCE;
  tt_check(tm_stream_options_default(&sopt) == TM_OK && sopt.size == sizeof sopt && sopt.source_height == 512,
           "stream options: defaults");
  sopt.source_height = 1080;
  sopt.units = TM_UNITS_SOURCE;
  tt_check(tm_target_workspace_size(m, nt / 30, &tsz) == TM_OK && tm_source_view_workspace_size(m, ts, &vsz) == TM_OK &&
               tm_source_workspace_size(m, ts, &opt, &psz) == TM_OK,
           "stream: sizes");
  ws = ws_alloc(tsz > vsz ? (tsz > psz ? tsz : psz) : (vsz > psz ? vsz : psz));
  tt_check(tm_target_new(m, tgt, nt / 30, 720, ws, tsz, &t) == TM_OK, "stream: target");
  view = (float *)malloc(sizeof(float) * info.view_channels);
  tt_check(RUN(tm_source_view_code(m, src, ts, 1080, view, info.view_channels, ws, vsz)) == TM_OK, "stream: view code");
  want = (float *)malloc(sizeof(float) * ns);
  tt_check(tm_target_retarget(m, t, src, ts, &opt, want, ns, ws, psz, NULL) == TM_OK, "stream: offline");
  tt_check(tm_stream_latency(m, &lat) == TM_OK && lat >= 40 && lat <= 56, "stream: latency");
  tt_check(tm_stream_state_size(m, &ssz) == TM_OK, "stream: state size");
  raw = (unsigned char *)malloc(ssz + TM_STREAM_ALIGN);
  mem = raw + ((TM_STREAM_ALIGN - (uintptr_t)raw % TM_STREAM_ALIGN) % TM_STREAM_ALIGN);
  tt_check(tm_stream_init(m, t, view, info.view_channels, &sopt, mem, ssz - 1, &st) == TM_WORKSPACE_TOO_SMALL,
           "stream: short memory");
  tt_check(tm_stream_init(m, t, view, info.view_channels, &sopt, mem + 4, ssz, &st) == TM_MISALIGNED,
           "stream: misaligned memory");
  sopt.units = 7;
  tt_check(tm_stream_init(m, t, view, info.view_channels, &sopt, mem, ssz, &st) == TM_INVALID_ARGUMENT,
           "stream: unknown units");
  sopt.units = TM_UNITS_SOURCE;
  sopt.size = 8;
  tt_check(tm_stream_init(m, t, view, info.view_channels, &sopt, mem, ssz, &st) == TM_INVALID_ARGUMENT,
           "stream: options size below the first version");
  sopt.size = sizeof sopt;
  tt_check(tm_stream_init(m, t, view, info.view_channels, &sopt, mem, ssz, &st) == TM_OK, "stream: init");
  out = (float *)malloc(sizeof(float) * ns);
  buf = (float *)malloc(sizeof(float) * 30 * (lat + 16));
  {
    /* The frame read from the buffer the call writes: refused before anything is read, the
     * frame not taken (also with confidences; and the next push is not refused by a span
     * the refused one left behind). */
    for (j = 0; j < 30; j++) buf[j] = src[j * ts];
    tt_check(tm_stream_push(st, buf, buf, 30 * (lat + 1), &n) == TM_INVALID_ARGUMENT, "stream: frame == out refused");
    tt_check(tm_stream_push(st, buf + 30, buf, 30 * (lat + 1), &n) == TM_INVALID_ARGUMENT,
             "stream: frame inside out refused");
    tt_check(tm_stream_push_confidence(st, frame, buf, 0.5f, buf, 30 * (lat + 1), &n) == TM_INVALID_ARGUMENT,
             "stream: conf == out refused");
  }
  {
    /* Each frame read from the previous push's output buffer (a buffer that call wrote, and
     * this call only reads): accepted. */
    float *bufs[2];
    bufs[0] = buf;
    bufs[1] = (float *)malloc(sizeof(float) * 30 * (lat + 16));
    for (i = 0; i < ts; i++) {
      float *o = bufs[i % 2], *in = bufs[(i + 1) % 2];
      for (j = 0; j < 30; j++) in[j] = src[j * ts + i];
      tt_check(RUN(tm_stream_push(st, in, o, 30 * (lat + 1), &n)) == TM_OK, "stream: push");
      memcpy(out + 30 * got, o, sizeof(float) * 30 * n);
      got += n;
      tt_check(i + 1 - got <= lat, "stream: a frame within the latency");
    }
    for (j = 0; j < 30; j++) frame[j] = src[j * ts + ts - 1];
    free(bufs[1]);
  }
  { /* at the clip's end, provisional frames with lag 0 are what flush gives */
    float *prov = (float *)malloc(sizeof(float) * 30 * (lat + 16));
    size_t k = 0;
    tt_check(RUN(tm_stream_provisional(st, 0, prov, 30 * (lat + 16), &k)) == TM_OK && k == ts - got,
             "stream: provisional frames");
    tt_check(tm_stream_provisional(st, 0, prov, 0, &k) == TM_BUFFER_TOO_SMALL, "stream: provisional, short output");
    tt_check(RUN(tm_stream_flush(st, buf, 30 * (lat + 16), &n)) == TM_OK && n == k, "stream: flush");
    tt_check(memcmp(prov, buf, sizeof(float) * 30 * n) == 0, "stream: provisional(0) at the end = flush");
    tt_check(tm_stream_provisional(st, 0, prov, 30 * (lat + 16), &k) == TM_INVALID_ARGUMENT,
             "stream: provisional after flush");
    free(prov);
  }
  memcpy(out + 30 * got, buf, sizeof(float) * 30 * n);
  got += n;
  tt_check(got == ts, "stream: every frame once");
  for (i = 0; i < ts; i++)
    for (j = 0; j < 30; j++) {
      double d = fabs((double)out[30 * i + j] - want[j * ts + i]);
      if (d > worst) worst = d;
    }
  tt_check(worst <= 1e-3, "stream equals the offline retarget");
  tt_check(tm_stream_push(st, frame, buf, 30 * (lat + 1), &n) == TM_INVALID_ARGUMENT, "stream: push after flush");
  {
    /* Detector frames with confidences: a joint missing (NaN) in every third frame after the
     * first is its last confident position, so the stream equals one fed the filled frames. */
    unsigned char *raw2 = (unsigned char *)malloc(ssz + TM_STREAM_ALIGN);
    unsigned char *mem2 = raw2 + ((TM_STREAM_ALIGN - (uintptr_t)raw2 % TM_STREAM_ALIGN) % TM_STREAM_ALIGN);
    tm_stream *a = NULL, *b = NULL;
    float conf[15], held[30], fa[30], *oa = (float *)malloc(sizeof(float) * 30 * (lat + 16));
    float *ob = (float *)malloc(sizeof(float) * 30 * (lat + 16));
    size_t na = 0, nb = 0, same = 1;
    tt_check(tm_stream_init(m, t, view, info.view_channels, &sopt, mem, ssz, &a) == TM_OK &&
                 tm_stream_init(m, t, view, info.view_channels, &sopt, mem2, ssz, &b) == TM_OK,
             "stream: two streams");
    for (j = 0; j < 15; j++) conf[j] = 0.9f;
    conf[4] = 0.0f;
    for (j = 0; j < 30; j++) frame[j] = src[j * ts];
    tt_check(tm_stream_push_confidence(a, frame, conf, 0.3f, oa, 30 * (lat + 16), &na) == TM_MISSING_JOINT,
             "stream: a joint never seen is refused");
    for (i = 0; i < ts; i++) {
      for (j = 0; j < 30; j++) frame[j] = fa[j] = src[j * ts + i];
      conf[4] = (i > 0 && i % 3 == 0) ? 0.0f : 0.9f;
      if (conf[4] < 0.3f) {
        frame[8] = frame[9] = NAN;
        fa[8] = held[8];
        fa[9] = held[9];
      }
      memcpy(held, fa, sizeof held);
      tt_check(RUN(tm_stream_push_confidence(a, frame, conf, 0.3f, oa, 30 * (lat + 16), &na)) == TM_OK &&
                   RUN(tm_stream_push(b, fa, ob, 30 * (lat + 16), &nb)) == TM_OK && na == nb,
               "stream: push with confidences");
      if (memcmp(oa, ob, sizeof(float) * 30 * na) != 0) same = 0;
    }
    tt_check(tm_stream_flush(a, oa, 30 * (lat + 16), &na) == TM_OK && tm_stream_flush(b, ob, 30 * (lat + 16), &nb) == TM_OK &&
                 na == nb && memcmp(oa, ob, sizeof(float) * 30 * na) == 0 && same,
             "stream: missing joints held, as the filled frames give");
    tt_check(tm_stream_push_confidence(NULL, frame, conf, 0.3f, oa, 30, &na) == TM_NULL_PARAMETER &&
                 tm_stream_push_confidence(a, frame, NULL, 0.3f, oa, 30, &na) == TM_NULL_PARAMETER,
             "stream: confidences, null pointers");
    free(oa);
    free(ob);
    free(raw2);
  }
  {
    /* A given view code: the source's own gives tm_target_retarget()'s numbers. */
    float *again = (float *)malloc(sizeof(float) * ns), *mid = (float *)malloc(sizeof(float) * info.view_channels);
    tt_check(RUN(tm_target_retarget_view(m, t, view, info.view_channels, src, ts, &opt, again, ns, ws, psz, NULL)) ==
                 TM_OK,
             "retarget with a view code");
    tt_check(memcmp(again, want, sizeof(float) * ns) == 0, "the source's view code gives tm_target_retarget()");
    tt_check(RUN(tm_interpolate_codes(view, view, info.view_channels, 0.3f, mid)) == TM_OK &&
                 fabs(mid[0] - view[0]) < 1e-6,
             "interpolate codes");
    tt_check(tm_interpolate_codes(view, view, info.view_channels, (float)NAN, mid) == TM_NON_FINITE, "NaN alpha");
    tt_check(tm_target_retarget_view(m, t, view, info.view_channels - 1, src, ts, &opt, again, ns, ws, psz, NULL) !=
                 TM_OK,
             "short view code");
    free(again);
    free(mid);
  }
  { /* A 3D-joints stream equals tm_target_retarget_joints3d() of the whole clip. */
    size_t n3 = 45 * ts, p3;
    float *w3 = (float *)malloc(sizeof(float) * n3), *o3 = (float *)malloc(sizeof(float) * n3);
    float *b3 = (float *)malloc(sizeof(float) * 45 * (lat + 16));
    void *ws3;
    tm_stream *s3 = NULL;
    tt_check(tm_source_joints3d_workspace_size(m, ts, &opt, &p3) == TM_OK, "stream 3D: size");
    ws3 = ws_alloc(p3);
    tt_check(tm_target_retarget_joints3d(m, t, src, ts, &opt, w3, n3, ws3, p3, NULL) == TM_OK, "stream 3D: offline");
    tt_check(RUN(tm_stream_init_joints3d(m, t, view, info.view_channels, &sopt, mem, ssz, &s3)) == TM_OK,
             "stream 3D: init");
    got = 0;
    for (i = 0; i < ts; i++) {
      for (j = 0; j < 30; j++) frame[j] = src[j * ts + i];
      tt_check(tm_stream_push(s3, frame, b3, 45 * (lat + 1), &n) == TM_OK, "stream 3D: push");
      memcpy(o3 + 45 * got, b3, sizeof(float) * 45 * n);
      got += n;
    }
    tt_check(tm_stream_flush(s3, b3, 45 * (lat + 16), &n) == TM_OK, "stream 3D: flush");
    memcpy(o3 + 45 * got, b3, sizeof(float) * 45 * n);
    got += n;
    tt_check(got == ts, "stream 3D: every frame once");
    worst = 0;
    for (i = 0; i < ts; i++)
      for (j = 0; j < 45; j++) {
        double d = fabs((double)o3[45 * i + j] - w3[j * ts + i]);
        if (d > worst) worst = d;
      }
    tt_check(worst <= 1e-3, "3D stream equals the offline 3D joints");
    free(ws3);
    free(w3);
    free(o3);
    free(b3);
  }
  tt_check(tm_stream_push(NULL, frame, buf, 30, &n) == TM_NULL_PARAMETER, "stream: null");
  free(raw);
  free(out);
  free(buf);
  free(view);
  free(want);
  free(ws);
  free(src);
  free(tgt);
  tm_target_free(t);
  tt_cases_close(&c);
  tm_model_free(m);
}

static void test_threads(void) {
  tm_model *m = load("official_f16");
  tt_cases c;
  size_t ns, nt, ws_size, i;
  float *src, *tgt, *expect;
  void *ws;
  tm_options opt;
  pthread_t th[4];
  job jobs[4];
  open_cases(&c, "official_f16");
  src = get(&c, "p_long_src", &ns);
  tgt = get(&c, "p_long_tgt", &nt);
  tm_options_default(&opt);
  opt.units = TM_UNITS_TARGET;
  tm_pipeline_workspace_size(m, ns / 30, nt / 30, &opt, &ws_size);
  ws = ws_alloc(ws_size);
  expect = (float *)malloc(sizeof(float) * ns);
  tt_check(tm_retarget_pixels(m, src, ns / 30, tgt, nt / 30, &opt, expect, ns, ws, ws_size, NULL) == TM_OK,
           "single thread");
  free(ws);
  for (i = 0; i < 4; i++) {
    job j;
    j.m = m;
    j.src = src;
    j.tgt = tgt;
    j.ts = ns / 30;
    j.tt = nt / 30;
    j.ws_size = ws_size;
    j.expect = expect;
    j.ok = 0;
    jobs[i] = j;
    pthread_create(&th[i], NULL, worker, &jobs[i]);
  }
  for (i = 0; i < 4; i++) {
    pthread_join(th[i], NULL);
    tt_check(jobs[i].ok, "thread result identical");
  }
  free(src);
  free(tgt);
  free(expect);
  tt_cases_close(&c);
  tm_model_free(m);
}

/* The retarget as tasks, each stage's tasks on their own threads: bit-identical to
 * tm_retarget(). */
typedef struct task_job {
  const tm_model *m;
  const tm_task_plan *plan;
  size_t stage, task, frames;
  const float *src, *tgt;
  float *out;
  void *ws;
  tm_status status;
} task_job;

static void *task_worker(void *arg) {
  task_job *j = (task_job *)arg;
  j->status = tm_retarget_task_run(j->m, j->plan, j->stage, j->task, j->src, j->tgt, j->out, 30 * j->frames,
                                   j->ws, j->plan->workspace_size);
  return NULL;
}

/* Runs every stage of `plan` in order, each stage's tasks on their own pthreads. */
static void run_stages(const tm_model *m, const tm_task_plan *plan, size_t frames, const float *src,
                       const float *tgt, float *out, void *ws) {
  size_t stage, t;
  for (stage = 0; stage < plan->stages; stage++) {
    pthread_t th[16];
    task_job jobs[16];
    for (t = 0; t < plan->tasks[stage]; t++) {
      task_job j;
      j.m = m;
      j.plan = plan;
      j.stage = stage;
      j.task = t;
      j.frames = frames;
      j.src = src;
      j.tgt = tgt;
      j.out = out;
      j.ws = ws;
      j.status = TM_PANIC;
      jobs[t] = j;
      pthread_create(&th[t], NULL, task_worker, &jobs[t]);
    }
    for (t = 0; t < plan->tasks[stage]; t++) {
      pthread_join(th[t], NULL);
      tt_check(jobs[t].status == TM_OK, "task ran");
    }
  }
}

static void test_tasks(void) {
  tm_model *m = load("official_f16");
  tt_cases c;
  tm_task_plan plan;
  size_t ws_size, stage, t, parts;
  float *x, *xb, want[30 * 64], got[30 * 64];
  void *ws;
  open_cases(&c, "official_f16");
  x = get(&c, "x", NULL);
  xb = get(&c, "x_body", NULL);
  tm_retarget_workspace_size(m, 64, 40, &ws_size);
  ws = ws_alloc(ws_size);
  tt_check(tm_retarget(m, x, xb, 1, 64, 40, want, 30 * 64, ws, ws_size) == TM_OK, "retarget for tasks");
  free(ws);
  for (parts = 1; parts <= 4; parts += 3) {
    tt_check(tm_retarget_task_plan(m, 64, 40, parts, &plan) == TM_OK && plan.stages == 4, "task plan");
    ws = ws_alloc(plan.workspace_size);
    memset(got, 0, sizeof got);
    run_stages(m, &plan, 64, x, xb, got, ws);
    tt_check(memcmp(got, want, sizeof got) == 0, "tasks bit-identical to tm_retarget");
    /* Once more on this thread, in reverse task order, counting allocations inside. */
    memset(got, 0, sizeof got);
    for (stage = 0; stage < plan.stages; stage++)
      for (t = plan.tasks[stage]; t-- > 0;)
        tt_check(RUN(tm_retarget_task_run(m, &plan, stage, t, x, xb, got, 30 * 64, ws, plan.workspace_size)) ==
                     TM_OK,
                 "task ran in reverse order");
    tt_check(memcmp(got, want, sizeof got) == 0, "reverse-order tasks bit-identical");
    tt_check(tm_retarget_task_run(m, &plan, plan.stages, 0, x, xb, got, 30 * 64, ws, plan.workspace_size) ==
                 TM_INVALID_ARGUMENT,
             "no such stage");
    tt_check(tm_retarget_task_run(m, &plan, 0, 5, x, xb, got, 30 * 64, ws, plan.workspace_size) == TM_INVALID_ARGUMENT,
             "no such task");
    tt_check(tm_retarget_task_run(m, &plan, 0, 0, x, NULL, got, 30 * 64, ws, plan.workspace_size) == TM_NULL_PARAMETER,
             "task without its input");
    tt_check(tm_retarget_task_run(m, &plan, 0, 0, x, xb, got, 30 * 64, ws, plan.workspace_size - 4) ==
                 TM_WORKSPACE_TOO_SMALL,
             "task workspace too small");
    free(ws);
  }
  tt_check(tm_retarget_task_plan(m, 64, 40, 0, &plan) == TM_INVALID_ARGUMENT, "zero parts");
  tt_check(tm_retarget_task_plan(m, 60, 40, 2, &plan) == TM_INVALID_LENGTH, "odd length plan");
  free(x);
  free(xb);
  tt_cases_close(&c);
  tm_model_free(m);
}

/* A long clip cut in time: the tasks of each stage on their own threads give tm_retarget()'s
 * numbers bit for bit, for 2 and 3 chunks, onto a short and a long target. */
static void test_tasks_long(void) {
  enum { T = 1024 };
  tm_model *m = load("official_f16");
  tt_cases c;
  tm_task_plan plan;
  size_t ws_size, t, r, parts, k;
  float *x, *src, *tgt, *want, *got;
  void *ws;
  open_cases(&c, "official_f16");
  x = get(&c, "x", NULL);
  src = (float *)malloc(sizeof(float) * 30 * T);
  tgt = (float *)malloc(sizeof(float) * 30 * 700);
  want = (float *)malloc(sizeof(float) * 30 * T);
  got = (float *)malloc(sizeof(float) * 30 * T);
  /* The fixture's first item played forth and back; the target its second item likewise. */
  for (r = 0; r < 30; r++) {
    for (t = 0; t < T; t++) {
      k = t % 126;
      src[r * T + t] = x[r * 64 + (k < 64 ? k : 126 - k)];
      if (t < 700) tgt[r * 700 + t] = x[1920 + r * 64 + (k < 64 ? k : 126 - k)];
    }
  }
  tm_retarget_workspace_size(m, T, 700, &ws_size);
  ws = ws_alloc(ws_size);
  tt_check(tm_retarget(m, src, tgt, 1, T, 700, want, 30 * T, ws, ws_size) == TM_OK, "long retarget");
  free(ws);
  for (parts = 2; parts <= 3; parts++) {
    tt_check(tm_retarget_task_plan(m, T, 700, parts, &plan) == TM_OK && plan.stages == 4 &&
                 plan.tasks[0] == parts && plan.tasks[2] == parts,
             "long task plan: a chunk a part");
    ws = ws_alloc(plan.workspace_size);
    memset(got, 0, sizeof(float) * 30 * T);
    run_stages(m, &plan, T, src, tgt, got, ws);
    tt_check(memcmp(got, want, sizeof(float) * 30 * T) == 0, "long clip tasks bit-identical to tm_retarget");
    free(ws);
  }
  free(x);
  free(src);
  free(tgt);
  free(want);
  free(got);
  tt_cases_close(&c);
  tm_model_free(m);
}

/* tm_model_init_static: the model in caller memory, no allocation at all; same numbers as
 * tm_model_new; exact allocation counts of tm_model_new and tm_target_new. */
static void test_static_model(void) {
  char path[640], msg[256];
  size_t len, need = 0, ws_size = 0, frames = 0;
  unsigned char *bytes, *mem, *raw;
  tm_model *m = NULL, *heap = NULL;
  tm_target *t = NULL;
  tm_options opt;
  tt_cases c;
  float *src, *tgt, *want, out[1920];
  void *ws;
  long before;
  snprintf(path, sizeof path, "%s/official_f16.safetensors", dir);
  bytes = tt_read_file(path, &len);
  if (!bytes) exit(2);
  tt_check(tm_model_storage_size(bytes, len, &need) == TM_OK && need > 0, "static: storage size");
  tt_check(tm_model_storage_size(bytes, 10, &need) == TM_INVALID_FILE, "static: size of a bad file");
  tt_check(tm_model_storage_size(bytes, len, &need) == TM_OK, "static: size again");
  raw = (unsigned char *)malloc(need + TM_MODEL_ALIGN);
  mem = raw + ((TM_MODEL_ALIGN - (uintptr_t)raw % TM_MODEL_ALIGN) % TM_MODEL_ALIGN);
  tt_check(tm_model_init_static(bytes, len, mem, need - 1, msg, sizeof msg, &m) == TM_BUFFER_TOO_SMALL && !m,
           "static: short memory");
  tt_check(tm_model_init_static(bytes, len, mem + 4, need, msg, sizeof msg, &m) == TM_MISALIGNED && !m,
           "static: misaligned memory");
  tt_check(tm_model_init_static(bytes, len, NULL, need, msg, sizeof msg, &m) == TM_NULL_PARAMETER,
           "static: null memory");
  tt_check(tm_model_init_static(bytes, 100, mem, need, msg, sizeof msg, &m) == TM_INVALID_FILE && msg[0],
           "static: bad file with a message");
  before = ALLOCS();
  tt_check(tm_model_init_static(bytes, len, mem, need, msg, sizeof msg, &m) == TM_OK && m, "static: init");
#ifdef TT_COUNT_ALLOC
  tt_check(ALLOCS() == before, "static: tm_model_init_static allocates nothing");
  before = ALLOCS();
  tt_check(tm_model_new(bytes, len, msg, sizeof msg, &heap) == TM_OK, "static: heap model");
  tt_check(ALLOCS() - before == 2, "tm_model_new allocates exactly twice, as documented");
  before = ALLOCS();
  tt_check(tm_model_new(bytes, 100, msg, sizeof msg, &heap) != TM_OK, "static: failed load");
  tt_check(ALLOCS() == before, "a failed tm_model_new allocates nothing");
#else
  (void)before;
  tt_check(tm_model_new(bytes, len, msg, sizeof msg, &heap) == TM_OK, "static: heap model");
#endif
  free(bytes);
  open_cases(&c, "official_f16");
  src = get(&c, "p_eq64_src", NULL);
  tgt = get(&c, "p_eq64_tgt", NULL);
  want = get(&c, "p_eq64_out", NULL);
  tm_options_default(&opt);
  opt.source_height = 720.0; /* as the fixture's case `eq64` */
  opt.target_height = 1080.0;
  tt_check(tm_pipeline_workspace_size(m, 64, 64, &opt, &ws_size) == TM_OK, "static: ws size");
  ws = malloc(ws_size);
  tt_check(RUN(tm_retarget_pixels(m, src, 64, tgt, 64, &opt, out, 1920, ws, ws_size, &frames)) == TM_OK,
           "static: retarget");
  tt_close("static model vs fixture", out, want, 1920, 1e-3);
  {
    float out2[1920];
    tt_check(RUN(tm_retarget_pixels(heap, src, 64, tgt, 64, &opt, out2, 1920, ws, ws_size, &frames)) == TM_OK,
             "heap: retarget");
    tt_check(memcmp(out, out2, sizeof out) == 0, "static and heap models give identical results");
  }
  {
    size_t tws = 0;
    void *w;
    tt_check(tm_target_workspace_size(m, 64, &tws) == TM_OK, "static: target ws");
    w = malloc(tws);
    before = ALLOCS();
    tt_check(tm_target_new(m, tgt, 64, 1080.0, w, tws, &t) == TM_OK, "static: target");
#ifdef TT_COUNT_ALLOC
    tt_check(ALLOCS() - before == 2, "tm_target_new allocates exactly twice, as documented");
#endif
    tm_target_free(t);
    free(w);
  }
  free(ws);
  free(src);
  free(tgt);
  free(want);
  tt_cases_close(&c);
  tm_model_free(m); /* frees nothing: the memory is ours */
  tm_model_free(heap);
  free(raw);
}

/* Every reading (options.reading: the TM_READING_* flags alone and together, the presets by
 * name). Each workspace is larger and exact, runs without allocating, differs from the
 * single run, and an encoded target gives the same numbers; reserved bits and both speed
 * flags are refused. */
static void test_ensemble(void) {
  tm_model *m = load("official_f16");
  tt_cases c;
  tm_target *t = NULL;
  tm_options one, ens;
  size_t ns, nt, w1, we, wt, i;
  unsigned k;
  float *src, *tgt, *a, *b, *single;
  double apart = 0;
  void *ws;
  open_cases(&c, "official_f16");
  src = get(&c, "p_neq_src", &ns);
  tgt = get(&c, "p_neq_tgt", &nt);
  tm_options_default(&one);
  tt_check(one.reading == TM_READING_PLAIN && one.size == sizeof one, "reading: plain by default");
  one.source_height = 720;
  one.target_height = 1080;
  one.units = TM_UNITS_SOURCE;
  tm_pipeline_workspace_size(m, ns / 30, nt / 30, &one, &w1);
  a = (float *)malloc(sizeof(float) * ns);
  b = (float *)malloc(sizeof(float) * ns);
  single = (float *)malloc(sizeof(float) * ns);
  ws = ws_alloc(w1);
  tt_check(RUN(tm_retarget_pixels(m, src, ns / 30, tgt, nt / 30, &one, single, ns, ws, w1, NULL)) == TM_OK,
           "ensemble: single run");
  free(ws);
  tm_target_workspace_size(m, nt / 30, &wt);
  ws = ws_alloc(wt);
  tt_check(tm_target_new(m, tgt, nt / 30, 1080.0, ws, wt, &t) == TM_OK, "ensemble: target");
  free(ws);
  {
    uint32_t flags = 99;
    tt_check(tm_reading_parse("recommended", &flags) == TM_OK && flags == TM_READING_RECOMMENDED, "reading: preset name");
    tt_check(tm_reading_parse("flips+held-edges", &flags) == TM_OK &&
                 flags == (TM_READING_FLIPS | TM_READING_HELD_EDGES),
             "reading: parts by name");
    tt_check(tm_reading_parse("fast", &flags) == TM_INVALID_ARGUMENT && tm_reading_parse(NULL, &flags) == TM_NULL_PARAMETER,
             "reading: unknown name");
    ens = one;
    ens.reading = 16;
    tt_check(tm_pipeline_workspace_size(m, ns / 30, nt / 30, &ens, &we) == TM_INVALID_ARGUMENT, "reading: reserved bit");
    ens.reading = TM_READING_TWO_SPEEDS | TM_READING_CHOSEN_SPEEDS;
    tt_check(tm_pipeline_workspace_size(m, ns / 30, nt / 30, &ens, &we) == TM_INVALID_ARGUMENT, "reading: two speed flags");
  }
  for (k = 1; k < 16; k++) {
    if ((k & 12) == 12) continue;
    ens = one;
    ens.reading = k;
    apart = 0;
    tt_check(tm_pipeline_workspace_size(m, ns / 30, nt / 30, &ens, &we) == TM_OK && we > w1, "ensemble: workspace");
    ws = ws_alloc(we);
    tt_check(RUN(tm_retarget_pixels(m, src, ns / 30, tgt, nt / 30, &ens, a, ns, ws, we, NULL)) == TM_OK,
             "ensemble: run");
    for (i = 0; i < ns; i++) {
      double d = fabs((double)a[i] - single[i]);
      tt_check(isfinite(a[i]), "ensemble: finite");
      if (d > apart) apart = d;
    }
    tt_check(apart > 0.05, "ensemble: differs from one run");
    free(ws);
    tt_check(tm_source_workspace_size(m, ns / 30, &ens, &we) == TM_OK, "ensemble: source workspace");
    ws = ws_alloc(we);
    tt_check(tm_target_retarget(m, t, src, ns / 30, &ens, b, ns, ws, we - 4, NULL) == TM_WORKSPACE_TOO_SMALL,
             "ensemble: one float short");
    tt_check(RUN(tm_target_retarget(m, t, src, ns / 30, &ens, b, ns, ws, we, NULL)) == TM_OK &&
                 memcmp(a, b, sizeof(float) * ns) == 0,
             "ensemble: encoded target bit-identical");
    free(ws);
  }
  tm_target_free(t);
  free(a);
  free(b);
  free(single);
  free(src);
  free(tgt);
  tt_cases_close(&c);
  tm_model_free(m);
}

/* A member of the stream-group test: its slot, the pushes it joins at and ends at (flushed
 * or left), the source frames it replays (from `offset`), its target, units and output. */
typedef struct {
  size_t slot, join, end;
  int flush;
  size_t offset, target;
  uint32_t units, j3;
} group_spec;

/* What the member's own stream returns for the same frames (its flush included). */
static size_t group_alone(tm_model *m, tm_target *t, const float *view, size_t cv, const group_spec *sp,
                          const float *src, size_t ts, float *got) {
  tm_stream_options so;
  tm_stream *st = NULL;
  size_t ssz = 0, n = 0, k = 0, i, j, fl = sp->j3 ? 45 : 30;
  unsigned char *mem;
  float fr[30], *buf = (float *)malloc(sizeof(float) * 45 * 64);
  tm_stream_options_default(&so);
  so.source_height = 1080;
  so.units = sp->units;
  tm_stream_state_size(m, &ssz);
  mem = (unsigned char *)tt_alloc16(ssz);
  tt_check((sp->j3 ? tm_stream_init_joints3d(m, t, view, cv, &so, mem, ssz, &st)
                   : tm_stream_init(m, t, view, cv, &so, mem, ssz, &st)) == TM_OK,
           "stream group: a member's own stream");
  for (i = 0; i < sp->end - sp->join; i++) {
    for (j = 0; j < 30; j++) fr[j] = src[j * ts + sp->offset + i];
    tm_stream_push(st, fr, buf, 45 * 64, &n);
    memcpy(got + k, buf, sizeof(float) * fl * n);
    k += fl * n;
  }
  if (sp->flush && tm_stream_flush(st, buf, 45 * 64, &n) == TM_OK) {
    memcpy(got + k, buf, sizeof(float) * fl * n);
    k += fl * n;
  }
  free(buf);
  free(mem);
  return k;
}

/* Stream groups (experimental): every member bit-identical to its own stream, with
 * independent members joining and leaving between pushes (a slot reused, 2D and 3D, every
 * unit), and a shared source onto three bodies; the statuses of bad calls; no allocation
 * inside a push or flush. */
static void test_stream_group(void) {
  static const group_spec indep[5] = {{0, 0, 120, 1, 0, 0, TM_UNITS_OFFICIAL, 0},
                                      {1, 9, 140, 1, 30, 1, TM_UNITS_TARGET, 1},
                                      {2, 0, 61, 0, 5, 2, TM_UNITS_SOURCE, 0},
                                      {2, 70, 140, 0, 50, 0, TM_UNITS_TARGET, 0},
                                      {3, 3, 100, 1, 77, 1, TM_UNITS_OFFICIAL, 1}};
  static const group_spec shared[3] = {{0, 0, 150, 1, 0, 0, TM_UNITS_OFFICIAL, 0},
                                       {1, 0, 150, 1, 0, 1, TM_UNITS_TARGET, 1},
                                       {2, 0, 50, 0, 0, 2, TM_UNITS_SOURCE, 0}};
  static const size_t lens[3] = {64, 100, 40};
  tm_model *m = load("official_f16");
  tt_cases c;
  tm_model_info info;
  tm_target *t[3] = {NULL, NULL, NULL};
  tm_stream_group *g = NULL;
  tm_stream_options so;
  size_t ns, nt, ts, tl, tsz = 0, vsz = 0, gsz = 0, counts[4], n = 0, stride = 45 * 64, i, j, k, r, f;
  size_t gotn[5];
  float *src, *tgt, *view, *part, *outs, *frames, *got[5], *want;
  unsigned char *mem;
  void *ws;
  int same = 1, counted = 1;
  open_cases(&c, "official_f16");
  src = get(&c, "p_long_src", &ns);
  tgt = get(&c, "p_long_tgt", &nt);
  ts = ns / 30;
  tl = nt / 30;
  tm_model_get_info(m, &info);
  tm_target_workspace_size(m, 100, &tsz);
  tm_source_view_workspace_size(m, 64, &vsz);
  ws = ws_alloc(tsz > vsz ? tsz : vsz);
  part = (float *)malloc(sizeof(float) * 30 * 100);
  for (k = 0; k < 3; k++) {
    for (r = 0; r < 30; r++)
      for (f = 0; f < lens[k]; f++) part[r * lens[k] + f] = tgt[r * tl + f];
    tt_check(tm_target_new(m, part, lens[k], 720, ws, tsz, &t[k]) == TM_OK, "stream group: targets");
  }
  for (r = 0; r < 30; r++)
    for (f = 0; f < 64; f++) part[r * 64 + f] = src[r * ts + f];
  view = (float *)malloc(sizeof(float) * info.view_channels);
  tt_check(tm_source_view_code(m, part, 64, 1080, view, info.view_channels, ws, vsz) == TM_OK,
           "stream group: view code");
  tm_stream_options_default(&so);
  so.source_height = 1080;
  outs = (float *)malloc(sizeof(float) * stride * 4);
  frames = (float *)malloc(sizeof(float) * 30 * 4);
  want = (float *)malloc(sizeof(float) * 45 * 200);
  for (k = 0; k < 5; k++) {
    got[k] = (float *)malloc(sizeof(float) * 45 * 200);
    gotn[k] = 0;
  }

  /* Sizes and statuses. */
  tt_check(tm_stream_group_state_size(m, 0, 0, &gsz) == TM_INVALID_ARGUMENT &&
               tm_stream_group_state_size(m, 1025, 0, &gsz) == TM_INVALID_ARGUMENT &&
               tm_stream_group_state_size(m, 4, 2, &gsz) == TM_INVALID_ARGUMENT &&
               tm_stream_group_state_size(NULL, 4, 0, &gsz) == TM_NULL_PARAMETER,
           "stream group: members 0 or past 1024, shared not 0/1, NULL model");
  {
    size_t one = 0, four = 0, four_shared = 0;
    tm_stream_state_size(m, &one);
    tm_stream_group_state_size(m, 4, 0, &four);
    tm_stream_group_state_size(m, 4, 1, &four_shared);
    /* (The group's handle holds its kernel-call row table, under 64 KiB.) */
    tt_check(four > one && four < 4 * one + 65536 && four_shared < four,
             "stream group: a member's state about a stream's; a shared source's encoder once");
  }
  tm_stream_group_state_size(m, 4, 0, &gsz);
  mem = (unsigned char *)tt_alloc16(gsz + 16);
  tt_check(tm_stream_group_init(m, 4, 0, 512, mem, gsz - 1, &g) == TM_WORKSPACE_TOO_SMALL &&
               tm_stream_group_init(m, 4, 0, 512, mem + 4, gsz, &g) == TM_MISALIGNED,
           "stream group: short or misaligned memory");
  tt_check(tm_stream_group_init(m, 4, 0, 512, NULL, gsz, &g) == TM_NULL_PARAMETER &&
               tm_stream_group_init(m, 4, 1, (double)NAN, mem, gsz, &g) == TM_INVALID_ARGUMENT,
           "stream group: NULL memory; a NaN source height");
  tt_check(tm_stream_group_init(m, 4, 0, 512, mem, gsz, &g) == TM_OK, "stream group: init");
  tt_check(tm_stream_group_join(g, 4, t[0], view, info.view_channels, &so, 0) == TM_INVALID_ARGUMENT &&
               tm_stream_group_join(g, 0, t[0], view, info.view_channels, &so, 2) == TM_INVALID_ARGUMENT &&
               tm_stream_group_join(g, 0, t[0], view, info.view_channels - 1, &so, 0) != TM_OK &&
               tm_stream_group_leave(g, 0) == TM_INVALID_ARGUMENT &&
               tm_stream_group_join(NULL, 0, t[0], view, info.view_channels, &so, 0) == TM_NULL_PARAMETER,
           "stream group: no such slot, joints3d not 0/1, a short view, leaving a free slot, NULL group");

  /* Independent members. */
  for (i = 0; i <= 140; i++) {
    for (k = 0; k < 5; k++)
      if (indep[k].end == i) {
        if (indep[k].flush) {
          tt_check(RUN(tm_stream_group_flush_member(g, indep[k].slot, outs, stride, &n)) == TM_OK,
                   "stream group: flush a member");
          memcpy(got[k] + gotn[k], outs, sizeof(float) * (indep[k].j3 ? 45 : 30) * n);
          gotn[k] += (indep[k].j3 ? 45 : 30) * n;
          tt_check(tm_stream_group_flush_member(g, indep[k].slot, outs, stride, &n) == TM_INVALID_ARGUMENT,
                   "stream group: a member flushed once");
        }
        tt_check(tm_stream_group_leave(g, indep[k].slot) == TM_OK, "stream group: leave");
      }
    for (k = 0; k < 5; k++)
      if (indep[k].join == i) {
        so.units = indep[k].units;
        tt_check(tm_stream_group_join(g, indep[k].slot, t[indep[k].target], view, info.view_channels, &so,
                                      indep[k].j3) == TM_OK,
                 "stream group: join");
        tt_check(tm_stream_group_join(g, indep[k].slot, t[0], view, info.view_channels, &so, 0) == TM_INVALID_ARGUMENT,
                 "stream group: joining a slot in use");
      }
    if (i == 140) break;
    for (j = 0; j < 30 * 4; j++) frames[j] = (float)NAN; /* free slots' frames are not read */
    for (k = 0; k < 5; k++)
      if (indep[k].join <= i && i < indep[k].end)
        for (j = 0; j < 30; j++) frames[30 * indep[k].slot + j] = src[j * ts + indep[k].offset + i - indep[k].join];
    if (i == 20) {
      tt_check(tm_stream_group_push(g, frames, 30 * 4 - 1, outs, stride * 4, stride, counts, 4) == TM_INVALID_SHAPE &&
                   tm_stream_group_push(g, frames, 30 * 4, outs, stride * 4 - 1, stride, counts, 4) ==
                       TM_BUFFER_TOO_SMALL &&
                   tm_stream_group_push(g, frames, 30 * 4, outs, stride * 4, stride, counts, 3) == TM_INVALID_SHAPE &&
                   tm_stream_group_push(g, outs, 30 * 4, outs, stride * 4, stride, counts, 4) == TM_INVALID_ARGUMENT &&
                   tm_stream_group_push(g, frames, 30 * 4, outs, stride * 4, stride, (size_t *)(void *)outs, 4) ==
                       TM_INVALID_ARGUMENT,
               "stream group: wrong lengths, frames or counts inside the output: refused, nothing taken");
      {
        float keep = frames[30 * indep[0].slot + 7];
        frames[30 * indep[0].slot + 7] = (float)NAN;
        tt_check(tm_stream_group_push(g, frames, 30 * 4, outs, stride * 4, stride, counts, 4) == TM_NON_FINITE,
                 "stream group: a member's NaN frame is TM_NON_FINITE, nothing taken");
        frames[30 * indep[0].slot + 7] = keep;
      }
    }
    tt_check(RUN(tm_stream_group_push(g, frames, 30 * 4, outs, stride * 4, stride, counts, 4)) == TM_OK,
             "stream group: push");
    for (k = 0; k < 5; k++)
      if (indep[k].join <= i && i < indep[k].end) {
        size_t fl = indep[k].j3 ? 45 : 30;
        memcpy(got[k] + gotn[k], outs + stride * indep[k].slot, sizeof(float) * fl * counts[indep[k].slot]);
        gotn[k] += fl * counts[indep[k].slot];
      }
    counted &= i < 120 || i >= 140 || counts[0] == 0; /* slot 0 free after push 120 */
  }
  tt_check(counted, "stream group: a free slot returns nothing");
  for (k = 0; k < 5; k++) {
    size_t w = group_alone(m, t[indep[k].target], view, info.view_channels, &indep[k], src, ts, want);
    same &= w == gotn[k] && w > 0 && memcmp(want, got[k], sizeof(float) * w) == 0;
  }
  tt_check(same, "stream group: every independent member bit-identical to its own stream");
  free(mem);

  /* Member 1's outputs leave float's range (a frame near 1e38 at push 10): that push is
   * TM_NON_FINITE once, member 1 failed, member 0 goes on bit-identical to its own stream.
   * Before every push, one with no room: TM_BUFFER_TOO_SMALL when frames are due, nothing
   * taken (or TM_OK with no frame due: then it was the push). */
  {
    group_spec one = {0, 0, 100, 1, 0, 0, TM_UNITS_OFFICIAL, 0};
    size_t w, bad_at = 0, refused = 0;
    unsigned int f0 = 9, f1 = 9;
    int ok = 1;
    tm_status st;
    tm_stream_group_state_size(m, 2, 0, &gsz);
    mem = (unsigned char *)tt_alloc16(gsz);
    tt_check(tm_stream_group_init(m, 2, 0, 512, mem, gsz, &g) == TM_OK, "stream group: init of two");
    so.units = TM_UNITS_OFFICIAL;
    for (k = 0; k < 2; k++)
      tt_check(tm_stream_group_join(g, k, t[0], view, info.view_channels, &so, 0) == TM_OK, "stream group: join two");
    gotn[0] = 0;
    tt_check(tm_stream_group_flush_member(g, 0, outs, stride, &n) == TM_SEQUENCE_TOO_SHORT,
             "stream group: a member flushed before any push is TM_SEQUENCE_TOO_SHORT");
    for (i = 0; i < 100; i++) {
      for (k = 0; k < 2; k++)
        for (j = 0; j < 30; j++) frames[30 * k + j] = src[j * ts + i];
      if (i == 10)
        for (j = 31; j < 60; j += 2) frames[j] = (float)(100 + 3 * j) * 1e36f;
      st = tm_stream_group_push(g, frames, 60, outs, 0, 0, counts, 2);
      if (st == TM_BUFFER_TOO_SMALL) {
        refused++;
        st = tm_stream_group_push(g, frames, 60, outs, stride * 2, stride, counts, 2);
      }
      if (st == TM_NON_FINITE && !bad_at) bad_at = i;
      else ok &= st == TM_OK;
      memcpy(got[0] + gotn[0], outs, sizeof(float) * 30 * counts[0]);
      gotn[0] += 30 * counts[0];
    }
    tt_check(tm_stream_group_flush_member(g, 0, outs, stride, &n) == TM_OK &&
                 tm_stream_group_flush_member(g, 1, outs, stride, &n) == TM_NON_FINITE,
             "stream group: the healthy member flushes, the failed one is TM_NON_FINITE");
    memcpy(got[0] + gotn[0], outs, sizeof(float) * 30 * n);
    gotn[0] += 30 * n;
    tt_check(tm_stream_group_failed(g, 0, &f0) == TM_OK && tm_stream_group_failed(g, 1, &f1) == TM_OK && f0 == 0 &&
                 f1 == 1 && tm_stream_group_failed(g, 2, &f0) == TM_INVALID_ARGUMENT,
             "stream group: tm_stream_group_failed names the failed member");
    tt_check(ok && bad_at > 10, "stream group: the push whose outputs leave float's range is TM_NON_FINITE, once");
    tt_check(refused > 5, "stream group: a push without room for due frames is TM_BUFFER_TOO_SMALL");
    w = group_alone(m, t[0], view, info.view_channels, &one, src, ts, want);
    tt_check(w == gotn[0] && memcmp(want, got[0], sizeof(float) * w) == 0,
             "stream group: refused pushes took nothing; the other member bit-identical to its own stream");
    free(mem);
  }

  /* A shared source onto three bodies. */
  tm_stream_group_state_size(m, 3, 1, &gsz);
  mem = (unsigned char *)tt_alloc16(gsz);
  tt_check(tm_stream_group_init(m, 3, 1, 1080, mem, gsz, &g) == TM_OK, "stream group: shared init");
  for (k = 0; k < 3; k++) {
    /* Member 2 joins with a copy of its target, freed at once (it need not outlive the join). */
    tm_target *own = t[shared[k].target];
    if (k == 2) {
      for (r = 0; r < 30; r++)
        for (f = 0; f < lens[2]; f++) part[r * lens[2] + f] = tgt[r * tl + f];
      tt_check(tm_target_new(m, part, lens[2], 720, ws, tsz, &own) == TM_OK, "stream group: a copy of a target");
    }
    so.units = shared[k].units;
    tt_check(tm_stream_group_join(g, shared[k].slot, own, view, info.view_channels, &so, shared[k].j3) == TM_OK,
             "stream group: shared join");
    if (k == 2) tm_target_free(own);
    gotn[k] = 0;
  }
  tt_check(tm_stream_group_flush_member(g, 0, outs, stride, &n) == TM_INVALID_ARGUMENT,
           "stream group: a shared source's member is not flushed alone");
  for (i = 0; i < 150; i++) {
    if (i == 50) {
      tt_check(tm_stream_group_leave(g, 2) == TM_OK &&
                   tm_stream_group_join(g, 2, t[0], view, info.view_channels, &so, 0) == TM_INVALID_ARGUMENT,
               "stream group: a shared member leaves; none joins after the first push");
    }
    for (j = 0; j < 30; j++) frames[j] = src[j * ts + i];
    tt_check(RUN(tm_stream_group_push(g, frames, 30, outs, stride * 3, stride, counts, 3)) == TM_OK,
             "stream group: shared push");
    if (i == 100) {
      /* A preview of every member: frames out, and the group unchanged (its members stay
       * bit-identical to their own streams, checked below). */
      size_t pc[3] = {0, 0, 0};
      float *po = (float *)malloc(sizeof(float) * stride * 3);
      tt_check(RUN(tm_stream_group_provisional(g, 8, po, stride * 3, stride, pc, 3)) == TM_OK && pc[0] > 30 &&
                   pc[2] == 0,
               "stream group: a shared preview of every member (none for a member that left)");
      free(po);
    }
    for (k = 0; k < 3; k++)
      if (i < shared[k].end) {
        size_t fl = shared[k].j3 ? 45 : 30;
        memcpy(got[k] + gotn[k], outs + stride * k, sizeof(float) * fl * counts[k]);
        gotn[k] += fl * counts[k];
      }
  }
  tt_check(RUN(tm_stream_group_flush(g, outs, stride * 3, stride, counts, 3)) == TM_OK && counts[2] == 0,
           "stream group: shared flush");
  for (k = 0; k < 2; k++) {
    size_t fl = shared[k].j3 ? 45 : 30;
    memcpy(got[k] + gotn[k], outs + stride * k, sizeof(float) * fl * counts[k]);
    gotn[k] += fl * counts[k];
  }
  same = 1;
  for (k = 0; k < 3; k++) {
    size_t w = group_alone(m, t[shared[k].target], view, info.view_channels, &shared[k], src, ts, want);
    same &= w == gotn[k] && w > 0 && memcmp(want, got[k], sizeof(float) * w) == 0;
  }
  tt_check(same, "stream group: every member of a shared source bit-identical to its own stream");
  tt_check(tm_stream_group_push(g, frames, 30, outs, stride * 3, stride, counts, 3) == TM_INVALID_ARGUMENT,
           "stream group: a flushed shared source takes no more frames");
  free(mem);

  /* Confidence pushes: member 1's wrist below the threshold every 5th push (its
   * coordinates NaN then); each member bit-identical to its own tm_stream_push_confidence. */
  {
    tm_stream *own[2] = {NULL, NULL};
    unsigned char *smem[2];
    size_t ssz = 0, no = 0;
    float cf[30], fr1[30], *wnt[2], *buf = (float *)malloc(sizeof(float) * 45 * 64);
    size_t wn[2] = {0, 0}, previews = 0;
    int eq = 1, ok = 1;
    tm_stream_group_state_size(m, 2, 0, &gsz);
    mem = (unsigned char *)tt_alloc16(gsz);
    tm_stream_state_size(m, &ssz);
    so.units = TM_UNITS_OFFICIAL;
    tt_check(tm_stream_group_init(m, 2, 0, 512, mem, gsz, &g) == TM_OK, "group confidence: init");
    for (k = 0; k < 2; k++) {
      smem[k] = (unsigned char *)tt_alloc16(ssz);
      wnt[k] = (float *)malloc(sizeof(float) * 30 * 200);
      gotn[k] = 0;
      tt_check(tm_stream_group_join(g, k, t[0], view, info.view_channels, &so, 0) == TM_OK &&
                   tm_stream_init(m, t[0], view, info.view_channels, &so, smem[k], ssz, &own[k]) == TM_OK,
               "group confidence: members and their own streams");
    }
    for (j = 0; j < 30; j++) cf[j] = 0.9f;
    for (j = 0; j < 60; j++) frames[j] = src[(j % 30) * ts];
    cf[15 + 4] = 0.1f; /* member 1's wrist, never seen yet */
    tt_check(tm_stream_group_push_confidence(g, frames, 60, cf, 30, 0.5f, outs, stride * 2, stride, counts, 2) ==
                 TM_MISSING_JOINT,
             "group confidence: a limb joint missing before it was ever seen is TM_MISSING_JOINT, nothing taken");
    tt_check(tm_stream_group_push_confidence(g, frames, 59, cf, 30, 0.5f, outs, stride * 2, stride, counts, 2) ==
                     TM_INVALID_SHAPE &&
                 tm_stream_group_push_confidence(g, frames, 60, cf, 29, 0.5f, outs, stride * 2, stride, counts, 2) ==
                     TM_INVALID_SHAPE &&
                 tm_stream_group_push_confidence(g, frames, 60, cf, 30, (float)NAN, outs, stride * 2, stride, counts,
                                                 2) == TM_NON_FINITE,
             "group confidence: wrong lengths, a NaN threshold");
    for (i = 0; i < 120; i++) {
      for (k = 0; k < 2; k++)
        for (j = 0; j < 30; j++) frames[30 * k + j] = src[j * ts + (i + 11 * k) % ts];
      cf[15 + 4] = (i > 0 && i % 5 == 2) ? 0.1f : 0.9f;
      if (cf[15 + 4] < 0.5f) frames[30 + 8] = frames[30 + 9] = (float)NAN;
      ok &= RUN(tm_stream_group_push_confidence(g, frames, 60, cf, 30, 0.5f, outs, stride * 2, stride, counts, 2)) ==
            TM_OK;
      for (k = 0; k < 2; k++) {
        memcpy(got[k] + gotn[k], outs + stride * k, sizeof(float) * 30 * counts[k]);
        gotn[k] += 30 * counts[k];
        memcpy(fr1, frames + 30 * k, sizeof fr1);
        ok &= tm_stream_push_confidence(own[k], fr1, cf + 15 * k, 0.5f, buf, 45 * 64, &no) == TM_OK;
        memcpy(wnt[k] + wn[k], buf, sizeof(float) * 30 * no);
        wn[k] += 30 * no;
      }
      if (i % 9 == 4) {
        /* Previews: a member's equal to its own stream's, and nothing changes (the final
         * frames compared below stay bit-identical). */
        size_t np = 0, nq = 0;
        float *pa = (float *)malloc(sizeof(float) * 30 * 128), *pb = (float *)malloc(sizeof(float) * 30 * 128);
        for (k = 0; k < 2; k++) {
          ok &= tm_stream_group_provisional_member(g, k, 4, pa, 30 * 128, &np) == TM_OK &&
                tm_stream_provisional(own[k], 4, pb, 30 * 128, &nq) == TM_OK && np == nq &&
                memcmp(pa, pb, sizeof(float) * 30 * np) == 0;
          previews += np;
        }
        free(pa);
        free(pb);
      }
    }
    for (k = 0; k < 2; k++) eq &= wn[k] == gotn[k] && wn[k] > 0 && memcmp(wnt[k], got[k], sizeof(float) * wn[k]) == 0;
    tt_check(ok && eq, "group confidence: each member bit-identical to its own tm_stream_push_confidence");
    tt_check(previews > 100, "group preview: each member's tm_stream_group_provisional_member equals its own stream's");
    for (k = 0; k < 2; k++) {
      free(smem[k]);
      free(wnt[k]);
    }
    free(buf);
    free(mem);
  }

  /* Offline, one source onto the three targets: each bit-identical to its own run. */
  {
    tm_options o;
    size_t psz = 0, nn = 0;
    const tm_target *list[3];
    float *many = (float *)malloc(sizeof(float) * 3 * 30 * ts), *one = (float *)malloc(sizeof(float) * 30 * ts);
    void *pws;
    int eq = 1;
    tm_options_default(&o);
    o.source_height = 1080;
    o.units = TM_UNITS_TARGET;
    tm_source_workspace_size(m, ts, &o, &psz);
    pws = ws_alloc(psz);
    for (k = 0; k < 3; k++) list[k] = t[k];
    tt_check(RUN(tm_target_retarget_many(m, list, 3, src, ts, &o, many, 3 * 30 * ts, pws, psz, &nn)) == TM_OK &&
                 nn == ts,
             "retarget many: runs");
    for (k = 0; k < 3; k++) {
      tt_check(tm_target_retarget(m, t[k], src, ts, &o, one, 30 * ts, pws, psz, NULL) == TM_OK, "retarget many: each");
      eq &= memcmp(one, many + k * 30 * ts, sizeof(float) * 30 * ts) == 0;
    }
    tt_check(eq, "retarget many: every target bit-identical to its own tm_target_retarget");
    tt_check(tm_target_retarget_many(m, list, 0, src, ts, &o, many, 3 * 30 * ts, pws, psz, &nn) == TM_INVALID_ARGUMENT &&
                 tm_target_retarget_many(m, list, 3, src, ts, &o, many, 3 * 30 * ts - 1, pws, psz, &nn) ==
                     TM_BUFFER_TOO_SMALL &&
                 tm_target_retarget_many(m, list, 3, src, ts, &o, many, 3 * 30 * ts, pws, psz - 4, &nn) ==
                     TM_WORKSPACE_TOO_SMALL,
             "retarget many: no target, a short output, a short workspace");
    free(many);
    free(one);
    free(pws);
  }
  for (k = 0; k < 5; k++) free(got[k]);
  for (k = 0; k < 3; k++) tm_target_free(t[k]);
  free(want);
  free(frames);
  free(outs);
  free(view);
  free(part);
  free(ws);
  free(src);
  free(tgt);
  tt_cases_close(&c);
  tm_model_free(m);
}

/* The header's stack figures: every call family run on a thread given just that much stack
 * (a call that needed more would overflow it and crash the program). Not under ASan, whose
 * frames are larger, nor valgrind's quick runs. */
#ifndef TT_STACK_KIB
#define TT_STACK_KIB 128
#endif
typedef struct {
  int which, ok;
} stack_job;

static void *stack_body(void *p) {
  stack_job *j = (stack_job *)p;
  tm_model *m = NULL;
  tm_model_info info;
  tm_target *t = NULL;
  size_t len = 0, sz = 0, n = 0, c[4], i, k;
  char path[640];
  unsigned char *bytes;
  float *clip = (float *)malloc(sizeof(float) * 30 * 64), *out = (float *)malloc(sizeof(float) * 45 * 512), fr[120];
  float view[64];
  void *ws, *mem = NULL;
  snprintf(path, sizeof path, "%s/official_f16.safetensors", dir);
  bytes = tt_read_file(path, &len);
  for (i = 0; i < 30 * 64; i++) clip[i] = 200.0f + (float)(i / 64) * 9.0f + (float)(i % 7);
  j->ok = bytes && tm_model_new(bytes, len, NULL, 0, &m) == TM_OK && tm_model_get_info(m, &info) == TM_OK;
  free(bytes);
  if (!j->ok) return NULL;
  tm_target_workspace_size(m, 64, &sz);
  tm_source_view_workspace_size(m, 64, &n);
  ws = malloc(sz > n ? sz : n);
  j->ok = tm_target_new(m, clip, 64, 512, ws, sz, &t) == TM_OK &&
          tm_source_view_code(m, clip, 64, 512, view, info.view_channels, ws, n) == TM_OK;
  free(ws);
  if (j->ok && j->which == 0) {
    tm_options o;
    tm_options_default(&o);
    o.reading = TM_READING_RECOMMENDED;
    tm_pipeline_workspace_size(m, 64, 64, &o, &sz);
    ws = malloc(sz);
    j->ok = tm_retarget_pixels(m, clip, 64, clip, 64, &o, out, 30 * 64, ws, sz, NULL) == TM_OK;
    free(ws);
  } else if (j->ok && j->which == 1) {
    tm_stream *st = NULL;
    tm_stream_state_size(m, &sz);
    mem = tt_alloc16(sz);
    j->ok = tm_stream_init(m, t, view, info.view_channels, NULL, mem, sz, &st) == TM_OK;
    for (i = 0; j->ok && i < 100; i++) {
      for (k = 0; k < 30; k++) fr[k] = clip[k * 64 + i % 64];
      j->ok = tm_stream_push(st, fr, out, 45 * 64, &n) == TM_OK && tm_stream_provisional(st, 4, out, 45 * 512, &n) == TM_OK;
    }
    j->ok &= tm_stream_flush(st, out, 45 * 512, &n) == TM_OK;
  } else if (j->ok) {
    tm_stream_group *g = NULL;
    tm_stream_group_state_size(m, 4, 0, &sz);
    mem = tt_alloc16(sz);
    j->ok = tm_stream_group_init(m, 4, 0, 512, mem, sz, &g) == TM_OK;
    for (i = 0; j->ok && i < 4; i++) j->ok = tm_stream_group_join(g, i, t, view, info.view_channels, NULL, 0) == TM_OK;
    for (i = 0; j->ok && i < 100; i++) {
      for (k = 0; k < 120; k++) fr[k] = clip[(k % 30) * 64 + i % 64];
      j->ok = tm_stream_group_push(g, fr, 120, out, 45 * 512, 30 * 64, c, 4) == TM_OK &&
              tm_stream_group_provisional_member(g, 0, 4, out, 45 * 64, &n) == TM_OK;
    }
    j->ok &= tm_stream_group_flush_member(g, 1, out, 45 * 512, &n) == TM_OK;
  }
  free(mem);
  free(clip);
  free(out);
  tm_target_free(t);
  tm_model_free(m);
  return NULL;
}

static void test_stack(void) {
#if defined(__SANITIZE_ADDRESS__)
  return;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
  return;
#endif
#endif
  int w;
  if (quick) return;
  for (w = 0; w < 3; w++) {
    pthread_attr_t a;
    pthread_t th;
    stack_job j = {w, 0};
    pthread_attr_init(&a);
    pthread_attr_setstacksize(&a, (size_t)TT_STACK_KIB * 1024);
    tt_check(pthread_create(&th, &a, stack_body, &j) == 0 && pthread_join(th, NULL) == 0 && j.ok,
             w == 0   ? "stack: loading, a target, the recommended reading within the header's figure"
             : w == 1 ? "stack: a stream (init, push, provisional, flush) within the header's figure"
                      : "stack: a stream group (init, join, push, provisional, flush) within the header's figure");
    pthread_attr_destroy(&a);
  }
}

/* The size-prefixed options: a misaligned pointer, a size below the first version's, a
 * longer struct whose tail is zero (accepted) or not (an option this library lacks:
 * refused). (ffi-tests/test_options_compat.c runs a program built against the shortest
 * layout.) */
static void test_options_contract(void) {
  tm_model *m = load("official_f16");
  union {
    tm_options o;
    unsigned char bytes[sizeof(tm_options) + 64];
    double align;
  } big;
  unsigned char raw[sizeof(tm_options) + 16];
  tm_options *mis;
  size_t w = 0, w2 = 0;
  tm_options_default(&big.o);
  tt_check(tm_pipeline_workspace_size(m, 64, 64, &big.o, &w) == TM_OK && w > 0, "options: defaults");
  big.o.size = 8;
  tt_check(tm_pipeline_workspace_size(m, 64, 64, &big.o, &w2) == TM_INVALID_ARGUMENT, "options: size too small");
  memset(big.bytes + sizeof(tm_options), 0, 64);
  big.o.size = sizeof(tm_options) + 64;
  tt_check(tm_pipeline_workspace_size(m, 64, 64, &big.o, &w2) == TM_OK && w2 == w, "options: longer, zero tail");
  big.bytes[sizeof(tm_options) + 3] = 1;
  tt_check(tm_pipeline_workspace_size(m, 64, 64, &big.o, &w2) == TM_INVALID_ARGUMENT, "options: unknown option set");
  mis = (tm_options *)(void *)(raw + ((8 - (uintptr_t)raw % 8) % 8) + 4);
  tt_check(tm_pipeline_workspace_size(m, 64, 64, mis, &w2) == TM_MISALIGNED, "options: misaligned pointer");
  tt_check(tm_options_default(mis) == TM_MISALIGNED, "options: misaligned default");
  tm_model_free(m);
}

#ifdef TT_COUNT_ALLOC
/* The header: a failed allocation is TM_ALLOCATION_FAILED, never an abort, and the
 * handle's out-pointer stays untouched; twice (a failure leaves nothing behind), then
 * loading works again. */
static void test_allocation_failure(void) {
  char path[640];
  size_t len, tsz, nt, k;
  unsigned char *bytes;
  tm_model *m = load("small_f32"), *mo = NULL;
  tm_target *t = NULL;
  tt_cases c;
  float *tgt;
  void *ws;
  snprintf(path, sizeof path, "%s/small_f32.safetensors", dir);
  bytes = tt_read_file(path, &len);
  open_cases(&c, "small_f32");
  tgt = get(&c, "p_eq64_tgt", &nt);
  tm_target_workspace_size(m, nt / 30, &tsz);
  ws = ws_alloc(tsz);
  for (k = 0; k < 2; k++) {
    tm_status s1, s2;
    long before = tt_allocs;
    tt_fail_allocs = 1;
    s1 = tm_model_new(bytes, len, NULL, 0, &mo);
    s2 = tm_target_new(m, tgt, nt / 30, 512, ws, tsz, &t);
    tt_fail_allocs = 0;
    tt_check(s1 == TM_ALLOCATION_FAILED && mo == NULL, "allocation failure: tm_model_new returns TM_ALLOCATION_FAILED");
    tt_check(s2 == TM_ALLOCATION_FAILED && t == NULL, "allocation failure: tm_target_new returns TM_ALLOCATION_FAILED");
    tt_check(tt_allocs > before, "allocation failure: the allocations were tried");
  }
  /* The second allocation failing after the first succeeded: TM_ALLOCATION_FAILED, and the
   * first block is given back (nothing leaks). */
  {
    tm_status s1, s2;
    long live = tt_live;
    tt_fail_allocs = 1;
    tt_allow = 1;
    s1 = tm_model_new(bytes, len, NULL, 0, &mo);
    tt_allow = 1;
    s2 = tm_target_new(m, tgt, nt / 30, 512, ws, tsz, &t);
    tt_fail_allocs = 0;
    tt_allow = -1;
    tt_check(s1 == TM_ALLOCATION_FAILED && mo == NULL && s2 == TM_ALLOCATION_FAILED && t == NULL,
             "allocation failure: the second allocation failing is TM_ALLOCATION_FAILED");
    tt_check(tt_live == live, "allocation failure: after the second failed, the first block is freed");
  }
  /* And after it, both work again. */
  tt_check(tm_model_new(bytes, len, NULL, 0, &mo) == TM_OK && tm_target_new(m, tgt, nt / 30, 512, ws, tsz, &t) == TM_OK,
           "allocation failure: loading works afterwards");
  tm_target_free(t);
  tm_model_free(mo);
  free(ws);
  free(tgt);
  free(bytes);
  tt_cases_close(&c);
  tm_model_free(m);
}
#endif

/* TT_SUBSET=light runs only the single-threaded tests that are quick under valgrind,
 * TT_SUBSET=heavy only the others (threads, the stress loop, the task chunks, the recommended
 * reading); unset, all. TT_TIMES set: each test's CPU seconds on stderr. */
static int run_light = 1, run_heavy = 1, times = 0;
#define STEP(heavy, call)                                                        \
  do {                                                                           \
    if ((heavy) ? run_heavy : run_light) {                                       \
      clock_t t0_ = clock();                                                     \
      call;                                                                      \
      if (times)                                                                 \
        fprintf(stderr, "%-32s %8.2f s CPU\n", #call,                            \
                (double)(clock() - t0_) / CLOCKS_PER_SEC);                       \
    }                                                                            \
  } while (0)

int main(int argc, char **argv) {
  if (argc < 2) {
    fprintf(stderr, "usage: %s FIXTURES_DIR\n", argv[0]);
    return 2;
  }
  snprintf(dir, sizeof dir, "%s", argv[1]);
  quick = getenv("TT_QUICK") != NULL;
  times = getenv("TT_TIMES") != NULL;
  if (getenv("TT_SUBSET")) {
    run_light = strcmp(getenv("TT_SUBSET"), "light") == 0;
    run_heavy = strcmp(getenv("TT_SUBSET"), "heavy") == 0;
    if (!run_light && !run_heavy) {
      fprintf(stderr, "TT_SUBSET must be light or heavy\n");
      return 2;
    }
  }
  tt_check(tm_abi_version() == TM_ABI_VERSION, "ABI version");
  tt_check(tm_version_number() == TM_VERSION_NUMBER, "version number");
  tt_check(strlen(tm_version_string()) >= 5, "version string");
  STEP(0, test_numbers("official_f16"));
  STEP(0, test_numbers("small_f32"));
  STEP(0, test_numbers("small_bf16"));
  STEP(0, test_target_reuse());
  STEP(0, test_baselines());
  STEP(0, test_input());
  STEP(0, test_tracks());
  STEP(0, test_errors());
  STEP(0, test_promises());
  STEP(1, test_threads());
  STEP(1, test_stress());
  STEP(1, test_batch_threads());
  STEP(1, test_tasks());
  STEP(1, test_tasks_long());
  STEP(0, test_static_model());
  STEP(0, test_stream());
  STEP(0, test_stream_group());
  STEP(0, test_stack());
  STEP(1, test_ensemble());
  STEP(0, test_options_contract());
#ifdef TT_COUNT_ALLOC
  STEP(0, test_allocation_failure());
  tt_check(tt_run_allocs == 0, "no heap allocation inside runs");
  printf("allocations inside runs: %ld (of %ld in the whole program)\n", tt_run_allocs, (long)tt_allocs);
#endif
  return tt_summary(argv[0]);
}
