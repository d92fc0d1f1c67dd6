/* The ABI as the header freezes it: struct layouts, status values and the ABI version (a
 * change to any of them must change this file, and bump TM_ABI_VERSION), then the shared
 * library loaded, used and unloaded repeatedly with dlopen (no global state: an editor
 * that hot-reloads plug-ins gets the same numbers every time).
 * Usage: test_abi FIXTURES_DIR LIBTRANSMOMO_SO */
#define _GNU_SOURCE /* RTLD_NOLOAD */
#include "transmomo.h"

#include <dlfcn.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "common.h"

typedef uint32_t (*abi_fn)(void);
typedef tm_status (*opts_fn)(tm_options *);
typedef tm_status (*sopts_fn)(tm_stream_options *);

/* The library is not linked: every call goes through dlsym. */
static void layouts(void *h) {
  abi_fn abi;
  opts_fn odef;
  sopts_fn sdef;
  *(void **)(&abi) = dlsym(h, "tm_abi_version");
  *(void **)(&odef) = dlsym(h, "tm_options_default");
  *(void **)(&sdef) = dlsym(h, "tm_stream_options_default");
  if (!abi || !odef || !sdef) {
    tt_check(0, "abi: the library exports its version and defaults");
    return;
  }
  /* 64-bit targets (size_t and pointers of 8 bytes): the layouts the header documents. */
  tt_check(sizeof(size_t) != 8 || (sizeof(tm_options) == 64 && offsetof(tm_options, size) == 0 &&
                                    offsetof(tm_options, source_height) == 8 &&
                                    offsetof(tm_options, target_height) == 16 && offsetof(tm_options, units) == 24 &&
                                    offsetof(tm_options, reading) == 28 && offsetof(tm_options, use_angles) == 32 &&
                                    offsetof(tm_options, official_length) == 36 && offsetof(tm_options, angles) == 40),
           "abi: tm_options layout");
  tt_check(sizeof(size_t) != 8 || (sizeof(tm_stream_options) == 24 && offsetof(tm_stream_options, source_height) == 8 &&
                                    offsetof(tm_stream_options, units) == 16),
           "abi: tm_stream_options layout");
  /* Every field at its place (all size_t: the frozen order, on any target). */
  tt_check(sizeof(tm_model_info) == 7 * sizeof(size_t) && offsetof(tm_model_info, motion_channels) == 0 &&
               offsetof(tm_model_info, body_channels) == 1 * sizeof(size_t) &&
               offsetof(tm_model_info, view_channels) == 2 * sizeof(size_t) &&
               offsetof(tm_model_info, motion_min_frames) == 3 * sizeof(size_t) &&
               offsetof(tm_model_info, body_min_frames) == 4 * sizeof(size_t) &&
               offsetof(tm_model_info, view_min_frames) == 5 * sizeof(size_t) &&
               offsetof(tm_model_info, storage_bytes) == 6 * sizeof(size_t),
           "abi: tm_model_info layout");
  tt_check(sizeof(tm_task_plan) == (5 + TM_MAX_STAGES) * sizeof(size_t) && offsetof(tm_task_plan, stages) == 0 &&
               offsetof(tm_task_plan, tasks) == sizeof(size_t) &&
               offsetof(tm_task_plan, workspace_size) == (1 + TM_MAX_STAGES) * sizeof(size_t) &&
               offsetof(tm_task_plan, frames_src) == (2 + TM_MAX_STAGES) * sizeof(size_t) &&
               offsetof(tm_task_plan, frames_tgt) == (3 + TM_MAX_STAGES) * sizeof(size_t) &&
               offsetof(tm_task_plan, parts) == (4 + TM_MAX_STAGES) * sizeof(size_t),
           "abi: tm_task_plan layout");
  tt_check(TM_OK == 0 && TM_NULL_PARAMETER == 1 && TM_INVALID_FILE == 2 && TM_MISSING_TENSOR == 3 &&
               TM_BAD_TENSOR == 4 && TM_BAD_METADATA == 5 && TM_INVALID_SHAPE == 6 && TM_WORKSPACE_TOO_SMALL == 7 &&
               TM_BUFFER_TOO_SMALL == 8 && TM_NON_FINITE == 9 && TM_SEQUENCE_TOO_SHORT == 10 &&
               TM_INVALID_LENGTH == 11 && TM_INVALID_ARGUMENT == 12 && TM_MISALIGNED == 13 && TM_PANIC == 14 &&
               TM_ALLOCATION_FAILED == 15 && TM_MISSING_JOINT == 16,
           "abi: status values");
  tt_check(TM_ABI_VERSION == 6 && abi() == TM_ABI_VERSION, "abi: version 6, header and library agree");
  tt_check(TM_READING_PLAIN == 0 && TM_READING_FLIPS == 1 && TM_READING_HELD_EDGES == 2 && TM_READING_TWO_SPEEDS == 4 &&
               TM_READING_CHOSEN_SPEEDS == 8 && TM_READING_RECOMMENDED == 11,
           "abi: reading flags");
  {
    tm_options o;
    tm_stream_options so;
    memset(&o, 0xff, sizeof o);
    memset(&so, 0xff, sizeof so);
    tt_check(odef(&o) == TM_OK && o.size == sizeof o && o.source_height == 512 &&
                 o.target_height == 512 && o.units == TM_UNITS_OFFICIAL && o.reading == TM_READING_PLAIN &&
                 o.use_angles == 0 && o.official_length == 0,
             "abi: tm_options_default writes the documented defaults");
    tt_check(sdef(&so) == TM_OK && so.size == sizeof so && so.source_height == 512 &&
                 so.units == TM_UNITS_OFFICIAL,
             "abi: tm_stream_options_default writes the documented defaults");
  }
}

