/* The header's boundary promise, call by call: "No buffer a call writes may overlap another
 * buffer of the same call" (TM_INVALID_ARGUMENT, found before anything is read or written).
 * For every call and every pair of its buffers of which one is written (single-value
 * outputs, options structs, messages, a static model's memory and a stream's memory
 * included), the second is placed at the start of, at the end of, and just before the first:
 * each call must refuse and leave every buffer it writes as it was. Each call is then run
 * with separate buffers and must succeed, so a refusal is the overlap's. Also: a stream
 * frame read from the previous push's output, mixed plain and confidence pushes, and the
 * exact workspace of every run that takes a view code.
 * Usage: test_boundary FIXTURES_DIR */
#define _POSIX_C_SOURCE 200112L
#include "transmomo.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "common.h"

enum { T = 64, MAXB = 10 };
/* tm_stream_state_size() of the official model, as the header states it. */
#define STATE_OFFICIAL 68048

/* One buffer of a call: its bytes, the alignment its type needs, whether the call writes
 * it, whether it is fixed (memory that cannot move: a static model, a stream), and whether
 * the header lets it be NULL (an optional output, options that default). */
typedef struct {
  const void *init; /* the contents it is given (NULL: zeros); a fixed buffer's address */
  size_t bytes, align;
  int written, fixed, nullable;
  int finite; /* floats (4) or doubles (8) the call must refuse NaN in: TM_NON_FINITE */
} tt_buf;

/* Calls whose output length the wrapper passes less `outless`: one float short must be
 * TM_BUFFER_TOO_SMALL, with nothing past the buffer touched. */
static int shortable(const char *call) {
  static const char *const names[] = {"tm_encode_motion", "tm_decode", "tm_cross3d", "tm_reconstruct3d", "tm_retarget",
                                      "tm_retarget_grouped", "tm_retarget_pixels", "tm_retarget_joints3d",
                                      "tm_retarget_tracks", "tm_target_retarget", "tm_target_retarget_view",
                                      "tm_target_retarget_joints3d", "tm_joints3d_to_metres", "tm_preprocess",
                                      "tm_postprocess", "tm_rotate_project", "tm_scale_limbs", "tm_limb_norm",
                                      "tm_global_norm", "tm_median_filter", "tm_limb_norm_robust", "tm_smooth"};
  size_t i;
  for (i = 0; i < sizeof names / sizeof names[0]; i++)
    if (strcmp(call, names[i]) == 0) return 1;
  return 0;
}

#define RD(p, n, a) {(p), (n), (a), 0, 0, 0, 0}
#define FIN(p, n, a) {(p), (n), (a), 0, 0, 0, (int)(a)} /* read numbers, NaN refused */
#define WR(n, a) {NULL, (n), (a), 1, 0, 0, 0}
#define OPT_RD(p, n, a) {(p), (n), (a), 0, 0, 1, 0}
#define OPT_WR(n, a) {NULL, (n), (a), 1, 0, 1, 0}
#define WS(n) {NULL, (n), 4, 2, 0, 0, 0} /* a workspace: written, its size exact */
#define FIXED_RD(p, n) {(p), (n), 16, 0, 1, 0, 0}
#define FIXED_WR(p, n) {(p), (n), 16, 1, 1, 0, 0}

/* Bytes after every buffer the runner allocates, which no call may touch. */
enum { GUARD = 64 };

typedef tm_status (*tt_fn)(void **p);

/* The shared inputs, sizes and handles the wrappers below use. */
static tm_model *M;                /* in caller memory (tm_model_init_static) */
static void *mmem, *smem;          /* the memory of M and S */
static size_t msz;                 /* its bytes */
static tm_target *TG;              /* a target of M */
static tm_stream *S;               /* a stream in caller memory */
static size_t ssz;                 /* its bytes */
static unsigned char *file_bytes;  /* the weight file */
static size_t file_len;
static tm_model_info info;
static float src[30 * T], tgt[30 * T], learn[30 * T], conf[15 * T], ones15[15], world[45 * T];
static float motion[4096], body[512], view[512];
static double start2[2], angles3[3], local8[8];
static size_t lm, lb, wenc, wpool, wdec, wcross, wret, wgrp, wpix, wj3, wtrk, wtgt, wsrc, wsrcj, wview, wrob;
static tm_options opts;
static tm_stream_options sopts;
static tm_task_plan plan;
static char name_buf[] = "recommended";
static int overlaps_run = 0, calls_run = 0, nulls_run = 0, misaligned_run = 0, exact_run = 0, nan_run = 0, short_run = 0;
/* Bytes the wrappers take off the workspace size they pass (the exactness check). */
static size_t less = 0;
/* Floats the wrappers take off the output length they pass (the short-output check). */
static size_t outless = 0;

static size_t round_down(size_t v, size_t a) { return v / a * a; }

/* `a` and `b` equal over `n` bytes; counts a failure naming the call otherwise. */
static void same(const char *call, const char *what, const void *a, const void *b, size_t n) {
  char msg[200];
  if (memcmp(a, b, n) != 0) {
    snprintf(msg, sizeof msg, "%s: %s changed by a refused call", call, what);
    tt_check(0, msg);
  }
}

/* The check of one call: every overlapping placement refused with nothing written, then
 * the separate buffers run. */
