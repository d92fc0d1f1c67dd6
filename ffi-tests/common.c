#define _POSIX_C_SOURCE 200112L
#include "common.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int tt_passed = 0, tt_failed = 0;

void tt_check(int ok, const char *what) {
  if (ok) {
    tt_passed++;
  } else {
    tt_failed++;
    fprintf(stderr, "FAILED: %s\n", what);
  }
}

int tt_summary(const char *program) {
  printf("%s: %d passed, %d failed\n", program, tt_passed, tt_failed);
  return tt_failed == 0 ? 0 : 1;
}

unsigned char *tt_read_file(const char *path, size_t *len) {
  FILE *f = fopen(path, "rb");
  unsigned char *buf;
  long n;
  if (!f) return NULL;
  if (fseek(f, 0, SEEK_END) != 0 || (n = ftell(f)) < 0 || fseek(f, 0, SEEK_SET) != 0) {
    fclose(f);
    return NULL;
  }
  buf = (unsigned char *)malloc((size_t)n + 1);
  if (buf && fread(buf, 1, (size_t)n, f) != (size_t)n) {
    free(buf);
    buf = NULL;
  }
  fclose(f);
  *len = (size_t)n;
  return buf;
}

int tt_cases_open(tt_cases *c, const char *path) {
  uint64_t hlen = 0;
  int i;
  memset(c, 0, sizeof *c);
  c->bytes = tt_read_file(path, &c->len);
  if (!c->bytes || c->len < 8) return 0;
  for (i = 7; i >= 0; i--) hlen = (hlen << 8) | c->bytes[i];
  if (hlen > c->len - 8) return 0;
  c->header = (char *)malloc((size_t)hlen + 1);
  if (!c->header) return 0;
  memcpy(c->header, c->bytes + 8, (size_t)hlen);
  c->header[hlen] = 0;
  c->data_start = 8 + (size_t)hlen;
  return 1;
}

void tt_cases_close(tt_cases *c) {
  free(c->bytes);
  free(c->header);
  memset(c, 0, sizeof *c);
}

void *tt_alloc16(size_t bytes) {
  void *p = NULL;
  if (posix_memalign(&p, 16, bytes ? bytes : 16) != 0) {
    fprintf(stderr, "out of memory\n");
    exit(2);
  }
  return p;
}

unsigned char *tt_official(const char *dir, size_t frames, float *src, float *tgt, size_t *len) {
  char path[640];
  tt_cases c;
  unsigned char *bytes;
  float *s, *t;
  size_t n = 0, nt = 0, i, j;
  snprintf(path, sizeof path, "%s/official_f16.safetensors", dir);
  bytes = tt_read_file(path, len);
  snprintf(path, sizeof path, "%s/official_f16_cases.safetensors", dir);
  if (!bytes || *len < 8 || !tt_cases_open(&c, path)) {
    fprintf(stderr, "cannot read the official_f16 fixtures in %s\n", dir);
    exit(2);
  }
  s = tt_get(&c, "p_long_src", &n);
  t = tt_get(&c, "p_long_tgt", &nt);
  if (!s || !t || n < 30 * frames || nt < 30 * frames) {
    fprintf(stderr, "fixture clips missing\n");
    exit(2);
  }
  for (i = 0; i < 30; i++)
    for (j = 0; j < frames; j++) {
      src[i * frames + j] = s[i * (n / 30) + j];
      tgt[i * frames + j] = t[i * (nt / 30) + j];
    }
  free(s);
  free(t);
  tt_cases_close(&c);
  return bytes;
}

float *tt_get(const tt_cases *c, const char *name, size_t *n) {
  char key[128];
  const char *at, *end, *off;
  unsigned long long b, e;
  float *out;
  snprintf(key, sizeof key, "\"%s\":{", name);
  at = strstr(c->header, key);
  if (!at) return NULL;
  end = strchr(at + strlen(key), '}');
  off = strstr(at, "\"data_offsets\":[");
  if (!end || !off || off > end) return NULL;
  if (sscanf(off + 16, "%llu,%llu", &b, &e) != 2 || e < b || c->data_start + e > c->len) return NULL;
  *n = (size_t)(e - b) / 4;
  out = (float *)malloc((size_t)(e - b) + 4);
  if (!out) return NULL;
  memcpy(out, c->bytes + c->data_start + b, (size_t)(e - b)); /* little-endian host */
  return out;
}

double tt_close(const char *what, const float *got, const float *want, size_t n, double tol) {
  double worst = 0;
  size_t i, at = 0;
  for (i = 0; i < n; i++) {
    double d = fabs((double)got[i] - (double)want[i]);
    if (!(d <= worst)) {
      worst = d;
      at = i;
    }
  }
  if (!(worst <= tol)) {
    fprintf(stderr, "FAILED: %s: max |diff| %g > %g at %zu (got %g, want %g)\n", what, worst, tol, at,
            (double)got[at], (double)want[at]);
    tt_failed++;
  } else {
    tt_passed++;
  }
  return worst;
}
