/* Kernels built for riscv64 with -fast-specular-isa=xfastpow (prefix xf_),
 * beside the exec test's kernels.c: the forms the instruction must cover.
 * Every exponent is a non-integer (an integer one takes a multiply chain). */
#include <math.h>

#define CLAMP01(d) fmaxf(fminf((d), 1.f), 0.f)

/* A clamped specular loop: the case, no guard. */
void KERNEL(row_clamped)(float *restrict out, const float *restrict in, int n) {
  for (int i = 0; i < n; ++i)
    out[i] = powf(CLAMP01(in[i]), 20.5f);
}
/* s >= 256: the 16.16 form of the instruction. */
void KERNEL(row_wide)(float *restrict out, const float *restrict in, int n) {
  for (int i = 0; i < n; ++i)
    out[i] = powf(CLAMP01(in[i]), 300.25f);
}
/* Nothing known: both base checks and the call outside them. */
void KERNEL(row_raw)(float *restrict out, const float *restrict in, int n) {
  for (int i = 0; i < n; ++i)
    out[i] = powf(in[i], 6.35f);
}
/* A run-time exponent per element: converted to 8.16 by the float unit. */
void KERNEL(row_per_element)(float *restrict out, const float *restrict in,
                             const float *restrict s, int n) {
  for (int i = 0; i < n; ++i)
    out[i] = powf(fmaxf(in[i], 0.f), s[i]);
}
