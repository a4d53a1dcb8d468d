//===- test/unit/VariantsTest.cpp - The wide, double, total and chain forms ===//

#include "fastpow/Chain.h"
#include "fastpow/Datapath.h"
#include "fastpow/FloatBits.h"
#include "fastpow/ScalarOps.h"
#include "fastpow/fastpow.h"

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <cstring>
#include <vector>

using namespace fastpow;

namespace {

double doubleOf(uint64_t B) {
  double D;
  std::memcpy(&D, &B, sizeof D);
  return D;
}

double maxErrorOverFloats(float (*Fn)(float, float), float S, uint32_t Stride) {
  double Worst = 0;
  for (uint32_t B = 1; B <= k::OneBits; B += Stride) {
    float X = floatOf(B);
    Worst = std::max(Worst, std::fabs(double(Fn(X, S)) - std::pow(double(X), double(S))));
  }
  return Worst;
}

TEST(Wide, ErrorForLargeExponents) {
  for (float S : {256.0f, 300.0f, 1000.0f, 4096.0f, 20000.0f, 65535.0f})
    EXPECT_LE(maxErrorOverFloats(fastpowf_wide, S, 101), fastpow_max_abs_error())
        << "s = " << S;
}

TEST(Wide, MonotonicAt1000) {
  uint32_t S = fastpow_exponent_to_fixed_wide(1000.0f);
  uint32_t Prev = 0;
  for (uint32_t B = 0; B <= k::OneBits; ++B) {
    uint32_t R = fastpow_wide_bits(B, S);
    ASSERT_GE(R, Prev) << "base bits " << std::hex << B;
    Prev = R;
  }
}

TEST(Wide, ExponentConversion) {
  EXPECT_EQ(fastpow_exponent_to_fixed_wide(256.0f), 256u << 16);
  EXPECT_EQ(fastpow_exponent_to_fixed_wide(1000.5f), (1000u << 16) + 0x8000);
  EXPECT_EQ(fastpow_exponent_to_fixed_wide(65535.0f), 65535u << 16);
  EXPECT_EQ(fastpow_exponent_to_fixed_wide(65536.0f), 0xFFFFFFFFu);
  EXPECT_EQ(fastpow_exponent_to_fixed_wide(6.35f), fastpow_exponent_to_fixed(6.35f));
}

TEST(Double, AgreesWithFloatOnFloats) {
  // A double that is a normal float takes exactly the float path's values.
  for (float S : {0.5f, 6.35f, 60.0f})
    for (uint32_t B = k::MinNormalBits; B <= k::OneBits; B += 31) {
      float X = floatOf(B);
      uint32_t S16 = fastpow_exponent_to_fixed(S);
      ASSERT_EQ(fastpow_f64_fixed(double(X), S16), double(fastpow_fixed(X, S16)))
          << "x = " << X << ", s = " << S;
    }
}

TEST(Double, ErrorIncludingTinyAndSubnormalBases) {
  // Bases down to 2^-1074, at the small exponents where x^s is not 0.
  for (double S : {0.00138, 0.01, 0.5, 6.35, 60.0}) {
    double Worst = 0;
    for (int E = -1074; E < 0; ++E)
      for (double M : {1.0, 1.3, 1.7}) {
        double X = std::ldexp(M, E);
        Worst = std::max(Worst, std::fabs(fastpow_f64(X, S) - std::pow(X, S)));
      }
    for (uint64_t B = 0x3FE0000000000000ull; B < 0x3FF0000000000000ull; B += 0x100000007ull)
      Worst = std::max(Worst, std::fabs(fastpow_f64(doubleOf(B), S) - std::pow(doubleOf(B), S)));
    EXPECT_LE(Worst, fastpow_max_abs_error()) << "s = " << S;
  }
  EXPECT_EQ(fastpow_f64(0.0, 3.5), 0.0);
  // A nonzero double exponent below float's range is not s = 0.
  EXPECT_EQ(fastpow_f64(0.0, 1e-300), 0.0);
  EXPECT_NEAR(fastpow_f64(0.5, 1e-300), 1.0, 1e-4);
  EXPECT_EQ(fastpow_f64(0.0, 0.0), 1.0);
  EXPECT_EQ(fastpow_f64(1.0, 3.5), 1.0);
}

TEST(Total, SpecialCasesAreExactlyPowf) {
  const float Xs[] = {0.0f, -0.0f, 1.0f, -1.0f, INFINITY, -INFINITY, NAN,
                      -2.0f, -0.5f, 0.5f, 2.0f, 1e-45f, -1e-45f, 3e38f};
  const float Ss[] = {0.0f, -0.0f, 1.0f, -1.0f, 2.0f, 3.0f, -3.0f, 0.5f, -0.5f,
                      INFINITY, -INFINITY, NAN, 6.35f, -6.35f, 1e10f, 16777217.0f};
  for (float X : Xs)
    for (float S : Ss) {
      float Want = std::pow(X, S), Got = fastpowf_total(X, S);
      bool Special = std::isnan(X) || std::isnan(S) || std::isinf(X) ||
                     std::isinf(S) || X == 0 || S == 0 || std::fabs(X) == 1 ||
                     (X < 0 && std::trunc(S) != S);
      if (Special) {
        if (std::isnan(Want))
          EXPECT_TRUE(std::isnan(Got)) << "pow(" << X << ", " << S << ")";
        else
          EXPECT_EQ(bitsOf(Got), bitsOf(Want)) << "pow(" << X << ", " << S << ")";
      } else {
        EXPECT_EQ(std::signbit(Got), std::signbit(Want)) << "pow(" << X << ", " << S << ")";
      }
    }
}

TEST(Total, ErrorInTheUnitInterval) {
  for (float S : {0.5f, 6.35f, 100.0f, 255.0f, 1000.0f})
    EXPECT_LE(maxErrorOverFloats(fastpowf_total, S, 101), fastpow_max_abs_error())
        << "s = " << S;
}

TEST(Total, BasesJustAboveOneStayNearPow) {
  // Unit vectors' dot products round to 1.0000001: no visible artefact.
  for (float X : {1.0000001f, 1.0000002f, 1.000001f})
    for (float S : {1.5f, 6.35f, 60.0f, 255.0f, 1000.0f}) {
      double Want = std::pow(double(X), double(S));
      EXPECT_NEAR(fastpowf_total(X, S), Want, 0.02 * Want) << X << "^" << S;
    }
}

// pow(-0, s) and pow(-inf, s) are negative only for odd integer s: a
// non-integer s whose integer part is odd must not flip the sign.
TEST(Total, SignOnlyForOddIntegers) {
  EXPECT_EQ(bitsOf(fastpowf_total(-0.0f, 3.5f)), 0u);                  // +0
  EXPECT_EQ(fastpowf_total(-0.0f, -1.5f), INFINITY);                  // +inf
  EXPECT_EQ(fastpowf_total(-INFINITY, 3.25f), INFINITY);              // +inf
  EXPECT_EQ(bitsOf(fastpowf_total(-0.0f, 3.0f)), 0x80000000u);        // -0
  EXPECT_EQ(fastpowf_total(-INFINITY, 3.0f), -INFINITY);
  for (float S : {0.5f, 1.5f, 3.5f, 5.25f, 7.75f, 101.5f})
    for (float X : {-0.0f, -INFINITY})
      EXPECT_FALSE(std::signbit(fastpowf_total(X, S))) << X << "^" << S;
}

// No reciprocal: results from 2^126 to the top of float's range stay
// finite, those below 2^-126 of bases above 1 are subnormal rather than 0
// (below 1 they underflow to +0, as in the fmul core), and no
// intermediate is subnormal (so FTZ/DAZ cannot turn 1e38^0.25 into inf).
TEST(Total, WholeRangeOfResults) {
  EXPECT_NEAR(fastpowf_total(2.0f, 127.0f), 0x1p127, 0x1p127 * 1e-6);
  EXPECT_NEAR(fastpowf_total(FLT_MAX, 1.0f), FLT_MAX, FLT_MAX * 1e-6);
  EXPECT_NEAR(fastpowf_total(2.0f, -130.0f), 0x1p-130, 0x1p-130 * 1e-6);
  EXPECT_NEAR(fastpowf_total(-2.0f, -131.0f), -0x1p-131, 0x1p-131 * 1e-6);
  EXPECT_EQ(bitsOf(fastpowf_total(0.5f, 126.5f)), 0u);
  EXPECT_EQ(bitsOf(fastpowf_total(0.5f, 125.5f)), bitsOf(fastpowf_fmul(0.5f, 125.5f)));
  EXPECT_NEAR(fastpowf_total(1e38f, 0.25f), std::pow(1e38, 0.25), 1e9 * 0.05);
  EXPECT_EQ(fastpowf_total(4.0f, 65.0f), INFINITY);
  EXPECT_EQ(bitsOf(fastpowf_total(0.5f, 151.0f)), 0u);
  // Next to 1 the log is a series, good for any s: no saturation either.
  EXPECT_EQ(fastpowf_total(1.0f - 0x1p-24f, FLT_MAX), 0.0f);
  EXPECT_EQ(fastpowf_total(1.0f + 0x1p-23f, -FLT_MAX), 0.0f);
}

// On [+0, 1] with s in (0, 65536), the fmul core's domain, the total form
// is fastpowf_fmul bit for bit: a vector whose lanes all lie there takes
// the fmul core's sequence alone (DESIGN.md), and so do the runtime's entry
// points. The branch-free form against the fmul core: every subnormal and
// the 2^21 floats below 1 (where the total form's series would start) for
// two exponents, a stride of the rest for many, and the ends of the range;
// then the entry point, which takes the fast path, against the branch-free form.
TEST(Total, IsTheFmulCoreOnItsDomain) {
  ScalarOps O;
  auto Check = [&](uint32_t B, float S) {
    ASSERT_TRUE(totalIsFmul(O, B, bitsOf(S))) << "x bits " << B << " s " << S;
    uint32_t Total = fastpowTotalBits(O, B, bitsOf(S));
    ASSERT_EQ(Total, fastpowFmulBits(O, B, S)) << "x bits " << B << " s " << S;
    ASSERT_EQ(bitsOf(fastpowf_total(floatOf(B), S)), Total) << "x bits " << B << " s " << S;
  };
  for (float S : {0.75f, 6.35f})
    for (uint32_t B = 0; B <= k::MinNormalBits; ++B)
      Check(B, S);
  for (float S : {0x1p-20f, 0.3f, 1.0f, 23.7f, 65535.996f})
    for (uint32_t B = k::OneBits - (1u << 21); B <= k::OneBits; ++B)
      Check(B, S);
  for (float S : {0x1p-149f, 0x1p-20f, 0.3f, 0.999f, 1.0f, 1.25f, 6.35f, 10.0f, 23.7f, 60.0f,
                  126.0f, 255.5f, 1000.0f, 4096.0f, 40000.0f, 65535.996f})
    for (uint32_t B = 0; B <= k::OneBits; B += 4099)
      Check(B, S);
  for (float S : {0x1p-149f, 1.0f, 65535.996f})
    for (uint32_t B : {0u, 1u, k::MinNormalBits, k::OneBits - 1, k::OneBits})
      Check(B, S);
}

// The fast path's domain ends where the identity is no longer claimed.
TEST(Total, FastPathDomainEnds) {
  ScalarOps O;
  const uint32_t Below1 = k::OneBits - 1, Above1 = k::OneBits + 1;
  for (uint32_t X : {0u, 1u, k::MinNormalBits, Below1, k::OneBits})
    for (float S : {0x1p-149f, 1.0f, 65535.996f})
      EXPECT_TRUE(totalIsFmul(O, X, bitsOf(S))) << X << " " << S;
  for (uint32_t X : {0x80000000u, 0x80000001u, Above1, 0x7F800000u, 0x7FC00000u, 0xBF800000u})
    EXPECT_FALSE(totalIsFmul(O, X, bitsOf(23.7f))) << X;
  for (float S : {0.0f, -0.0f, -1.0f, 65536.0f, 1e9f, INFINITY, NAN, -NAN})
    EXPECT_FALSE(totalIsFmul(O, bitsOf(0.5f), bitsOf(S))) << S;
}

// The bound on [0, 1] holds for every s, 65536 and far beyond included,
// where the last ulp of the segments' log next to 1 would not.
TEST(Total, BoundInTheUnitIntervalForEveryExponent) {
  double Worst = 0;
  for (float S : {65536.0f, 1e5f, 1e6f, 5.6e6f, 1e7f, 1e8f, 1e9f, 1e12f})
    for (uint32_t B = k::OneBits - 200000; B < k::OneBits; B += 7) {
      float X = floatOf(B);
      Worst = std::max(Worst, std::fabs(double(fastpowf_total(X, S)) -
                                        std::pow(double(X), double(S))));
    }
  EXPECT_LE(Worst, fastpow_max_abs_error());
}

// The relative bound outside [0, 1]: with d the largest error of the
// log's segments (in log2 units) and e the largest relative error of the
// 2^y segments, both found here over every fraction, x^s is within
// 2^(|s| d) (1 + e) - 1 of pow, relative, wherever the result is normal.
TEST(Total, RelativeBoundOutsideTheUnitInterval) {
  ScalarOps O;
  double LogError = 0, ExpError = 0;
  for (uint32_t Frac = 0; Frac < (1u << 23); ++Frac) {
    uint32_t X = k::OneBits | Frac; // x in [1, 2): -log2 x in (-1, 0].
    double Approx = double(int32_t(negLogOfFloat(O, X, SiteFacts()))) * 0x1p-23;
    LogError = std::max(LogError, std::fabs(Approx + std::log2(double(floatOf(X)))));
    double Pow2 = double(floatOf(twoToMinus(O, Frac))); // 2^-(Frac/2^23)
    ExpError = std::max(ExpError, std::fabs(Pow2 / std::exp2(-double(Frac) * 0x1p-23) - 1));
  }
  EXPECT_LT(LogError, 0.0236); // The documented figures (docs/ACCURACY.md).
  EXPECT_LT(ExpError, 0.0171);
  for (float S : {0.25f, 0.5f, 1.5f, 3.7f, 10.25f, 40.5f, -0.5f, -3.7f, -10.25f})
    for (uint32_t B = 0x3F800001u; B < 0x7F000000u; B += 40009) {
      float X = floatOf(B);
      double Want = std::pow(double(X), double(S));
      if (Want > 3e38 || Want < 0x1p-126)
        continue;
      double Bound = std::exp2(std::fabs(S) * LogError) * (1 + ExpError) - 1 + 1e-5;
      ASSERT_LE(std::fabs(fastpowf_total(X, S) / Want - 1), Bound) << X << "^" << S;
    }
}

TEST(Chain, MatchesPowWithinUlps) {
  for (unsigned N : {1u, 2u, 3u, 5u, 8u, 13u, 40u, 64u})
    for (float X : {0.1f, 0.5f, 0.77f, 0.999f, -0.8f}) {
      float Got = fastpow_chain_f32(X, N);
      double Want = std::pow(double(X), double(N));
      if (std::fabs(Want) < 1e-30) // Below float's normal range.
        continue;
      EXPECT_NEAR(Got, Want, std::fabs(Want) * 8 * N * 1.2e-7) << X << "^" << N;
    }
  EXPECT_EQ(fastpow_chain_f32(0.3f, 3), 0.3f * 0.3f * 0.3f);
  EXPECT_EQ(fastpow_chain_f32(0.3f, 0), 1.0f);
  EXPECT_EQ(fastpow_chain_f64(0.3, 5), (0.3 * 0.3) * (0.3 * 0.3) * 0.3);
}

TEST(Chain, EveryDefaultChainWithinNUlps) {
  // Each squaring doubles the relative error and each multiply adds half an
  // ulp: x^n by the chain stays within n ulps of pow.
  for (unsigned N = 1; N < 4096; ++N) {
    if (chainMultiplies(N) > DefaultMaxChainMultiplies)
      continue;
    for (uint32_t B = 0x3F000000; B < k::OneBits; B += 4099) {
      float X = floatOf(B);
      double Want = std::pow(double(X), double(N));
      if (Want < 1e-37) // Below float's normal range.
        continue;
      ASSERT_NEAR(fastpow_chain_f32(X, N), Want, Want * N * 0x1p-23) << X << "^" << N;
    }
  }
}

TEST(Chain, CostModel) {
  EXPECT_EQ(chainMultiplies(1), 0u);
  EXPECT_EQ(chainMultiplies(3), 2u);
  EXPECT_EQ(chainMultiplies(8), 3u);
  EXPECT_EQ(chainMultiplies(40), 6u);
  EXPECT_EQ(chainMultiplies(63), 10u);
  EXPECT_EQ(chainMultiplies(35), 7u); // clang's -ffast-math chain: ours too.
  EXPECT_LE(chainMultiplies(35), DefaultMaxChainMultiplies);
  EXPECT_GT(chainMultiplies(255), DefaultMaxChainMultiplies);
}

TEST(Fmul, ErrorForEveryExponentRange) {
  // One bound from tiny s to far beyond the 8.16 register.
  for (float S : {0.01f, 0.5f, 4.2f, 6.35f, 60.0f, 255.99998f, 256.0f, 1425.0f,
                  65535.0f})
    EXPECT_LE(maxErrorOverFloats(fastpowf_fmul, S, 101), fastpow_max_abs_error())
        << "s = " << S;
  // Next to 1 the log is off by its last ulp, which s multiplies: within
  // the bound below 65536 (the range the pass uses), not far beyond it.
  double NearOne = 0;
  for (uint32_t B = k::OneBits - 4096; B < k::OneBits; ++B)
    for (float S : {1000.0f, 20000.0f, 65535.0f}) {
      float X = floatOf(B);
      NearOne = std::max(NearOne, std::fabs(double(fastpowf_fmul(X, S)) -
                                            std::pow(double(X), double(S))));
    }
  EXPECT_LE(NearOne, fastpow_max_abs_error());
  EXPECT_GT(std::fabs(fastpowf_fmul(1.0f - 0x1p-23f, 5.6e6f) - std::pow(1 - 0x1p-23, 5.6e6)),
            0.1);
}

TEST(Fmul, MonotonicInTheBase) {
  for (float S : {0.3f, 6.35f, 1425.0f}) {
    uint32_t Prev = 0;
    for (uint32_t B = 0; B <= k::OneBits; ++B) {
      uint32_t R = fastpow_fmul_bits(B, S);
      ASSERT_GE(R, Prev) << "s = " << S << ", base bits " << std::hex << B;
      Prev = R;
    }
  }
}

TEST(Fmul, ExactCases) {
  for (float X : {0.0f, -0.0f, 1e-45f, 0.25f, 0.999f, 1.0f}) {
    EXPECT_EQ(fastpowf_fmul(X, 0.0f), 1.0f) << X;          // pow(x, 0) = 1
    EXPECT_EQ(fastpowf_fmul(1.0f, X + 1.0f), 1.0f) << X;   // pow(1, s) = 1
  }
  for (float S : {1e-3f, 1.0f, 6.35f, 1425.0f, INFINITY})
    EXPECT_EQ(bitsOf(fastpowf_fmul(0.0f, S)), 0u) << S;    // pow(0, s > 0) = +0
  EXPECT_EQ(fastpowf_fmul(0.5f, INFINITY), 0.0f);
  EXPECT_EQ(fastpowf_fmul(1.0f, INFINITY), 1.0f);
  // Agrees with the wide core's log where both apply, to the rounding of
  // the float product.
  EXPECT_NEAR(fastpowf_fmul(0.76f, 1000.0f), fastpowf_wide(0.76f, 1000.0f), 1e-30);
}

// A constant s >= 1 lets the emitted code drop the subnormal renormalization
// and the x == 0 case: for every zero and subnormal base, of either sign,
// the reduced sequence returns the full one's bits (+0), on every core; also
// as the planner emits it, with no sign mask (SiteFacts::ZeroUnderflows: a
// -0 or a negative subnormal reads as a negative log, which the paper core's
// logical shift and the fmul core's |product| make underflow).
TEST(Facts, ExponentAtLeastOneSettlesZeroAndSubnormalBases) {
  ScalarOps O;
  SiteFacts Reduced;
  Reduced.BaseMayBeSubnormal = false;
  Reduced.BaseMayBeZero = false;
  SiteFacts Unmasked = Reduced;
  Unmasked.BaseMayBeNegative = false;
  Unmasked.ZeroUnderflows = true;
  for (const SiteFacts &F : {Reduced, Unmasked})
    for (uint32_t Sign : {0u, 0x80000000u})
      for (uint32_t M = 0; M < k::MinNormalBits; ++M) {
        uint32_t X = Sign | M;
        for (uint32_t S16 : {1u << 16, (1u << 16) + 1, 3u << 16, PaperCore.FixedMax}) {
          ASSERT_EQ(fastpowBits(O, X, S16, F), fastpowBits(O, X, S16)) << M;
          ASSERT_EQ(fastpowBits(O, X, S16, F, WideCore),
                    fastpowBits(O, X, S16, SiteFacts(), WideCore)) << M;
        }
        for (float S : {1.0f, 1.0000001f, 6.35f, 1425.0f, 65535.0f})
          ASSERT_EQ(fastpowFmulBits(O, X, S, F), fastpowFmulBits(O, X, S)) << M;
        ASSERT_EQ(fastpowFmulBits(O, X, 1.0f), 0u) << M;
      }
}

// A constant exponent clamps the fmul core's log where its product reaches
// the underflow, instead of the product: the same bits for every log below
// 2^31 around the bound and across the range, and 0 for a "log" at or above
// 2^31 (a -0 that lost its sign mask).
TEST(Facts, UnderflowLogClampIsTheProductClamp) {
  ScalarOps O;
  uint64_t State = 0x9E3779B97F4A7C15u;
  auto Next = [&] { return uint32_t((State = State * 6364136223846793005u + 1) >> 33); };
  for (float S : {0.5f, 1.0f, 1.0001f, 6.35f, 20.3f, 23.7f, 47.3f, 1425.0f, 65535.0f}) {
    SiteFacts Clamped;
    Clamped.UnderflowLog = fmulUnderflowLog(S);
    ASSERT_NE(Clamped.UnderflowLog, 0u) << S;
    auto Check = [&](uint32_t L) {
      ASSERT_EQ(powOfNegLogFmul(O, L, S, Clamped), powOfNegLogFmul(O, L, S, SiteFacts()))
          << "log " << L << " s " << S;
    };
    uint32_t T0 = Clamped.UnderflowLog;
    for (uint32_t L = T0 > 4096 ? T0 - 4096 : 0; L < T0 + 4096 && L < 0x80000000u; ++L)
      Check(L);
    for (int I = 0; I < 200000; ++I)
      Check(Next() & 0x7FFFFFFFu);
    for (uint32_t L : {0x80000000u, 0xBF800000u, 0xFFFFFFFFu})
      ASSERT_EQ(powOfNegLogFmul(O, L, S, Clamped), 0u) << S;
  }
  EXPECT_EQ(fmulUnderflowLog(0.0f), 0u);
  EXPECT_EQ(fmulUnderflowLog(1e-3f), 0u); // No log below 2^31 gets there.
}

// The total form drops the renormalization for a constant |s| >= 1.25: a
// subnormal base's result is then below 2^-150 (or, for s <= -1.25, above
// 2^128), which rounds to +-0 (inf) with the raw bits' log as with the
// renormalized one. Every subnormal, of either sign, integer and odd
// exponents included.
TEST(Facts, TotalFormDropsTheRenormalizationForLargeExponents) {
  ScalarOps O;
  SiteFacts Reduced;
  Reduced.BaseMayBeSubnormal = false;
  for (float S : {1.25f, 1.2500001f, 1.5f, 3.0f, 6.35f, 20.3f, 35.0f, 1425.0f, 1e9f, -1.25f,
                  -3.0f, -6.35f, -1e9f})
    for (uint32_t Sign : {0u, 0x80000000u})
      for (uint32_t M = 1; M < k::MinNormalBits; ++M) {
        uint32_t X = Sign | M;
        ASSERT_EQ(fastpowTotalBits(O, X, bitsOf(S), Reduced), fastpowTotalBits(O, X, bitsOf(S)))
            << "x bits " << X << " s " << S;
      }
}

} // namespace
