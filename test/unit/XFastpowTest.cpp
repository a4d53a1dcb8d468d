//===- test/unit/XFastpowTest.cpp - The instruction's encoding and bits ----===//

#include "fastpow/ScalarOps.h"
#include "fastpow/XFastpow.h"
#include "fastpow/Rungs.h"
#include "fastpow/fastpow.h"

#include <gtest/gtest.h>

#include <cstring>

using namespace fastpow;

TEST(XFastpow, EncodingRoundTrips) {
  // .insn r 0x0B, 0, 0, a4, a4, a3 as LLVM's assembler encodes it.
  EXPECT_EQ(xfastpow::encode(xfastpow::Funct3Paper, 14, 14, 13), 0x00d7070bu);
  for (uint32_t F3 : {xfastpow::Funct3Paper, xfastpow::Funct3Wide})
    for (uint32_t Rd = 0; Rd < 32; Rd += 5)
      for (uint32_t Rs1 = 0; Rs1 < 32; Rs1 += 3)
        for (uint32_t Rs2 = 0; Rs2 < 32; Rs2 += 7) {
          xfastpow::Fields F;
          ASSERT_TRUE(xfastpow::decode(xfastpow::encode(F3, Rd, Rs1, Rs2), F));
          EXPECT_EQ(F.Funct3, F3);
          EXPECT_EQ(F.Rd, Rd);
          EXPECT_EQ(F.Rs1, Rs1);
          EXPECT_EQ(F.Rs2, Rs2);
        }
}

TEST(XFastpow, OtherInstructionsAreNotIt) {
  xfastpow::Fields F;
  EXPECT_FALSE(xfastpow::decode(0x00000013u, F));                        // nop
  EXPECT_FALSE(xfastpow::decode(xfastpow::encode(2, 1, 2, 3), F));        // funct3 2
  EXPECT_FALSE(xfastpow::decode(xfastpow::encode(0, 1, 2, 3) | 1u << 25, F)); // funct7 1
  EXPECT_FALSE(xfastpow::decode(0x0000002Bu, F));                        // custom-1
}

TEST(XFastpow, IsThePaperRung) {
  // The 8.16 form reads the register's 24 bits; 16.16 all 32; both the
  // paper rung's datapath on every operand, in and out of the domain.
  for (uint64_t B = 0; B <= 0xFFFFFFFFu; B += 65521u * 61u)
    for (uint64_t S = 0; S <= 0xFFFFFFFFu; S += 0x00FFFFFFu / 3u + 977u) {
      EXPECT_EQ(fastpow_xfastpow(0, B, S), fastpow_bits(B, S & 0x00FFFFFFu));
      EXPECT_EQ(fastpow_xfastpow(1, B, S), fastpow_wide_bits(B, S));
    }
  const int Paper = fastpow_rung_find("paper"), Insn = fastpow_rung_find("xfastpow");
  ASSERT_GE(Insn, 0);
  EXPECT_EQ(rung(RungId::Instruction).MaxAbsError, rung(RungId::Paper).MaxAbsError);
  for (float S : {0.f, 0.5f, 6.35f, 255.99998f, 256.f, 300.25f, 65535.f})
    for (uint32_t B = 0; B <= 0x3F800000u; B += 8191) {
      float X;
      std::memcpy(&X, &B, sizeof X);
      ASSERT_EQ(fastpow_rung_bits(Insn, B, S), fastpow_rung_bits(Paper, B, S));
      uint32_t Fixed = S < 256.f ? fastpow_exponent_to_fixed(S) : fastpow_exponent_to_fixed_wide(S);
      ASSERT_EQ(fastpow_xfastpow(S < 256.f ? 0 : 1, B, Fixed), fastpow_rung_bits(Paper, B, S))
          << "x = " << X << ", s = " << S;
    }
}

// The instruction's run-time exponent on a core with a float unit: one
// rounding conversion, equal to the integer one for every s in [0, 256).
TEST(XFastpow, FloatConversionOverEveryFloat) {
  ScalarOps O;
  for (uint32_t B = 0; B < 0x43800000u; ++B) {
    float S;
    std::memcpy(&S, &B, sizeof S);
    uint32_t Want = exponentToFixed(O, B, PaperCore.FixedMax);
    if (exponentToFixedInRange(O, S) != Want)
      FAIL() << "s = " << S << " (0x" << std::hex << B << ")";
  }
  // -0, which the guard's s >= 0 lets through.
  EXPECT_EQ(exponentToFixedInRange(O, -0.0f), 0u);
}

TEST(XFastpow, NoEmulationOffRISCV) {
#if !(defined(__riscv) && defined(__linux__))
  EXPECT_EQ(fastpow_install_emulation(), -1);
  EXPECT_EQ(fastpow_emulated_count(), 0u);
#endif
}