typedef tm_status (*model_new_fn)(const uint8_t *, size_t, char *, size_t, tm_model **);
typedef void (*model_free_fn)(tm_model *);
typedef tm_status (*ws_fn)(const tm_model *, size_t, size_t, const tm_options *, size_t *);
typedef tm_status (*run_fn)(const tm_model *, const float *, size_t, const float *, size_t, const tm_options *, float *,
                            size_t, void *, size_t, size_t *);

static void reload(const char *dir, const char *so) {
  char path[640];
  size_t len, n, i, k, ts;
  unsigned char *bytes;
  tt_cases c;
  float *src, *tgt, *first = NULL, *out;
  int same = 1, loaded = 1, unloaded = 1;
  snprintf(path, sizeof path, "%s/small_f32.safetensors", dir);
  bytes = tt_read_file(path, &len);
  snprintf(path, sizeof path, "%s/small_f32_cases.safetensors", dir);
  if (!bytes || !tt_cases_open(&c, path)) {
    fprintf(stderr, "cannot read the small_f32 fixtures in %s\n", dir);
    exit(2);
  }
  src = tt_get(&c, "p_eq64_src", &n);
  tgt = tt_get(&c, "p_eq64_tgt", &k);
  ts = n / 30;
  out = (float *)malloc(sizeof(float) * n);
  for (k = 0; k < 10; k++) {
    void *h = dlopen(so, RTLD_NOW | RTLD_LOCAL);
    tm_model *m = NULL;
    size_t wsz = 0;
    void *ws;
    if (!h) {
      fprintf(stderr, "dlopen %s: %s\n", so, dlerror());
      loaded = 0;
      break;
    }
    {
      model_new_fn mnew;
      model_free_fn mfree;
      ws_fn wsq;
      run_fn run;
      /* POSIX: a function pointer from dlsym through a data pointer. */
      *(void **)(&mnew) = dlsym(h, "tm_model_new");
      *(void **)(&mfree) = dlsym(h, "tm_model_free");
      *(void **)(&wsq) = dlsym(h, "tm_pipeline_workspace_size");
      *(void **)(&run) = dlsym(h, "tm_retarget_pixels");
      if (!mnew || !mfree || !wsq || !run || mnew(bytes, len, NULL, 0, &m) != TM_OK || wsq(m, ts, ts, NULL, &wsz) != TM_OK) {
        loaded = 0;
        dlclose(h);
        break;
      }
      ws = malloc(wsz);
      loaded &= run(m, src, ts, tgt, ts, NULL, out, n, ws, wsz, NULL) == TM_OK;
      free(ws);
      mfree(m);
    }
    if (!first) {
      first = (float *)malloc(sizeof(float) * n);
      memcpy(first, out, sizeof(float) * n);
    } else {
      for (i = 0; i < n; i++) same &= out[i] == first[i];
    }
    dlclose(h);
    /* Unloaded for real (nothing of it stays resident), so the next dlopen starts afresh. */
    unloaded &= dlopen(so, RTLD_NOW | RTLD_NOLOAD) == NULL;
  }
  tt_check(loaded, "reload: 10 dlopen/load/run/free/dlclose cycles");
  tt_check(unloaded, "reload: dlclose unloads the library each time");
  tt_check(same && first != NULL, "reload: every cycle gives the same numbers");
  free(first);
  free(out);
  free(src);
  free(tgt);
  free(bytes);
  tt_cases_close(&c);
}

int main(int argc, char **argv) {
  if (argc < 3) {
    fprintf(stderr, "usage: %s FIXTURES_DIR LIBTRANSMOMO_SO\n", argv[0]);
    return 2;
  }
  {
    void *h = dlopen(argv[2], RTLD_NOW | RTLD_LOCAL);
    if (!h) {
      fprintf(stderr, "dlopen %s: %s\n", argv[2], dlerror());
      return 2;
    }
    layouts(h);
    dlclose(h);
  }
  reload(argv[1], argv[2]);
  return tt_summary(argv[0]);
}
