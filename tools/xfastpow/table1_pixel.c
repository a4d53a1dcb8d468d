/* One Phong pixel of the paper's scene, phong.h's shading: compiled twice by
 * tools/xfastpow/CMakeLists.txt, with libm's powf and with the Fastpow
 * instruction (KERNEL(name) gives each its prefix), for Table I's cycles
 * (table1.py). */
#include <math.h>

#define FP_FUNC static inline
#define FP_POW powf
#include "phong.h"

__attribute__((noinline)) int KERNEL(pixel)(const struct fp_scene *sc, int x, int y,
                                            unsigned char *out) {
  return fp_shade_pixel(sc, x, y, out);
}
