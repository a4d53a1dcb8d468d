/* The runtime's vector variants as a GCC-vectorized loop calls them
 * (runtime/vector_abi_*.cpp): the x86 vector function ABI's AVX-512 ('e',
 * 16 lanes), AVX2 ('d', 8) or SSE2 ('b', 4) fastpowf_fmul at the widest the
 * CPU has (each loop compiled for its ISA by attribute, as sleef_kernels.c),
 * the rest through the scalar fastpowf_fmul; its chain the scalar entry
 * point. runtime_simd_select() says which the report times. */
#include "runtime_simd_kernels.h"

#include "fastpow/fastpow.h"

#include <math.h>
#include <string.h>
#if defined(__x86_64__)
#include <immintrin.h>
#endif

/* fmaxf(fminf(v, 1), 0) as the vector loops' min and max compute it (NaN
 * gives 1), spelled so that GCC, which compiles this file, inlines it (its
 * fminf and fmaxf are calls without -ffast-math). */
static inline float clamp01(float v) {
  float t = v < 1.f ? v : 1.f;
  return t > 0.f ? t : 0.f;
}
#define CLAMP01(v) clamp01(v)

/* The scalar entry point one element at a time: called through a pointer
 * the compiler cannot see through, so that no vectorizer (GCC's would
 * call the variant) turns the loop into vector calls. */
static float (*volatile ScalarEntry)(float, float) = fastpowf_fmul;
static void scalar_loop(const float *restrict x, float s, float *restrict y, int n) {
  float (*f)(float, float) = ScalarEntry;
  for (int i = 0; i < n; ++i)
    y[i] = f(CLAMP01(x[i]), s);
}
static float chain(float c, float s, int n) {
  for (int i = 0; i < n; ++i)
    c = 0.25f + 0.5f * fastpowf_fmul(CLAMP01(c), s);
  return c;
}

#if defined(__x86_64__)
__m512 _ZGVeN16vv_fastpowf_fmul(__m512, __m512);
__m256 _ZGVdN8vv_fastpowf_fmul(__m256, __m256);
__m128 _ZGVbN4vv_fastpowf_fmul(__m128, __m128);

#define VECTOR_LOOP(fn, isa, T, LANES, set1, setzero, loadu, storeu, min, max, VEC)         \
  __attribute__((target(isa))) static void fn(const float *restrict x, float s,            \
                                              float *restrict y, int n) {                  \
    const T vs = set1(s), zero = setzero(), one = set1(1.0f);                              \
    int i = 0;                                                                             \
    for (; i + LANES <= n; i += LANES)                                                     \
      storeu(y + i, VEC(max(min(loadu(x + i), one), zero), vs));                           \
    for (; i < n; ++i)                                                                     \
      y[i] = fastpowf_fmul(CLAMP01(x[i]), s);                                              \
  }
VECTOR_LOOP(loop_e, "avx512f", __m512, 16, _mm512_set1_ps, _mm512_setzero_ps,
            _mm512_loadu_ps, _mm512_storeu_ps, _mm512_min_ps, _mm512_max_ps,
            _ZGVeN16vv_fastpowf_fmul)
VECTOR_LOOP(loop_d, "avx2", __m256, 8, _mm256_set1_ps, _mm256_setzero_ps, _mm256_loadu_ps,
            _mm256_storeu_ps, _mm256_min_ps, _mm256_max_ps, _ZGVdN8vv_fastpowf_fmul)
VECTOR_LOOP(loop_b, "sse2", __m128, 4, _mm_set1_ps, _mm_setzero_ps, _mm_loadu_ps,
            _mm_storeu_ps, _mm_min_ps, _mm_max_ps, _ZGVbN4vv_fastpowf_fmul)
#endif

struct runtime_simd_entry runtime_simd_select(const char *widest) {
  struct runtime_simd_entry E = {"scalar", 1, scalar_loop, scalar_loop, chain};
#if defined(__x86_64__)
  __builtin_cpu_init();
  int cap = !widest || !*widest ? 3 : !strcmp(widest, "avx512f") ? 3
            : !strcmp(widest, "avx2")                           ? 2
                                                                : 1;
  if (cap >= 3 && __builtin_cpu_supports("avx512f"))
    E.isa = "AVX-512F ('e')", E.lanes = 16, E.loop = loop_e;
  else if (cap >= 2 && __builtin_cpu_supports("avx2"))
    E.isa = "AVX2 ('d')", E.lanes = 8, E.loop = loop_d;
  else
    E.isa = "SSE2 ('b')", E.lanes = 4, E.loop = loop_b;
#else
  (void)widest;
#endif
  return E;
}
