//===- hw/tb/tb_fastpow.cpp - Verilator testbench of the Fastpow unit -----===//
//
// Drives two verilated fastpow_unit models, WIDE=1 (Vfastpow_unit_w: 8.16 and
// 16.16 modes) and WIDE=0 (Vfastpow_unit_p: the paper's 8.16-only unit),
// with a new input on every cycle, and compares every result with the
// runtime reference of the same process: the instruction's semantics,
// fastpow_xfastpow(funct3, x, s) (include/fastpow/XFastpow.h), which is
//   8.16 : fastpow_bits(x, s & 0x00FFFFFF)   (24-bit exponent register)
//   16.16: fastpow_wide_bits(x, s)
// Each input's expected value waits in a queue with the cycle it was
// sampled on; out_valid must rise exactly 4 cycles later (latency 4, see
// hw/rtl/fastpow_unit.v) and never otherwise. Unused input bits are driven
// with random values (s[31:24] in 8.16 mode, in_wide on the WIDE=0 unit,
// everything during bubbles), so the test also shows that they are ignored.
//
// Usage: fastpow-rtl-tb            CI set (>= 1e7 results, see hw/README.md)
//        fastpow-rtl-tb --full     every float in [0, 1] x the exponent list
//                                  below (both units; hours, see README)
//        options: --model=wide|paper|both (default both), --seed=N
// Exit status: 0 only if every result matched, out_valid followed in_valid
// exactly, and at least the promised number of results were checked.
//
//===----------------------------------------------------------------------===//

#include "Vfastpow_unit_p.h"
#include "Vfastpow_unit_w.h"
#include "verilated.h"

#include "fastpow/fastpow.h"

#include "ResultQueue.h"

#include <chrono>
#include <cinttypes>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <string>
#include <vector>

