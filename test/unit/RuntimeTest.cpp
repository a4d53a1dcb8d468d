//===- test/unit/RuntimeTest.cpp - The runtime reference, checked ----------===//
//
// The reference is checked against the paper's own equations written out
// literally (one's complements and all), the saturation rules, exhaustive
// monotonicity, and its error against double-precision pow.
//
//===----------------------------------------------------------------------===//

#include "fastpow/Datapath.h"
#include "fastpow/ScalarOps.h"
#include "fastpow/fastpow.h"
#include "fastpow/FloatBits.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>
#include <cstdio>
#include <cstring>
#include <thread>
#include <vector>

using namespace fastpow;

namespace {

// Eq. 6 as printed: a segment constant (with the +0.000002H/+0.000004H
// carries, in units of 2^-23 = 0.000002H) plus the one's complements of
// cos and of x>>2.
uint32_t paperNegLog(uint32_t CosBits) {
  uint32_t X = CosBits & 0x7FFFFF;
  uint32_t Top2 = X >> 21;
  if (Top2 == 0)
    return (0x7Fu << 23) + 2 + ~CosBits + ~(X >> 2);
  if (Top2 == 3)
    return (0x7Eu << 23) + (0xC00000u >> 1) + 1 + ~CosBits + (X >> 2);
  return (0x7Eu << 23) + (0xF00000u >> 1) + 1 + ~CosBits;
}

// Eq. 9 as printed, including the hidden bit, for a 23-bit eta. In the
// first segment Fig. 7 adds 0.000002H, not 1.000002H: the carry out of the
// 23-bit one's complement of eta>>2 is the hidden bit.
uint32_t paperTwoToEta(uint32_t Eta) {
  uint32_t Top2 = Eta >> 21, Q = Eta >> 2;
  if (Top2 == 0)
    return Eta + (~Q & 0x7FFFFF) + 1;
  if (Top2 == 3)
    return Eta + Q + (0xC00000u >> 1);
  return Eta + (0xF00000u >> 1);
}

TEST(Datapath, LogSegmentsAreEquation6) {
  ScalarOps O;
  // Every fraction, for a few exponents of the base (subnormal to 0.5).
  for (uint32_t Exp : {0u, 1u, 100u, 125u, 126u}) {
    for (uint32_t X = 0; X < (1u << 23); ++X) {
      uint32_t Cos = (Exp << 23) | X;
      uint32_t Ours = threeSegments(O, O.sub(0, Cos), X, k::LogK0, k::LogK1,
                                    k::LogK2);
      ASSERT_EQ(Ours, paperNegLog(Cos)) << "cos bits " << std::hex << Cos;
    }
  }
}

// The emitted form takes the largest of the three lines; the paper picks
// the line by the fraction's two MSBs. Equal for every fraction, for each
// set of constants the datapath uses (float log, double log, 2^eta).
TEST(Datapath, MaxOfLinesIsTheSegmentSelect) {
  ScalarOps O;
  const uint32_t Constants[][3] = {{k::LogK0, k::LogK1, k::LogK2},
                                   {0, k::LogK1 - k::LogK0, k::LogK2 - k::LogK0},
                                   {k::ExpK0, k::ExpK1, k::ExpK2}};
  for (const auto &K : Constants)
    for (uint32_t Frac = 0; Frac < (1u << 23); ++Frac)
      ASSERT_EQ(threeSegments(O, 0, Frac, K[0], K[1], K[2]),
                threeSegmentsBySelect(O, 0, Frac, K[0], K[1], K[2]))
          << "frac " << Frac << " constants " << K[0];
}

TEST(Datapath, LogSegmentBoundaries) {
  ScalarOps O;
  // -log2 at x = 0.25, 0.75 from both sides (N = -1): Eq. 3 is continuous.
  auto NegLog = [&](uint32_t Frac) {
    uint32_t Cos = (126u << 23) | Frac;
    return threeSegments(O, O.sub(0, Cos), Frac, k::LogK0, k::LogK1, k::LogK2);
  };
  // 1 - 1.25 * 0.25 = 0.6875; 1 - (0.25 + 0.0625) = 0.6875.
  EXPECT_EQ(NegLog(k::SegQuarter), uint32_t(0.6875 * (1 << 23)));
  EXPECT_NEAR(double(NegLog(k::SegQuarter - 1)), 0.6875 * (1 << 23), 2.0);
  // 1 - (0.75 + 0.0625) = 0.1875; 1 - (0.75 * 0.75 + 0.25) = 0.1875.
  EXPECT_EQ(NegLog(k::SegThreeQuarters), uint32_t(0.1875 * (1 << 23)));
  EXPECT_NEAR(double(NegLog(k::SegThreeQuarters - 1)), 0.1875 * (1 << 23), 2.0);
  // x = 0.5 exactly: -log2(0.5) = 1.
  EXPECT_EQ(NegLog(0), 1u << 23);
}

TEST(Datapath, ExpSegmentsAreEquation9) {
  ScalarOps O;
  for (uint32_t Eta = 0; Eta < (1u << 23); ++Eta) {
    uint32_t Ours = threeSegments(O, Eta, Eta, k::ExpK0, k::ExpK1, k::ExpK2);
    uint32_t Paper = paperTwoToEta(Eta);
    ASSERT_EQ(Paper >> 23, 1u) << "2^eta must lie in [1, 2): eta " << Eta;
    ASSERT_EQ(Ours, Paper & 0x7FFFFF) << "eta " << Eta;
  }
}

// twoToMinus folds the paper's two fields into one sum (y cancels) and
// takes the 2^eta segments as |q - ExpFold| from the word's top. Equal to
// the fields as Fig. 7 builds them, for every y, at the integer parts the
// cores (0 to 126) and the total form (-129 to 190, wrapping) produce.
TEST(Datapath, TwoToMinusIsThePaperFields) {
  ScalarOps O;
  for (int32_t N : {-129, -1, 0, 1, 62, 125, 126, 190}) {
    for (uint32_t Y = 0; Y < (1u << 23); ++Y) {
      uint32_t Scaled = (uint32_t(N) << 23) | Y;
      uint32_t Eta = k::FracMask - Y;
      uint32_t Fields = k::ExpBase - (Scaled - Y) + (paperTwoToEta(Eta) & k::FracMask);
      ASSERT_EQ(twoToMinus(O, Scaled), Fields) << "n " << N << " y " << Y;
    }
  }
}

// The float cores renormalize a subnormal base by one multiply by 2^23;
// the paper core (and the RTL) by converting its integer mantissa. Both
// give the same log for every nonzero base in [0, 1] (0 takes the x == 0
// case either way): every subnormal, and every fraction of a few normal
// exponents (for normals the multiply only adds 23 to the exponent).
TEST(Datapath, RenormalizeByMultiplyIsByConversion) {
  ScalarOps O;
  SiteFacts F;
  auto Check = [&](uint32_t Mag) {
    ASSERT_EQ(negLogOfFloat(O, Mag, F, Renormalize::ByMultiply),
              negLogOfFloat(O, Mag, F, Renormalize::ByConversion))
        << "bits " << std::hex << Mag;
  };
  for (uint32_t Mag = 1; Mag < (1u << 23); ++Mag)
    Check(Mag);
  for (uint32_t Exp : {1u, 2u, 100u, 126u})
    for (uint32_t Frac = 0; Frac < (1u << 23); ++Frac)
      Check((Exp << 23) | Frac);
  Check(k::OneBits);
}

TEST(Datapath, ExpSegmentBoundaries) {
  ScalarOps O;
  auto Frac = [&](uint32_t Eta) {
    return threeSegments(O, Eta, Eta, k::ExpK0, k::ExpK1, k::ExpK2);
  };
  // 2^0.25 ~ 1.1875 and 2^0.75 ~ 1.6875 on both sides of each boundary.
  EXPECT_EQ(Frac(k::SegQuarter), uint32_t(0.1875 * (1 << 23)));
  EXPECT_NEAR(double(Frac(k::SegQuarter - 1)), 0.1875 * (1 << 23), 2.0);
  EXPECT_EQ(Frac(k::SegThreeQuarters), uint32_t(0.6875 * (1 << 23)));
  EXPECT_NEAR(double(Frac(k::SegThreeQuarters - 1)), 0.6875 * (1 << 23), 2.0);
  EXPECT_EQ(Frac(0), 0u);
  EXPECT_EQ(Frac(k::FracMask), k::FracMask - 1); // Just below 2.0.
}

TEST(Runtime, PaperExampleFigure8) {
  // cos = 0.45, S = 6.35: pow gives 0.0062791.
  EXPECT_NEAR(fastpowf(0.45f, 6.35f), std::pow(0.45, 6.35), 0.0002);
  EXPECT_EQ(fastpow_exponent_to_fixed(6.35f), 0x6599Au);
}

TEST(Runtime, Saturation) {
  for (float S : {1e-30f, 1e-6f, 0.5f, 1.0f, 6.35f, 60.0f, 255.99998f}) {
    EXPECT_EQ(bitsOf(fastpowf(1.0f, S)), bitsOf(1.0f)) << S;
    EXPECT_EQ(bitsOf(fastpowf(0.0f, S)), 0u) << S;
    EXPECT_EQ(bitsOf(fastpowf(-0.0f, S)), 0u) << S;
  }
  // s = 0 gives 1 for every base, 0 included.
  for (float X : {0.0f, -0.0f, 1e-45f, 1e-30f, 0.25f, 0.5f, 0.999f, 1.0f})
    EXPECT_EQ(bitsOf(fastpowf(X, 0.0f)), bitsOf(1.0f)) << X;
  EXPECT_EQ(bitsOf(fastpow_fixed(0.3f, 0)), bitsOf(1.0f));
}

TEST(Runtime, UnderflowIsExactlyZero) {
  // n = s * -log2(x) >= 126 has no normal result: it is 0, never a
  // subnormal or a wrapped exponent.
  EXPECT_EQ(bitsOf(fastpowf(0.5f, 126.0f)), 0u);
  EXPECT_EQ(bitsOf(fastpowf(0.5f, 125.0f)) >> 23, 1u); // 2^-125, normal.
  EXPECT_EQ(bitsOf(fastpowf(1e-30f, 255.0f)), 0u);
  EXPECT_EQ(bitsOf(fastpowf(1e-45f, 2.0f)), 0u);
  EXPECT_EQ(bitsOf(fastpowf(1e-45f, 255.99998f)), 0u);
  // Every output is 0 or a normal number in (0, 1].
  for (uint32_t B = 1; B < k::OneBits; B += 4099) {
    float R = fastpowf(floatOf(B), 7.0f);
    EXPECT_TRUE(R == 0.0f || (std::isnormal(R) && R <= 1.0f)) << B;
  }
}

TEST(Runtime, ExponentConversion) {
  EXPECT_EQ(fastpow_exponent_to_fixed(0.0f), 0u);
  EXPECT_EQ(fastpow_exponent_to_fixed(-0.0f), 0u);
  EXPECT_EQ(fastpow_exponent_to_fixed(1.0f), 0x10000u);
  EXPECT_EQ(fastpow_exponent_to_fixed(0.5f), 0x8000u);
  EXPECT_EQ(fastpow_exponent_to_fixed(255.0f), 0xFF0000u);
  EXPECT_EQ(fastpow_exponent_to_fixed(255.99998f), FASTPOW_FIXED_MAX);
  EXPECT_EQ(fastpow_exponent_to_fixed(256.0f), FASTPOW_FIXED_MAX);
  EXPECT_EQ(fastpow_exponent_to_fixed(INFINITY), FASTPOW_FIXED_MAX);
  EXPECT_EQ(fastpow_exponent_to_fixed(NAN), FASTPOW_FIXED_MAX);
  EXPECT_EQ(fastpow_exponent_to_fixed(1e-30f), 1u); // Never 0 for s != 0.
  EXPECT_EQ(fastpow_exponent_to_fixed(1e-45f), 1u);
  EXPECT_TRUE(fastpow_exponent_in_range(0.0f));
  EXPECT_TRUE(fastpow_exponent_in_range(255.99998f));
  EXPECT_FALSE(fastpow_exponent_in_range(256.0f));
  EXPECT_FALSE(fastpow_exponent_in_range(-1.0f));
  EXPECT_FALSE(fastpow_exponent_in_range(NAN));
}

TEST(Runtime, ExponentConversionRoundsToNearest) {
  // Every float in [0, 256): round(s * 2^16), ties up, at least 1 if s > 0,
  // saturated to 24 bits. s * 2^16 + 0.5 is exact in double.
  for (uint32_t B = 0; B < bitsOf(256.0f); ++B) {
    double Scaled = double(floatOf(B)) * 65536.0;
    double Want = std::floor(Scaled + 0.5);
    if (Want > FASTPOW_FIXED_MAX)
      Want = FASTPOW_FIXED_MAX;
    if (Want == 0 && B != 0)
      Want = 1;
    ASSERT_EQ(fastpow_exponent_to_fixed(floatOf(B)), uint32_t(Want))
        << "s bits " << std::hex << B;
  }
}

// Runs Body(Begin, End) over [Begin, End) split across the machine's cores.
template <typename Fn> void parallelFor(uint32_t Begin, uint32_t End, Fn Body) {
  unsigned N = std::max(1u, std::thread::hardware_concurrency());
  std::vector<std::thread> Workers;
  uint32_t Step = (End - Begin) / N + 1;
  for (unsigned I = 0; I < N; ++I) {
    uint32_t Lo = Begin + I * Step, Hi = std::min<uint64_t>(End, uint64_t(Lo) + Step);
    if (Lo < Hi)
      Workers.emplace_back(Body, Lo, Hi);
  }
  for (auto &W : Workers)
    W.join();
}

class Monotonic : public ::testing::TestWithParam<float> {};

TEST_P(Monotonic, InBaseOverEveryFloatInUnitInterval) {
  // Every float in (0, 1], in order: the result never decreases (Section IV
  // requires it, or highlights get dark rings).
  uint32_t S16 = fastpow_exponent_to_fixed(GetParam());
  std::atomic<uint64_t> Drops{0};
  std::atomic<uint32_t> FirstDrop{0};
  parallelFor(1, k::OneBits + 1, [&](uint32_t Lo, uint32_t Hi) {
    uint32_t Prev = fastpow_bits(Lo - 1, S16);
    for (uint32_t B = Lo; B < Hi; ++B) {
      uint32_t R = fastpow_bits(B, S16);
      if (R < Prev) { // Results are non-negative floats: bits order them.
        if (Drops++ == 0)
          FirstDrop = B;
      }
      Prev = R;
    }
  });
  EXPECT_EQ(Drops.load(), 0u) << "first decrease at base bits " << std::hex
                              << FirstDrop.load();
}

INSTANTIATE_TEST_SUITE_P(PaperExponents, Monotonic,
                         ::testing::Values(1.0f, 6.35f, 10.0f, 60.0f,
                                           255.99998f));

TEST(Accuracy, MaxAbsErrorOnGrid) {
  // The grid of docs/ACCURACY.md: s = 0, 0.1, ..., 255.9 and 255.99998;
  // x = i / 4096 for i = 0..4096 plus every 97th float in (0, 1).
  std::vector<float> Bases;
  for (int I = 0; I <= 4096; ++I)
    Bases.push_back(float(I) / 4096.0f);
  for (uint32_t B = 1; B < k::OneBits; B += 97 * 4096)
    Bases.push_back(floatOf(B));
  std::vector<float> Exponents;
  for (int I = 0; I < 2560; ++I)
    Exponents.push_back(float(I) / 10.0f);
  Exponents.push_back(255.99998f);

  double Worst = 0;
  float WorstX = 0, WorstS = 0;
  for (float S : Exponents)
    for (float X : Bases) {
      double E = std::fabs(double(fastpowf(X, S)) - std::pow(double(X), double(S)));
      if (E > Worst) {
        Worst = E;
        WorstX = X;
        WorstS = S;
      }
    }
  std::printf("max abs error %.6f at x = %.7g, s = %.7g (paper: %.6f)\n",
              Worst, WorstX, WorstS, FASTPOW_PAPER_MAX_ABS_ERROR);
  EXPECT_LE(Worst, k::MaxAbsError);
  // The approximation is real: it is not pow.
  EXPECT_GT(Worst, 0.01);
}

TEST(Accuracy, Exponent635OverEveryFloat) {
  // The case the issue names: s = 6.35 over every float in (0, 1).
  double Worst = 0;
  std::mutex M;
  parallelFor(1, k::OneBits, [&](uint32_t Lo, uint32_t Hi) {
    double Local = 0;
    for (uint32_t B = Lo; B < Hi; ++B) {
      float X = floatOf(B);
      Local = std::max(Local, std::fabs(double(fastpowf(X, 6.35f)) -
                                        std::pow(double(X), 6.35)));
    }
    std::lock_guard<std::mutex> Lock(M);
    Worst = std::max(Worst, Local);
  });
  std::printf("s = 6.35: max abs error %.6f over every float in (0, 1)\n", Worst);
  EXPECT_LE(Worst, 0.0200);
}

} // namespace

namespace {

TEST(Accuracy, SubnormalBasesAreRenormalized) {
  // Every subnormal base, for the small exponents where a subnormal's
  // x^s is far from 0 (at s = 0.01, (2^-149)^s = 0.36).
  for (float S : {0.0005f, 0.003f, 0.0105f, 0.05f, 0.5f, 1.0f}) {
    double Worst = 0;
    for (uint32_t B = 1; B < k::MinNormalBits; ++B) {
      float X = floatOf(B);
      Worst = std::max(Worst, std::fabs(double(fastpowf(X, S)) -
                                        std::pow(double(X), double(S))));
    }
    EXPECT_LE(Worst, k::MaxAbsError) << "s = " << S;
  }
  // The smallest subnormal: -log2 is exactly 149.
  ScalarOps O;
  EXPECT_EQ(fastpowBits(O, 1u, 0x10000u), 0u); // 2^-149 underflows at s = 1.
  float Root = fastpow_fixed(floatOf(1), 0x100); // s = 2^-8: 2^-0.582
  EXPECT_NEAR(Root, std::pow(2.0, -149.0 / 256), 0.01);
}

} // namespace
