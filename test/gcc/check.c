/* The loops of loops.c, vectorized by GCC (or by clang with the plugin) into calls of the runtime's
 * vector variants, against the scalar reference lane for lane: 1e7 inputs
 * per loop (bases in [0, 1] at a stride and at random, then every kind of
 * float; exponents from the specular range and arbitrary bits). Built
 * without vectorization, so the reference here stays scalar. Exit 77 (a
 * skip) when the CPU lacks what the loops were built for. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check_bits.h"
#include "fastpow/fastpow.h"

#ifndef FASTPOW_CHECK_NAME /* who compiled loops.c */
#define FASTPOW_CHECK_NAME "gcc-vector"
#endif

void row_fmul(float *restrict out, const float *restrict x, float s, int n);
void row_fmul_per_element(float *restrict out, const float *restrict x,
                          const float *restrict s, int n);
void row_fmul_const(float *restrict out, const float *restrict x, int n);
void row_paper(float *restrict out, const float *restrict x, float s, int n);
void row_total(float *restrict out, const float *restrict x, const float *restrict s, int n);
void row_poly3(float *restrict out, const float *restrict x, float s, int n);
void row_poly6(float *restrict out, const float *restrict x, float s, int n);

enum { N = 10000000 };
static unsigned long Checked, Mismatches;

static void compare(const char *Name, const float *Got, const float *X, const float *S,
                    float (*Ref)(float, float)) {
  for (int I = 0; I < N; ++I) {
    uint32_t Want = bits(Ref(X[I], S[I]));
    ++Checked;
    if (bits(Got[I]) != Want && ++Mismatches <= 10)
      printf("MISMATCH %s: x=0x%08x s=0x%08x got=0x%08x want=0x%08x\n", Name, bits(X[I]),
             bits(S[I]), bits(Got[I]), Want);
  }
}

/* The reference through a pointer: the scalar entry point, not a variant. */
static float (*volatile RefFmul)(float, float) = fastpowf_fmul;
static float (*volatile RefPaper)(float, float) = fastpowf;
static float (*volatile RefTotal)(float, float) = fastpowf_total;
static float (*volatile RefPoly3)(float, float) = fastpowf_poly3;
static float (*volatile RefPoly6)(float, float) = fastpowf_poly6;

int main(int argc, char **argv) {
  (void)argc;
  (void)argv;
#if defined(__x86_64__) && defined(FASTPOW_NEEDS)
  __builtin_cpu_init();
  if (!__builtin_cpu_supports(FASTPOW_NEEDS)) {
    printf(FASTPOW_CHECK_NAME ": this CPU has no %s: skipped\n", FASTPOW_NEEDS);
    return 77;
  }
#endif
  float *X = malloc(sizeof(float) * N), *S = malloc(sizeof(float) * N);
  float *Same = malloc(sizeof(float) * N), *Out = malloc(sizeof(float) * N);
  for (int I = 0; I < N; ++I) {
    uint32_t R = rnd();
    X[I] = I < N / 2 ? fromBits((uint32_t)((uint64_t)I * 0x3F800001u / (N / 2)))
           : I % 4 ? fromBits(R % 0x3F800001u)
                   : fromBits(R); /* any float: NaNs, infinities, negatives */
    S[I] = I % 8 ? (float)(rnd() % 25600) / 100.f : fromBits(rnd());
  }
  float Shininess = 23.7f;
  for (int I = 0; I < N; ++I)
    Same[I] = Shininess;

  row_fmul(Out, X, Shininess, N);
  compare("row_fmul", Out, X, Same, RefFmul);
  row_fmul_per_element(Out, X, S, N);
  compare("row_fmul_per_element", Out, X, S, RefFmul);
  for (int I = 0; I < N; ++I)
    Same[I] = 10.5f;
  row_fmul_const(Out, X, N);
  compare("row_fmul_const", Out, X, Same, RefFmul);
  for (int I = 0; I < N; ++I)
    Same[I] = Shininess;
  row_paper(Out, X, Shininess, N);
  compare("row_paper", Out, X, Same, RefPaper);
  row_total(Out, X, S, N);
  compare("row_total", Out, X, S, RefTotal);
  row_poly3(Out, X, Shininess, N);
  compare("row_poly3", Out, X, Same, RefPoly3);
  row_poly6(Out, X, Shininess, N);
  compare("row_poly6", Out, X, Same, RefPoly6);
  printf(FASTPOW_CHECK_NAME ": %lu results checked against the scalar reference, %lu mismatches\n",
         Checked, Mismatches);
  return Mismatches != 0;
}