namespace {

constexpr uint64_t Latency = 4;
constexpr uint32_t OneBits = 0x3F800000u;

uint64_t Rng = 0x9E3779B97F4A7C15ull;
uint32_t rnd() { // xorshift64*
  Rng ^= Rng >> 12;
  Rng ^= Rng << 25;
  Rng ^= Rng >> 27;
  return uint32_t((Rng * 0x2545F4914F6CDD1Dull) >> 32);
}

uint32_t reference(uint32_t X, uint32_t S, bool Wide) {
  return fastpow_xfastpow(Wide ? 1 : 0, X, S);
}

template <class Model> struct Harness {
  const char *Name;
  bool HasWide;
  Model M;
  ResultQueue Results;
  uint64_t Cycle = 0;
  // Output statistics of the current measurement window.
  uint64_t WinResults = 0, WinFirst = 0, WinLast = 0, WinInputs = 0, WinCycles = 0;

  Harness(VerilatedContext *Ctx, const char *N, bool W)
      : Name(N), HasWide(W), M(Ctx), Results(N, Latency, "x", "s") {
    M.clk = 0;
    M.rst_n = 0;
    M.in_valid = 0;
    for (int I = 0; I < 3; ++I)
      tick(false);
    M.rst_n = 1;
  }

  // One clock cycle: inputs applied, outputs observed as the consumer's
  // register captures them on this rising edge, then the edge.
  void cycle(bool Valid, uint32_t X, uint32_t S, bool Wide) {
    M.in_valid = Valid;
    M.in_base = X;
    M.in_exp = S;
    M.in_wide = Wide;
    M.clk = 0;
    M.eval();
    observe();
    if (Valid)
      Results.expect(Cycle, X, S, reference(X, S, Wide && HasWide),
                     Wide && HasWide ? "16.16" : "8.16");
    ++WinCycles;
    WinInputs += Valid;
    M.clk = 1;
    M.eval();
    ++Cycle;
  }

  void tick(bool) { // reset cycles: nothing observed
    M.clk = 0;
    M.eval();
    M.clk = 1;
    M.eval();
  }

  void observe() {
    if (!Results.observe(Cycle, M.out_valid, M.out_result))
      return;
    if (!WinResults)
      WinFirst = Cycle;
    WinLast = Cycle;
    ++WinResults;
  }

  void drain() {
    for (unsigned I = 0; I < Latency + 2; ++I)
      cycle(false, rnd(), rnd(), rnd() & 1);
    Results.drained(Cycle);
  }

  void window() { WinResults = WinFirst = WinLast = WinInputs = WinCycles = 0; }
  double throughput() const {
    return WinResults ? double(WinResults) / double(WinLast - WinFirst + 1) : 0.0;
  }

  // Exponent bits the mode ignores get random values.
  void push(uint32_t X, uint32_t S, bool Wide) {
    if (!(Wide && HasWide))
      S = (S & 0x00FFFFFFu) | (rnd() & 0xFF000000u);
    cycle(true, X, S, HasWide ? Wide : (rnd() & 1));
  }
};

using WideH = Harness<Vfastpow_unit_w>;
using PaperH = Harness<Vfastpow_unit_p>;

struct Runner {
  WideH *W = nullptr;
  PaperH *P = nullptr;
  uint64_t Submitted = 0;
  // 8.16 inputs go to both units, 16.16 inputs to the WIDE=1 unit only.
  void in816(uint32_t X, uint32_t S) {
    if (W) W->push(X, S, false);
    if (P) P->push(X, S, false);
    Submitted += (W != nullptr) + (P != nullptr);
  }
  void in1616(uint32_t X, uint32_t S) {
    if (W) { W->push(X, S, true); ++Submitted; }
  }
  void drain() {
    if (W) W->drain();
    if (P) P->drain();
  }
  uint64_t checked() const { return (W ? W->Results.Checked : 0) + (P ? P->Results.Checked : 0); }
  uint64_t mismatches() const {
    return (W ? W->Results.Mismatches : 0) + (P ? P->Results.Mismatches : 0);
  }
  uint64_t protocolErrors() const {
    return (W ? W->Results.ProtocolErrors : 0) + (P ? P->Results.ProtocolErrors : 0);
  }
};

double now() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

const uint32_t SpecialX[] = {0x00000000u, 0x80000000u, 0x3F800000u, 0xBF800000u, 0x3F800001u,
                             0x3F7FFFFFu, 0x3F000000u, 0x00000001u, 0x00000002u, 0x00000003u,
                             0x007FFFFFu, 0x00400000u, 0x00800000u, 0x00800001u, 0x7F800000u,
                             0xFF800000u, 0x7FC00000u, 0x7FFFFFFFu, 0xFFFFFFFFu, 0x40000000u,
                             0x3E800000u, 0x3F400000u, 0x3F600000u, 0x3F200000u, 0x80000001u};
const uint32_t SpecialS[] = {0x00000000u, 0x00000001u, 0x00000002u, 0x00000080u, 0x0000FFFFu,
                             0x00010000u, 0x00018000u, 0x00FFFFFFu, 0x00800000u, 0x01000000u,
                             0xFF000000u, 0x01000001u, 0x7FFFFFFFu, 0x80000000u, 0xFFFFFFFFu,
                             0x00FF0000u, 0x007F0000u, 0x00200000u, 0x0A000000u, 0xFFFF0000u};

// The exponents of --full (every float in [0, 1] against each), chosen so
// that every path of the datapath is taken: see hw/README.md.
const uint32_t Full816[] = {
    0x000000u, // s = 0: saturation to 1.0 (over x = 0 too)
    0x000001u, // s = 2^-16: product tiny, n = 0, eta near 1 (top 2^eta segment)
    0x000080u, // s = 2^-9
    0x008000u, // s = 0.5
    0x010000u, // s = 1: Scaled = the log itself, every log and eta segment
    0x018000u, // s = 1.5
    0x0A0000u, // s = 10
    0x200000u, // s = 32 (a typical Phong exponent)
    0x3243F7u, // s = 50.27 (fraction bits in every position)
    0x7E0000u, // s = 126: underflow exactly at -log2 x >= 1
    0x800000u, // s = 128
    0xFFFFFFu, // s = 256 - 2^-16: the largest, underflow for most x
};
const uint32_t Full1616[] = {
    0x00000000u, // s = 0 in the wide mode
    0x00000001u, // s = 2^-16
    0x00010000u, // s = 1
    0x00C90FDBu, // s = 201.06
    0x01000000u, // s = 256: beyond the 8.16 register
    0x0FFFFFFFu, // s = 4096 - 2^-16
    0xFFFFFFFFu, // s = 65536 - 2^-16: the largest
};

} // namespace

