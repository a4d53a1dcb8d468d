//===- test/unit/DispatchTest.cpp - The entry points' forms agree --------===//
//
// On x86-64 each float entry point is an ifunc choosing a form for the CPU
// (runtime/dispatch_x86.cpp): its lane form for AVX-512VL or SSE4.1, else the
// scalar code. Every form against the scalar one, on the forms this CPU
// runs (the others are reported as skipped): every float base in [0, 1] at
// a stride against specular exponents, then arbitrary bits for both.
//
//===----------------------------------------------------------------------===//

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <random>

#if defined(FASTPOW_LANE_DISPATCH)

extern "C" {
#define FASTPOW_ENTRY_POINT(NAME, BODY)                                                     \
  float fastpow_scalar_##NAME(float, float);                                                \
  float fastpow_lane_sse41_##NAME(float, float);                                            \
  float fastpow_lane_avx512_##NAME(float, float);
#include "fastpow/VectorVariants.def"
}

namespace {

using EntryPoint = float (*)(float, float);
struct Forms {
  const char *Name;
  EntryPoint Scalar, SSE41, AVX512;
};
const Forms AllForms[] = {
#define FASTPOW_ENTRY_POINT(NAME, BODY)                                                     \
  {#NAME, fastpow_scalar_##NAME, fastpow_lane_sse41_##NAME, fastpow_lane_avx512_##NAME},
#include "fastpow/VectorVariants.def"
};

uint32_t bits(float F) {
  uint32_t B;
  std::memcpy(&B, &F, 4);
  return B;
}
float fromBits(uint32_t B) {
  float F;
  std::memcpy(&F, &B, 4);
  return F;
}

/// Mismatches of \p Form against the scalar form of \p F.
uint64_t mismatches(const Forms &F, EntryPoint Form) {
  uint64_t Bad = 0;
  auto Check = [&](float X, float S) {
    uint32_t Want = bits(F.Scalar(X, S)), Got = bits(Form(X, S));
    if (Got != Want && ++Bad <= 5)
      ADD_FAILURE() << F.Name << "(" << X << " [0x" << std::hex << bits(X) << "], " << S
                    << " [0x" << bits(S) << "]): 0x" << Got << " against the scalar form's 0x"
                    << Want;
  };
  const float Exponents[] = {0.f, 1e-30f, 0.5f, 1.f, 2.f, 10.5f, 23.7f, 100.f, 255.99998f,
                             1425.f, 65535.f, 70000.f, -3.f};
  for (float S : Exponents)
    for (uint32_t B = 0; B <= 0x3F800000u; B += 509)
      Check(fromBits(B), S);
  std::mt19937 G(32);
  for (int I = 0; I < (1 << 20); ++I)
    Check(fromBits(G()), I % 2 ? fromBits(G()) : float(G() % 25600) / 100.f);
  return Bad;
}

void checkForm(bool Runs, const char *ISA, EntryPoint Forms::*Form) {
  if (!Runs)
    GTEST_SKIP() << "this CPU has no " << ISA;
  for (const Forms &F : AllForms)
    EXPECT_EQ(mismatches(F, F.*Form), 0u) << F.Name << "'s " << ISA << " form";
}

TEST(Dispatch, SSE41LanesAreTheScalarForm) {
  __builtin_cpu_init();
  checkForm(__builtin_cpu_supports("sse4.1"), "SSE4.1", &Forms::SSE41);
}

TEST(Dispatch, AVX512LanesAreTheScalarForm) {
  __builtin_cpu_init();
  checkForm(__builtin_cpu_supports("avx512vl"), "AVX-512VL", &Forms::AVX512);
}

} // namespace

#endif
