//===- hw/tb/ResultQueue.h - Expected results in flight through a pipe ---===//
//
// The testbenches' check of a pipelined model with a fixed latency: each
// input's expected result waits here with the cycle it was sampled on;
// observe() is given the outputs as a consumer's register captures them on
// a rising edge, and the oldest result must come exactly Latency cycles
// after its input, with out_valid never raised otherwise. Counts results,
// mismatches (the first ten printed) and protocol errors.
//
//===----------------------------------------------------------------------===//

#ifndef FASTPOW_HW_TB_RESULTQUEUE_H
#define FASTPOW_HW_TB_RESULTQUEUE_H

#include <cinttypes>
#include <cstdint>
#include <cstdio>
#include <deque>

class ResultQueue {
public:
  struct Pending {
    uint64_t Cycle;
    uint32_t A, B, Expected;
    const char *Kind; // The mode, for the mismatch line.
  };

  ResultQueue(const char *Name, uint64_t Latency, const char *NameA, const char *NameB)
      : Name(Name), Latency(Latency), NameA(NameA), NameB(NameB) {}

  void expect(uint64_t Cycle, uint32_t A, uint32_t B, uint32_t Expected, const char *Kind) {
    Queue.push_back({Cycle, A, B, Expected, Kind});
  }

  /// The outputs captured on the rising edge that ends \p Cycle. True when
  /// a result was checked (its mode is then LastKind).
  bool observe(uint64_t Cycle, bool OutValid, uint32_t Got) {
    bool Due = !Queue.empty() && Queue.front().Cycle + Latency <= Cycle;
    if (!OutValid) {
      if (Due) {
        protocolError(Cycle, "expected out_valid (result dropped)");
        Queue.pop_front();
      }
      return false;
    }
    if (Queue.empty()) {
      protocolError(Cycle, "out_valid without an input");
      return false;
    }
    Pending P = Queue.front();
    Queue.pop_front();
    uint64_t L = Cycle - P.Cycle;
    MinLatency = L < MinLatency ? L : MinLatency;
    MaxLatency = L > MaxLatency ? L : MaxLatency;
    if (L != Latency)
      protocolError(Cycle, "out_valid at the wrong cycle");
    ++Checked;
    LastKind = P.Kind;
    if (Got != P.Expected) {
      if (Mismatches < 10)
        std::printf("MISMATCH %s: %s %s=0x%08" PRIX32 " %s=0x%08" PRIX32 " got=0x%08" PRIX32
                    " expected=0x%08" PRIX32 "\n",
                    Name, P.Kind, NameA, P.A, NameB, P.B, Got, P.Expected);
      ++Mismatches;
    }
    return true;
  }

  void protocolError(uint64_t Cycle, const char *What) {
    if (ProtocolErrors++ < 10)
      std::printf("PROTOCOL %s: cycle %" PRIu64 ": %s\n", Name, Cycle, What);
  }

  /// After the pipe has been flushed: nothing may still be in flight.
  void drained(uint64_t Cycle) {
    if (!Queue.empty())
      protocolError(Cycle, "results still pending after the drain");
    Queue.clear();
  }

  bool latencyExact() const { return !Checked || (MinLatency == Latency && MaxLatency == Latency); }

  const char *Name;
  const uint64_t Latency;
  uint64_t Checked = 0, Mismatches = 0, ProtocolErrors = 0;
  uint64_t MinLatency = ~0ull, MaxLatency = 0;
  const char *LastKind = nullptr;

private:
  const char *NameA, *NameB;
  std::deque<Pending> Queue;
};

#endif // FASTPOW_HW_TB_RESULTQUEUE_H
