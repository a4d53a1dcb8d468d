// Checks that the older project's shading was compiled with the plugin:
// its results are the runtime reference's bits, and differ from libm's.
#include <fastpow/fastpow.h>

#include <cmath>
#include <cstdio>
#include <vector>

void shadeSpecular(float *out, const float *cosAlpha, int n);

FASTPOW_DISABLE int main() {
  const int N = 4097;
  std::vector<float> In(N), Out(N);
  for (int I = 0; I < N; ++I)
    In[I] = I / 4096.0f;
  shadeSpecular(Out.data(), In.data(), N);
  int Differ = 0;
  for (int I = 0; I < N; ++I) {
    float Want = fastpowf_fmul(In[I], 24.6f);
    if (Out[I] != Want) {
      std::printf("x = %a: got %a, the reference %a\n", In[I], Out[I], Want);
      return 1;
    }
    Differ += Out[I] != std::pow(In[I], 24.6f);
  }
  if (!Differ) {
    std::printf("every result equals libm's powf: the plugin did not run\n");
    return 1;
  }
  std::printf("legacy example: the reference's bits at %d bases (%d differ from libm)\n", N, Differ);
  return 0;
}
