/* user_loops.c's loops, vectorized by clang into calls of the variants GCC
 * made of user.c, against the scalar functions element for element: 1e6
 * inputs a loop at several lengths (so that the vector bodies, the
 * remainders and the masked tails all run), the conditional loops' other
 * elements left as they were. Built without vectorization. Exit 77 (a
 * skip) when the CPU lacks what the loops were built for. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check_bits.h"
#include "user.h"

enum { N = 1000000 };
static unsigned long Checked, Mismatches;

static void mismatch(const char *Loop, int I, double Got, double Want) {
  if (++Mismatches <= 10)
    printf("MISMATCH %s[%d]: got %a want %a\n", Loop, I, Got, Want);
}

/* The scalar functions through pointers: never a variant. */
static float (*volatile Shade)(float, float) = shade;
static float (*volatile ShadeUniform)(float, float) = shade_uniform;
static float (*volatile ShadeLinear)(float, float, int) = shade_linear;
static double (*volatile ShadeDouble)(double, double) = shade_double;

int main(void) {
#if defined(__x86_64__) && defined(FASTPOW_NEEDS)
  __builtin_cpu_init();
  if (!__builtin_cpu_supports(FASTPOW_NEEDS)) {
    printf("clang-declare-simd: this CPU has no %s: skipped\n", FASTPOW_NEEDS);
    return 77;
  }
#endif
  float *X = malloc(sizeof(float) * N), *S = malloc(sizeof(float) * N);
  float *Out = malloc(sizeof(float) * N);
  double *XD = malloc(sizeof(double) * N), *SD = malloc(sizeof(double) * N);
  double *OutD = malloc(sizeof(double) * N);
  for (int I = 0; I < N; ++I) {
    X[I] = (float)(rnd() % 1000001) / 1e6f;
    S[I] = (float)(rnd() % 25600) / 100.f;
    XD[I] = (double)rnd() / 4294967296.0;
    SD[I] = (double)(rnd() % 25600) / 100.0;
  }
  const int Lengths[] = {N, N - 1, N - 7, 13, 3};
  for (unsigned L = 0; L < sizeof(Lengths) / sizeof(Lengths[0]); ++L) {
    int Len = Lengths[L];
    const float Shininess = 23.7f, Sentinel = -1.0f;

    user_row(Out, X, S, Len);
    for (int I = 0; I < Len; ++I, ++Checked)
      if (Out[I] != Shade(X[I], S[I]))
        mismatch("user_row", I, Out[I], Shade(X[I], S[I]));

    for (int I = 0; I < Len; ++I)
      Out[I] = Sentinel;
    user_row_if(Out, X, S, Len);
    for (int I = 0; I < Len; ++I, ++Checked) {
      float Want = X[I] > 0.5f ? Shade(X[I], S[I]) : Sentinel;
      if (memcmp(&Out[I], &Want, sizeof Want))
        mismatch("user_row_if", I, Out[I], Want);
    }

    user_row_uniform(Out, X, Shininess, Len);
    for (int I = 0; I < Len; ++I, ++Checked)
      if (Out[I] != ShadeUniform(X[I], Shininess))
        mismatch("user_row_uniform", I, Out[I], ShadeUniform(X[I], Shininess));

    user_row_linear(Out, X, Shininess, Len);
    for (int I = 0; I < Len; ++I, ++Checked)
      if (Out[I] != ShadeLinear(X[I], Shininess, I))
        mismatch("user_row_linear", I, Out[I], ShadeLinear(X[I], Shininess, I));

    for (int I = 0; I < Len; ++I)
      OutD[I] = Sentinel;
    user_row_double_if(OutD, XD, SD, Len);
    for (int I = 0; I < Len; ++I, ++Checked) {
      double Want = XD[I] < 0.25 ? ShadeDouble(XD[I], SD[I]) : Sentinel;
      if (memcmp(&OutD[I], &Want, sizeof Want))
        mismatch("user_row_double_if", I, OutD[I], Want);
    }
  }
  printf("clang-declare-simd: %lu results checked against the scalar functions, %lu mismatches\n",
         Checked, Mismatches);
  return Mismatches != 0;
}
