/*
 * Peers.h - published "fast pow" approximations that Fastpow is compared with.
 *
 * Every function approximates pow(x, s) for x in [0, 1] and s in [0, 256) and
 * is written to return a finite value in [0, 1] for every such input (no NaN,
 * no inf, no undefined behaviour: bit casts go through memcpy, and floats are
 * clamped into range before any float -> integer conversion).  The code is
 * branch-free so that loops over it auto-vectorize at -O3.  Clamps use
 * ternary selects rather than fminf/fmaxf: GCC keeps those as libm calls
 * (which block vectorization) unless fast-math flags are given, and the
 * selects also map NaN to the bound.
 *
 * C99 header, also valid C++17.
 */
#ifndef FASTPOW_REPORT_PEERS_H
#define FASTPOW_REPORT_PEERS_H

#include <math.h>
#include <stdint.h>
#include <string.h>

static inline uint32_t peer_bits_(float f) {
  uint32_t u;
  memcpy(&u, &f, sizeof u);
  return u;
}

static inline float peer_float_(uint32_t u) {
  float f;
  memcpy(&f, &u, sizeof f);
  return f;
}

static inline float peer_max_(float a, float b) { return (a > b) ? a : b; }
static inline float peer_min_(float a, float b) { return (a < b) ? a : b; }

/* Float (already clamped to [0, 2^31)) -> IEEE bit pattern -> float. */
static inline float peer_from_bits_f_(float b) {
  return peer_float_((uint32_t)(int32_t)b);
}

/* Reference: the textbook identity x^s = 2^(s * log2 x), via libm.
   The select gives pow(0, 0) = 1 instead of exp2f(0 * -inf) = NaN. */
static inline float peer_exp2log2(float x, float s) {
  float p = s * log2f(x);
  return (s == 0.0f) ? 1.0f : exp2f(p);
}

/* Paul Mineiro, "fastapprox" (2011): log2 from the exponent bits plus a
   rational correction in the mantissa m in [0.5, 1). */
static inline float peer_mineiro_fastlog2_(float x) {
  uint32_t b = peer_bits_(x) & 0x7FFFFFFFu; /* treat -0 as +0 */
  float m = peer_float_((b & 0x007FFFFFu) | 0x3F000000u);
  float y = (float)(int32_t)b * 1.1920928955078125e-7f; /* 2^-23 */
  return y - 124.22551499f - 1.498030302f * m - 1.72587999f / (0.3520887068f + m);
}

/* Mineiro (2011): 2^p by writing (p + 127 - correction) * 2^23 into the bits,
   with a rational correction in the fractional part z; p clamped at -126 so
   the result underflows toward 0 instead of wrapping. */
static inline float peer_mineiro_fastpow2_(float p) {
  float offset = (p < 0.0f) ? 1.0f : 0.0f;
  float clipp = peer_min_(peer_max_(p, -126.0f), 126.0f); /* upper clamp: overflow guard only */
  int32_t w = (int32_t)clipp;
  float z = clipp - (float)w + offset;
  float b = 8388608.0f * (clipp + 121.2740575f + 27.7280233f / (4.84252568f - z) - 1.49012907f * z);
  return peer_from_bits_f_(peer_max_(b, 0.0f));
}

/* Mineiro (2011) fastpow(x, p) = fastpow2(p * fastlog2(x)).  fastpow2 of a
   tiny negative argument overshoots 1 by up to ~1.5e-5, so clamp at 1. */
static inline float peer_mineiro_fastpow(float x, float s) {
  return peer_min_(peer_mineiro_fastpow2_(s * peer_mineiro_fastlog2_(x)), 1.0f);
}

/* Mineiro (2011) "faster" variants: log2 is the raw bit pattern scaled by
   2^-23 minus a tuned bias 126.94269504; pow2 is the inverse (Schraudolph's
   idea).  fasterlog2(1) = +0.0573, which s up to 256 amplifies to 2^14 at
   x = 1, so the result is clamped to 1. */
static inline float peer_mineiro_fasterpow(float x, float s) {
  uint32_t bx = peer_bits_(x) & 0x7FFFFFFFu;
  float l = (float)(int32_t)bx * 1.1920928955078125e-7f - 126.94269504f;
  float p = peer_min_(peer_max_(s * l, -126.0f), 126.0f);
  float b = 8388608.0f * (p + 126.94269504f);
  return peer_min_(peer_from_bits_f_(b), 1.0f);
}

/* N. Schraudolph, "A fast, compact approximation of the exponential function"
   (1999): the float bit pattern is a piecewise-linear log2, so
   bits(x^s) ~ s * (bits(x) - bits(1)) + bits(1); negative results give +0. */
static inline float peer_schraudolph(float x, float s) {
  int32_t d = (int32_t)(peer_bits_(x) & 0x7FFFFFFFu) - 0x3F800000;
  float b = s * (float)d + 1065353216.0f; /* 0x3F800000 = bits(1.0f) */
  return peer_from_bits_f_(peer_min_(peer_max_(b, 0.0f), 1065353216.0f));
}

/* C. Schlick, "An inexpensive BRDF model for physically-based rendering"
   (1994): x^n ~ x / (n - n x + x).  The denominator is 0 only at x = n = 0,
   where the selects give 1/1 = pow(0, 0) = 1 (dividing unconditionally keeps
   the loop free of control flow). */
static inline float peer_schlick(float x, float s) {
  float den = s - s * x + x;
  int ok = den > 0.0f;
  return (ok ? x : 1.0f) / (ok ? den : 1.0f);
}

/* Repeated squaring: Euler's limit (1 + y/n)^n -> e^y with n = 2^k and
   y = s * (x - 1) ~ s * ln x near x = 1, i.e. k squarings of one linear
   term (a common shader trick for specular powers); base clamped at 0. */
static inline float peer_squaring4(float x, float s) {
  float b = peer_max_(1.0f - s * (1.0f - x) * (1.0f / 16.0f), 0.0f);
  b *= b; b *= b; b *= b; b *= b;
  return b;
}

static inline float peer_squaring8(float x, float s) {
  float b = peer_max_(1.0f - s * (1.0f - x) * (1.0f / 256.0f), 0.0f);
  b *= b; b *= b; b *= b; b *= b;
  b *= b; b *= b; b *= b; b *= b;
  return b;
}

/* The paper's comparison: a 512-interval table of pow(x, s) over [0, 1]
   (513 samples), rebuilt per s, read with linear interpolation. */
typedef struct {
  float v[513];
} peer_table512;

static inline void peer_table512_build(peer_table512 *t, float s) {
  int i;
  for (i = 0; i <= 512; ++i)
    t->v[i] = (float)pow((double)i / 512.0, (double)s);
}

static inline float peer_table512_eval(const peer_table512 *t, float x) {
  float f = peer_min_(peer_max_(x * 512.0f, 0.0f), 512.0f); /* also maps NaN to 0 */
  int32_t i = (int32_t)f;
  i = (i > 511) ? 511 : i;
  float fr = f - (float)i;
  return (1.0f - fr) * t->v[i] + fr * t->v[i + 1];
}

#endif /* FASTPOW_REPORT_PEERS_H */
