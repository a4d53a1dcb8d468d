/* The Fortran routines of shade.f90, scalar.f90 and total.f90, compiled by
 * flang with the plugin, against the runtime, every result bit for bit:
 * 1e6 bases (in [0, 1], below and above it; any float for the total form)
 * and exponents (the specular range, 0, beyond 65536; any float for the
 * total form). Where the guard's facts fail (s outside (0, 65536)) the
 * call is libm's powf, which is the reference there. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check_bits.h"
#include "fastpow/fastpow.h"

void fortran_shade_row(int n, const float *x, float s, float *y);
void fortran_shade_row_const(int n, const float *x, float *y);
void fortran_shade_row_per_element(int n, const float *x, const float *s, float *y);
float fortran_shade_one(float x, float s);
void fortran_shade_row_total(int n, const float *x, const float *s, float *y);

enum { N = 1000000 };
static unsigned long Checked, Mismatches;

static void expect(const char *Name, int I, float X, float S, float Got, float Want) {
  ++Checked;
  if (bits(Got) != bits(Want) && ++Mismatches <= 10)
    printf("MISMATCH %s[%d]: x=%a s=%a got=%a want=%a\n", Name, I, X, S, Got, Want);
}

static float clamp01(float X) { return X < 0.f ? 0.f : X > 1.f ? 1.f : X; }
/* The guarded fmul sequence: the runtime's bits where 0 < s < 65536. */
static float guarded(float X, float S) {
  return S > 0.f && S < 65536.f ? fastpowf_fmul(X, S) : powf(X, S);
}

int main(void) {
  float *X = malloc(sizeof(float) * N), *S = malloc(sizeof(float) * N);
  float *AnyX = malloc(sizeof(float) * N), *AnyS = malloc(sizeof(float) * N);
  float *Y = malloc(sizeof(float) * N);
  for (int I = 0; I < N; ++I) {
    X[I] = (float)((int)(rnd() % 1400001) - 200000) / 1e6f; /* [-0.2, 1.2] */
    S[I] = I % 16 == 0 ? 0.f : I % 16 == 1 ? 70000.f : (float)(rnd() % 25600) / 100.f;
    AnyX[I] = I % 2 ? fromBits(rnd()) : X[I];
    AnyS[I] = I % 3 ? fromBits(rnd()) : S[I];
  }
  const float Shininess[] = {23.7f, 1.0f, 0.5f, 200.f, 0.f};
  for (unsigned K = 0; K < sizeof(Shininess) / sizeof(Shininess[0]); ++K) {
    fortran_shade_row(N, X, Shininess[K], Y);
    for (int I = 0; I < N; ++I)
      expect("shade_row", I, X[I], Shininess[K], Y[I], guarded(clamp01(X[I]), Shininess[K]));
  }
  fortran_shade_row_const(N, X, Y);
  for (int I = 0; I < N; ++I)
    expect("shade_row_const", I, X[I], 10.5f, Y[I], fastpowf_fmul(clamp01(X[I]), 10.5f));
  /* Clamped from below only: above 1 the guard calls powf. */
  fortran_shade_row_per_element(N, X, S, Y);
  for (int I = 0; I < N; ++I) {
    float B = X[I] < 0.f ? 0.f : X[I];
    expect("shade_row_per_element", I, X[I], S[I], Y[I], B <= 1.f ? guarded(B, S[I]) : powf(B, S[I]));
  }
  for (int I = 0; I < N; ++I)
    expect("shade_one", I, X[I], S[I], fortran_shade_one(X[I], S[I]), guarded(clamp01(X[I]), S[I]));
  fortran_shade_row_total(N, AnyX, AnyS, Y);
  for (int I = 0; I < N; ++I)
    expect("shade_row_total", I, AnyX[I], AnyS[I], Y[I], fastpowf_total(AnyX[I], AnyS[I]));
  printf("fortran: %lu results checked against the runtime, %lu mismatches\n", Checked, Mismatches);
  return Mismatches != 0;
}
