//===- test/unit/VectorAbiTest.cpp - Every exported vector variant ---------===//
//
// Each vector-function ABI variant the runtime exports (runtime/vector_abi_*),
// unmasked and masked, against its scalar entry point lane by lane, on the
// ISAs this CPU runs (the others are reported as skipped): bases in [0, 1]
// and every other kind of float, specular and arbitrary exponents, mixed in
// a vector and, for the total form's fast path, not.
//
//===----------------------------------------------------------------------===//

#include "fastpow/fastpow.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

#if defined(__x86_64__)
#include <immintrin.h>

namespace {

using Scalar = float (*)(float, float);

uint32_t bits(float F) {
  uint32_t B;
  std::memcpy(&B, &F, 4);
  return B;
}

struct Inputs {
  std::vector<float> X, S;
  Inputs() {
    std::mt19937 G(26);
    for (int I = 0; I < (1 << 19); ++I) {
      uint32_t R = G();
      float X1, S1;
      // A quarter of the 16-lane blocks lie wholly in [0, 1] x (0, 256), where
      // the total form's variants take the fmul body.
      bool Clamped = I / 16 % 4 == 1;
      uint32_t XB = I % 4 || Clamped ? R % 0x3F800001u : R;
      std::memcpy(&X1, &XB, 4);
      uint32_t SB = G();
      std::memcpy(&S1, &SB, 4);
      X.push_back(X1);
      S.push_back(Clamped ? float(G() % 25599 + 1) / 100.f
                          : I % 8 ? float(G() % 25600) / 100.f : S1);
    }
  }
};
const Inputs &inputs() {
  static Inputs In;
  return In;
}

/// Runs \p Lanes-wide \p Call over the inputs; counts lanes unlike \p Ref.
template <int Lanes, class CallFn>
unsigned long mismatches(CallFn Call, Scalar Ref) {
  const Inputs &In = inputs();
  unsigned long Bad = 0;
  for (size_t I = 0; I + Lanes <= In.X.size(); I += Lanes) {
    float Out[Lanes];
    Call(&In.X[I], &In.S[I], Out);
    for (int K = 0; K < Lanes; ++K)
      Bad += bits(Out[K]) != bits(Ref(In.X[I + K], In.S[I + K]));
  }
  return Bad;
}

} // namespace

// The variants, as the ABI declares them.
extern "C" {
#define DECLARE(name)                                                          \
  __m128 _ZGVbN4vv_##name(__m128, __m128);                                     \
  __m128 _ZGVbM4vv_##name(__m128, __m128, __m128);                             \
  __m256 _ZGVcN8vv_##name(__m256, __m256);                                     \
  __m256 _ZGVcM8vv_##name(__m256, __m256, __m256);                             \
  __m256 _ZGVdN8vv_##name(__m256, __m256);                                     \
  __m256 _ZGVdM8vv_##name(__m256, __m256, __m256);                             \
  __m512 _ZGVeN16vv_##name(__m512, __m512);                                    \
  __m512 _ZGVeM16vv_##name(__m512, __m512, unsigned);
DECLARE(fastpowf_fmul)
DECLARE(fastpowf)
DECLARE(fastpowf_total)
DECLARE(fastpowf_poly3)
DECLARE(fastpowf_poly4)
DECLARE(fastpowf_poly5)
DECLARE(fastpowf_poly6)
}

