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

using namespace fastpow;

namespace {

class Ladder : public ::testing::TestWithParam<int> {
protected:
  const Rung &row() const { return Rungs[GetParam()]; }
  float eval(float X, float S) const { return fastpowf_rung(GetParam(), X, S); }
};

std::string rungName(const ::testing::TestParamInfo<int> &I) { return Rungs[I.param].Name; }

TEST_P(Ladder, TableAndRuntimeAgree) {
  EXPECT_STREQ(fastpow_rung_name(GetParam()), row().Name);
  EXPECT_EQ(fastpow_rung_find(row().Name), GetParam());
  EXPECT_EQ(fastpow_rung_max_abs_error(GetParam()), row().MaxAbsError);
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
  if (!row().GPUOnly)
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

INSTANTIATE_TEST_SUITE_P(Rungs, Ladder, ::testing::Range(0, int(NumRungs)), rungName);

TEST(Ladder, RungsGrowMoreAccurate) {
  for (unsigned I = 2; I < NumRungs && !Rungs[I].GPUOnly; ++I)
    EXPECT_LT(Rungs[I].MaxAbsError, Rungs[I - 1].MaxAbsError) << Rungs[I].Name;
  // The two targets: 1e-4 absolute, 1e-3 relative.
  EXPECT_LE(rung(RungId::Poly5).MaxAbsError, 1e-4);
  EXPECT_LE(rung(RungId::Poly6).MaxRelError, 1e-3);
}

} // namespace
