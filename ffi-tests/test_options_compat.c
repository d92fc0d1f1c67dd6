/* A program built against the shortest tm_options layout the size-prefixed contract has
 * (its first version: size, the two frame heights, units, reading), with its own
 * declarations instead of today's header, run against today's library: it gets the numbers
 * of today's struct with the same values and the defaults for every field added since
 * (the view, the official cut). This is what a program compiled against an older header
 * does when the struct grows; TM_ABI_VERSION does not change for it. */
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The old header's declarations (ABI 6, first layout), frozen here. */
typedef uint32_t tm_status;
typedef struct tm_model tm_model;
typedef struct old_options {
  size_t size;
  double source_height;
  double target_height;
  uint32_t units;
  uint32_t reading;
} old_options;
tm_status tm_model_new(const uint8_t *bytes, size_t len, char *message, size_t message_len, tm_model **model_out);
void tm_model_free(tm_model *model);
tm_status tm_pipeline_workspace_size(const tm_model *model, size_t frames_src, size_t frames_tgt,
                                     const old_options *options, size_t *bytes_out);
tm_status tm_retarget_pixels(const tm_model *model, const float *src, size_t frames_src, const float *tgt,
                             size_t frames_tgt, const old_options *options, float *out, size_t out_len, void *workspace,
                             size_t workspace_size, size_t *frames_out);
uint32_t tm_abi_version(void);
tm_status tm_options_default(void *options);

/* The layout of a later header, for the comparison: the same first fields, then those added
 * (the view, the official cut), which the old program never sets. */
typedef struct later_options {
  old_options head;
  uint32_t use_angles;
  uint32_t official_length;
  double angles[3];
} later_options;

enum { T = 40 };

static int failed = 0, passed = 0;
static void check(int ok, const char *what) {
  if (ok) {
    passed++;
  } else {
    failed++;
    fprintf(stderr, "FAILED: %s\n", what);
  }
}

int main(int argc, char **argv) {
  static float src[30 * T], tgt[30 * T], a[30 * T], b[30 * T];
  char path[4096];
  FILE *f;
  unsigned char *bytes;
  long len;
  size_t wa = 0, wb = 0, i;
  void *ws;
  tm_model *m = NULL;
  old_options old;
  later_options now;
  if (argc < 2) return 2;
  snprintf(path, sizeof path, "%s/official_f16.safetensors", argv[1]);
  f = fopen(path, "rb");
  if (!f) return 2;
  fseek(f, 0, SEEK_END);
  len = ftell(f);
  rewind(f);
  bytes = (unsigned char *)malloc((size_t)len);
  if (!bytes || fread(bytes, 1, (size_t)len, f) != (size_t)len) return 2;
  fclose(f);
  check(tm_model_new(bytes, (size_t)len, NULL, 0, &m) == 0, "load");
  free(bytes);
  for (i = 0; i < 30 * T; i++) {
    src[i] = 300.0f + (float)((i / T) * 37 % 200) + 20.0f * sinf(0.1f * (float)(i % T));
    tgt[i] = 280.0f + (float)((i / T) * 41 % 230) + 10.0f * cosf(0.07f * (float)(i % T));
  }
  check(tm_abi_version() == 6, "the ABI the old program was built for");
  old.size = sizeof old;
  old.source_height = 720;
  old.target_height = 1080;
  old.units = 1;   /* TM_UNITS_SOURCE then */
  old.reading = 3; /* flips | held edges, by the old header's numbers */
  check(tm_options_default(&now) == 0 && now.head.size == sizeof now, "the library's struct is the later layout");
  now.head.source_height = 720;
  now.head.target_height = 1080;
  now.head.units = 1;
  now.head.reading = 3;
  check(sizeof old < sizeof now, "the old struct is shorter");
  check(tm_pipeline_workspace_size(m, T, T, &old, &wa) == 0 &&
            tm_pipeline_workspace_size(m, T, T, &now.head, &wb) == 0 && wa == wb,
        "old layout: the same workspace size");
  ws = malloc(wa);
  check(ws && tm_retarget_pixels(m, src, T, tgt, T, &old, a, 30 * T, ws, wa, NULL) == 0, "old layout: runs");
  check(tm_retarget_pixels(m, src, T, tgt, T, &now.head, b, 30 * T, ws, wa, NULL) == 0,
        "new layout: runs");
  check(memcmp(a, b, sizeof a) == 0, "old layout: bit-identical to today's struct with the defaults");
  old.reading = 16; /* a reserved bit */
  check(tm_pipeline_workspace_size(m, T, T, &old, &wa) != 0, "old layout: reserved reading bits refused");
  free(ws);
  tm_model_free(m);
  printf("%s: %d passed, %d failed\n", argv[0], passed, failed);
  return failed ? 1 : 0;
}
