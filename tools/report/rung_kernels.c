/* The report's Fastpow kernels: powf of a clamped base with a run-time
 * exponent, compiled by clang with the plugin once per rung and flag set
 * (KERNEL(name) gives the prefix). The clamp proves the base in [0, 1]; the
 * exponent's guard stays, as in a per-material loop. */
#include <math.h>

#define CLAMP01(v) fmaxf(fminf((v), 1.f), 0.f)

void KERNEL(loop)(const float *restrict x, float s, float *restrict y, int n) {
  for (int i = 0; i < n; ++i)
    y[i] = powf(CLAMP01(x[i]), s);
}

/* Latency: each call waits for the one before (the base stays in [1/4, 3/4]). */
float KERNEL(chain)(float c, float s, int n) {
  for (int i = 0; i < n; ++i)
    c = 0.25f + 0.5f * powf(CLAMP01(c), s);
  return c;
}
