/* The FMA peak of one core, for reading kernel speeds against: 12 independent chains of
 * 512-bit, then 256-bit, fused multiply-adds (enough to cover the latency on every x86 core
 * we measure on).
 *
 *     gcc -O3 -funroll-loops -mavx2 -mfma tools/fma_peak.c -o /tmp/fma_peak && /tmp/fma_peak
 *
 * Measured: 111 GFLOP/s (zmm) and 114 (ymm) on the 2-core AMD EPYC (Zen 4) VM, 2026-12-19;
 * 101.8 (ymm) on the 2-core AMD EPYC (Zen 3, no AVX-512) VM, 2026-12-23. */
#include <immintrin.h>
#include <stdio.h>
#include <time.h>

static double now(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + t.tv_nsec * 1e-9;
}

/* 512-bit part in its own function, run only where the CPU has AVX-512F (Zen 3 has not). */
__attribute__((target("avx512f"))) static void zmm_peak(long n) {
    __m512 a[12], b = _mm512_set1_ps(1.0000001f), c = _mm512_set1_ps(1e-7f);
    for (int i = 0; i < 12; i++) a[i] = _mm512_set1_ps((float)i);
    double t = now();
    for (long k = 0; k < n; k++)
        for (int i = 0; i < 12; i++) a[i] = _mm512_fmadd_ps(a[i], b, c);
    t = now() - t;
    float s = 0;
    for (int i = 0; i < 12; i++) s += _mm512_reduce_add_ps(a[i]);
    printf("zmm: %.1f GFLOP/s (checksum %g)\n", n * 12.0 * 32 / t / 1e9, s);
}

int main(void) {
    const long n = 200000000;
    double t;
    float s;
    if (__builtin_cpu_supports("avx512f"))
        zmm_peak(n);
    else
        printf("zmm: no AVX-512F on this CPU\n");
    __m256 y[12], yb = _mm256_set1_ps(1.0000001f), yc = _mm256_set1_ps(1e-7f);
    for (int i = 0; i < 12; i++) y[i] = _mm256_set1_ps((float)i);
    t = now();
    for (long k = 0; k < n; k++)
        for (int i = 0; i < 12; i++) y[i] = _mm256_fmadd_ps(y[i], yb, yc);
    t = now() - t;
    s = 0;
    float o[8];
    for (int i = 0; i < 12; i++) {
        _mm256_storeu_ps(o, y[i]);
        for (int j = 0; j < 8; j++) s += o[j];
    }
    printf("ymm: %.1f GFLOP/s (checksum %g)\n", n * 12.0 * 16 / t / 1e9, s);
    return 0;
}
