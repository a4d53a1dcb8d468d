/* Checks, from the installed package, that the shading code was compiled
 * with the plugin: its results are the runtime reference's bits, and differ
 * from libm's. */
#include <fastpow/fastpow.h>

#include <math.h>
#include <stdio.h>

void shade_specular(float *restrict out, const float *restrict cos_alpha, int n);

/* The whole target is compiled with -fast-specular; this function opts out,
 * so its powf is libm's. */
FASTPOW_DISABLE int main(void) {
  enum { N = 4097 };
  static float in[N], out[N];
  for (int i = 0; i < N; ++i)
    in[i] = i / 4096.0f;
  shade_specular(out, in, N);
  int differ = 0;
  for (int i = 0; i < N; ++i) {
    float x = in[i];
    float got = out[i], want = fastpowf_fmul(x, 24.6f);
    if (got != want) {
      printf("x = %a: got %a, the reference %a\n", x, got, want);
      return 1;
    }
    differ += got != powf(x, 24.6f);
  }
  if (!differ) {
    printf("every result equals libm's powf: the plugin did not run\n");
    return 1;
  }
  printf("install example: the reference's bits at 4097 bases (%d differ from libm)\n", differ);
  return 0;
}
