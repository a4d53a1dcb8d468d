//===- test/unit/LadderTest.cpp - Every rung of the accuracy ladder --------===//
//
// Each rung's reference against its bounds and the stiff and extreme suite
// (tools/report/StiffSuite.h). The exec test proves the emitted IR computes
// these same bits.
//
//===----------------------------------------------------------------------===//

#include "StiffSuite.h"

#include "fastpow/Rungs.h"
#include "fastpow/fastpow.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <tuple>

using namespace fastpow;

namespace {

/// A rung, and whether its fused form (one FMA a Horner term): both must
/// keep the rung's bounds and pass the stiff suite.
class Ladder : public ::testing::TestWithParam<std::tuple<int, bool>> {
protected:
  int id() const { return std::get<0>(GetParam()); }
  bool fused() const { return std::get<1>(GetParam()); }
  const Rung &row() const { return Rungs[id()]; }
  float eval(float X, float S) const {
    return fused() ? fastpowf_rung_fused(id(), X, S) : fastpowf_rung(id(), X, S);
  }
  void SetUp() override {
    if (fused() && !row().Poly)
      GTEST_SKIP() << "only the polynomial rungs have a fused form";
  }
};

std::string rungName(const ::testing::TestParamInfo<std::tuple<int, bool>> &I) {
  return std::string(Rungs[std::get<0>(I.param)].Name) + (std::get<1>(I.param) ? "_fused" : "");
}

TEST_P(Ladder, TableAndRuntimeAgree) {
  EXPECT_STREQ(fastpow_rung_name(id()), row().Name);
  EXPECT_EQ(fastpow_rung_find(row().Name), id());
  EXPECT_EQ(fastpow_rung_max_abs_error(id()), row().MaxAbsError);
}

TEST_P(Ladder, FusedFormDiffersOnlyInRounding) {
  if (!fused())
    GTEST_SKIP();
  // Not the same bits (it rounds once less a term), but within an ulp or
  // two of the same result over [0, 1].
  unsigned Differ = 0;
  for (uint32_t B = 0x00800000u; B <= 0x3F800000u; B += 4099) {
    float X = stiff::floatOfBits(B);
    float A = fastpowf_rung(id(), X, 24.6f), F = eval(X, 24.6f);
    Differ += A != F;
    EXPECT_NEAR(A, F, 4e-7f + 1e-6f * A) << "x = " << X;
  }
  EXPECT_GT(Differ, 0u);
}

TEST_P(Ladder, PassesTheStiffSuite) {
  auto Boundaries = row().Poly ? stiff::polyBoundaries() : stiff::segmentBoundaries();
  auto Cases = stiff::runStiffSuite([&](float X, float S) { return eval(X, S); },
                                    row().MaxAbsError, row().ExponentLimit, Boundaries);
  EXPECT_GT(Cases.size(), 60u);
  for (const stiff::Case &C : Cases)
    EXPECT_TRUE(C.Passed) << C.Name << ": " << C.Detail;
}

TEST_P(Ladder, WithinItsBounds) {
  // Every 37th float in [0, 1], at exponents across the rung's domain.
  double Worst = 0, WorstRel = 0;
  for (float S : {0.1f, 0.4545f, 1.0f, 3.3f, 4.2052f, 10.0f, 24.6f, 60.0f, 255.99998f,
                  1000.0f, 65535.0f}) {
    if (S >= row().ExponentLimit)
      continue;
    for (uint32_t B = 0; B <= 0x3F800000u; B += 37) {
      float X = stiff::floatOfBits(B);
      double Want = std::pow(double(X), double(S));
      double Err = std::fabs(eval(X, S) - Want);
      Worst = std::max(Worst, Err);
      if (Want >= 0x1p-125)
        WorstRel = std::max(WorstRel, Err / Want);
    }
  }
  EXPECT_LE(Worst, row().MaxAbsError);
  EXPECT_LE(WorstRel, row().MaxRelError);
  // The bound is measured, not slack: the worst case is within 3x of it.
  // (The GPU rung's runtime is a model of the hardware: its bound is the
  // hardware's, derived.)
  if (row().Needs != RungNeeds::GPU)
    EXPECT_GT(Worst, row().MaxAbsError / 3);
}

TEST_P(Ladder, PolynomialsHoldForAnyExponent) {
  if (!row().Poly)
    GTEST_SKIP() << "the segment rungs stop at 65536";
  for (float S : {1e5f, 1e7f, 3e38f, INFINITY}) {
    double Worst = 0;
    auto Check = [&](float X) {
      Worst = std::max(Worst, std::fabs(eval(X, S) - std::pow(double(X), double(S))));
    };
    for (uint32_t B = 0x3F000000u; B < 0x3F800000u; B += 7)
      Check(stiff::floatOfBits(B));
    Check(1.0f); // pow(1, inf) = 1: the product 0 * inf is NaN.
    Check(0.0f);
    EXPECT_LE(Worst, row().MaxAbsError) << "s = " << S;
  }
}

INSTANTIATE_TEST_SUITE_P(Rungs, Ladder,
                         ::testing::Combine(::testing::Range(0, int(NumRungs)),
                                            ::testing::Bool()),
                         rungName);

TEST(Ladder, RungsGrowMoreAccurate) {
  for (unsigned I = 2; I < NumRungs && !Rungs[I].targetOnly(); ++I)
    EXPECT_LT(Rungs[I].MaxAbsError, Rungs[I - 1].MaxAbsError) << Rungs[I].Name;
  // The two targets: 1e-4 absolute, 1e-3 relative.
  EXPECT_LE(rung(RungId::Poly5).MaxAbsError, 1e-4);
  EXPECT_LE(rung(RungId::Poly6).MaxRelError, 1e-3);
}

} // namespace
