//===- tools/demo/Demo.cpp - The shaded sphere, with and without Fastpow ---===//
//
// Renders the paper's scene (Figs. 11 and 12: S = 10 and S = 60) with the
// shading kernel compiled with and without -fast-specular, then prints the
// largest specular error, the largest 8-bit pixel difference, the PSNR
// (Eq. 11) and the speed-up, timed in this run.
//
//===----------------------------------------------------------------------===//

#include "fastpow/Chain.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

extern "C" {
void fast_shade10(float *, const float *, const float *, const float *, int);
void libm_shade10(float *, const float *, const float *, const float *, int);
void fast_shade60(float *, const float *, const float *, const float *, int);
void libm_shade60(float *, const float *, const float *, const float *, int);
void fast_shade10_5(float *, const float *, const float *, const float *, int);
void libm_shade10_5(float *, const float *, const float *, const float *, int);
}

namespace {

using ShadeFn = void (*)(float *, const float *, const float *, const float *,
                         int);

struct Scene {
  std::vector<float> Nx, Ny, Nz;
  int Pixels = 0;
};

/// A sphere filling a Size x Size image: unit normals of its visible pixels.
Scene sphere(int Size) {
  Scene S;
  for (int Y = 0; Y < Size; ++Y)
    for (int X = 0; X < Size; ++X) {
      float U = (2.f * X + 1) / Size - 1, V = 1 - (2.f * Y + 1) / Size;
      float R2 = U * U + V * V;
      if (R2 >= 1)
        continue;
      float W = std::sqrt(1 - R2), L = std::sqrt(U * U + V * V + W * W);
      S.Nx.push_back(U / L);
      S.Ny.push_back(V / L);
      S.Nz.push_back(W / L);
    }
  S.Pixels = int(S.Nx.size());
  return S;
}

double medianSeconds(ShadeFn Fn, const Scene &S, std::vector<float> &Out) {
  std::vector<double> Times;
  for (int Rep = 0; Rep < 31; ++Rep) {
    auto T0 = std::chrono::steady_clock::now();
    Fn(Out.data(), S.Nx.data(), S.Ny.data(), S.Nz.data(), S.Pixels);
    Times.push_back(std::chrono::duration<double>(
                        std::chrono::steady_clock::now() - T0).count());
  }
  std::nth_element(Times.begin(), Times.begin() + 15, Times.end());
  return Times[15];
}

} // namespace

int main() {
  const Scene S = sphere(1024);
  std::printf("Fastpow demo: Phong-shaded sphere, %d shaded pixels\n", S.Pixels);
  std::printf("%-6s %-15s %-15s %-15s %-9s %s\n", "S", "lowering",
              "max |spec err|", "max 8-bit diff", "PSNR dB", "speed-up");
  struct Variant {
    float Shininess;
    ShadeFn Fast, Libm;
    // What the pass makes of this exponent (its chain rule, Chain.h).
    const char *lowering() const {
      bool Chain = Shininess == std::floor(Shininess) &&
                   fastpow::chainMultiplies(unsigned(Shininess)) <=
                       fastpow::DefaultMaxChainMultiplies;
      return Chain ? "multiply chain" : "Fastpow";
    }
  };
  for (const Variant &V : {Variant{10.f, fast_shade10, libm_shade10},
                           Variant{10.5f, fast_shade10_5, libm_shade10_5},
                           Variant{60.f, fast_shade60, libm_shade60}}) {
    float Shininess = V.Shininess;
    std::vector<float> Fast(S.Pixels), Libm(S.Pixels);
    double TFast = medianSeconds(V.Fast, S, Fast);
    double TLibm = medianSeconds(V.Libm, S, Libm);
    double MaxErr = 0, SqErr = 0;
    int MaxDiff = 0;
    for (int I = 0; I < S.Pixels; ++I) {
      // Intensity is 255 * (... + 0.4 * spec): recover the specular error.
      MaxErr = std::max(MaxErr, std::fabs(double(Fast[I]) - Libm[I]) / (255.0 * 0.4));
      int A = int(std::lround(Fast[I])), B = int(std::lround(Libm[I]));
      MaxDiff = std::max(MaxDiff, std::abs(A - B));
      SqErr += double(A - B) * (A - B);
    }
    double Mse = SqErr / S.Pixels;
    double Psnr = Mse == 0 ? INFINITY : 10 * std::log10(255.0 * 255.0 / Mse);
    std::printf("%-6g %-15s %-15.6f %-15d %-9.2f %.2fx\n", Shininess, V.lowering(),
                MaxErr, MaxDiff, Psnr, TLibm / TFast);
  }
  std::printf("(paper: max error 0.019217, PSNR above 40 dB; speed-up is libm "
              "time / fast time, median of 31 runs in this process)\n");
  return 0;
}
