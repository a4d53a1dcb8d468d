/* xfastpow code run from a constructor, before main and before the user's
 * other start-up code: the runtime's handler is installed first (its
 * constructor's priority), so it already emulates. Exits nonzero on a
 * wrong result; dies by SIGILL if the handler came too late. */
#include <stdio.h>
#include <string.h>

#include "fastpow/fastpow.h"

void xk_row_clamped(float *restrict out, const float *restrict in, int n);

static float In[4] = {0.f, 0.25f, 0.9f, 1.f}, Out[4];

__attribute__((constructor)) static void shadeEarly(void) { xk_row_clamped(Out, In, 4); }

int main(void) {
  int Paper = fastpow_rung_find("paper"), Bad = 0;
  for (int I = 0; I < 4; ++I) {
    float Want = fastpowf_rung(Paper, In[I], 20.5f);
    Bad += memcmp(&Want, &Out[I], sizeof Want) != 0;
  }
  printf("early constructor: %d of 4 results differ\n", Bad);
  return Bad != 0;
}
