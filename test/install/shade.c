/* Shading code of a user's project: compiled with -fast-specular through
 * fastpow_enable(). */
#include <math.h>

float shade_specular(float cos_alpha) {
  float c = fminf(fmaxf(cos_alpha, 0.f), 1.f);
  return powf(c, 24.6f);
}
