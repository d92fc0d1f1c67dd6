/* Test support shared by the C and C++ programs: file reading, a reader for the float32
 * tensors of the committed fixture files, comparison and counting. */
#ifndef TM_TESTS_COMMON_H
#define TM_TESTS_COMMON_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Whole file into a malloc'd buffer (NULL on failure); *len receives its size. */
unsigned char *tt_read_file(const char *path, size_t *len);

/* A fixture file: the parsed safetensors header and its bytes. */
typedef struct tt_cases {
  unsigned char *bytes;
  size_t len;
  char *header; /* NUL-terminated copy */
  size_t data_start;
} tt_cases;

int tt_cases_open(tt_cases *c, const char *path);
void tt_cases_close(tt_cases *c);
/* Copies float32 tensor `name` into a malloc'd array; *n receives its element count.
 * Returns NULL when absent. */
float *tt_get(const tt_cases *c, const char *name, size_t *n);

/* `bytes` (at least 16) aligned to 16 bytes, for free(); exits with status 2 when out of memory. */
void *tt_alloc16(size_t bytes);

/* The official model's file (malloc'd; *len receives its size, at least 8 bytes) and the
 * first `frames` frames of its fixtures' two long clips into `src` and `tgt` ((15, 2, frames)
 * layout, 30 * frames floats each); exits with status 2 when they cannot be read. */
unsigned char *tt_official(const char *dir, size_t frames, float *src, float *tgt, size_t *len);

/* Largest |a - b|; prints and counts a failure when above tol. */
double tt_close(const char *what, const float *got, const float *want, size_t n, double tol);

extern int tt_passed, tt_failed;
void tt_check(int ok, const char *what);
int tt_summary(const char *program);

#ifdef __cplusplus
}
#endif
#endif
