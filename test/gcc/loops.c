/* Loops a GCC user writes against fastpow/fastpow.h: built by GCC with -O3
 * -fopenmp-simd (test/gcc/CMakeLists.txt), each calls a vector variant of
 * the runtime (the test checks the object for it). */
#include "fastpow/fastpow.h"

void row_fmul(float *restrict out, const float *restrict x, float s, int n) {
  for (int i = 0; i < n; ++i)
    out[i] = fastpowf_fmul(x[i], s);
}

void row_fmul_per_element(float *restrict out, const float *restrict x,
                          const float *restrict s, int n) {
  for (int i = 0; i < n; ++i)
    out[i] = fastpowf_fmul(x[i], s[i]);
}

void row_fmul_const(float *restrict out, const float *restrict x, int n) {
  for (int i = 0; i < n; ++i)
    out[i] = fastpowf_fmul(x[i], 10.5f);
}

void row_paper(float *restrict out, const float *restrict x, float s, int n) {
  for (int i = 0; i < n; ++i)
    out[i] = fastpowf(x[i], s);
}

void row_total(float *restrict out, const float *restrict x, const float *restrict s, int n) {
  for (int i = 0; i < n; ++i)
    out[i] = fastpowf_total(x[i], s[i]);
}

void row_poly3(float *restrict out, const float *restrict x, float s, int n) {
  for (int i = 0; i < n; ++i)
    out[i] = fastpowf_poly3(x[i], s);
}

void row_poly6(float *restrict out, const float *restrict x, float s, int n) {
  for (int i = 0; i < n; ++i)
    out[i] = fastpowf_poly6(x[i], s);
}
