/* tools/render/phong.h with the paper rung's reference for pow, behind the
 * guard the pass emits for its (R.V)^S call (a base clamped from below
 * only, a run-time exponent): what shade.c built with xfastpow must give. */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "fastpow/fastpow.h"

static float paper_rung_pow(float x, float s) {
  if (x <= 1.f && s >= 0.f && s < 256.f)
    return fastpowf_rung(fastpow_rung_find("paper"), x, s);
  return powf(x, s);
}

#define FP_FUNC static inline
#define FP_POW paper_rung_pow
#include "phong.h"

int reference_render(const struct fp_scene *sc, unsigned char *rgb) {
  int shaded = 0;
  for (int y = 0; y < sc->height; ++y)
    for (int x = 0; x < sc->width; ++x)
      shaded += fp_shade_pixel(sc, x, y, rgb + 3 * (y * sc->width + x));
  return shaded;
}
