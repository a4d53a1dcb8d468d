/* A Phong-shaded sphere, the paper's test scene: one light, the viewer on
 * the z axis, normals given per pixel. Compiled twice by clang with the
 * plugin loaded, with and without -fast-specular; KERNEL(n) names each. */
#include <math.h>

static inline float clamp01(float x) { return fmaxf(fminf(x, 1.f), 0.f); }

/* Writes one 8-bit-range intensity per pixel (0..255, not rounded). */
#define SHADE(NAME, S)                                                               \
  void KERNEL(shade##NAME)(float *restrict out, const float *restrict nx,         \
                        const float *restrict ny, const float *restrict nz,    \
                        int n) {                                               \
    const float lx = 0.4082483f, ly = 0.4082483f, lz = 0.8164966f;             \
    const float ka = 0.1f, kd = 0.5f, ks = 0.4f;                               \
    for (int i = 0; i < n; ++i) {                                              \
      float ndotl = nx[i] * lx + ny[i] * ly + nz[i] * lz;                      \
      /* R = 2 (N.L) N - L; V = (0, 0, 1), so R.V is R's z. */                 \
      float rdotv = 2.f * ndotl * nz[i] - lz;                                  \
      float spec = powf(clamp01(rdotv), S);                             \
      out[i] = 255.f * (ka + kd * fmaxf(ndotl, 0.f) + ks * spec);              \
    }                                                                          \
  }

SHADE(10, 10.f)  /* an integer with a short chain: multiplies */
SHADE(10_5, 10.5f)
SHADE(60, 60.f)