// One ISA's four calls of a function (unmasked; masked, every lane on).
#define ISA_CALLS(name)                                                        \
  __attribute__((target("sse2"))) void b_##name(const float *X, const float *S, float *O) { \
    _mm_storeu_ps(O, _ZGVbN4vv_##name(_mm_loadu_ps(X), _mm_loadu_ps(S)));     \
  }                                                                            \
  __attribute__((target("sse2"))) void bm_##name(const float *X, const float *S, float *O) { \
    _mm_storeu_ps(O, _ZGVbM4vv_##name(_mm_loadu_ps(X), _mm_loadu_ps(S),       \
                                      _mm_castsi128_ps(_mm_set1_epi32(-1))));  \
  }                                                                            \
  __attribute__((target("avx"))) void c_##name(const float *X, const float *S, float *O) { \
    _mm256_storeu_ps(O, _ZGVcN8vv_##name(_mm256_loadu_ps(X), _mm256_loadu_ps(S))); \
  }                                                                            \
  __attribute__((target("avx"))) void cm_##name(const float *X, const float *S, float *O) { \
    _mm256_storeu_ps(O, _ZGVcM8vv_##name(_mm256_loadu_ps(X), _mm256_loadu_ps(S), \
                                         _mm256_castsi256_ps(_mm256_set1_epi32(-1)))); \
  }                                                                            \
  __attribute__((target("avx2"))) void d_##name(const float *X, const float *S, float *O) { \
    _mm256_storeu_ps(O, _ZGVdN8vv_##name(_mm256_loadu_ps(X), _mm256_loadu_ps(S))); \
  }                                                                            \
  __attribute__((target("avx2"))) void dm_##name(const float *X, const float *S, float *O) { \
    _mm256_storeu_ps(O, _ZGVdM8vv_##name(_mm256_loadu_ps(X), _mm256_loadu_ps(S), \
                                         _mm256_castsi256_ps(_mm256_set1_epi32(-1)))); \
  }                                                                            \
  __attribute__((target("avx512f"))) void e_##name(const float *X, const float *S, float *O) { \
    _mm512_storeu_ps(O, _ZGVeN16vv_##name(_mm512_loadu_ps(X), _mm512_loadu_ps(S))); \
  }                                                                            \
  __attribute__((target("avx512f"))) void em_##name(const float *X, const float *S, float *O) { \
    _mm512_storeu_ps(O, _ZGVeM16vv_##name(_mm512_loadu_ps(X), _mm512_loadu_ps(S), 0xFFFFu)); \
  }
namespace {
ISA_CALLS(fastpowf_fmul)
ISA_CALLS(fastpowf)
ISA_CALLS(fastpowf_total)
ISA_CALLS(fastpowf_poly3)
ISA_CALLS(fastpowf_poly4)
ISA_CALLS(fastpowf_poly5)
ISA_CALLS(fastpowf_poly6)
} // namespace

#define VARIANT_TEST(name)                                                     \
  TEST(VectorAbi, name##EveryVariantIsTheScalarFunction) {                     \
    __builtin_cpu_init();                                                      \
    Scalar Ref = name;                                                         \
    EXPECT_EQ(mismatches<4>(b_##name, Ref), 0u);                               \
    EXPECT_EQ(mismatches<4>(bm_##name, Ref), 0u);                              \
    if (__builtin_cpu_supports("avx")) {                                       \
      EXPECT_EQ(mismatches<8>(c_##name, Ref), 0u);                             \
      EXPECT_EQ(mismatches<8>(cm_##name, Ref), 0u);                            \
    }                                                                          \
    if (__builtin_cpu_supports("avx2")) {                                      \
      EXPECT_EQ(mismatches<8>(d_##name, Ref), 0u);                             \
      EXPECT_EQ(mismatches<8>(dm_##name, Ref), 0u);                            \
    }                                                                          \
    if (__builtin_cpu_supports("avx512f")) {                                   \
      EXPECT_EQ(mismatches<16>(e_##name, Ref), 0u);                            \
      EXPECT_EQ(mismatches<16>(em_##name, Ref), 0u);                           \
    }                                                                          \
  }
VARIANT_TEST(fastpowf_fmul)
VARIANT_TEST(fastpowf)
VARIANT_TEST(fastpowf_total)
VARIANT_TEST(fastpowf_poly3)
VARIANT_TEST(fastpowf_poly4)
VARIANT_TEST(fastpowf_poly5)
VARIANT_TEST(fastpowf_poly6)

#endif // __x86_64__
