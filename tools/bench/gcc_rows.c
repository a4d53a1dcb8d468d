/* A GCC user's specular loop against fastpow/fastpow.h, compiled by GCC
 * (tools/bench/CMakeLists.txt: -O3 -fopenmp-simd at -march=x86-64-v3 and
 * native, P the flag set): glibc's powf, and the runtime's fastpowf_fmul,
 * which GCC vectorizes into calls of its vector variant. Timed by
 * gcc_bench.cpp against each other in the same run. */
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

__attribute__((optimize("no-tree-vectorize"))) void KERNEL(fmul_scalar)(
    float *restrict out, const float *restrict in, float s, int n) {
  for (int i = 0; i < n; ++i)
    out[i] = fastpowf_fmul(CLAMP01(in[i]), s);
}
