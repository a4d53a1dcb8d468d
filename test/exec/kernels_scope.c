/* The scope rule through clang's pipeline: exponents below 1 that reach pow
 * through a select or a phi stay libm's, bit for bit. Compiled at -O2 and
 * -O3 with -fast-specular and the cost model off (so that only the scope
 * rule can leave a call). KERNEL(n) names each copy. */
#include <math.h>

static inline float clamp01(float x) { return fmaxf(fminf(x, 1.f), 0.f); }

/* Two gamma calls the optimizer sinks into one on a select. */
float KERNEL(gamma_branches)(float x, int c) {
  float y = clamp01(x), out;
  if (c)
    out = powf(y, 0.5f);
  else
    out = powf(y, 1 / 2.2f);
  return out;
}

/* A user's own select of two constants below 1. */
float KERNEL(gamma_select)(float x, int linear) {
  return powf(clamp01(x), linear ? 0.8f : 0.4545f);
}

/* One gamma arm, one run-time arm: the gamma arm (and any s below 1) libm's,
 * s >= 1 the sequence's. */
float KERNEL(gamma_or_specular)(float x, float s, int gamma) {
  return powf(clamp01(x), gamma ? 0.4545f : s);
}
