//===- tools/accuracy/Accuracy.cpp - Error of the reference on a dense grid ===//
//
// fastpow-accuracy [s-step] [s-max] [x-stride]: the largest |fastpow - pow|
// (pow in double) for s = 0, step, ..., s-max and every x-stride-th float
// in [0.125, 1), where the worst errors lie (Fig. 10: small s, x near 1).
// Defaults reproduce the dense-grid figure of docs/ACCURACY.md.
//
//===----------------------------------------------------------------------===//

#include "fastpow/fastpow.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

int main(int argc, char **argv) {
  double Step = argc > 1 ? std::atof(argv[1]) : 0.005;
  double Max = argc > 2 ? std::atof(argv[2]) : 16.0;
  unsigned Stride = argc > 3 ? unsigned(std::atoi(argv[3])) : 61;
  if (!(Step > 0) || !(Max >= 0) || Max >= 256 || Stride == 0) {
    std::fprintf(stderr, "usage: fastpow-accuracy [s-step > 0] [s-max < 256] "
                         "[x-stride > 0]\n");
    return 2;
  }
  double Worst = 0;
  float WorstX = 0, WorstS = 0;
  const uint32_t Lo = 0x3E000000, Hi = 0x3F800000; // [0.125, 1)
  for (long I = 0; I * Step <= Max; ++I) {
    float S = float(I * Step);
    for (uint32_t B = Lo; B < Hi; B += Stride) {
      float X;
      std::memcpy(&X, &B, sizeof X);
      double E = std::fabs(double(fastpowf(X, S)) - std::pow(double(X), double(S)));
      if (E > Worst) {
        Worst = E;
        WorstX = X;
        WorstS = S;
      }
    }
  }
  std::printf("s in [0, %g] step %g, every %u-th float in [0.125, 1): max abs "
              "error %.6f at x = %.8g, s = %.8g (paper: %.6f)\n",
              Max, Step, Stride, Worst, WorstX, WorstS, FASTPOW_PAPER_MAX_ABS_ERROR);
  return 0;
}
