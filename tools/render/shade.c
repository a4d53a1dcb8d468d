/* The paper's experiment on the CPU: every pixel through phong.h. Compiled
 * twice by clang in one build: plainly (pow) and with the plugin and
 * -fast-specular (KERNEL(name) gives each its prefix). The exponent comes
 * from the material at run time, so even an integer one (S = 10, S = 60)
 * takes Fastpow rather than a multiply chain. */
#include <math.h>

#define FP_FUNC static inline
#define FP_POW powf
#include "phong.h"

int KERNEL(render)(const struct fp_scene *sc, unsigned char *rgb) {
  int shaded = 0;
  for (int y = 0; y < sc->height; ++y)
    for (int x = 0; x < sc->width; ++x)
      shaded += fp_shade_pixel(sc, x, y, rgb + 3 * (y * sc->width + x));
  return shaded;
}
