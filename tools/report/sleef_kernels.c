/* SLEEF's powf (1.0 ulp) and fastpowf (350 ulp) through their 16-lane
 * AVX-512 entry points, Sleef_powf16_u10 and Sleef_fastpowf16_u3500, and
 * their scalar ones for the scalar columns. Compiled with -mavx512f; the
 * report calls the vector loops only where the CPU has AVX-512F. */
#include <immintrin.h>
#include <math.h>
#include <sleef.h>

#define CLAMP01(v) fmaxf(fminf((v), 1.f), 0.f)

#define SLEEF_KERNELS(name, vec, scalar)                                       \
  void sleef_loop_##name(const float *restrict x, float s, float *restrict y, \
                         int n) {                                              \
    const __m512 vs = _mm512_set1_ps(s), zero = _mm512_setzero_ps(),           \
                 one = _mm512_set1_ps(1.0f);                                   \
    int i = 0;                                                                 \
    for (; i + 16 <= n; i += 16) {                                             \
      __m512 c = _mm512_loadu_ps(x + i);                                       \
      c = _mm512_max_ps(_mm512_min_ps(c, one), zero);                          \
      _mm512_storeu_ps(y + i, vec(c, vs));                                     \
    }                                                                          \
    for (; i < n; ++i)                                                         \
      y[i] = scalar(CLAMP01(x[i]), s);                                         \
  }                                                                            \
  void sleef_scalar_loop_##name(const float *restrict x, float s,             \
                                float *restrict y, int n) {                    \
    for (int i = 0; i < n; ++i)                                                \
      y[i] = scalar(CLAMP01(x[i]), s);                                         \
  }                                                                            \
  float sleef_chain_##name(float c, float s, int n) {                          \
    for (int i = 0; i < n; ++i)                                                \
      c = 0.25f + 0.5f * scalar(CLAMP01(c), s);                                \
    return c;                                                                  \
  }

SLEEF_KERNELS(u10, Sleef_powf16_u10, Sleef_powf_u10)
SLEEF_KERNELS(fast_u3500, Sleef_fastpowf16_u3500, Sleef_fastpowf_u3500)
