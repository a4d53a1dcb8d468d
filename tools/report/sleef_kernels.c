/* SLEEF's powf (1.0 ulp) and fastpowf (350 ulp) at the widest vector width
 * the CPU has: the AVX-512F (16 lanes), AVX2 (8) or SSE4.1 and SSE2 (4)
 * entry points on x86-64, each loop compiled for its ISA with a target
 * attribute, so that one binary runs on every x86-64 CPU. Elsewhere, and
 * for the scalar columns, the scalar entry points. sleef_select() says
 * which the report times. */
#include "sleef_kernels.h"

#include <math.h>
#include <string.h>
#if defined(__x86_64__)
#include <immintrin.h>
#endif
#include <sleef.h>

#define CLAMP01(v) fmaxf(fminf((v), 1.f), 0.f)

#define SCALAR_KERNELS(name, scalar)                                           \
  static void scalar_loop_##name(const float *restrict x, float s,             \
                                 float *restrict y, int n) {                   \
    for (int i = 0; i < n; ++i)                                                \
      y[i] = scalar(CLAMP01(x[i]), s);                                         \
  }                                                                            \
  static float chain_##name(float c, float s, int n) {                         \
    for (int i = 0; i < n; ++i)                                                \
      c = 0.25f + 0.5f * scalar(CLAMP01(c), s);                                \
    return c;                                                                  \
  }

SCALAR_KERNELS(u10, Sleef_powf_u10)
SCALAR_KERNELS(fast_u3500, Sleef_fastpowf_u3500)

#if defined(__x86_64__)
/* sleef.h declares the 256- and 512-bit entry points only in a translation
 * unit compiled for AVX or AVX-512 (__AVX__, __AVX512F__); these loops are
 * compiled for them by attribute, so they are declared here as SLEEF's
 * header declares them. */
#ifndef __AVX512F__
__m512 Sleef_powf16_u10avx512f(__m512, __m512);
__m512 Sleef_fastpowf16_u3500avx512f(__m512, __m512);
#endif
#ifndef __AVX__
__m256 Sleef_powf8_u10avx2(__m256, __m256);
__m256 Sleef_fastpowf8_u3500avx2(__m256, __m256);
#endif

/* One vector loop: LANES at a time through VEC, the rest through SCALAR. */
#define VECTOR_LOOP(fn, isa, T, LANES, set1, setzero, loadu, storeu, min, max, \
                    VEC, SCALAR)                                               \
  __attribute__((target(isa))) static void fn(const float *restrict x,        \
                                              float s, float *restrict y,      \
                                              int n) {                         \
    const T vs = set1(s), zero = setzero(), one = set1(1.0f);                  \
    int i = 0;                                                                 \
    for (; i + LANES <= n; i += LANES)                                         \
      storeu(y + i, VEC(max(min(loadu(x + i), one), zero), vs));               \
    for (; i < n; ++i)                                                         \
      y[i] = SCALAR(CLAMP01(x[i]), s);                                         \
  }

#define AVX512_LOOP(fn, VEC, SCALAR)                                           \
  VECTOR_LOOP(fn, "avx512f", __m512, 16, _mm512_set1_ps, _mm512_setzero_ps,    \
              _mm512_loadu_ps, _mm512_storeu_ps, _mm512_min_ps, _mm512_max_ps, \
              VEC, SCALAR)
#define AVX2_LOOP(fn, VEC, SCALAR)                                             \
  VECTOR_LOOP(fn, "avx2,fma", __m256, 8, _mm256_set1_ps, _mm256_setzero_ps,    \
              _mm256_loadu_ps, _mm256_storeu_ps, _mm256_min_ps, _mm256_max_ps, \
              VEC, SCALAR)
#define SSE_LOOP(fn, isa, VEC, SCALAR)                                         \
  VECTOR_LOOP(fn, isa, __m128, 4, _mm_set1_ps, _mm_setzero_ps, _mm_loadu_ps,   \
              _mm_storeu_ps, _mm_min_ps, _mm_max_ps, VEC, SCALAR)

AVX512_LOOP(avx512_u10, Sleef_powf16_u10avx512f, Sleef_powf_u10)
AVX512_LOOP(avx512_fast_u3500, Sleef_fastpowf16_u3500avx512f, Sleef_fastpowf_u3500)
AVX2_LOOP(avx2_u10, Sleef_powf8_u10avx2, Sleef_powf_u10)
AVX2_LOOP(avx2_fast_u3500, Sleef_fastpowf8_u3500avx2, Sleef_fastpowf_u3500)
SSE_LOOP(sse4_u10, "sse4.1", Sleef_powf4_u10sse4, Sleef_powf_u10)
SSE_LOOP(sse4_fast_u3500, "sse4.1", Sleef_fastpowf4_u3500sse4, Sleef_fastpowf_u3500)
SSE_LOOP(sse2_u10, "sse2", Sleef_powf4_u10sse2, Sleef_powf_u10)
SSE_LOOP(sse2_fast_u3500, "sse2", Sleef_fastpowf4_u3500sse2, Sleef_fastpowf_u3500)
#endif

#if defined(__x86_64__)
static int has_avx512f(void) { return __builtin_cpu_supports("avx512f"); }
static int has_avx2(void) {
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
}
static int has_sse41(void) { return __builtin_cpu_supports("sse4.1"); }
static int has_sse2(void) { return 1; } /* Every x86-64 CPU. */

/* From the widest down. */
static const struct {
  const char *name, *label;
  int lanes;
  sleef_loop_fn *u10, *fast_u3500;
  int (*runs_here)(void);
} isas[] = {
    {"avx512f", "AVX-512F", 16, avx512_u10, avx512_fast_u3500, has_avx512f},
    {"avx2", "AVX2", 8, avx2_u10, avx2_fast_u3500, has_avx2},
    {"sse4.1", "SSE4.1", 4, sse4_u10, sse4_fast_u3500, has_sse41},
    {"sse2", "SSE2", 4, sse2_u10, sse2_fast_u3500, has_sse2},
};
#endif

struct sleef_entry sleef_select(const char *widest) {
  struct sleef_entry E = {"scalar", 1, scalar_loop_u10, scalar_loop_fast_u3500,
                          scalar_loop_u10, scalar_loop_fast_u3500, chain_u10,
                          chain_fast_u3500};
#if defined(__x86_64__)
  const int count = (int)(sizeof isas / sizeof isas[0]);
  int first = 0;
  for (int i = 0; widest && *widest && i < count; ++i)
    if (!strcmp(isas[i].name, widest))
      first = i;
  __builtin_cpu_init();
  for (int i = first; i < count; ++i)
    if (isas[i].runs_here()) {
      E.isa = isas[i].label, E.lanes = isas[i].lanes;
      E.loop_u10 = isas[i].u10, E.loop_fast_u3500 = isas[i].fast_u3500;
      break;
    }
#else
  (void)widest;
#endif
  return E;
}
