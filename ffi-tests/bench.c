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
#define _POSIX_C_SOURCE 199309L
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
