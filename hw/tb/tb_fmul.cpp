//===- hw/tb/tb_fmul.cpp - Verilator testbench of fmul32 and fastpow_fmul -===//
//
// Drives the merged unit (Vfastpow_fmul: in_op 0 = multiply, 1 = Fastpow)
// and the plain multiplier (Vfmul32) with the same in_a and in_b on every
// cycle, and compares every result with this process's references:
//   multiply: the host's binary32 multiply (round to nearest even,
//             subnormals kept), a NaN result as the canonical 0x7FC00000;
//   Fastpow : fastpow_bits(in_a, in_b & 0x00FFFFFF), the runtime.
// fmul32 is checked as a multiplier on every input, Fastpow-mode inputs
// included. Each input's expected value waits in a queue with the cycle it
// was sampled on; out_valid must rise exactly 4 cycles later and never
// otherwise. Modes switch freely from one cycle to the next, and bubbles
// carry random garbage on every data input.
//
// Usage: fastpow-fmul-tb                    the CI set (>= 2e7 interleaved inputs)
//        fastpow-fmul-tb --mul-pairs=N      also N random multiply pairs
//        fastpow-fmul-tb --pow-index=I      also every float in [0, 1] against
//                                           the I-th exponent of the list below
//        fastpow-fmul-tb --full             all of them: 1e9 pairs, every sweep
//        --seed=N
// Exit status 0 only if every result matched, every latency was 4, and at
// least the promised number of results were checked.
//
//===----------------------------------------------------------------------===//

#include "Vfastpow_fmul.h"
#include "Vfmul32.h"
#include "verilated.h"

#include "fastpow/fastpow.h"

#include "ResultQueue.h"

#include <chrono>
#include <cinttypes>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace {

constexpr uint64_t Latency = 4;
constexpr uint32_t OneBits = 0x3F800000u;
constexpr uint32_t CanonicalNaN = 0x7FC00000u;

uint64_t Rng = 0x9E3779B97F4A7C15ull;
uint32_t rnd() { // xorshift64*
  Rng ^= Rng >> 12;
  Rng ^= Rng << 25;
  Rng ^= Rng >> 27;
  return uint32_t((Rng * 0x2545F4914F6CDD1Dull) >> 32);
}

uint32_t multiplyRef(uint32_t A, uint32_t B) {
  float X, Y;
  std::memcpy(&X, &A, 4);
  std::memcpy(&Y, &B, 4);
  float R = X * Y;
  if (R != R)
    return CanonicalNaN;
  uint32_t Bits;
  std::memcpy(&Bits, &R, 4);
  return Bits;
}

uint32_t fastpowRef(uint32_t A, uint32_t B) { return fastpow_bits(A, B & 0x00FFFFFFu); }

const char *const MultiplyKind = "multiply";
const char *const FastpowKind = "fastpow";

// One model and its expected results.
template <class Model, bool HasOp> struct Pipe {
  Model M;
  ResultQueue Results;
  uint64_t Cycle = 0, CheckedOp[2] = {0, 0};

  Pipe(VerilatedContext *Ctx, const char *Name) : M(Ctx), Results(Name, Latency, "a", "b") {
    M.clk = 0;
    M.rst_n = 0;
    M.in_valid = 0;
    for (int I = 0; I < 3; ++I) {
      M.clk = 0;
      M.eval();
      M.clk = 1;
      M.eval();
    }
    M.rst_n = 1;
  }

  // One clock cycle: inputs applied, the outputs observed as a consumer's
  // register captures them on this rising edge, then the edge.
  void cycle(bool Valid, bool Op, uint32_t A, uint32_t B, uint32_t Expected) {
    M.in_valid = Valid;
    if constexpr (HasOp)
      M.in_op = Op;
    M.in_a = A;
    M.in_b = B;
    M.clk = 0;
    M.eval();
    if (Results.observe(Cycle, M.out_valid, M.out_result))
      ++CheckedOp[Results.LastKind == FastpowKind];
    if (Valid)
      Results.expect(Cycle, A, B, Expected, Op ? FastpowKind : MultiplyKind);
    M.clk = 1;
    M.eval();
    ++Cycle;
  }
};

