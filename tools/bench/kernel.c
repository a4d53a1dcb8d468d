/* The benchmarked loop, compiled four ways (with/without -fast-specular, at
 * -O3 and -O3 -march=native); KERNEL(n) names each variant. */
#include <math.h>

static inline float clamp01(float x) { return fmaxf(fminf(x, 1.f), 0.f); }

void KERNEL(specular)(float *restrict out, const float *restrict in, int n) {
  for (int i = 0; i < n; ++i)
    out[i] = powf(clamp01(in[i]), 6.35f);
}
