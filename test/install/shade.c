/* Shading code of a user's project: compiled with -fast-specular through
 * fastpow_enable(). A row at a time, so the loop vectorizes (a single
 * scalar call does not pay on x86-64, and the cost model leaves it). */
#include <math.h>

void shade_specular(float *restrict out, const float *restrict cos_alpha, int n) {
  for (int i = 0; i < n; ++i)
    out[i] = powf(fminf(fmaxf(cos_alpha[i], 0.f), 1.f), 24.6f);
}
