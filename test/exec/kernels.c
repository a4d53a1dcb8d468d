/* Shading kernels for the execution test. Compiled twice by clang with the
 * plugin loaded: with -fast-specular into fast_* and without into libm_*
 * (KERNEL(name) picks the prefix). */
#include <math.h>

#define CLAMP01(d) fmaxf(fminf((d), 1.f), 0.f)
#define SCALAR(name, s)                                                        \
  float KERNEL(name)(float d) { return powf(CLAMP01(d), s); }
#define ROW(name, s)                                                           \
  void KERNEL(row_##name)(float *restrict out, const float *restrict in,      \
                          int n) {                                             \
    for (int i = 0; i < n; ++i)                                                \
      out[i] = powf(CLAMP01(in[i]), s);                                        \
  }

#define EXPONENTS(X)                                                           \
  X(s0, 0.0f) X(shalf, 0.5f) X(s3, 3.0f) X(s635, 6.35f) X(s10, 10.0f)          \
  X(s60, 60.0f) X(s255, 255.99998f)

/* The clamp alone, so the test applies exactly the compiled clamp (clang's
 * minnum treats a signaling NaN like a quiet one; glibc's fminf does not). */
float KERNEL(clamp)(float d) { return CLAMP01(d); }

EXPONENTS(SCALAR)
EXPONENTS(ROW)
