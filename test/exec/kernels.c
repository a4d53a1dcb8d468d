/* Shading kernels for the execution test. Compiled twice by clang with the
 * plugin loaded: with -fast-specular (and -fast-specular-double) into fast_*
 * and without into libm_* (KERNEL(name) picks the prefix). */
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
  X(s60, 60.0f) X(s255, 255.99998f) X(s1000, 1000.0f)

/* The clamp alone, so the test applies exactly the compiled clamp (clang's
 * minnum treats a signaling NaN like a quiet one; glibc's fminf does not). */
float KERNEL(clamp)(float d) { return CLAMP01(d); }
float KERNEL(max0)(float d) { return fmaxf(d, 0.f); }

EXPONENTS(SCALAR)
EXPONENTS(ROW)

/* std::max(0.f, d) in C: clamped from below only, so guarded. */
float KERNEL(below_only)(float d) { return powf(d > 0.f ? d : 0.f, 47.3f); }

/* A run-time exponent from a material. */
struct material {
  float kd, shininess;
};
float KERNEL(material)(const struct material *m, float d) {
  return powf(CLAMP01(d), m->shininess);
}

/* double pow with a constant exponent. */
double KERNEL(dbl)(double d) { return pow(fmax(fmin(d, 1.0), 0.0), 47.3); }

/* -ffast-math's form of an integer exponent. */
float KERNEL(powi1000)(float d) { return __builtin_powif(CLAMP01(d), 1000); }

/* Guarded loops, which the vectorizer widens with a masked cold call: the
 * base bounded below only, nothing known, a loop-invariant run-time
 * exponent, and a per-element one from a material table. */
void KERNEL(row_below_only)(float *restrict out, const float *restrict in, int n) {
  for (int i = 0; i < n; ++i)
    out[i] = powf(fmaxf(in[i], 0.f), 23.7f);
}
void KERNEL(row_raw)(float *restrict out, const float *restrict in, int n) {
  for (int i = 0; i < n; ++i)
    out[i] = powf(in[i], 20.3f);
}
void KERNEL(row_invariant)(float *restrict out, const float *restrict in, int n,
                           float s) {
  for (int i = 0; i < n; ++i)
    out[i] = powf(CLAMP01(in[i]), s);
}
void KERNEL(row_per_element)(float *restrict out, const float *restrict in,
                             const int *restrict mat, const float *shininess,
                             int n) {
  for (int i = 0; i < n; ++i)
    out[i] = powf(CLAMP01(in[i]), shininess[mat[i]]);
}