int main(int argc, char **argv) {
  bool Full = false;
  int FullIndex = -1; // --full-index=I: only entry I of Full816 ++ Full1616
  std::string ModelSel = "both";
  for (int I = 1; I < argc; ++I) {
    if (!std::strcmp(argv[I], "--full"))
      Full = true;
    else if (!std::strncmp(argv[I], "--model=", 8))
      ModelSel = argv[I] + 8;
    else if (!std::strncmp(argv[I], "--full-index=", 13))
      Full = true, FullIndex = std::atoi(argv[I] + 13);
    else if (!std::strncmp(argv[I], "--seed=", 7))
      Rng = std::strtoull(argv[I] + 7, nullptr, 0) | 1;
    else {
      std::fprintf(stderr, "usage: %s [--full | --full-index=I] [--model=wide|paper|both] [--seed=N]\n",
                   argv[0]);
      return 2;
    }
  }
  auto Ctx = new VerilatedContext;
  Ctx->commandArgs(1, argv);
  Runner R;
  if (ModelSel == "both" || ModelSel == "wide")
    R.W = new WideH(Ctx, "WIDE=1", true);
  if (ModelSel == "both" || ModelSel == "paper")
    R.P = new PaperH(Ctx, "WIDE=0", false);
  if (!R.W && !R.P) {
    std::fprintf(stderr, "unknown --model=%s\n", ModelSel.c_str());
    return 2;
  }
  double T0 = now();
  auto phase = [&](const char *What, double Since, uint64_t Before) {
    double Dt = now() - Since;
    uint64_t N = R.checked() - Before;
    std::printf("  %-52s %12" PRIu64 " results %8.2f s %6.2f M/s\n", What, N, Dt,
                Dt > 0 ? N / Dt / 1e6 : 0.0);
    std::fflush(stdout);
  };

  // --- Latency and throughput: a continuous run, then one with bubbles. ---
  double Tp = now();
  uint64_t B0 = R.checked();
  if (R.W) R.W->window();
  if (R.P) R.P->window();
  for (unsigned I = 0; I < 200000; ++I) {
    uint32_t X = rnd() % 0x3F800001u;
    R.in816(X, rnd());
    R.in1616(X, rnd());
  }
  R.drain();
  double TputW = R.W ? R.W->throughput() : 1.0, TputP = R.P ? R.P->throughput() : 1.0;
  uint64_t BubIn = 0, BubCycles = 0, BubOut = 0;
  auto bubbles = [&](auto *H) {
    if (!H)
      return;
    H->window();
    for (unsigned I = 0; I < 200000; ++I) {
      if (rnd() % 4 == 0) // a bubble: garbage on the data inputs
        H->cycle(false, rnd(), rnd(), rnd() & 1);
      else
        H->push(rnd(), rnd(), rnd() & 1), ++R.Submitted;
    }
    H->drain();
    BubIn += H->WinInputs;
    BubCycles += H->WinCycles;
    BubOut += H->WinResults;
  };
  bubbles(R.W);
  bubbles(R.P);
  phase("latency/throughput runs (random inputs)", Tp, B0);

  // --- Special values: every pair, both modes. ---
  Tp = now();
  B0 = R.checked();
  for (uint32_t X : SpecialX)
    for (uint32_t S : SpecialS) {
      R.in816(X, S);
      R.in1616(X, S);
    }
  phase("special x times special s", Tp, B0);

  if (!Full) {
    // Floats in [0, 1] with a stride (each with a random 8.16 exponent and
    // one from the list), every 24-bit exponent for four bases, 16.16 and
    // out-of-domain random inputs. Sizes: hw/README.md.
    const uint32_t Stride = 509; // odd prime: every fraction residue is hit
    Tp = now();
    B0 = R.checked();
    unsigned J = 0;
    for (uint32_t X = 0; X <= OneBits; X += Stride) {
      R.in816(X, rnd() & 0x00FFFFFFu);
      R.in816(X, Full816[J++ % (sizeof Full816 / 4)]);
    }
    phase("[0,1] stride 509: random and listed 8.16 s", Tp, B0);

    Tp = now();
    B0 = R.checked();
    // 0.5, 1 - 2^-24 (the log is its last ulp: only large s move it), 0.9
    // (the middle segment) and a subnormal (its renormalized log).
    const uint32_t Bases[] = {0x3F000000u, 0x3F7FFFFFu, 0x3F666666u, 0x00000001u};
    for (uint32_t X : Bases) {
      if (X == 0x3F000000u && R.W && R.P) { // split the two units over bases
        for (uint32_t S = 0; S < (1u << 24); ++S) R.W->push(X, S, false), ++R.Submitted;
        for (uint32_t S = 0; S < (1u << 24); ++S) R.P->push(X, S, false), ++R.Submitted;
        continue;
      }
      // The other bases: on alternating units, so each base runs once.
      static unsigned Alt = 0;
      for (uint32_t S = 0; S < (1u << 24); ++S) {
        if (R.W && (!R.P || Alt % 2 == 0))
          R.W->push(X, S, false), ++R.Submitted;
        else
          R.P->push(X, S, false), ++R.Submitted;
      }
      ++Alt;
    }
    phase("every 24-bit s for x = 0.5, 0x3F7FFFFF, 0.9, 2^-149", Tp, B0);

    Tp = now();
    B0 = R.checked();
    for (unsigned I = 0; I < 2000000; ++I) {
      uint32_t X = rnd() % 0x3F800001u;
      uint32_t S = rnd();
      R.in1616(X, I % 2 ? S : S >> (rnd() % 32));
    }
    for (uint32_t X = 0; X <= OneBits; X += 4093)
      R.in1616(X, Full1616[(X / 4093) % (sizeof Full1616 / 4)]);
    phase("16.16: random x in [0,1], random s; stride 4093", Tp, B0);

    Tp = now();
    B0 = R.checked();
    for (unsigned I = 0; I < 1000000; ++I) {
      uint32_t X = rnd(), S = rnd();
      R.in816(X, S);
      R.in1616(X, S);
    }
    phase("random 32-bit x and s (out of domain), both modes", Tp, B0);
  } else {
    // One sweep of every x in [0, 1] per listed exponent; --full-index
    // counts the 8.16 list, then the 16.16 one.
    int Index = 0;
    auto Sweep = [&](uint32_t S, bool Wide) {
      if (FullIndex >= 0 && Index++ != FullIndex)
        return;
      Tp = now();
      B0 = R.checked();
      for (uint64_t X = 0; X <= OneBits; ++X)
        Wide ? R.in1616(uint32_t(X), S) : R.in816(uint32_t(X), S);
      char Buf[64];
      std::snprintf(Buf, sizeof Buf, Wide ? "every x in [0,1], 16.16 s=0x%08" PRIX32
                                          : "every x in [0,1], 8.16 s=0x%06" PRIX32, S);
      phase(Buf, Tp, B0);
    };
    for (uint32_t S : Full816)
      Sweep(S, false);
    for (uint32_t S : Full1616)
      Sweep(S, true);
  }
  R.drain();
  double Dt = now() - T0;

  uint64_t Checked = R.checked();
  // --full: 12 sweeps of 8.16 on both models, 7 of 16.16 on the wide one;
  // --full-index=I: its one sweep, on each model it runs on.
  const uint64_t Sweep = 0x3F800001ull;
  const uint64_t SweepModels = ModelSel != "both" ? 1 : FullIndex < 12 ? 2 : 1;
  const uint64_t Promised = FullIndex >= 0 ? Sweep * SweepModels
                            : Full         ? 12ull * Sweep * 2 + 7ull * Sweep
                                           : 10000000ull;
  bool Latencies = true;
  auto lat = [&](auto *H) {
    if (H && !H->Results.latencyExact())
      Latencies = false;
  };
  lat(R.W);
  lat(R.P);
  uint64_t MinL = ~0ull, MaxL = 0;
  if (R.W) MinL = std::min(MinL, R.W->Results.MinLatency), MaxL = std::max(MaxL, R.W->Results.MaxLatency);
  if (R.P) MinL = std::min(MinL, R.P->Results.MinLatency), MaxL = std::max(MaxL, R.P->Results.MaxLatency);
  double Tput = std::min(TputW, TputP);
  std::printf("latency_cycles=%" PRIu64 " (min %" PRIu64 ", max %" PRIu64 ") throughput=%.3f"
              " bubbles: in_valid_rate=%.3f out_rate=%.3f out_valid_follows_in_valid=%s\n",
              MaxL, MinL, MaxL, Tput, BubCycles ? double(BubIn) / BubCycles : 0.0,
              BubCycles ? double(BubOut) / BubCycles : 0.0,
              R.protocolErrors() ? "no" : "yes");
  std::printf("checked=%" PRIu64 " (submitted %" PRIu64 ", promised >= %" PRIu64
              ") mismatches=%" PRIu64 " protocol_errors=%" PRIu64 " time=%.1f s rate=%.2f M results/s\n",
              Checked, R.Submitted, Promised, R.mismatches(), R.protocolErrors(), Dt,
              Checked / Dt / 1e6);
  bool Ok = !R.mismatches() && !R.protocolErrors() && Latencies && Tput == 1.0 &&
            BubOut == BubIn && Checked == R.Submitted;
  if (ModelSel == "both" || FullIndex >= 0) // A model left out of --full promises less.
    Ok = Ok && Checked >= Promised;
  std::printf("%s\n", Ok ? "PASS" : "FAIL");
  delete R.W;
  delete R.P;
  delete Ctx;
  return Ok ? 0 : 1;
}
