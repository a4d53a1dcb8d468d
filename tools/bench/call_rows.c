/* A specular loop as each C user writes it against fastpow/fastpow.h, for
 * tools/bench/frontends_bench.cpp: glibc's powf, the runtime's
 * fastpowf_fmul (clamped) and fastpowf_total (any base). Compiled by GCC 12
 * (-O3 -fopenmp-simd: its vectorizer calls the runtime's vector variants),
 * by clang without the plugin (one call an element), by clang with the
 * plugin (the variants, or with -fast-specular the sequence inline) and
 * with vectorization off (one call an element, for the scalar entry
 * points' own cost); KERNEL(n) names each build's functions. */
#include <math.h>

#include "fastpow/fastpow.h"

/* A clamp GCC inlines (its fminf and fmaxf are calls without -ffast-math). */
#define CLAMP01(v) ((v) < 0.f ? 0.f : (v) > 1.f ? 1.f : (v))

void KERNEL(powf)(float *restrict out, const float *restrict in, float s, int n) {
  for (int i = 0; i < n; ++i)
    out[i] = powf(CLAMP01(in[i]), s);
}

void KERNEL(fmul)(float *restrict out, const float *restrict in, float s, int n) {
  for (int i = 0; i < n; ++i)
    out[i] = fastpowf_fmul(CLAMP01(in[i]), s);
}

void KERNEL(total)(float *restrict out, const float *restrict in, float s, int n) {
  for (int i = 0; i < n; ++i)
    out[i] = fastpowf_total(in[i], s);
}