struct Bench {
  Pipe<Vfastpow_fmul, true> Merged;
  Pipe<Vfmul32, false> Plain;
  uint64_t Submitted = 0;
  Bench(VerilatedContext *Ctx) : Merged(Ctx, "fastpow_fmul"), Plain(Ctx, "fmul32") {}

  void input(bool Op, uint32_t A, uint32_t B) {
    uint32_t Product = multiplyRef(A, B);
    Merged.cycle(true, Op, A, B, Op ? fastpowRef(A, B) : Product);
    Plain.cycle(true, Op, A, B, Product);
    Submitted += 2;
  }
  void bubble() {
    uint32_t A = rnd(), B = rnd();
    bool Op = rnd() & 1;
    Merged.cycle(false, Op, A, B, 0);
    Plain.cycle(false, Op, A, B, 0);
  }
  void drain() {
    for (unsigned I = 0; I < Latency + 2; ++I)
      bubble();
    Merged.Results.drained(Merged.Cycle);
    Plain.Results.drained(Plain.Cycle);
  }
  uint64_t checked() const { return Merged.Results.Checked + Plain.Results.Checked; }
  uint64_t mismatches() const { return Merged.Results.Mismatches + Plain.Results.Mismatches; }
  uint64_t protocolErrors() const {
    return Merged.Results.ProtocolErrors + Plain.Results.ProtocolErrors;
  }
};

double now() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

// Operand classes, crossed: zeros, subnormals, normals, the edges of the
// normal range, infinities and NaNs (quiet, signalling, with payloads).
const uint32_t ClassValues[] = {
    0x00000000u, 0x00000001u, 0x00000002u, 0x00000003u, 0x00012345u, 0x00400000u, 0x007FFFFFu,
    0x00800000u, 0x00800001u, 0x00FFFFFFu, 0x01000000u, 0x0C000000u, 0x1F800000u, 0x20000000u,
    0x2F800001u, 0x33800000u, 0x34000000u, 0x3E800000u, 0x3F000000u, 0x3F3504F3u, 0x3F7FFFFFu,
    0x3F800000u, 0x3F800001u, 0x3FB504F3u, 0x3FFFFFFFu, 0x40000000u, 0x40490FDBu, 0x4B7FFFFFu,
    0x5F000000u, 0x5F7FFFFFu, 0x5F800000u, 0x60000000u, 0x7E800000u, 0x7F000000u, 0x7F7FFFFFu,
    0x7F800000u, 0x7F800001u, 0x7FA00000u, 0x7FC00000u, 0x7FFFFFFFu};

// A float with a random fraction and a biased exponent field E.
uint32_t withExponent(int E) { return (uint32_t(E) << 23) | (rnd() & 0x007FFFFFu); }

// Multiply operands drawn to reach every path: uniform bit patterns,
// products next to the subnormal boundary and the overflow boundary,
// subnormal operands, and class values against random ones.
void multiplyOperands(uint32_t &A, uint32_t &B) {
  uint32_t Sign = rnd() & 0x80000000u, Sign2 = rnd() & 0x80000000u;
  switch (rnd() % 8) {
  case 0:
  case 1:
    A = rnd(), B = rnd();
    return;
  case 2: { // product exponent near the subnormal range: ea + eb - 127 in [-30, 3]
    int Ea = 1 + rnd() % 254;
    int Eb = 127 - Ea - 30 + int(rnd() % 34);
    Eb = Eb < 1 ? 1 : Eb > 254 ? 254 : Eb;
    A = withExponent(Ea) | Sign, B = withExponent(Eb) | Sign2;
    return;
  }
  case 3: { // product exponent near overflow: ea + eb - 127 in [250, 256]
    int Ea = 123 + rnd() % 132;
    int Eb = 127 + 250 - Ea + int(rnd() % 7);
    Eb = Eb < 1 ? 1 : Eb > 254 ? 254 : Eb;
    A = withExponent(Ea) | Sign, B = withExponent(Eb) | Sign2;
    return;
  }
  case 4: // a subnormal times a normal that brings it back (or not)
    A = (rnd() & 0x007FFFFFu) | Sign, B = withExponent(100 + rnd() % 155) | Sign2;
    return;
  case 5: // exact halfway cases are likelier with short fractions
    A = (rnd() & 0xFFFFF000u), B = (rnd() & 0xFFFFFF00u);
    return;
  case 6:
    A = ClassValues[rnd() % (sizeof ClassValues / 4)] | Sign, B = rnd();
    return;
  default:
    A = withExponent(1 + rnd() % 254) | Sign, B = withExponent(1 + rnd() % 254) | Sign2;
    return;
  }
}

