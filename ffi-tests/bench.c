/* Latency of libtransmomo as a C user links it: tm_retarget_pixels and the learning-space
 * tm_retarget at T frames, one thread, on the kernels tm_model_isa() reports. Prints one
 * JSON line per case, in the format of `transmomo bench` (the Rust figure, run beside it by
 * `make bench`; "retarget_pixels_default" under `retarget`'s reading, TM_READING_RECOMMENDED),
 * and fails when the library is not on the best instruction set this CPU has
 * (as the compiler's own CPU detection, __builtin_cpu_supports, sees it).
 *
 * With THREADS > 1 it also times the learning-space retarget as the task API's chunks
 * (tm_retarget_task_plan with PARTS parts, THREADS by default), each stage's tasks taken
 * by THREADS pthreads, as "retarget_tasksN": a long clip on all cores from C.
 *
 *   bench LABEL MODEL.safetensors [FRAMES] [ITERS] [THREADS] [PARTS]
 */
#define _POSIX_C_SOURCE 200112L
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "common.h"
#include "transmomo.h"

static double now_ms(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec / 1e6;
}

static int cmp_double(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/* The best ISA by the compiler runtime's detection (independent of the library's). */
static const char *expected_isa(void) {
#if defined(__x86_64__) && defined(__GNUC__)
  __builtin_cpu_init();
  int avx2 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  if (avx2 && __builtin_cpu_supports("avx512f")) return "avx512";
  if (avx2) return "avx2";
#endif
  return "generic";
}

/* The (15, 2, T) skeleton of `transmomo bench` (bench_pixels in src/bin/transmomo/main.rs). */
static void bench_pixels(float *x, size_t t) {
  for (size_t j = 0; j < 15; j++) {
    for (size_t f = 0; f < t; f++) {
      float jf = (float)j, ff = (float)f;
      x[(2 * j) * t + f] = 256.0f + 20.0f * (float)(j % 5) - 40.0f + 10.0f * sinf(0.1f * ff + jf);
      x[(2 * j + 1) * t + f] = 100.0f + 22.0f * jf + 5.0f * cosf(0.13f * ff + jf);
    }
  }
}

typedef tm_status (*run_fn)(void *ctx);

/* Median and minimum over `iters` timed runs after a warm-up; -1 if a run fails. */
static int time_runs(run_fn f, void *ctx, size_t iters, double *median, double *min) {
  double *t = malloc(iters * sizeof *t);
  if (!t) return -1;
  for (size_t i = 0; i < iters / 10 + 3; i++)
    if (f(ctx) != TM_OK) return free(t), -1;
  for (size_t i = 0; i < iters; i++) {
    double s = now_ms();
    if (f(ctx) != TM_OK) return free(t), -1;
    t[i] = now_ms() - s;
  }
  qsort(t, iters, sizeof *t, cmp_double);
  *median = t[iters / 2];
  *min = t[0];
  free(t);
  return 0;
}

typedef struct {
  const tm_model *m;
  const float *src;
  size_t t;
  float *out;
  void *ws;
  size_t ws_len;
  const tm_options *opts;
} ctx_t;

static tm_status run_pixels(void *p) {
  ctx_t *c = p;
  return tm_retarget_pixels(c->m, c->src, c->t, c->src, c->t, c->opts, c->out, 30 * c->t, c->ws,
                            c->ws_len, NULL);
}

static tm_status run_learning(void *p) {
  ctx_t *c = p;
  return tm_retarget(c->m, c->src, c->src, 1, c->t, c->t, c->out, 30 * c->t, c->ws, c->ws_len);
}

/* The task API on `threads` pthreads: the stages in order, each stage's tasks taken one at
 * a time from a shared counter by whichever thread is free (a slower core takes fewer),
 * each stage's threads joined before the next. */
typedef struct {
  ctx_t c;
  tm_task_plan plan;
  size_t threads, stage, next;
  pthread_mutex_t lock;
  tm_status status;
} tasks_ctx_t;

static void *run_share(void *p) {
  tasks_ctx_t *k = p;
  for (;;) {
    pthread_mutex_lock(&k->lock);
    size_t t = k->next++;
    int stop = t >= k->plan.tasks[k->stage] || k->status != TM_OK;
    pthread_mutex_unlock(&k->lock);
    if (stop) return NULL;
    tm_status st = tm_retarget_task_run(k->c.m, &k->plan, k->stage, t, k->c.src, k->c.src,
                                        k->c.out, 30 * k->c.t, k->c.ws, k->plan.workspace_size);
    if (st != TM_OK) {
      pthread_mutex_lock(&k->lock);
      k->status = st;
      pthread_mutex_unlock(&k->lock);
    }
  }
}

static tm_status run_tasks(void *p) {
  tasks_ctx_t *k = p;
  k->status = TM_OK;
  for (k->stage = 0; k->stage < k->plan.stages; k->stage++) {
    pthread_t th[64];
    size_t n = k->threads < k->plan.tasks[k->stage] ? k->threads : k->plan.tasks[k->stage];
    if (n > 64) n = 64;
    k->next = 0;
    size_t started = 0;
    while (started + 1 < n && pthread_create(&th[started], NULL, run_share, k) == 0) started++;
    if (started + 1 < n) {
      /* No more threads: stop the stage (this thread takes no task) and join the started. */
      pthread_mutex_lock(&k->lock);
      k->status = TM_PANIC;
      pthread_mutex_unlock(&k->lock);
    } else {
      run_share(k);
    }
    for (size_t i = 0; i < started; i++) pthread_join(th[i], NULL);
    if (k->status != TM_OK) return k->status;
  }
  return TM_OK;
}

/* Stream groups: one push of a group of `n` members (independent, each its own source
 * frame; or one shared source), beside `n` separate streams pushed one after another; and
 * one source onto `n` encoded targets offline beside `n` tm_target_retarget() calls. */
typedef struct {
  tm_stream_group *g;
  tm_stream **st;
  const tm_model *m;
  const tm_target **targets;
  const float *src;
  size_t t, n, k, stride;
  int shared;
  float *frames, *out, *offline;
  size_t *counts;
  void *ws;
  size_t ws_len;
} group_ctx_t;

static void frame_at(const float *src, size_t t, size_t k, float *f) {
  for (size_t j = 0; j < 30; j++) f[j] = src[j * t + k % t];
}

/* Pushes a timed run makes: four periods of the decoder's 8 (a push that completes a
 * period runs the layers, the others little), so a run's time is the amortised cost. */
#define PUSHES 32

static tm_status run_group(void *p) {
  group_ctx_t *c = p;
  for (size_t r = 0; r < PUSHES; r++, c->k++) {
    for (size_t i = 0; i < (c->shared ? 1 : c->n); i++) frame_at(c->src, c->t, c->k + 7 * i, c->frames + 30 * i);
    tm_status s = tm_stream_group_push(c->g, c->frames, c->shared ? 30 : 30 * c->n, c->out, c->stride * c->n,
                                       c->stride, c->counts, c->n);
    if (s != TM_OK) return s;
  }
  return TM_OK;
}

static tm_status run_separate(void *p) {
  group_ctx_t *c = p;
  size_t got = 0;
  for (size_t r = 0; r < PUSHES; r++, c->k++)
    for (size_t i = 0; i < c->n; i++) {
      frame_at(c->src, c->t, c->k + 7 * i, c->frames);
      tm_status s = tm_stream_push(c->st[i], c->frames, c->out, c->stride, &got);
      if (s != TM_OK) return s;
    }
  return TM_OK;
}

static tm_status run_many(void *p) {
  group_ctx_t *c = p;
  return tm_target_retarget_many(c->m, c->targets, c->n, c->src, c->t, NULL, c->offline, 30 * c->t * c->n, c->ws,
                                 c->ws_len, NULL);
}

static tm_status run_each(void *p) {
  group_ctx_t *c = p;
  for (size_t i = 0; i < c->n; i++) {
    tm_status s = tm_target_retarget(c->m, c->targets[i], c->src, c->t, NULL, c->offline + 30 * c->t * i, 30 * c->t,
                                     c->ws, c->ws_len, NULL);
    if (s != TM_OK) return s;
  }
  return TM_OK;
}

/* Two threads over 64 independent members: two groups of 32, each pushed by its own
 * pthread (the groups share nothing but the model), PUSHES pushes per timed run. */
typedef struct {
  group_ctx_t *half[2];
} pair_ctx_t;

static void *push_half(void *p) {
  group_ctx_t *c = p;
  return run_group(c) == TM_OK ? NULL : (void *)c;
}

static tm_status run_pair(void *p) {
  pair_ctx_t *c = p;
  pthread_t th;
  void *r0, *r1;
  if (pthread_create(&th, NULL, push_half, c->half[1]) != 0) return TM_INVALID_ARGUMENT;
  r0 = push_half(c->half[0]);
  pthread_join(th, &r1);
  return r0 || r1 ? TM_INVALID_ARGUMENT : TM_OK;
}

static int bench_groups(const char *label, const tm_model *m, const char *isa, const float *src, size_t t,
                        size_t iters) {
  tm_model_info info;
  size_t tsz = 0, vsz = 0, ssz = 0, psz = 0;
  tm_target *tg = NULL;
  int failed = 0;
  double med, min;
  tm_model_get_info(m, &info);
  if (tm_target_workspace_size(m, t, &tsz) != TM_OK || tm_source_view_workspace_size(m, t, &vsz) != TM_OK ||
      tm_stream_state_size(m, &ssz) != TM_OK || tm_source_workspace_size(m, t, NULL, &psz) != TM_OK)
    return 1;
  void *ws = malloc(tsz > vsz ? (tsz > psz ? tsz : psz) : (vsz > psz ? vsz : psz));
  float *view = malloc(sizeof(float) * info.view_channels);
  if (!ws || !view || tm_target_new(m, src, t, 512, ws, tsz, &tg) != TM_OK ||
      tm_source_view_code(m, src, t, 512, view, info.view_channels, ws, vsz) != TM_OK)
    return 1;
  static const size_t ns[4] = {1, 4, 16, 64};
  for (size_t q = 0; q < 4; q++) {
    size_t n = ns[q], gsz = 0;
    group_ctx_t c = {0};
    c.n = n;
    c.t = t;
    c.src = src;
    c.m = m;
    c.stride = 30 * 64;
    c.frames = malloc(sizeof(float) * 30 * n);
    c.out = malloc(sizeof(float) * c.stride * n);
    c.counts = malloc(sizeof(size_t) * n);
    for (int sh = 0; sh < 2; sh++) {
      c.shared = sh;
      void *mem = NULL;
      if (tm_stream_group_state_size(m, n, (uint32_t)sh, &gsz) != TM_OK || posix_memalign(&mem, 64, gsz) != 0 ||
          tm_stream_group_init(m, n, (uint32_t)sh, 512, mem, gsz, &c.g) != TM_OK)
        return 1;
      for (size_t i = 0; i < n; i++)
        if (tm_stream_group_join(c.g, i, tg, view, info.view_channels, NULL, 0) != TM_OK) return 1;
      if (time_runs(run_group, &c, iters / 8 + 5, &med, &min) != 0) {
        fprintf(stderr, "tm_stream_group_push failed\n");
        failed = 1;
      } else {
        printf("{\"impl\":\"%s\",\"case\":\"stream_group_%s\",\"members\":%zu,\"isa\":\"%s\","
               "\"median_us_per_member_frame\":%.3f,\"min_us_per_member_frame\":%.3f}\n",
               label, sh ? "shared" : "independent", n, isa, 1e3 * med / (double)(PUSHES * n), 1e3 * min / (double)(PUSHES * n));
      }
      free(mem);
    }
    c.st = malloc(sizeof(tm_stream *) * n);
    void **mems = malloc(sizeof(void *) * n);
    for (size_t i = 0; i < n; i++)
      if (posix_memalign(&mems[i], 64, ssz) != 0 ||
          tm_stream_init(m, tg, view, info.view_channels, NULL, mems[i], ssz, &c.st[i]) != TM_OK)
        return 1;
    c.k = 0;
    if (time_runs(run_separate, &c, iters / 8 + 5, &med, &min) != 0) {
      fprintf(stderr, "tm_stream_push failed\n");
      failed = 1;
    } else {
      printf("{\"impl\":\"%s\",\"case\":\"streams_separate\",\"members\":%zu,\"isa\":\"%s\","
             "\"median_us_per_member_frame\":%.3f,\"min_us_per_member_frame\":%.3f}\n",
             label, n, isa, 1e3 * med / (double)(PUSHES * n), 1e3 * min / (double)(PUSHES * n));
    }
    for (size_t i = 0; i < n; i++) free(mems[i]);
    free(mems);
    free(c.st);
    if (n == 16) {
      /* Offline: one source onto 16 encoded targets (the same body 16 times). */
      const tm_target **list = malloc(sizeof(tm_target *) * n);
      for (size_t i = 0; i < n; i++) list[i] = tg;
      c.targets = list;
      c.ws = ws;
      c.ws_len = psz;
      c.offline = malloc(sizeof(float) * 30 * t * n);
      for (int e = 0; e < 2; e++) {
        if (time_runs(e ? run_each : run_many, &c, iters / 4 + 1, &med, &min) != 0) {
          fprintf(stderr, "tm_target_retarget_many failed\n");
          failed = 1;
        } else {
          printf("{\"impl\":\"%s\",\"case\":\"%s\",\"targets\":%zu,\"frames\":%zu,\"isa\":\"%s\","
                 "\"median_ms\":%.4f,\"min_ms\":%.4f}\n",
                 label, e ? "target_retarget_x16" : "target_retarget_many16", n, t, isa, med, min);
        }
      }
      free(c.offline);
      free(list);
    }
    free(c.frames);
    free(c.out);
    free(c.counts);
  }
  {
    /* One group of 64 beside two of 32 on two threads. */
    group_ctx_t h[2];
    pair_ctx_t pc = {{&h[0], &h[1]}};
    void *mem[2] = {NULL, NULL};
    size_t gsz = 0;
    for (int q = 0; q < 2; q++) {
      memset(&h[q], 0, sizeof h[q]);
      h[q].n = 32;
      h[q].t = t;
      h[q].src = src;
      h[q].m = m;
      h[q].stride = 30 * 64;
      h[q].k = (size_t)q * 7 * 32;
      h[q].frames = malloc(sizeof(float) * 30 * 32);
      h[q].out = malloc(sizeof(float) * h[q].stride * 32);
      h[q].counts = malloc(sizeof(size_t) * 32);
      if (tm_stream_group_state_size(m, 32, 0, &gsz) != TM_OK || posix_memalign(&mem[q], 64, gsz) != 0 ||
          tm_stream_group_init(m, 32, 0, 512, mem[q], gsz, &h[q].g) != TM_OK)
        return 1;
      for (size_t i = 0; i < 32; i++)
        if (tm_stream_group_join(h[q].g, i, tg, view, info.view_channels, NULL, 0) != TM_OK) return 1;
    }
    if (time_runs(run_pair, &pc, iters / 8 + 5, &med, &min) != 0) {
      fprintf(stderr, "two threads over two groups failed\n");
      failed = 1;
    } else {
      printf("{\"impl\":\"%s\",\"case\":\"stream_group_2threads\",\"members\":64,\"isa\":\"%s\","
             "\"median_us_per_member_frame\":%.3f,\"min_us_per_member_frame\":%.3f}\n",
             label, isa, 1e3 * med / (double)(PUSHES * 64), 1e3 * min / (double)(PUSHES * 64));
    }
    for (int q = 0; q < 2; q++) {
      free(mem[q]);
      free(h[q].frames);
      free(h[q].out);
      free(h[q].counts);
    }
  }
  tm_target_free(tg);
  free(view);
  free(ws);
  return failed;
}

int main(int argc, char **argv) {
  if (argc < 3) {
    fprintf(stderr, "usage: %s LABEL MODEL.safetensors [FRAMES] [ITERS]\n", argv[0]);
    return 2;
  }
  const char *label = argv[1];
  size_t t = argc > 3 ? (size_t)strtoul(argv[3], NULL, 10) : 64;
  size_t iters = argc > 4 ? (size_t)strtoul(argv[4], NULL, 10) : 200;
  size_t threads = argc > 5 ? (size_t)strtoul(argv[5], NULL, 10) : 1;
  size_t parts = argc > 6 ? (size_t)strtoul(argv[6], NULL, 10) : threads;
  if (t == 0 || iters == 0 || threads == 0 || parts == 0) return 2;
  size_t len = 0;
  unsigned char *bytes = tt_read_file(argv[2], &len);
  if (!bytes) {
    fprintf(stderr, "cannot read %s\n", argv[2]);
    return 1;
  }
  char msg[256];
  tm_model *m = NULL;
  if (tm_model_new(bytes, len, msg, sizeof msg, &m) != TM_OK) {
    fprintf(stderr, "%s: %s\n", argv[2], msg);
    return 1;
  }
  free(bytes);
  const char *isa = NULL;
  if (tm_model_isa(m, &isa) != TM_OK || !isa) return 1;

  /* `retarget`'s reading: the recommended preset. */
  tm_options dflt;
  tm_options_default(&dflt);
  dflt.reading = TM_READING_RECOMMENDED;
  size_t ws_pix = 0, ws_dflt = 0, ws_lrn = 0;
  if (tm_pipeline_workspace_size(m, t, t, NULL, &ws_pix) != TM_OK ||
      tm_pipeline_workspace_size(m, t, t, &dflt, &ws_dflt) != TM_OK ||
      tm_retarget_workspace_size(m, t, t, &ws_lrn) != TM_OK)
    return 1;
  size_t ws_len = ws_pix > ws_lrn ? ws_pix : ws_lrn;
  if (ws_dflt > ws_len) ws_len = ws_dflt;
  float *src = malloc(30 * t * sizeof *src), *learn = malloc(30 * t * sizeof *learn);
  float *out = malloc(30 * t * sizeof *out);
  void *ws = malloc(ws_len);
  if (!src || !learn || !out || !ws) return 1;
  bench_pixels(src, t);
  for (size_t i = 0; i < 30 * t; i++) learn[i] = (float)((i * 7919) % 1000) / 500.0f - 1.0f;

  int failed = 0;
  double med, min;
  ctx_t c = {m, src, t, out, ws, ws_len, NULL};
  for (int d = 0; d < 2; d++) {
    c.opts = d ? &dflt : NULL;
    if (time_runs(run_pixels, &c, iters, &med, &min) != 0) {
      fprintf(stderr, "tm_retarget_pixels failed\n");
      failed = 1;
    } else {
      printf("{\"impl\":\"%s\",\"case\":\"retarget_pixels%s\",\"frames\":%zu,\"batch\":1,"
             "\"isa\":\"%s\",\"median_ms\":%.4f,\"min_ms\":%.4f}\n",
             label, d ? "_default" : "", t, isa, med, min);
    }
  }
  c.opts = NULL;
  c.src = learn;
  if (time_runs(run_learning, &c, iters, &med, &min) != 0) {
    fprintf(stderr, "tm_retarget failed\n");
    failed = 1;
  } else {
    printf("{\"impl\":\"%s\",\"case\":\"retarget\",\"frames\":%zu,\"batch\":1,"
           "\"isa\":\"%s\",\"median_ms\":%.4f,\"min_ms\":%.4f}\n",
           label, t, isa, med, min);
  }
  if (threads > 1) {
    tasks_ctx_t k;
    k.c = c;
    k.threads = threads;
    pthread_mutex_init(&k.lock, NULL);
    void *tws = NULL;
    if (tm_retarget_task_plan(m, t, t, parts, &k.plan) != TM_OK ||
        !(tws = malloc(k.plan.workspace_size))) {
      fprintf(stderr, "tm_retarget_task_plan failed\n");
      failed = 1;
    } else {
      k.c.ws = tws;
      if (time_runs(run_tasks, &k, iters, &med, &min) != 0) {
        fprintf(stderr, "tm_retarget_task_run failed\n");
        failed = 1;
      } else {
        printf("{\"impl\":\"%s\",\"case\":\"retarget_tasks%zu\",\"frames\":%zu,\"batch\":1,"
               "\"isa\":\"%s\",\"chunks\":%zu,\"median_ms\":%.4f,\"min_ms\":%.4f}\n",
               label, threads, t, isa, k.plan.tasks[0], med, min);
      }
    }
    free(tws);
    pthread_mutex_destroy(&k.lock);
  }
  if (getenv("BENCH_GROUPS")) failed |= bench_groups(label, m, isa, src, t, iters);
  const char *want = expected_isa();
  if (strcmp(isa, want) != 0) {
    fprintf(stderr, "%s: the library runs \"%s\" kernels, but this CPU has %s\n", label, isa,
            want);
    failed = 1;
  }
  free(src);
  free(learn);
  free(out);
  free(ws);
  tm_model_free(m);
  return failed;
}
