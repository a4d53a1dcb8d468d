/* Loops compiled with the cost model on, as users build: where the loop
 * vectorizes the sequence stays (vector body and scalar remainder alike),
 * where it stays scalar (-fno-vectorize, a float reduction without
 * reassociation) the call is put back (LoopChoice.h). Compiled twice:
 * choice_vec (-O2) and choice_scalar (-O2 -fno-vectorize -fno-slp-vectorize). */
#include <math.h>

static inline float clamp01(float x) { return fmaxf(fminf(x, 1.f), 0.f); }

void KERNEL(clamped)(float *restrict out, const float *restrict in, int n) {
  for (int i = 0; i < n; ++i)
    out[i] = powf(clamp01(in[i]), 6.35f);
}

void KERNEL(below_only)(float *restrict out, const float *restrict in, int n) {
  for (int i = 0; i < n; ++i)
    out[i] = powf(fmaxf(in[i], 0.f), 23.7f);
}

void KERNEL(invariant)(float *restrict out, const float *restrict in, int n, float s) {
  for (int i = 0; i < n; ++i)
    out[i] = powf(clamp01(in[i]), s);
}

/* In order, as C says: no build vectorizes it. */
float KERNEL(reduction)(const float *restrict in, int n) {
  float acc = 0.f;
  for (int i = 0; i < n; ++i)
    acc += powf(clamp01(in[i]), 6.35f);
  return acc;
}