// Fastpow operands: bases in [0, 1] mostly, then out-of-domain ones;
// the exponent register's top byte is garbage the unit must ignore.
void fastpowOperands(uint32_t &A, uint32_t &B) {
  uint32_t R = rnd() % 10;
  A = R < 7 ? rnd() % (OneBits + 1) : R < 8 ? ClassValues[rnd() % (sizeof ClassValues / 4)] : rnd();
  B = rnd();
  if (rnd() % 8 == 0)
    B >>= rnd() % 24; // small exponents too
}

// The exponents of the Fastpow sweeps (hw/tb/tb_fastpow.cpp's 8.16 list).
const uint32_t Sweep816[] = {0x000000u, 0x000001u, 0x000080u, 0x008000u, 0x010000u, 0x018000u,
                             0x0A0000u, 0x200000u, 0x3243F7u, 0x7E0000u, 0x800000u, 0xFFFFFFu};
constexpr int SweepCount = sizeof Sweep816 / 4;

} // namespace

int main(int argc, char **argv) {
  uint64_t Interleaved = 20000000, MulPairs = 0;
  std::vector<int> PowSweeps;
  for (int I = 1; I < argc; ++I) {
    if (!std::strcmp(argv[I], "--full")) {
      MulPairs = 1000000000ull;
      for (int S = 0; S < SweepCount; ++S)
        PowSweeps.push_back(S);
    } else if (!std::strncmp(argv[I], "--mul-pairs=", 12))
      MulPairs = std::strtoull(argv[I] + 12, nullptr, 0);
    else if (!std::strncmp(argv[I], "--pow-index=", 12))
      PowSweeps.push_back(std::atoi(argv[I] + 12));
    else if (!std::strncmp(argv[I], "--seed=", 7))
      Rng = std::strtoull(argv[I] + 7, nullptr, 0) | 1;
    else {
      std::fprintf(stderr,
                   "usage: %s [--full] [--mul-pairs=N] [--pow-index=0..%d] [--seed=N]\n",
                   argv[0], SweepCount - 1);
      return 2;
    }
  }
  for (int S : PowSweeps)
    if (S < 0 || S >= SweepCount) {
      std::fprintf(stderr, "--pow-index must be 0..%d\n", SweepCount - 1);
      return 2;
    }

  auto Ctx = new VerilatedContext;
  Ctx->commandArgs(1, argv);
  auto *B = new Bench(Ctx);
  double T0 = now();
  auto phase = [&](const char *What, double Since, uint64_t Before) {
    double Dt = now() - Since;
    uint64_t N = B->checked() - Before;
    std::printf("  %-58s %12" PRIu64 " results %8.2f s %6.2f M/s\n", What, N, Dt,
                Dt > 0 ? N / Dt / 1e6 : 0.0);
    std::fflush(stdout);
  };

  // Every pair of class values, with both signs, in both modes.
  double Tp = now();
  uint64_t B0 = B->checked();
  for (uint32_t X : ClassValues)
    for (uint32_t Y : ClassValues)
      for (uint32_t Signs = 0; Signs < 4; ++Signs) {
        uint32_t A = X | (Signs & 1 ? 0x80000000u : 0), Bv = Y | (Signs & 2 ? 0x80000000u : 0);
        B->input(false, A, Bv);
        B->input(true, A, Bv);
      }
  phase("every pair of operand classes, both signs, both modes", Tp, B0);

  // The interleaved run: each cycle a bubble (1 in 8), or an input in a
  // mode drawn afresh.
  Tp = now();
  B0 = B->checked();
  uint64_t Inputs = 0, Switches = 0;
  bool LastOp = false;
  while (Inputs < Interleaved) {
    if (rnd() % 8 == 0) {
      B->bubble();
      continue;
    }
    bool Op = rnd() & 1;
    uint32_t A, Bv;
    Op ? fastpowOperands(A, Bv) : multiplyOperands(A, Bv);
    B->input(Op, A, Bv);
    Switches += Op != LastOp;
    LastOp = Op;
    ++Inputs;
  }
  B->drain();
  phase("interleaved modes with bubbles", Tp, B0);

  // Every subnormal times a power of two that brings it into the normal
  // range (or keeps it below): every leading-zero count and shift.
  Tp = now();
  B0 = B->checked();
  for (uint32_t M = 0; M < 0x00800000u; M += 3)
    B->input(false, M | (M & 4 ? 0x80000000u : 0), withExponent(110 + (M % 40)));
  phase("subnormals (stride 3) times 2^-17 .. 2^22", Tp, B0);

  // Fastpow: floats in [0, 1] with a stride, against the listed exponents.
  Tp = now();
  B0 = B->checked();
  unsigned J = 0;
  for (uint32_t X = 0; X <= OneBits; X += 509)
    B->input(true, X, Sweep816[J++ % SweepCount] | (rnd() & 0xFF000000u));
  phase("fastpow: [0,1] stride 509, listed exponents", Tp, B0);

  uint64_t Promised = 2 * (sizeof ClassValues / 4) * (sizeof ClassValues / 4) * 4 * 2 +
                      2 * Interleaved;
  if (MulPairs) {
    Tp = now();
    B0 = B->checked();
    for (uint64_t I = 0; I < MulPairs; ++I) {
      uint32_t A, Bv;
      multiplyOperands(A, Bv);
      B->input(false, A, Bv);
    }
    phase("random multiply pairs", Tp, B0);
    Promised += 2 * MulPairs;
  }
  for (int S : PowSweeps) {
    Tp = now();
    B0 = B->checked();
    for (uint64_t X = 0; X <= OneBits; ++X)
      B->input(true, uint32_t(X), Sweep816[S]);
    char Buf[64];
    std::snprintf(Buf, sizeof Buf, "fastpow: every x in [0,1], s=0x%06" PRIX32, Sweep816[S]);
    phase(Buf, Tp, B0);
    Promised += 2 * uint64_t(OneBits + 1);
  }
  B->drain();
  double Dt = now() - T0;

  uint64_t Checked = B->checked();
  const ResultQueue &MR = B->Merged.Results, &PR = B->Plain.Results;
  bool Latencies = MR.Checked && PR.Checked && MR.latencyExact() && PR.latencyExact();
  std::printf("latency_cycles=%" PRIu64 " (min %" PRIu64 ", max %" PRIu64
              ") both modes; interleaved inputs=%" PRIu64 " mode switches=%" PRIu64 "\n",
              MR.MaxLatency, std::min(MR.MinLatency, PR.MinLatency),
              std::max(MR.MaxLatency, PR.MaxLatency), Inputs, Switches);
  std::printf("fastpow_fmul: multiply %" PRIu64 " fastpow %" PRIu64 "; fmul32: %" PRIu64 "\n",
              B->Merged.CheckedOp[0], B->Merged.CheckedOp[1], PR.Checked);
  std::printf("checked=%" PRIu64 " (submitted %" PRIu64 ", promised >= %" PRIu64
              ") mismatches=%" PRIu64 " protocol_errors=%" PRIu64
              " time=%.1f s rate=%.2f M results/s\n",
              Checked, B->Submitted, Promised, B->mismatches(), B->protocolErrors(), Dt,
              Checked / Dt / 1e6);
  bool Ok = !B->mismatches() && !B->protocolErrors() && Latencies && Checked == B->Submitted &&
            Checked >= Promised && B->Merged.CheckedOp[0] && B->Merged.CheckedOp[1];
  std::printf("%s\n", Ok ? "PASS" : "FAIL");
  delete B;
  delete Ctx;
  return Ok ? 0 : 1;
}
