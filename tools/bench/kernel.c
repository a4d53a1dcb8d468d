/* The benchmarked loops, compiled with and without -fast-specular (and with
 * the total policy), at -O3 and -O3 -march=native; KERNEL(n) names each. */
#include <math.h>

static inline float clamp01(float x) { return fmaxf(fminf(x, 1.f), 0.f); }

void KERNEL(specular)(float *restrict out, const float *restrict in, int n) {
  for (int i = 0; i < n; ++i)
    out[i] = powf(clamp01(in[i]), 6.35f);
}

/* Nothing known of the base: guarded by default, branch-free under
 * -fast-specular-policy=total. */
void KERNEL(unclamped)(float *restrict out, const float *restrict in, int n) {
  for (int i = 0; i < n; ++i)
    out[i] = powf(in[i], 6.35f);
}
