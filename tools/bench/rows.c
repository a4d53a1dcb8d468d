/* The benchmarked shading loops, one per row of the README's table. The
 * same source is compiled with and without -fast-specular (and with the
 * total policy) under each flag set; KERNEL(n) names each copy. */
#include <math.h>

static inline float clamp01(float x) { return fmaxf(fminf(x, 1.f), 0.f); }

/* 1. Clamped base, constant exponent. */
void KERNEL(clamped)(float *restrict out, const float *restrict in, int n) {
  for (int i = 0; i < n; ++i)
    out[i] = powf(clamp01(in[i]), 6.35f);
}

/* 2. Clamped base, loop-invariant run-time exponent. */
void KERNEL(invariant)(float *restrict out, const float *restrict in, int n, float s) {
  for (int i = 0; i < n; ++i)
    out[i] = powf(clamp01(in[i]), s);
}

/* 3. Bounded below only (std::max(0.f, dot)). */
void KERNEL(below_only)(float *restrict out, const float *restrict in, int n) {
  for (int i = 0; i < n; ++i)
    out[i] = powf(fmaxf(in[i], 0.f), 23.7f);
}

/* 4. Per-element exponent from a material table. */
void KERNEL(per_element)(float *restrict out, const float *restrict in,
                         const int *restrict mat, const float *restrict shininess,
                         int n) {
  for (int i = 0; i < n; ++i)
    out[i] = powf(clamp01(in[i]), shininess[mat[i]]);
}

/* 5. An integer exponent: clang's own chain under -ffast-math. */
void KERNEL(integer)(float *restrict out, const float *restrict in, int n) {
  for (int i = 0; i < n; ++i)
    out[i] = powf(fmaxf(in[i], 0.f), 35.f);
}

/* 6. Nothing known of the base. */
void KERNEL(unknown)(float *restrict out, const float *restrict in, int n) {
  for (int i = 0; i < n; ++i)
    out[i] = powf(in[i], 20.3f);
}

/* 7. A scalar ray tracer: one shaded hit at a time, the exponent from the
 * hit's material. */
struct material {
  float kd, ks, shininess;
};
struct hit {
  float ndotl, ndoth;
  const struct material *m;
};
__attribute__((noinline)) static float shade(const struct hit *h) {
  float diffuse = h->m->kd * fmaxf(h->ndotl, 0.f);
  return diffuse + h->m->ks * powf(fmaxf(h->ndoth, 0.f), h->m->shininess);
}
void KERNEL(ray_tracer)(float *restrict out, const struct hit *restrict hits, int n) {
  for (int i = 0; i < n; ++i)
    out[i] = shade(&hits[i]);
}