static void overlaps(const char *call, tt_fn f, int n, const tt_buf *b) {
  void *dflt[MAXB], *p[MAXB], *snap[MAXB];
  int h, g, k, pl;
  char msg[200];
  tm_status s;
  for (k = 0; k < n; k++) {
    if (b[k].fixed) {
      dflt[k] = (void *)b[k].init;
      continue;
    }
    dflt[k] = tt_alloc16(b[k].bytes + GUARD);
    if (b[k].init)
      memcpy(dflt[k], b[k].init, b[k].bytes);
    else
      memset(dflt[k], 0, b[k].bytes);
    memset((unsigned char *)dflt[k] + b[k].bytes, 0xa5, GUARD);
  }
  /* Each required pointer NULL: TM_NULL_PARAMETER; an optional one: the call runs. Each
   * pointer one byte off its type's alignment: TM_MISALIGNED. */
  for (h = 0; h < n; h++) {
    for (k = 0; k < n; k++) p[k] = dflt[k];
    p[h] = NULL; /* a fixed buffer is a handle: NULL is TM_NULL_PARAMETER too */
    s = f(p);
    nulls_run++;
    snprintf(msg, sizeof msg, "%s: buffer %d NULL gives %s (got %u)", call, h,
             b[h].nullable ? "TM_OK" : "TM_NULL_PARAMETER", (unsigned)s);
    tt_check(s == (b[h].nullable ? TM_OK : TM_NULL_PARAMETER), msg);
    if (b[h].align > 1 && !b[h].fixed) {
      unsigned char *off = (unsigned char *)tt_alloc16(b[h].bytes + 16);
      memcpy(off + 1, dflt[h], b[h].bytes);
      p[h] = off + 1;
      s = f(p);
      misaligned_run++;
      snprintf(msg, sizeof msg, "%s: buffer %d misaligned gives TM_MISALIGNED (got %u)", call, h, (unsigned)s);
      tt_check(s == TM_MISALIGNED, msg);
      free(off);
    }
  }
  /* The runs above may have written the buffers (an optional pointer NULL runs the call):
   * back to their contents, every byte defined, before the overlaps compare them. */
  for (k = 0; k < n; k++)
    if (!b[k].fixed) {
      if (b[k].init)
        memcpy(dflt[k], b[k].init, b[k].bytes);
      else
        memset(dflt[k], 0, b[k].bytes);
    }
  for (h = 0; h < n; h++)
    for (g = 0; g < n; g++) {
      if (g == h || b[g].fixed || !(b[g].written || b[h].written)) continue;
      for (pl = 0; pl < 3; pl++) {
        /* The host h, and the guest g placed at its start (0), over its end (1), or ending
         * inside its start (2). A fixed host (its handle at its start) is entered at the
         * end only. */
        unsigned char *region = NULL, *H, *G, *win, *saved = NULL;
        size_t win_len, span, ga = b[g].align;
        if (b[h].fixed && (pl != 1 || b[g].bytes + 4096 > b[h].bytes)) continue;
        if (b[h].fixed) {
          H = (unsigned char *)b[h].init;
        } else {
          size_t pad = (b[g].bytes + 15) / 16 * 16;
          region = (unsigned char *)tt_alloc16(pad + b[h].bytes + pad);
          memset(region, 0x5a, pad + b[h].bytes + pad);
          H = region + pad;
          memcpy(H, dflt[h], b[h].bytes);
        }
        G = pl == 0 ? H : pl == 1 ? H + round_down(b[h].bytes - 1, ga) : H - round_down(b[g].bytes - 1, ga);
        if (b[h].fixed) G = H + round_down(b[h].bytes - b[g].bytes, ga); /* inside, at its end */
        if (b[h].fixed) {
          win = G;
          win_len = b[g].bytes;
          saved = (unsigned char *)malloc(win_len);
          memcpy(saved, win, win_len);
        } else {
          win = G < H ? G : H;
          span = (size_t)((G + b[g].bytes > H + b[h].bytes ? G + b[g].bytes : H + b[h].bytes) - win);
          win_len = span;
        }
        if (!b[g].written) memcpy(G, b[g].init ? b[g].init : dflt[g], b[g].bytes);
        for (k = 0; k < n; k++) {
          p[k] = k == h ? (void *)H : k == g ? (void *)G : dflt[k];
          snap[k] = NULL;
          if (k != h && k != g && b[k].written && !b[k].fixed) {
            snap[k] = malloc(b[k].bytes ? b[k].bytes : 1);
            memcpy(snap[k], p[k], b[k].bytes);
          }
        }
        {
          unsigned char *wsnap = (unsigned char *)malloc(win_len);
          memcpy(wsnap, win, win_len);
          s = f(p);
          overlaps_run++;
          snprintf(msg, sizeof msg, "%s: buffer %d %s buffer %d refused (got %u)", call, g,
                   pl == 0 ? "at the start of" : pl == 1 ? "over the end of" : "ending inside", h, (unsigned)s);
          tt_check(s == TM_INVALID_ARGUMENT, msg);
          same(call, "the overlapping buffers", win, wsnap, win_len);
          free(wsnap);
        }
        for (k = 0; k < n; k++)
          if (snap[k]) {
            same(call, "another written buffer", p[k], snap[k], b[k].bytes);
            free(snap[k]);
          }
        if (saved) {
          memcpy(win, saved, win_len);
          free(saved);
        }
        free(region);
      }
    }
  s = f(dflt);
  calls_run++;
  snprintf(msg, sizeof msg, "%s: separate buffers run (got %u)", call, (unsigned)s);
  tt_check(s == TM_OK, msg);
  /* The output one float short of what the shapes imply: TM_BUFFER_TOO_SMALL. */
  if (shortable(call)) {
    outless = 1;
    for (k = 0; k < n; k++) p[k] = dflt[k];
    s = f(p);
    outless = 0;
    short_run++;
    snprintf(msg, sizeof msg, "%s: an output one float short is TM_BUFFER_TOO_SMALL (got %u)", call, (unsigned)s);
    tt_check(s == TM_BUFFER_TOO_SMALL, msg);
  }
  /* A NaN in each numeric input: TM_NON_FINITE. */
  for (h = 0; h < n; h++)
    if (b[h].finite) {
      unsigned char *nan_buf = (unsigned char *)tt_alloc16(b[h].bytes);
      memcpy(nan_buf, dflt[h], b[h].bytes);
      if (b[h].finite == 4) {
        float v = (float)NAN;
        memcpy(nan_buf, &v, 4);
      } else {
        double v = NAN;
        memcpy(nan_buf, &v, 8);
      }
      for (k = 0; k < n; k++) p[k] = k == h ? (void *)nan_buf : dflt[k];
      s = f(p);
      nan_run++;
      snprintf(msg, sizeof msg, "%s: a NaN in buffer %d is TM_NON_FINITE (got %u)", call, h, (unsigned)s);
      tt_check(s == TM_NON_FINITE, msg);
      free(nan_buf);
    }
  /* The workspace size the query gave, less 1 or 4 bytes: refused. */
  for (k = 0; k < n; k++)
    if (b[k].written == 2) {
      for (less = 1; less <= 4; less += 3) {
        s = f(dflt);
        exact_run++;
        snprintf(msg, sizeof msg, "%s: the workspace less %zu bytes is TM_WORKSPACE_TOO_SMALL (got %u)", call, less,
                 (unsigned)s);
        tt_check(s == TM_WORKSPACE_TOO_SMALL, msg);
      }
      less = 0;
    }
  /* Nothing past any buffer was touched, by this run or by the refused ones. */
  for (k = 0; k < n; k++)
    if (!b[k].fixed) {
      size_t i;
      int intact = 1;
      for (i = 0; i < GUARD; i++) intact &= ((unsigned char *)dflt[k])[b[k].bytes + i] == 0xa5;
      snprintf(msg, sizeof msg, "%s: nothing written past buffer %d", call, k);
      tt_check(intact, msg);
      free(dflt[k]);
    }
}

