// tb_mul.cpp - mul_booth_wallace (the partial-product reduction under every
// design) against the exact product: every operand pair of every width from
// 1 x 1 to 10 x 10, then corner and random pairs at the designs' widths,
// 24 x 24, 25 x 24 and 32 x 32 (the 32 x 32 linear array, mul_csa, beside
// it). sum + carry modulo 2^(WA+WB) must be a * b. Tops: mul_reductions.v.
//
//   fastpow-mul-tb [--pairs=N]   (N random and corner pairs; default 1e7)

#include "Vmul_design_widths.h"
#include "Vmul_small_widths.h"
#include "verilated.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <vector>

namespace {

uint64_t mask(unsigned Bits) { return Bits >= 64 ? ~0ull : (1ull << Bits) - 1; }

/// 64 bits of a Verilator wide output from bit \p Lsb.
uint64_t slot(const VlWide<200> &W, unsigned Lsb) {
  return uint64_t(W[Lsb / 32]) | uint64_t(W[Lsb / 32 + 1]) << 32;
}

struct Counts {
  uint64_t Checked = 0, Bad = 0;
  void check(bool Ok, const char *What, unsigned WA, unsigned WB, uint64_t A, uint64_t B,
             uint64_t Got, uint64_t Want) {
    ++Checked;
    if (Ok || ++Bad > 10)
      return;
    std::printf("MISMATCH %s %ux%u: a=0x%llx b=0x%llx sum+carry=0x%llx want 0x%llx\n", What, WA,
                WB, (unsigned long long)A, (unsigned long long)B, (unsigned long long)Got,
                (unsigned long long)Want);
  }
};

/// Operands that exercise the Booth recoding's edges: zero, one, all ones,
/// every power of two, alternating bits, runs of ones that start or end at
/// each digit boundary, and those inverted.
std::vector<uint32_t> corners() {
  std::vector<uint32_t> C = {0u, 1u, 2u, 3u, 0xFFFFFFFFu, 0x55555555u, 0xAAAAAAAAu, 0x33333333u,
                             0xCCCCCCCCu, 0x66666666u, 0x99999999u, 0x0F0F0F0Fu, 0xF0F0F0F0u,
                             0x80000001u, 0x7FFFFFFFu, 0x00FFFFFFu, 0x01FFFFFFu, 0x00800000u,
                             0x00FFFFFEu, 0x00C00000u};
  for (unsigned K = 0; K < 32; ++K) {
    C.push_back(1u << K);
    C.push_back(~0u << K);            // ones from bit K up
    C.push_back(~0u >> (31 - K));     // ones up to bit K
    C.push_back(0x3u << K);           // a run of two across a boundary
  }
  std::vector<uint32_t> All = C;
  for (uint32_t V : C)
    All.push_back(~V);
  return All;
}

} // namespace

int main(int argc, char **argv) {
  long long Pairs = 10000000;
  for (int I = 1; I < argc; ++I)
    if (!std::strncmp(argv[I], "--pairs=", 8))
      Pairs = std::atoll(argv[I] + 8);
  Verilated::commandArgs(argc, argv);
  Vmul_small_widths M;
  Vmul_design_widths D;
  Counts Small, Big;

  // Every pair of every width up to 10 x 10: each instance reads the low
  // bits of the 10-bit operands, so 2^20 evaluations cover all of them.
  for (uint32_t A = 0; A < 1024; ++A)
    for (uint32_t B = 0; B < 1024; ++B) {
      M.small_a = A;
      M.small_b = B;
      M.eval();
      for (unsigned WA = 1; WA <= 10; ++WA)
        for (unsigned WB = 1; WB <= 10; ++WB) {
          unsigned K = (WA - 1) * 10 + (WB - 1);
          uint64_t Sum = slot(M.small_out, 64 * K) & mask(32),
                   Carry = slot(M.small_out, 64 * K + 32) & mask(32);
          uint64_t Got = (Sum + Carry) & mask(WA + WB);
          uint64_t Want = uint64_t(A & mask(WA)) * (B & mask(WB));
          Small.check(Got == Want, "exhaustive", WA, WB, A & mask(WA), B & mask(WB), Got, Want);
        }
    }

  // The designs' widths: corner pairs, then random ones of mixed density.
  auto Big3 = [&](uint32_t A, uint32_t B) {
    D.big_a = A;
    D.big_b = B;
    D.eval();
    uint64_t A24 = A & mask(24), A25 = A & mask(25), B24 = B & mask(24);
    uint64_t Got24 = (D.sum24 + D.carry24) & mask(48), Got25 = (D.sum25 + D.carry25) & mask(49);
    Big.check(Got24 == A24 * B24, "24x24", 24, 24, A24, B24, Got24, A24 * B24);
    Big.check(Got25 == A25 * B24, "25x24", 25, 24, A25, B24, Got25, A25 * B24);
    uint64_t P = uint64_t(A) * B;
    Big.check(D.sum32 + D.carry32 == P, "32x32 booth", 32, 32, A, B, D.sum32 + D.carry32, P);
    Big.check(D.csa_sum32 + D.csa_carry32 == P, "32x32 csa", 32, 32, A, B,
              D.csa_sum32 + D.csa_carry32, P);
  };
  std::vector<uint32_t> C = corners();
  long long Done = 0;
  for (uint32_t A : C)
    for (uint32_t B : C) {
      Big3(A, B);
      ++Done;
    }
  std::mt19937_64 G(33);
  for (; Done < Pairs; ++Done) {
    uint64_t R = G();
    uint32_t A = uint32_t(R), B = uint32_t(R >> 32);
    switch (Done % 4) {
    case 1: A &= uint32_t(G()); B |= uint32_t(G()); break;  // sparse a, dense b
    case 2: A |= uint32_t(G()); B &= uint32_t(G()); break;  // dense a, sparse b
    case 3: A = C[G() % C.size()]; break;                   // a corner against random
    default: break;
    }
    Big3(A, B);
  }
  std::printf("mul_booth_wallace: %llu exhaustive checks (every pair, 1x1 to 10x10), %llu at "
              "24x24, 25x24 and 32x32 (%lld pairs, %zu corner pairs among them): %llu mismatches\n",
              (unsigned long long)Small.Checked, (unsigned long long)Big.Checked, Done,
              C.size() * C.size(), (unsigned long long)(Small.Bad + Big.Bad));
  return Small.Bad + Big.Bad ? 1 : 0;
}
