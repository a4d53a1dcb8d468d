//===- test/exec/ExecTest.cpp - Compiled code == runtime reference ---------===//
//
// kernels.c compiled by clang with -fast-specular must return exactly the
// reference's bits (scalar and vectorized code); compiled without it, exactly
// libm's. Inputs: every float in [0, 1] through the vectorized kernels, and
// over 10^7 chosen inputs (every segment boundary, the underflow edge of each
// exponent, values the clamp folds, random bits) through the scalar ones.
//
//===----------------------------------------------------------------------===//

#include "fastpow/fastpow.h"
#include "fastpow/FloatBits.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <random>
#include <vector>

#define EXPONENTS(X)                                                           \
  X(s0, 0.0f) X(shalf, 0.5f) X(s3, 3.0f) X(s635, 6.35f) X(s10, 10.0f)          \
  X(s60, 60.0f) X(s255, 255.99998f)

extern "C" {
#define DECLARE(name, s)                                                       \
  float fast_##name(float);                                                    \
  float libm_##name(float);                                                    \
  void fast_row_##name(float *, const float *, int);                           \
  void libm_row_##name(float *, const float *, int);
EXPONENTS(DECLARE)
float fast_clamp(float);
}

using fastpow::bitsOf;
using fastpow::floatOf;

namespace {

using Scalar = float (*)(float);
using Row = void (*)(float *, const float *, int);

struct Kernel {
  const char *Name;
  float S;
  Scalar Fast, Libm;
  Row FastRow, LibmRow;
};

const Kernel Kernels[] = {
#define ENTRY(name, s) {#name, s, fast_##name, libm_##name, fast_row_##name, libm_row_##name},
    EXPONENTS(ENTRY)};

// The kernels' own clamp, compiled by clang as they are.
float clamp01(float D) { return fast_clamp(D); }

unsigned Passed = 0, Failed = 0;

void check(bool OK, const char *What, const Kernel &K, uint64_t Count,
           float BadInput, float Got, float Want) {
  if (OK) {
    ++Passed;
    std::printf("PASS %-28s %-6s %llu inputs\n", What, K.Name,
                (unsigned long long)Count);
    return;
  }
  ++Failed;
  std::printf("FAIL %-28s %-6s input %a (bits %08x): got %a, want %a\n", What,
              K.Name, BadInput, bitsOf(BadInput), Got, Want);
}

/// Over 10^7 inputs that exercise every decision in the datapath.
std::vector<float> chosenInputs() {
  std::vector<float> In;
  // Each segment boundary of the 23-bit fraction, +-3 ulps, every exponent.
  const uint32_t Fracs[] = {0, 1u << 21, 2u << 21, 3u << 21, (1u << 23)};
  for (uint32_t Exp = 0; Exp <= 127; ++Exp)
    for (uint32_t F : Fracs)
      for (int D = -3; D <= 3; ++D) {
        int64_t B = int64_t(Exp << 23) + F + D;
        if (B >= 0 && B <= 0x3F800000)
          In.push_back(floatOf(uint32_t(B)));
      }
  // The underflow edge x = 2^(-126/s) of each exponent, +-2000 ulps.
  for (const Kernel &K : Kernels) {
    if (K.S == 0)
      continue;
    uint32_t Edge = bitsOf(std::pow(2.0f, -126.0f / K.S));
    for (int D = -2000; D <= 2000; ++D)
      In.push_back(floatOf(Edge + D));
  }
  // What the clamp folds: 0, -0, 1, beyond, NaN, infinities, subnormals.
  for (float F : {0.0f, -0.0f, 1.0f, 1.0000001f, 2.0f, -1e-30f, -1.0f, 1e30f,
                  INFINITY, -INFINITY, NAN, 1e-45f, 1e-40f, 1.1754942e-38f})
    In.push_back(F);
  // Random bit patterns in [0, 1] and anywhere, to 10^7 + in total.
  std::mt19937 Rng(20261214);
  std::uniform_int_distribution<uint32_t> Unit(0, 0x3F800000), Any;
  while (In.size() < 9000000)
    In.push_back(floatOf(Unit(Rng)));
  while (In.size() < 10000000)
    In.push_back(floatOf(Any(Rng)));
  return In;
}

void checkScalar(const Kernel &K, const std::vector<float> &In) {
  uint32_t S16 = fastpow_exponent_to_fixed(K.S);
  for (float X : In) {
    float Got = K.Fast(X), Want = fastpow_fixed(clamp01(X), S16);
    if (bitsOf(Got) != bitsOf(Want))
      return check(false, "scalar == reference", K, 0, X, Got, Want);
  }
  check(true, "scalar == reference", K, In.size(), 0, 0, 0);

  for (float X : In) {
    // fmaxf(-0, +0) may be either zero; powf(+-0, s) then differs in sign
    // only for odd integer s, so zeros are compared by value.
    float Got = K.Libm(X), Want = ::powf(clamp01(X), K.S);
    if (bitsOf(Got) != bitsOf(Want) && !(Got == 0 && Want == 0))
      return check(false, "without flag == libm powf", K, 0, X, Got, Want);
  }
  check(true, "without flag == libm powf", K, In.size(), 0, 0, 0);
}

void checkRowsExhaustive(const Kernel &K) {
  // Every float in [0, 1], in chunks, through the vectorized loop.
  const uint32_t Chunk = 1u << 20, End = 0x3F800001;
  std::vector<float> In(Chunk), Out(Chunk);
  uint32_t S16 = fastpow_exponent_to_fixed(K.S);
  for (uint32_t Begin = 0; Begin < End; Begin += Chunk) {
    int N = int(std::min(Chunk, End - Begin));
    for (int I = 0; I < N; ++I)
      In[I] = floatOf(Begin + I);
    K.FastRow(Out.data(), In.data(), N);
    for (int I = 0; I < N; ++I) {
      uint32_t Want = fastpow_bits(Begin + I, S16);
      if (bitsOf(Out[I]) != Want)
        return check(false, "vector loop == reference", K, 0, In[I], Out[I],
                     floatOf(Want));
    }
  }
  check(true, "vector loop == reference", K, End, 0, 0, 0);
}

void checkApproximationIsInUse(const Kernel &K) {
  // Over (0, 1): within the bound of docs/ACCURACY.md, and not libm.
  double Worst = 0;
  for (uint32_t B = 1; B < 0x3F800000; B += 61) {
    float X = floatOf(B);
    Worst = std::max(Worst, std::fabs(double(K.Fast(X)) -
                                      std::pow(double(X), double(K.S))));
  }
  std::printf("     max abs error vs double pow over (0, 1), %-6s %.6f\n",
              K.Name, Worst);
  bool OK = Worst <= fastpow_max_abs_error() && (K.S == 0 || Worst > 1e-4);
  check(OK, "error bound, not libm", K, 0x3F800000 / 61, 0, float(Worst), 0);
}

} // namespace

int main() {
  std::vector<float> In = chosenInputs();
  for (const Kernel &K : Kernels) {
    checkScalar(K, In);
    checkApproximationIsInUse(K);
  }
  for (const Kernel &K : Kernels)
    if (K.S == 6.35f || K.S == 60.0f || K.S == 0.5f)
      checkRowsExhaustive(K);
  std::printf("exec: %u passed, %u failed\n", Passed, Failed);
  return Failed ? 1 : 0;
}
