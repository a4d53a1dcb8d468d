/* Loops a clang user writes over their own `declare simd` functions
 * (user.h), built by clang with the plugin and -fopenmp-simd: each calls a
 * vector variant (the test checks the object for one), masked where the
 * call is conditional, with the uniform and linear parameters as declared. */
#include "user.h"

void user_row(float *restrict out, const float *restrict x, const float *restrict s, int n) {
  for (int i = 0; i < n; ++i)
    out[i] = shade(x[i], s[i]);
}

void user_row_if(float *restrict out, const float *restrict x, const float *restrict s, int n) {
  for (int i = 0; i < n; ++i)
    if (x[i] > 0.5f)
      out[i] = shade(x[i], s[i]);
}

void user_row_uniform(float *restrict out, const float *restrict x, float s, int n) {
  for (int i = 0; i < n; ++i)
    out[i] = shade_uniform(x[i], s);
}

void user_row_linear(float *restrict out, const float *restrict x, float s, int n) {
  for (int i = 0; i < n; ++i)
    out[i] = shade_linear(x[i], s, i);
}

void user_row_double_if(double *restrict out, const double *restrict x,
                        const double *restrict s, int n) {
  for (int i = 0; i < n; ++i)
    if (x[i] < 0.25)
      out[i] = shade_double(x[i], s[i]);
}