#define CHECK(call, ...)                                                              \
  do {                                                                                \
    const tt_buf bufs_[] = {__VA_ARGS__};                                             \
    overlaps(#call, w_##call, (int)(sizeof bufs_ / sizeof bufs_[0]), bufs_);          \
  } while (0)

#define F(k) ((float *)p[k])
#define CF(k) ((const float *)p[k])
#define Z(k) ((size_t *)p[k])
#define MP ((const tm_model *)p[0])
#define OPT(k) ((const tm_options *)p[k])

/* The wrappers: buffer k of the call is p[k], in the order the CHECK lines give. */
static tm_status w_tm_reading_parse(void **p) { return tm_reading_parse((const char *)p[0], (uint32_t *)p[1]); }
static tm_status w_tm_model_new(void **p) {
  tm_status s = tm_model_new((const uint8_t *)p[0], file_len, (char *)p[1], 64, (tm_model **)p[2]);
  if (s == TM_OK) tm_model_free(*(tm_model **)p[2]);
  return s;
}
static tm_status w_tm_model_storage_size(void **p) { return tm_model_storage_size((const uint8_t *)p[0], file_len, Z(1)); }
static tm_status w_tm_model_init_static(void **p) {
  return tm_model_init_static((const uint8_t *)p[0], file_len, p[1], msz, (char *)p[2], 64, (tm_model **)p[3]);
}
static tm_status w_tm_model_get_info(void **p) { return tm_model_get_info(MP, (tm_model_info *)p[1]); }
static tm_status w_tm_model_isa(void **p) { return tm_model_isa(MP, (const char **)p[1]); }
static tm_status w_tm_code_len(void **p) { return tm_code_len(MP, TM_PART_MOTION, T, Z(1)); }
static tm_status w_tm_motion_frames(void **p) { return tm_motion_frames(MP, T, Z(1)); }
static tm_status w_tm_decoded_frames(void **p) { return tm_decoded_frames(MP, lm, Z(1)); }
static tm_status w_tm_encode_workspace_size(void **p) { return tm_encode_workspace_size(MP, TM_PART_BODY, T, Z(1)); }
static tm_status w_tm_decode_workspace_size(void **p) { return tm_decode_workspace_size(MP, lm, Z(1)); }
static tm_status w_tm_cross_workspace_size(void **p) { return tm_cross_workspace_size(MP, T, T, T, Z(1)); }
static tm_status w_tm_retarget_workspace_size(void **p) { return tm_retarget_workspace_size(MP, T, T, Z(1)); }
static tm_status w_tm_retarget_grouped_workspace_size(void **p) {
  return tm_retarget_grouped_workspace_size(MP, T, T, 2, Z(1));
}
static tm_status w_tm_pipeline_workspace_size(void **p) { return tm_pipeline_workspace_size(MP, T, T, OPT(1), Z(2)); }
static tm_status w_tm_pipeline_output_frames(void **p) { return tm_pipeline_output_frames(MP, T, T, OPT(1), Z(2)); }
static tm_status w_tm_joints3d_workspace_size(void **p) { return tm_joints3d_workspace_size(MP, T, T, OPT(1), Z(2)); }
static tm_status w_tm_target_workspace_size(void **p) { return tm_target_workspace_size(MP, T, Z(1)); }
static tm_status w_tm_source_workspace_size(void **p) { return tm_source_workspace_size(MP, T, OPT(1), Z(2)); }
static tm_status w_tm_source_joints3d_workspace_size(void **p) {
  return tm_source_joints3d_workspace_size(MP, T, OPT(1), Z(2));
}
static tm_status w_tm_track_workspace_size(void **p) { return tm_track_workspace_size(MP, T, T, OPT(1), Z(2)); }
static tm_status w_tm_stream_state_size(void **p) { return tm_stream_state_size(MP, Z(1)); }
static tm_status w_tm_stream_latency(void **p) { return tm_stream_latency(MP, Z(1)); }
static tm_status w_tm_source_view_workspace_size(void **p) { return tm_source_view_workspace_size(MP, T, Z(1)); }
static tm_status w_tm_retarget_task_plan(void **p) { return tm_retarget_task_plan(MP, T, T, 1, (tm_task_plan *)p[1]); }
static tm_status w_tm_target_new(void **p) {
  tm_status s = tm_target_new(MP, CF(1), T, 512, p[2], wtgt - less, (tm_target **)p[3]);
  if (s == TM_OK) tm_target_free(*(tm_target **)p[3]);
  return s;
}
static tm_status w_tm_encode_motion(void **p) {
  return tm_encode_motion(MP, CF(1), 1, T, F(2), info.motion_channels * lm - outless, p[3], wenc - less);
}
static tm_status w_tm_encode_pooled(void **p) {
  return tm_encode_pooled(MP, TM_PART_BODY, CF(1), 1, T, F(2), info.body_channels, F(3), info.body_channels * lb, p[4],
                          wpool - less);
}
static tm_status w_tm_decode(void **p) {
  return tm_decode(MP, CF(1), CF(2), CF(3), 1, lm, F(4), 45 * T - outless, p[5], wdec - less);
}
static tm_status w_tm_cross3d(void **p) { return tm_cross3d(MP, CF(1), CF(2), CF(3), 1, T, T, T, F(4), 45 * T - outless, p[5], wcross - less); }
static tm_status w_tm_reconstruct3d(void **p) { return tm_reconstruct3d(MP, CF(1), 1, T, F(2), 45 * T - outless, p[3], wcross - less); }
static tm_status w_tm_retarget(void **p) { return tm_retarget(MP, CF(1), CF(2), 1, T, T, F(3), 30 * T - outless, p[4], wret - less); }
static tm_status w_tm_retarget_grouped(void **p) {
  return tm_retarget_grouped(MP, CF(1), CF(2), 1, T, T, 2, F(3), 30 * T - outless, p[4], wgrp - less);
}
static tm_status w_tm_retarget_pixels(void **p) {
  return tm_retarget_pixels(MP, CF(1), T, CF(2), T, OPT(3), F(4), 30 * T - outless, p[5], wpix - less, Z(6));
}
static tm_status w_tm_retarget_joints3d(void **p) {
  return tm_retarget_joints3d(MP, CF(1), T, CF(2), T, OPT(3), F(4), 45 * T - outless, p[5], wj3 - less, Z(6));
}
static tm_status w_tm_retarget_tracks(void **p) {
  return tm_retarget_tracks(MP, CF(1), CF(2), T, CF(3), CF(4), T, 0.5f, TM_FILL_LINEAR, 1.0, OPT(5), F(6), 30 * T - outless, p[7],
                            wtrk - less, Z(8));
}
static tm_status w_tm_target_retarget(void **p) {
  return tm_target_retarget(MP, TG, CF(1), T, OPT(2), F(3), 30 * T - outless, p[4], wsrc - less, Z(5));
}
static tm_status w_tm_target_retarget_view(void **p) {
  return tm_target_retarget_view(MP, TG, CF(1), info.view_channels, CF(2), T, OPT(3), F(4), 30 * T - outless, p[5], wsrc - less, Z(6));
}
static tm_status w_tm_target_retarget_joints3d(void **p) {
  return tm_target_retarget_joints3d(MP, TG, CF(1), T, OPT(2), F(3), 45 * T - outless, p[4], wsrcj - less, Z(5));
}
static tm_status w_tm_joints3d_to_metres(void **p) { return tm_joints3d_to_metres(CF(0), T, 1.75, F(1), 45 * T - outless, (double *)p[2]); }
static tm_status w_tm_interpolate_codes(void **p) { return tm_interpolate_codes(CF(0), CF(1), info.body_channels, 0.25f, F(2)); }
static tm_status w_tm_preprocess(void **p) { return tm_preprocess(MP, CF(1), T, 512, F(2), 30 * T - outless, (double *)p[3]); }
static tm_status w_tm_postprocess(void **p) {
  return tm_postprocess(MP, CF(1), 2, T, (const double *)p[2], 1.0, F(3), 30 * T - outless);
}
static tm_status w_tm_rotate_project(void **p) { return tm_rotate_project(CF(0), T, (const double *)p[1], 1, F(2), 30 * T - outless); }
static tm_status w_tm_scale_limbs(void **p) { return tm_scale_limbs(CF(0), 2, T, 1.1, (const double *)p[1], F(2), 30 * T - outless); }
static tm_status w_tm_limb_norm(void **p) { return tm_limb_norm(CF(0), T, CF(1), T, F(2), 30 * T - outless); }
static tm_status w_tm_global_norm(void **p) { return tm_global_norm(CF(0), T, CF(1), T, F(2), 30 * T - outless); }
static tm_status w_tm_median_filter(void **p) { return tm_median_filter(CF(0), 2, T, 2, F(1), 30 * T - outless); }
static tm_status w_tm_limb_norm_robust(void **p) {
  return tm_limb_norm_robust(CF(0), T, CF(1), T, 2, 0.5, F(2), 30 * T - outless, p[3], wrob - less);
}
static tm_status w_tm_fill_missing(void **p) { return tm_fill_missing(F(0), CF(1), T, 0.5f, TM_FILL_LINEAR, Z(2)); }
static tm_status w_tm_smooth(void **p) { return tm_smooth(CF(0), 2, T, 1.5, F(1), 30 * T - outless); }
static tm_status w_tm_despike(void **p) { return tm_despike(F(0), T, 0.12f, F(1), 15 * T, Z(2), Z(3)); }
static tm_status w_tm_source_view_code(void **p) {
  return tm_source_view_code(MP, CF(1), T, 512, F(2), info.view_channels, p[3], wview - less);
}
static tm_status w_tm_stream_init(void **p) {
  return tm_stream_init(MP, TG, CF(1), info.view_channels, (const tm_stream_options *)p[2], p[3], ssz,
                        (tm_stream **)p[4]);
}
static tm_status w_tm_stream_init_joints3d(void **p) {
  return tm_stream_init_joints3d(MP, TG, CF(1), info.view_channels, (const tm_stream_options *)p[2], p[3], ssz,
                                 (tm_stream **)p[4]);
}
static tm_status w_tm_stream_push(void **p) { return tm_stream_push((tm_stream *)p[0], CF(1), F(2), 30 * 64, Z(3)); }
static tm_status w_tm_stream_push_confidence(void **p) {
  return tm_stream_push_confidence((tm_stream *)p[0], CF(1), CF(2), 0.5f, F(3), 30 * 64, Z(4));
}
static tm_status w_tm_stream_provisional(void **p) { return tm_stream_provisional((tm_stream *)p[0], 0, F(1), 30 * 64, Z(2)); }
static tm_status w_tm_stream_flush(void **p) { return tm_stream_flush((tm_stream *)p[0], F(1), 30 * 64, Z(2)); }
static tm_status w_tm_options_default(void **p) { return tm_options_default((tm_options *)p[0]); }
static tm_status w_tm_stream_options_default(void **p) { return tm_stream_options_default((tm_stream_options *)p[0]); }
static tm_status w_tm_target_body_code(void **p) { return tm_target_body_code(TG, F(0), info.body_channels); }
static tm_status w_tm_limb_norm_robust_workspace_size(void **p) { return tm_limb_norm_robust_workspace_size(T, T, Z(0)); }

/* A task's buffers are those of its stage: the inputs at stage 0, the output at the last. */
static tm_status w_tm_retarget_task_run(void **p) {
  return tm_retarget_task_run(MP, (const tm_task_plan *)p[1], 0, 0, CF(2), CF(3), NULL, 0, p[4], plan.workspace_size - less);
}
static tm_status w_tm_retarget_task_run_last(void **p) {
  return tm_retarget_task_run(MP, (const tm_task_plan *)p[1], plan.stages - 1, 0, NULL, NULL, F(2), 30 * T, p[3],
                              plan.workspace_size - less);
}

static void setup(const char *dir) {
  size_t i, j;
  void *ws;
  tm_model *heap = NULL;
  file_bytes = tt_official(dir, T, src, tgt, &file_len);
  tt_check(tm_model_storage_size(file_bytes, file_len, &msz) == TM_OK, "setup: storage size");
  mmem = tt_alloc16(msz);
  memset(mmem, 0, msz);
  tt_check(tm_model_init_static(file_bytes, file_len, mmem, msz, NULL, 0, &M) == TM_OK, "setup: static model");
  tt_check(tm_model_new(file_bytes, file_len, NULL, 0, &heap) == TM_OK, "setup: model");
  tm_model_free(heap);
  tm_model_get_info(M, &info);
  tm_code_len(M, TM_PART_MOTION, T, &lm);
  tm_code_len(M, TM_PART_BODY, T, &lb);
  tm_options_default(&opts);
  tm_stream_options_default(&sopts);
  tm_encode_workspace_size(M, TM_PART_MOTION, T, &wenc);
  tm_encode_workspace_size(M, TM_PART_BODY, T, &wpool);
  tm_decode_workspace_size(M, lm, &wdec);
  tm_cross_workspace_size(M, T, T, T, &wcross);
  tm_retarget_workspace_size(M, T, T, &wret);
  tm_retarget_grouped_workspace_size(M, T, T, 2, &wgrp);
  tm_pipeline_workspace_size(M, T, T, &opts, &wpix);
  tm_joints3d_workspace_size(M, T, T, &opts, &wj3);
  tm_track_workspace_size(M, T, T, &opts, &wtrk);
  tm_target_workspace_size(M, T, &wtgt);
  tm_source_workspace_size(M, T, &opts, &wsrc);
  tm_source_joints3d_workspace_size(M, T, &opts, &wsrcj);
  tm_source_view_workspace_size(M, T, &wview);
  tm_limb_norm_robust_workspace_size(T, T, &wrob);
  tm_stream_state_size(M, &ssz);
  tm_retarget_task_plan(M, T, T, 1, &plan);
  tt_check(info.motion_channels * lm <= sizeof motion / sizeof motion[0] && info.body_channels <= 512 &&
               info.view_channels <= 512,
           "setup: code sizes fit");
  tt_check(tm_preprocess(M, src, T, 512, learn, 30 * T, start2) == TM_OK, "setup: learning space");
  {
    size_t all[] = {wenc, wpool, wcross, wtgt, wview}, big = 0;
    for (i = 0; i < sizeof all / sizeof all[0]; i++)
      if (all[i] > big) big = all[i];
    ws = tt_alloc16(big);
  }
  tt_check(tm_encode_motion(M, learn, 1, T, motion, info.motion_channels * lm, ws, wenc) == TM_OK, "setup: motion");
  {
    float *seq = (float *)malloc(sizeof(float) * info.body_channels * lb);
    tt_check(tm_encode_pooled(M, TM_PART_BODY, learn, 1, T, body, info.body_channels, seq, info.body_channels * lb, ws,
                              wpool) == TM_OK,
             "setup: body code");
    free(seq);
  }
  tt_check(tm_source_view_code(M, src, T, 512, view, info.view_channels, ws, wview) == TM_OK, "setup: view code");
  tt_check(tm_reconstruct3d(M, learn, 1, T, world, 45 * T, ws, wcross) == TM_OK, "setup: 3D");
  tt_check(tm_target_new(M, tgt, T, 512, ws, wtgt, &TG) == TM_OK, "setup: target");
  free(ws);
  for (i = 0; i < 15; i++) ones15[i] = 1.0f;
  for (i = 0; i < 15 * T; i++) conf[i] = (i % 7 == 3) ? 0.2f : 0.9f;
  for (j = 0; j < T; j++) conf[4 * T + j] = 0.9f; /* each joint confident somewhere */
  angles3[0] = 0.3;
  angles3[2] = 0.1;
  for (i = 0; i < 8; i++) local8[i] = 0.9 + 0.02 * (double)i;
  smem = tt_alloc16(ssz);
  memset(smem, 0, ssz);
  tt_check(tm_stream_init(M, TG, view, info.view_channels, &sopts, smem, ssz, &S) == TM_OK, "setup: stream");
}

/* Frame j of the source clip as a stream takes it. */
static void frame_of(const float *clip, size_t j, float *f) {
  size_t i;
  for (i = 0; i < 30; i++) f[i] = clip[i * T + j];
}

/* A frame read from the buffer the previous push wrote is accepted; plain pushes count as
 * seen for a later confidence push; the stream state's size is what the header says. */
static void test_stream_rules(void) {
  size_t lat, i, j, n, got = 0, want_n = 0, sz, head;
  unsigned char *ma = (unsigned char *)tt_alloc16(ssz), *mb = (unsigned char *)tt_alloc16(ssz);
  tm_stream *a = NULL, *b = NULL;
  float fr[30], cf[15], *A, *B, *oa, *ob;
  tm_stream_latency(M, &lat);
  A = (float *)malloc(sizeof(float) * 30 * (lat + 1));
  B = (float *)malloc(sizeof(float) * 30 * (lat + 1));
  oa = (float *)malloc(sizeof(float) * 30 * (T + lat + 9));
  ob = (float *)malloc(sizeof(float) * 30 * (T + lat + 9));
  tt_check(tm_stream_init(M, TG, view, info.view_channels, &sopts, ma, ssz, &a) == TM_OK &&
               tm_stream_init(M, TG, view, info.view_channels, &sopts, mb, ssz, &b) == TM_OK,
           "rules: two streams");
  /* push(fr, A) then push(A, B): the second frame lives where the first call wrote. */
  frame_of(src, 0, fr);
  tt_check(tm_stream_push(a, fr, A, 30 * (lat + 1), &n) == TM_OK && n == 0, "rules: first push");
  frame_of(src, 1, A);
  tt_check(tm_stream_push(a, A, B, 30 * (lat + 1), &n) == TM_OK && n == 0,
           "rules: frame in the previous call's output accepted");
  frame_of(src, 2, B);
  tt_check(tm_stream_push(a, B, A, 30 * (lat + 1), &n) == TM_OK && n == 0, "rules: and back");
  /* Stream a: plain pushes, then from frame 10 on confidence pushes in which joint 4 (a
   * wrist) is missing every other frame. Stream b: the same frames, plain, the wrist held
   * where it was last seen. The outputs are bit-identical. */
  for (j = 0; j < 3; j++) {
    frame_of(src, j, fr);
    tt_check(tm_stream_push(b, fr, ob + 30 * want_n, 30 * (lat + 1), &n) == TM_OK, "rules: b push");
    want_n += n;
  }
  {
    float held[2] = {0.0f, 0.0f};
    for (j = 3; j < T; j++) {
      frame_of(src, j, fr);
      for (i = 0; i < 15; i++) cf[i] = 1.0f;
      if (j >= 10 && j % 2 == 0) {
        cf[4] = 0.0f;
        fr[8] = fr[9] = 1e30f; /* anything: not read */
      }
      if (j < 10) {
        tt_check(tm_stream_push(a, fr, oa + 30 * got, 30 * (lat + 1), &n) == TM_OK, "rules: a plain push");
      } else {
        tm_status s = tm_stream_push_confidence(a, fr, cf, 0.5f, oa + 30 * got, 30 * (lat + 1), &n);
        if (j == 10) tt_check(s == TM_OK, "rules: a confidence push after plain ones, a limb joint missing");
        if (s != TM_OK) break;
      }
      got += n;
      if (cf[4] == 0.0f) {
        fr[8] = held[0];
        fr[9] = held[1];
      } else {
        held[0] = fr[8];
        held[1] = fr[9];
      }
      tt_check(tm_stream_push(b, fr, ob + 30 * want_n, 30 * (lat + 1), &n) == TM_OK, "rules: b push");
      want_n += n;
    }
  }
  tt_check(tm_stream_flush(a, oa + 30 * got, 30 * (lat + 9), &n) == TM_OK, "rules: a flush");
  got += n;
  tt_check(tm_stream_flush(b, ob + 30 * want_n, 30 * (lat + 9), &n) == TM_OK, "rules: b flush");
  want_n += n;
  tt_check(got == want_n && got == T && memcmp(oa, ob, sizeof(float) * 30 * got) == 0,
           "rules: mixed pushes equal the held clip, bit for bit");
  /* The state's size as the header states it: the handle, then the floats. */
  tt_check(tm_stream_state_size(M, &sz) == TM_OK, "rules: state size");
  head = sz - 52768;
  printf("stream state: %zu bytes (handle %zu)\n", sz, head);
  tt_check(sz == STATE_OFFICIAL, "rules: the official stream state's size as the header states it");
  tt_check(head % TM_STREAM_ALIGN == 0, "rules: the handle part is aligned");
  free(A);
  free(B);
  free(oa);
  free(ob);
  free(ma);
  free(mb);
}

/* Every run that takes a view code refuses a byte less than its query says. */
static void test_view_sizes(void) {
  float *out = (float *)malloc(sizeof(float) * 45 * T), v[512];
  size_t q, d;
  void *ws;
  unsigned char *mem;
  tm_stream *st = NULL;
  tm_options o;
  tm_options_default(&o);
  tm_source_workspace_size(M, T, &o, &q);
  ws = tt_alloc16(q + 64);
  for (d = 1; d <= 4; d += 3)
    tt_check(tm_target_retarget_view(M, TG, view, info.view_channels, src, T, &o, out, 30 * T, ws, q - d, NULL) ==
                 TM_WORKSPACE_TOO_SMALL,
             "view sizes: tm_target_retarget_view refuses the query less 1 and 4 bytes");
  tt_check(tm_target_retarget_view(M, TG, view, info.view_channels, src, T, &o, out, 30 * T, ws, q, NULL) == TM_OK,
           "view sizes: tm_target_retarget_view runs in the query's size");
  tt_check(tm_target_retarget(M, TG, src, T, &o, out, 30 * T, ws, q - 1, NULL) == TM_WORKSPACE_TOO_SMALL,
           "view sizes: tm_target_retarget refuses the query less 1 byte");
  o.reading = TM_READING_RECOMMENDED;
  tm_source_workspace_size(M, T, &o, &q);
  free(ws);
  ws = tt_alloc16(q + 64);
  tt_check(tm_target_retarget_view(M, TG, view, info.view_channels, src, T, &o, out, 30 * T, ws, q - 4, NULL) ==
                   TM_WORKSPACE_TOO_SMALL &&
               tm_target_retarget_view(M, TG, view, info.view_channels, src, T, &o, out, 30 * T, ws, q, NULL) == TM_OK,
           "view sizes: exact with the recommended reading too");
  tm_source_view_workspace_size(M, T, &q);
  tt_check(tm_source_view_code(M, src, T, 512, v, info.view_channels, ws, q - 1) == TM_WORKSPACE_TOO_SMALL &&
               tm_source_view_code(M, src, T, 512, v, info.view_channels, ws, q) == TM_OK,
           "view sizes: tm_source_view_code exact");
  /* A view code of another length: TM_INVALID_SHAPE (lengths given with a buffer are exact). */
  tt_check(tm_target_retarget_view(M, TG, view, info.view_channels + 1, src, T, &o, out, 30 * T, ws, q, NULL) ==
                   TM_INVALID_SHAPE &&
               tm_target_retarget_view(M, TG, view, info.view_channels - 1, src, T, &o, out, 30 * T, ws, q, NULL) ==
                   TM_INVALID_SHAPE,
           "view sizes: a view code of another length is TM_INVALID_SHAPE");
  {
    /* A misaligned options struct is refused, as the header says (aligned for the struct). */
    unsigned char *raw = (unsigned char *)tt_alloc16(sizeof(tm_options) + 16);
    memcpy(raw + 4, &o, sizeof o);
    tm_source_workspace_size(M, T, &o, &q);
    tt_check(tm_source_workspace_size(M, T, (const tm_options *)(void *)(raw + 4), &d) == TM_MISALIGNED,
             "options: a misaligned tm_options is TM_MISALIGNED");
    free(raw);
  }
  mem = (unsigned char *)tt_alloc16(ssz);
  tt_check(tm_stream_init(M, TG, view, info.view_channels + 1, NULL, mem, ssz, &st) == TM_INVALID_SHAPE,
           "view sizes: tm_stream_init with a view code of another length is TM_INVALID_SHAPE");
  tt_check(tm_stream_init(M, TG, view, info.view_channels, NULL, mem, ssz - 1, &st) == TM_WORKSPACE_TOO_SMALL &&
               tm_stream_init(M, TG, view, info.view_channels, NULL, mem, ssz, &st) == TM_OK,
           "view sizes: tm_stream_init exact");
  free(mem);
  free(ws);
  free(out);
}

/* Outputs longer than the shapes imply are accepted, the rest untouched and the result the
 * same; handles' out-pointers are untouched when a call fails. */
static void test_untouched(void) {
  enum { EXTRA = 50 };
  float *a = (float *)malloc(sizeof(float) * (45 * T + EXTRA)), *b = (float *)malloc(sizeof(float) * (45 * T + EXTRA));
  size_t i, k, nf;
  int tail_ok;
  void *ws = tt_alloc16(wpix > wenc ? wpix : wenc);
  void *sentinel = (void *)&sentinel;
  tm_model *mo = (tm_model *)sentinel;
  tm_target *to = (tm_target *)sentinel;
  tm_stream *so = (tm_stream *)sentinel;
  unsigned char *mem = (unsigned char *)tt_alloc16(msz > ssz ? msz : ssz);
  float nan_tgt[30 * T];
  for (k = 0; k < 3; k++) {
    size_t n = k == 0 ? 30 * T : k == 1 ? info.motion_channels * lm : 30 * T;
    tm_status s1, s2;
    for (i = 0; i < n + EXTRA; i++) a[i] = b[i] = -7.0f;
    if (k == 0) {
      s1 = tm_retarget_pixels(M, src, T, tgt, T, &opts, a, n, ws, wpix, &nf);
      s2 = tm_retarget_pixels(M, src, T, tgt, T, &opts, b, n + EXTRA, ws, wpix, &nf);
    } else if (k == 1) {
      s1 = tm_encode_motion(M, learn, 1, T, a, n, ws, wenc);
      s2 = tm_encode_motion(M, learn, 1, T, b, n + EXTRA, ws, wenc);
    } else {
      s1 = tm_smooth(src, 2, T, 1.5, a, n);
      s2 = tm_smooth(src, 2, T, 1.5, b, n + EXTRA);
    }
    tail_ok = 1;
    for (i = n; i < n + EXTRA; i++) tail_ok &= b[i] == -7.0f;
    tt_check(s1 == TM_OK && s2 == TM_OK && memcmp(a, b, sizeof(float) * n) == 0 && tail_ok,
             k == 0   ? "longer output: tm_retarget_pixels the same, the rest untouched"
             : k == 1 ? "longer output: tm_encode_motion the same, the rest untouched"
                      : "longer output: tm_smooth the same, the rest untouched");
  }
  tt_check(tm_model_new(file_bytes, file_len / 2, NULL, 0, &mo) != TM_OK && mo == (tm_model *)sentinel,
           "model_out untouched when tm_model_new fails");
  tt_check(tm_model_init_static(file_bytes, file_len, mem, msz - 1, NULL, 0, &mo) == TM_BUFFER_TOO_SMALL &&
               mo == (tm_model *)sentinel,
           "model_out untouched when tm_model_init_static fails");
  memcpy(nan_tgt, tgt, sizeof nan_tgt);
  nan_tgt[5] = (float)NAN;
  tt_check(tm_target_new(M, nan_tgt, T, 512, ws, wtgt, &to) == TM_NON_FINITE && to == (tm_target *)sentinel,
           "target_out untouched when tm_target_new fails");
  tt_check(tm_stream_init(M, TG, view, info.view_channels, NULL, mem, ssz - 16, &so) == TM_WORKSPACE_TOO_SMALL &&
               so == (tm_stream *)sentinel,
           "stream_out untouched when tm_stream_init fails");
  free(mem);
  free(ws);
  free(a);
  free(b);
}

/* Smaller promises of the header, one check each. */
static void test_small_promises(void) {
  size_t g1 = 0, g2 = 0, g4 = 0, n = 0, i, lat = 0, got = 0;
  float *a = (float *)malloc(sizeof(float) * 45 * T), *b = (float *)malloc(sizeof(float) * 45 * T), code[512];
  double kscale = 0;
  size_t k;
  tm_task_plan pl;
  tm_stream *st = NULL;
  unsigned char *mem = (unsigned char *)tt_alloc16(ssz);
  float fr[30], *out;
  int ok;
  /* The grouped workspace grows with the group. */
  tt_check(tm_retarget_grouped_workspace_size(M, T, T, 1, &g1) == TM_OK &&
               tm_retarget_grouped_workspace_size(M, T, T, 2, &g2) == TM_OK &&
               tm_retarget_grouped_workspace_size(M, T, T, 4, &g4) == TM_OK && g1 <= g2 && g2 <= g4 && g1 < g4,
           "grouped workspace grows with the group");
  /* Task plans: stages 1 and 3 are one task each; no frames is too short. */
  tt_check(tm_retarget_task_plan(M, 1024, T, 4, &pl) == TM_OK && pl.stages == 4 && pl.tasks[1] == 1 &&
               pl.tasks[3] == 1 && pl.tasks[0] == pl.tasks[2] && pl.tasks[0] >= 2,
           "task plan: stages 1 and 3 one task, 0 and 2 a task a chunk");
  tt_check(tm_retarget_task_plan(M, 0, T, 1, &pl) == TM_SEQUENCE_TOO_SHORT, "task plan: 0 frames too short");
  /* Motion and decoded lengths. */
  tt_check(tm_motion_frames(M, 60, &n) == TM_OK && n >= 60 && n % 8 == 0 && tm_motion_frames(M, n, &g1) == TM_OK &&
               g1 == n,
           "motion frames: the smallest length >= frames the network maps onto itself");
  tt_check(tm_motion_frames(M, 0, &n) == TM_OK && n == info.motion_min_frames,
           "motion frames: for 0 frames, the shortest motion length");
  tt_check(tm_motion_frames(M, (size_t)-1, &n) == TM_INVALID_LENGTH, "motion frames: an impossible length");
  tt_check(tm_decoded_frames(M, 0, &n) == TM_SEQUENCE_TOO_SHORT, "decoded frames: an empty code is too short");
  /* Helpers: the radius and sigma ranges, NaN and degenerate bodies. */
  tt_check(tm_median_filter(src, 2, T, 8, a, 30 * T) == TM_OK && tm_median_filter(src, 2, T, 9, a, 30 * T) != TM_OK,
           "median filter: radius 8 runs, 9 is refused");
  tt_check(tm_smooth(src, 2, T, 0.0, a, 30 * T) == TM_OK && memcmp(a, src, sizeof(float) * 30 * T) == 0 &&
               tm_smooth(src, 2, T, 16.0, a, 30 * T) == TM_OK && tm_smooth(src, 2, T, 16.5, a, 30 * T) != TM_OK,
           "smooth: sigma 0 copies, 16 runs, beyond 16 is refused");
  for (i = 0; i < 45 * T; i++) b[i] = world[i];
  b[7] = (float)NAN;
  tt_check(tm_joints3d_to_metres(b, T, 1.75, a, 45 * T, &kscale) == TM_NON_FINITE, "metres: a NaN joint is TM_NON_FINITE");
  memset(b, 0, sizeof(float) * 45 * T);
  tt_check(tm_joints3d_to_metres(b, T, 1.75, a, 45 * T, &kscale) == TM_INVALID_ARGUMENT,
           "metres: a body of no extent is TM_INVALID_ARGUMENT");
  tt_check(tm_joints3d_to_metres(world, T, 1.75, a, 45 * T, NULL) == TM_OK, "metres: scale_out may be NULL");
  {
    float other[512], mid[512];
    int close = 1;
    for (i = 0; i < info.body_channels; i++) other[i] = body[i] + 1.0f;
    tt_check(tm_interpolate_codes(body, other, info.body_channels, 0.25f, mid) == TM_OK, "interpolate: runs");
    for (i = 0; i < info.body_channels; i++) close &= fabsf(mid[i] - (0.75f * body[i] + 0.25f * other[i])) <= 1e-5f;
    tt_check(close, "interpolate: (1 - alpha) a + alpha b");
  }
  (void)code;
  /* Detector tracks of any lengths in the query's workspace, cleaned and smoothed: the
   * cleaning's scratch fits (a short source onto a long target with the official cut, whose
   * pipeline needs less than one smoothed track, once overran it: TM_PANIC). */
  {
    size_t fs[] = {1, 2, 8, 24, 64}, ft[] = {1, 24, 64, 200}, i2, j2, w = 0;
    int all = 1;
    tm_options cut;
    tm_options_default(&cut);
    cut.official_length = 1;
    for (i2 = 0; i2 < 5; i2++)
      for (j2 = 0; j2 < 4; j2++) {
        float *sx = (float *)malloc(sizeof(float) * 30 * fs[i2]), *tx = (float *)malloc(sizeof(float) * 30 * ft[j2]);
        float *o = (float *)malloc(sizeof(float) * 30 * fs[i2]);
        void *wsp;
        tm_status st2;
        for (k = 0; k < 30 * fs[i2]; k++) sx[k] = src[(k / fs[i2]) * T + (k % fs[i2]) % T];
        for (k = 0; k < 30 * ft[j2]; k++) tx[k] = tgt[(k / ft[j2]) * T + (k % ft[j2]) % T];
        tm_track_workspace_size(M, fs[i2], ft[j2], &opts, &w);
        wsp = tt_alloc16(w);
        st2 = tm_retarget_tracks(M, sx, NULL, fs[i2], tx, NULL, ft[j2], 0.3f, TM_FILL_LINEAR | TM_FILL_DESPIKE, 2.0, &opts,
                                 o, 30 * fs[i2], wsp, w, NULL);
        all &= st2 == TM_OK;
        free(wsp);
        if (fs[i2] >= 8 && tm_track_workspace_size(M, fs[i2], ft[j2], &cut, &w) == TM_OK) {
          wsp = tt_alloc16(w);
          st2 = tm_retarget_tracks(M, sx, NULL, fs[i2], tx, NULL, ft[j2], 0.3f, TM_FILL_LINEAR | TM_FILL_DESPIKE, 2.0,
                                   &cut, o, 30 * fs[i2], wsp, w, NULL);
          all &= st2 == TM_OK;
        } else {
          wsp = NULL;
        }
        free(wsp);
        free(sx);
        free(tx);
        free(o);
      }
    tt_check(all, "tracks: every pair of lengths runs in the query's workspace (despiked, smoothed)");
  }
  /* A stream: the flush returns at most latency + 8 frames, then the stream takes nothing. */
  tm_stream_latency(M, &lat);
  out = (float *)malloc(sizeof(float) * 30 * (lat + 9));
  tt_check(tm_stream_init(M, TG, view, info.view_channels, NULL, mem, ssz, &st) == TM_OK, "stream rules: init");
  tt_check(tm_stream_flush(st, out, 30 * (lat + 9), &n) == TM_SEQUENCE_TOO_SHORT, "flush with nothing pushed");
  ok = 1;
  for (i = 0; i < T; i++) {
    frame_of(src, i, fr);
    ok &= tm_stream_push(st, fr, out, 30 * (lat + 1), &n) == TM_OK;
    got += n;
  }
  tt_check(ok && got > 0, "stream rules: a clip longer than the latency pushed");
  tt_check(tm_stream_flush(st, out, 30, &n) == TM_BUFFER_TOO_SMALL, "flush into too little room");
  tt_check(tm_stream_flush(st, out, 30 * (lat + 9), &n) == TM_OK && n <= lat + 8 && n >= lat - 7 && got + n == T,
           "flush: the rest, at most latency + 8 frames");
  tt_check(tm_stream_flush(st, out, 30 * (lat + 9), &n) == TM_INVALID_ARGUMENT, "flush: flushed already");
  tt_check(tm_stream_push(st, fr, out, 30 * (lat + 1), &n) == TM_INVALID_ARGUMENT, "push after flush");
  tt_check(tm_stream_provisional(st, 0, out, 30 * (lat + 1), &n) == TM_INVALID_ARGUMENT, "provisional after flush");
  tt_check(tm_stream_init_joints3d(M, TG, view, info.view_channels - 1, NULL, mem, ssz, &st) == TM_INVALID_SHAPE,
           "3D stream init: a view code of another length is TM_INVALID_SHAPE");
  /* A NULL target wherever a target is taken. */
  {
    size_t nf = 0;
    float *o2 = (float *)malloc(sizeof(float) * 45 * T);
    void *w2 = tt_alloc16(wsrcj > wsrc ? wsrcj : wsrc);
    tm_stream *s2 = NULL;
    tt_check(tm_target_retarget(M, NULL, src, T, NULL, o2, 30 * T, w2, wsrc, &nf) == TM_NULL_PARAMETER &&
                 tm_target_retarget_view(M, NULL, view, info.view_channels, src, T, NULL, o2, 30 * T, w2, wsrc, &nf) ==
                     TM_NULL_PARAMETER &&
                 tm_target_retarget_joints3d(M, NULL, src, T, NULL, o2, 45 * T, w2, wsrcj, &nf) == TM_NULL_PARAMETER &&
                 tm_target_body_code(NULL, o2, info.body_channels) == TM_NULL_PARAMETER &&
                 tm_stream_init(M, NULL, view, info.view_channels, NULL, mem, ssz, &s2) == TM_NULL_PARAMETER &&
                 tm_stream_init_joints3d(M, NULL, view, info.view_channels, NULL, mem, ssz, &s2) == TM_NULL_PARAMETER,
             "a NULL target is TM_NULL_PARAMETER for every call that takes one");
    free(w2);
    free(o2);
  }
  /* A push with too little room for the frames it finishes: TM_BUFFER_TOO_SMALL, the frame not
   * taken; pushed again with room, the stream goes on as one that never saw the refusal. */
  {
    unsigned char *m2 = (unsigned char *)tt_alloc16(ssz);
    tm_stream *x = NULL, *y = NULL;
    float *ox = (float *)malloc(sizeof(float) * 30 * (T + lat + 9)), *oy = (float *)malloc(sizeof(float) * 30 * (T + lat + 9));
    size_t gx = 0, gy = 0, refused = 0;
    int fine = tm_stream_init(M, TG, view, info.view_channels, NULL, mem, ssz, &x) == TM_OK &&
               tm_stream_init(M, TG, view, info.view_channels, NULL, m2, ssz, &y) == TM_OK;
    for (i = 0; i < T && fine; i++) {
      frame_of(src, i, fr);
      {
        /* No room at all: taken when nothing is due, refused when frames are. */
        tm_status s0 = tm_stream_push(x, fr, ox + 30 * gx, 0, &n);
        if (s0 == TM_BUFFER_TOO_SMALL) {
          refused++;
          s0 = tm_stream_push(x, fr, ox + 30 * gx, 30 * (lat + 1), &n);
        }
        fine &= s0 == TM_OK;
        gx += n;
      }
      fine &= tm_stream_push(y, fr, oy + 30 * gy, 30 * (lat + 1), &n) == TM_OK;
      gy += n;
    }
    fine &= tm_stream_flush(x, ox + 30 * gx, 30 * (lat + 9), &n) == TM_OK;
    gx += n;
    fine &= tm_stream_flush(y, oy + 30 * gy, 30 * (lat + 9), &n) == TM_OK;
    gy += n;
    tt_check(fine && refused > 0 && gx == gy && gx == T && memcmp(ox, oy, sizeof(float) * 30 * gx) == 0,
             "push with too little room: TM_BUFFER_TOO_SMALL, nothing taken, the stream unchanged");
    free(ox);
    free(oy);
    free(m2);
  }
  free(out);
  free(mem);
  free(a);
  free(b);
}

int main(int argc, char **argv) {
  size_t szt = sizeof(size_t), dbl = sizeof(double);
  if (argc < 2) {
    fprintf(stderr, "usage: %s FIXTURES_DIR\n", argv[0]);
    return 2;
  }
  setup(argv[1]);
  CHECK(tm_options_default, WR(sizeof(tm_options), 8));
  CHECK(tm_stream_options_default, WR(sizeof(tm_stream_options), 8));
  CHECK(tm_target_body_code, WR(4 * info.body_channels, 4));
  CHECK(tm_limb_norm_robust_workspace_size, WR(szt, szt));
  CHECK(tm_reading_parse, RD(name_buf, sizeof name_buf, 1), WR(4, 4));
  CHECK(tm_model_new, RD(file_bytes, file_len, 1), OPT_WR(64, 1), WR(sizeof(void *), sizeof(void *)));
  CHECK(tm_model_storage_size, RD(file_bytes, file_len, 1), WR(szt, szt));
  CHECK(tm_model_init_static, RD(file_bytes, file_len, 1), WR(msz, 16), OPT_WR(64, 1), WR(sizeof(void *), sizeof(void *)));
  CHECK(tm_model_get_info, FIXED_RD(M, msz), WR(sizeof(tm_model_info), szt));
  CHECK(tm_model_isa, FIXED_RD(M, msz), WR(sizeof(void *), sizeof(void *)));
  CHECK(tm_code_len, FIXED_RD(M, msz), WR(szt, szt));
  CHECK(tm_motion_frames, FIXED_RD(M, msz), WR(szt, szt));
  CHECK(tm_decoded_frames, FIXED_RD(M, msz), WR(szt, szt));
  CHECK(tm_encode_workspace_size, FIXED_RD(M, msz), WR(szt, szt));
  CHECK(tm_decode_workspace_size, FIXED_RD(M, msz), WR(szt, szt));
  CHECK(tm_cross_workspace_size, FIXED_RD(M, msz), WR(szt, szt));
  CHECK(tm_retarget_workspace_size, FIXED_RD(M, msz), WR(szt, szt));
  CHECK(tm_retarget_grouped_workspace_size, FIXED_RD(M, msz), WR(szt, szt));
  CHECK(tm_pipeline_workspace_size, FIXED_RD(M, msz), OPT_RD(&opts, sizeof opts, 8), WR(szt, szt));
  CHECK(tm_pipeline_output_frames, FIXED_RD(M, msz), OPT_RD(&opts, sizeof opts, 8), WR(szt, szt));
  CHECK(tm_joints3d_workspace_size, FIXED_RD(M, msz), OPT_RD(&opts, sizeof opts, 8), WR(szt, szt));
  CHECK(tm_target_workspace_size, FIXED_RD(M, msz), WR(szt, szt));
  CHECK(tm_source_workspace_size, FIXED_RD(M, msz), OPT_RD(&opts, sizeof opts, 8), WR(szt, szt));
  CHECK(tm_source_joints3d_workspace_size, FIXED_RD(M, msz), OPT_RD(&opts, sizeof opts, 8), WR(szt, szt));
  CHECK(tm_track_workspace_size, FIXED_RD(M, msz), OPT_RD(&opts, sizeof opts, 8), WR(szt, szt));
  CHECK(tm_stream_state_size, FIXED_RD(M, msz), WR(szt, szt));
  CHECK(tm_stream_latency, FIXED_RD(M, msz), WR(szt, szt));
  CHECK(tm_source_view_workspace_size, FIXED_RD(M, msz), WR(szt, szt));
  CHECK(tm_retarget_task_plan, FIXED_RD(M, msz), WR(sizeof(tm_task_plan), szt));
  CHECK(tm_target_new, FIXED_RD(M, msz), FIN(tgt, sizeof tgt, 4), WS(wtgt), WR(sizeof(void *), sizeof(void *)));
  CHECK(tm_encode_motion, FIXED_RD(M, msz), FIN(learn, sizeof learn, 4), WR(4 * info.motion_channels * lm, 4),
        WS(wenc));
  CHECK(tm_encode_pooled, FIXED_RD(M, msz), FIN(learn, sizeof learn, 4), WR(4 * info.body_channels, 4),
        WR(4 * info.body_channels * lb, 4), WS(wpool));
  CHECK(tm_decode, FIXED_RD(M, msz), FIN(motion, 4 * info.motion_channels * lm, 4), FIN(body, 4 * info.body_channels, 4),
        FIN(view, 4 * info.view_channels, 4), WR(4 * 45 * T, 4), WS(wdec));
  CHECK(tm_cross3d, FIXED_RD(M, msz), FIN(learn, sizeof learn, 4), FIN(learn, sizeof learn, 4),
        FIN(learn, sizeof learn, 4), WR(4 * 45 * T, 4), WS(wcross));
  CHECK(tm_reconstruct3d, FIXED_RD(M, msz), FIN(learn, sizeof learn, 4), WR(4 * 45 * T, 4), WS(wcross));
  CHECK(tm_retarget, FIXED_RD(M, msz), FIN(learn, sizeof learn, 4), FIN(learn, sizeof learn, 4), WR(4 * 30 * T, 4),
        WS(wret));
  CHECK(tm_retarget_grouped, FIXED_RD(M, msz), FIN(learn, sizeof learn, 4), FIN(learn, sizeof learn, 4),
        WR(4 * 30 * T, 4), WS(wgrp));
  CHECK(tm_retarget_pixels, FIXED_RD(M, msz), FIN(src, sizeof src, 4), FIN(tgt, sizeof tgt, 4),
        OPT_RD(&opts, sizeof opts, 8), WR(4 * 30 * T, 4), WS(wpix), OPT_WR(szt, szt));
  CHECK(tm_retarget_joints3d, FIXED_RD(M, msz), FIN(src, sizeof src, 4), FIN(tgt, sizeof tgt, 4),
        OPT_RD(&opts, sizeof opts, 8), WR(4 * 45 * T, 4), WS(wj3), OPT_WR(szt, szt));
  CHECK(tm_retarget_tracks, FIXED_RD(M, msz), FIN(src, sizeof src, 4), OPT_RD(conf, sizeof conf, 4), FIN(tgt, sizeof tgt, 4),
        OPT_RD(conf, sizeof conf, 4), OPT_RD(&opts, sizeof opts, 8), WR(4 * 30 * T, 4), WS(wtrk), OPT_WR(szt, szt));
  CHECK(tm_target_retarget, FIXED_RD(M, msz), FIN(src, sizeof src, 4), OPT_RD(&opts, sizeof opts, 8), WR(4 * 30 * T, 4),
        WS(wsrc), OPT_WR(szt, szt));
  CHECK(tm_target_retarget_view, FIXED_RD(M, msz), FIN(view, 4 * info.view_channels, 4), FIN(src, sizeof src, 4),
        OPT_RD(&opts, sizeof opts, 8), WR(4 * 30 * T, 4), WS(wsrc), OPT_WR(szt, szt));
  CHECK(tm_target_retarget_joints3d, FIXED_RD(M, msz), FIN(src, sizeof src, 4), OPT_RD(&opts, sizeof opts, 8),
        WR(4 * 45 * T, 4), WS(wsrcj), OPT_WR(szt, szt));
  CHECK(tm_joints3d_to_metres, FIN(world, sizeof world, 4), WR(sizeof world, 4), OPT_WR(dbl, dbl));
  CHECK(tm_interpolate_codes, FIN(body, 4 * info.body_channels, 4), FIN(body, 4 * info.body_channels, 4),
        WR(4 * info.body_channels, 4));
  CHECK(tm_preprocess, FIXED_RD(M, msz), FIN(src, sizeof src, 4), WR(sizeof learn, 4), OPT_WR(2 * dbl, dbl));
  CHECK(tm_postprocess, FIXED_RD(M, msz), FIN(learn, sizeof learn, 4), OPT_RD(start2, sizeof start2, dbl),
        WR(sizeof src, 4));
  CHECK(tm_rotate_project, FIN(world, sizeof world, 4), FIN(angles3, sizeof angles3, dbl), WR(sizeof src, 4));
  CHECK(tm_scale_limbs, FIN(src, sizeof src, 4), FIN(local8, sizeof local8, dbl), WR(sizeof src, 4));
  CHECK(tm_limb_norm, FIN(src, sizeof src, 4), FIN(tgt, sizeof tgt, 4), WR(sizeof src, 4));
  CHECK(tm_global_norm, FIN(src, sizeof src, 4), FIN(tgt, sizeof tgt, 4), WR(sizeof src, 4));
  CHECK(tm_median_filter, FIN(src, sizeof src, 4), WR(sizeof src, 4));
  CHECK(tm_limb_norm_robust, FIN(src, sizeof src, 4), FIN(tgt, sizeof tgt, 4), WR(sizeof src, 4), WS(wrob));
  {
    /* In-place arrays: written, with the clip as their contents. */
    const tt_buf fill[] = {{src, sizeof src, 4, 1, 0, 0, 0}, RD(conf, sizeof conf, 4), OPT_WR(15 * szt, szt)};
    const tt_buf spike[] = {{src, sizeof src, 4, 1, 0, 0, 0}, WR(4 * 15 * T, 4), OPT_WR(15 * szt, szt),
                             OPT_WR(2 * szt, szt)};
    overlaps("tm_fill_missing", w_tm_fill_missing, 3, fill);
    overlaps("tm_despike", w_tm_despike, 4, spike);
  }
  CHECK(tm_smooth, FIN(src, sizeof src, 4), WR(sizeof src, 4));
  CHECK(tm_source_view_code, FIXED_RD(M, msz), FIN(src, sizeof src, 4), WR(4 * info.view_channels, 4), WS(wview));
  CHECK(tm_stream_init, FIXED_RD(M, msz), FIN(view, 4 * info.view_channels, 4), OPT_RD(&sopts, sizeof sopts, 8),
        WR(ssz, 16), WR(sizeof(void *), sizeof(void *)));
  CHECK(tm_stream_init_joints3d, FIXED_RD(M, msz), FIN(view, 4 * info.view_channels, 4), OPT_RD(&sopts, sizeof sopts, 8),
        WR(ssz, 16), WR(sizeof(void *), sizeof(void *)));
  {
    float fr[30];
    size_t j, n;
    frame_of(src, 0, fr);
    CHECK(tm_stream_push, FIXED_WR(S, ssz), FIN(fr, sizeof fr, 4), WR(4 * 30 * 64, 4), WR(szt, szt));
    frame_of(src, 1, fr);
    CHECK(tm_stream_push_confidence, FIXED_WR(S, ssz), FIN(fr, sizeof fr, 4), RD(ones15, sizeof ones15, 4),
          WR(4 * 30 * 64, 4), WR(szt, szt));
    for (j = 2; j < T; j++) {
      float o[30 * 64];
      frame_of(src, j, fr);
      tm_stream_push(S, fr, o, 30 * 64, &n);
    }
    CHECK(tm_stream_provisional, FIXED_WR(S, ssz), WR(4 * 30 * 64, 4), WR(szt, szt));
    CHECK(tm_stream_flush, FIXED_WR(S, ssz), WR(4 * 30 * 64, 4), WR(szt, szt));
  }
  CHECK(tm_retarget_task_run, FIXED_RD(M, msz), RD(&plan, sizeof plan, szt), FIN(learn, sizeof learn, 4),
        FIN(learn, sizeof learn, 4), WS(plan.workspace_size));
  CHECK(tm_retarget_task_run_last, FIXED_RD(M, msz), RD(&plan, sizeof plan, szt), WR(4 * 30 * T, 4),
        WS(plan.workspace_size));
  test_stream_rules();
  test_view_sizes();
  test_untouched();
  test_small_promises();
  printf("boundary: %d calls; %d overlapping placements, %d NULL and %d misaligned pointers, %d short workspaces, "
         "%d NaN inputs, %d short outputs tried\n",
         calls_run, overlaps_run, nulls_run, misaligned_run, exact_run, nan_run, short_run);
  tm_target_free(TG);
  tm_model_free(M);
  free(smem);
  free(mmem);
  free(file_bytes);
  return tt_summary(argv[0]);
}
