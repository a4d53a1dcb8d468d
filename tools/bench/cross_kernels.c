/* The bench's loop shapes for tools/bench/cross_counts.py: the chosen one
 * runs once over n of 4096 elements, everything else over all 4096, so that
 * under qemu the instructions executed for n elements minus those for none
 * are the loop's alone. Bases in [0, 1] (the in-domain rows of the bench);
 * exponents 6.35 or per material. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static inline float clamp01(float x) { return fmaxf(fminf(x, 1.f), 0.f); }

__attribute__((noinline)) void clamped(float *restrict o, const float *restrict a, int n) {
  for (int i = 0; i < n; ++i) o[i] = powf(clamp01(a[i]), 6.35f);
}
__attribute__((noinline)) void invariant(float *restrict o, const float *restrict a, int n, float s) {
  for (int i = 0; i < n; ++i) o[i] = powf(clamp01(a[i]), s);
}
__attribute__((noinline)) void per_element(float *restrict o, const float *restrict a,
                                           const int *restrict m, const float *sh, int n) {
  for (int i = 0; i < n; ++i) o[i] = powf(clamp01(a[i]), sh[m[i]]);
}
__attribute__((noinline)) void below_only(float *restrict o, const float *restrict a, int n) {
  for (int i = 0; i < n; ++i) o[i] = powf(fmaxf(a[i], 0.f), 23.7f);
}
__attribute__((noinline)) void int35(float *restrict o, const float *restrict a, int n) {
  for (int i = 0; i < n; ++i) o[i] = powf(clamp01(a[i]), 35.f);
}
__attribute__((noinline)) void unclamped(float *restrict o, const float *restrict a, int n) {
  for (int i = 0; i < n; ++i) o[i] = powf(a[i], 20.3f);
}

int main(int argc, char **argv) {
  if (argc != 3)
    return 2;
  enum { Size = 4096 };
  int n = atoi(argv[2]);
  if (n < 0 || n > Size)
    return 2;
  static float a[Size], o[Size];
  static int m[Size];
  static const float sh[4] = {6.35f, 23.7f, 60.f, 120.5f};
  for (int i = 0; i < Size; ++i) {
    a[i] = (float)((i * 2654435761u) % 1000003u) / 1000003.f;
    m[i] = i & 3;
  }
  const char *k = argv[1];
  if (!strcmp(k, "clamped")) clamped(o, a, n);
  else if (!strcmp(k, "invariant")) invariant(o, a, n, sh[argc & 3]);
  else if (!strcmp(k, "per_element")) per_element(o, a, m, sh, n);
  else if (!strcmp(k, "below_only")) below_only(o, a, n);
  else if (!strcmp(k, "int35")) int35(o, a, n);
  else if (!strcmp(k, "unclamped")) unclamped(o, a, n);
  else return 2;
  float sum = 0.f;
  for (int i = 0; i < Size; ++i) sum += o[i];
  printf("%g\n", sum);
  return 0;
}
