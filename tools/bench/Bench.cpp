//===- tools/bench/Bench.cpp - powf loop with and without -fast-specular ---===//
//
// Times out[i] = powf(clamp01(in[i]), 6.35f) and the unclamped powf(in[i],
// 6.35f) over 4096 inputs in [-0.2, 1.2], compiled by clang with and without
// -fast-specular (guard and total policies), at -O3 and -O3 -march=native,
// and prints each fast variant's speed-up over the libm build of the same
// flags, measured in this run.
//
//===----------------------------------------------------------------------===//

#include "fastpow/fastpow.h"

#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <vector>

extern "C" {
#define VARIANT(v)                                                             \
  void v##_specular(float *, const float *, int);                             \
  void v##_unclamped(float *, const float *, int);
VARIANT(libm_o3)
VARIANT(fast_o3)
VARIANT(total_o3)
VARIANT(libm_native)
VARIANT(fast_native)
VARIANT(total_native)
}

namespace {

constexpr int N = 4096;

const std::vector<float> &inputs() {
  static const std::vector<float> In = [] {
    std::vector<float> V(N);
    std::mt19937 Rng(1);
    std::uniform_real_distribution<float> D(-0.2f, 1.2f); // Some clamping.
    for (float &X : V)
      X = D(Rng);
    return V;
  }();
  return In;
}

void runLoop(benchmark::State &State, void (*Loop)(float *, const float *, int)) {
  std::vector<float> Out(N);
  for (auto _ : State) {
    Loop(Out.data(), inputs().data(), N);
    benchmark::DoNotOptimize(Out.data());
    benchmark::ClobberMemory();
  }
  State.SetItemsProcessed(State.iterations() * N);
}

void runtimeReference(float *Out, const float *In, int Count) {
  uint32_t S16 = fastpow_exponent_to_fixed(6.35f);
  for (int I = 0; I < Count; ++I)
    Out[I] = fastpow_fixed(In[I] < 0 ? 0 : In[I] > 1 ? 1 : In[I], S16);
}

/// Console output as usual, then the ratios of this run's timings.
class RatioReporter : public benchmark::ConsoleReporter {
public:
  void ReportRuns(const std::vector<Run> &Runs) override {
    ConsoleReporter::ReportRuns(Runs);
    // One time per benchmark: the single run, or the median of repetitions.
    for (const Run &R : Runs) {
      if (R.error_occurred)
        continue;
      bool Median = R.run_type == Run::RT_Aggregate && R.aggregate_name == "median";
      if (R.run_type == Run::RT_Iteration || Median)
        Seconds[R.run_name.str()] = R.GetAdjustedCPUTime();
    }
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    std::printf("\nspeed-up of -fast-specular (libm time / fast time, same run):\n");
    ratio("clamped, -O3", "libm/O3", "fast/O3");
    ratio("clamped, -O3 -march=native", "libm/O3-native", "fast/O3-native");
    ratio("unclamped, guard, -O3", "libm/O3/unclamped", "fast/O3/unclamped");
    ratio("unclamped, total, -O3", "libm/O3/unclamped", "total/O3/unclamped");
    ratio("unclamped, total, -O3 -march=native", "libm/O3-native/unclamped",
          "total/O3-native/unclamped");
    ratio("runtime reference (scalar call) vs -O3 libm", "libm/O3", "runtime/fastpow_fixed");
  }

private:
  void ratio(const char *Label, const std::string &Base, const std::string &Fast) {
    if (Seconds.count(Base) && Seconds.count(Fast) && Seconds[Fast] > 0)
      std::printf("  %-45s %6.2fx\n", Label, Seconds[Base] / Seconds[Fast]);
  }
  std::map<std::string, double> Seconds;
};

} // namespace

BENCHMARK_CAPTURE(runLoop, libm/O3, libm_o3_specular)->Name("libm/O3");
BENCHMARK_CAPTURE(runLoop, fast/O3, fast_o3_specular)->Name("fast/O3");
BENCHMARK_CAPTURE(runLoop, libm/O3-native, libm_native_specular)->Name("libm/O3-native");
BENCHMARK_CAPTURE(runLoop, fast/O3-native, fast_native_specular)->Name("fast/O3-native");
BENCHMARK_CAPTURE(runLoop, runtime, runtimeReference)->Name("runtime/fastpow_fixed");
BENCHMARK_CAPTURE(runLoop, u1, libm_o3_unclamped)->Name("libm/O3/unclamped");
BENCHMARK_CAPTURE(runLoop, u2, fast_o3_unclamped)->Name("fast/O3/unclamped");
BENCHMARK_CAPTURE(runLoop, u3, total_o3_unclamped)->Name("total/O3/unclamped");
BENCHMARK_CAPTURE(runLoop, u4, libm_native_unclamped)->Name("libm/O3-native/unclamped");
BENCHMARK_CAPTURE(runLoop, u5, total_native_unclamped)->Name("total/O3-native/unclamped");

int main(int argc, char **argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv))
    return 1;
  RatioReporter Reporter;
  benchmark::RunSpecifiedBenchmarks(&Reporter);
  benchmark::Shutdown();
  return 0;
}
