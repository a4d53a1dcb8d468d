//===- tools/bench/gcc_bench.cpp - A GCC loop: powf against the variants --===//
//
// gcc_rows.c built by GCC at -march=x86-64-v3 and native: the powf loop,
// the fastpowf_fmul loop GCC vectorizes into the runtime's vector variant,
// and the same loop kept scalar. Prints ns per element and each loop's
// speed-up over the same flag set's powf loop, measured in the same run.
//
//===----------------------------------------------------------------------===//

#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <vector>

extern "C" {
#define ROWS(P)                                                                \
  void P##_powf(float *, const float *, float, int);                           \
  void P##_fmul(float *, const float *, float, int);                           \
  void P##_fmul_scalar(float *, const float *, float, int);
ROWS(gcc_v3)
ROWS(gcc_native)
}

namespace {

constexpr int N = 4096;
using Loop = void (*)(float *, const float *, float, int);

struct Reporter : benchmark::ConsoleReporter {
  std::map<std::string, double> Ns;
  void ReportRuns(const std::vector<Run> &Runs) override {
    ConsoleReporter::ReportRuns(Runs);
    for (const Run &R : Runs)
      if (R.run_type == Run::RT_Iteration || R.aggregate_name == "median")
        Ns[R.run_name.function_name] = R.GetAdjustedRealTime() / N;
  }
};

} // namespace

int main(int argc, char **argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv))
    return 1;
  static std::vector<float> In(N), Out(N);
  std::mt19937 G(7);
  std::uniform_real_distribution<float> U(-0.1f, 1.1f); // clamped below and above
  for (float &X : In)
    X = U(G);
  __builtin_cpu_init();
  struct Set {
    const char *Name;
    Loop Powf, Fmul, Scalar;
    bool Runs;
  } Sets[] = {{"v3", gcc_v3_powf, gcc_v3_fmul, gcc_v3_fmul_scalar,
               bool(__builtin_cpu_supports("avx2"))},
              {"native", gcc_native_powf, gcc_native_fmul, gcc_native_fmul_scalar, true}};
  for (const Set &S : Sets) {
    if (!S.Runs)
      continue;
    for (auto [Name, L] : {std::pair<const char *, Loop>{"powf", S.Powf},
                           {"fastpowf_fmul", S.Fmul},
                           {"fastpowf_fmul_scalar", S.Scalar}})
      benchmark::RegisterBenchmark((std::string("gcc/") + S.Name + "/" + Name).c_str(),
                                   [L = L](benchmark::State &State) {
                                     for (auto _ : State) {
                                       L(Out.data(), In.data(), 23.7f, N);
                                       benchmark::ClobberMemory();
                                     }
                                     State.SetItemsProcessed(State.iterations() * N);
                                   })
          ->MinTime(0.05);
  }
  Reporter R;
  benchmark::RunSpecifiedBenchmarks(&R);
  std::printf("\n| GCC 12 -O3 -fopenmp-simd | powf ns | fastpowf_fmul (vector variant) ns | "
              "speed-up | kept scalar ns | speed-up |\n|---|---|---|---|---|---|\n");
  for (const Set &S : Sets) {
    std::string P = std::string("gcc/") + S.Name + "/";
    if (!R.Ns.count(P + "powf"))
      continue;
    double Powf = R.Ns[P + "powf"], V = R.Ns[P + "fastpowf_fmul"],
           Sc = R.Ns[P + "fastpowf_fmul_scalar"];
    std::printf("| -march=%s | %.3f | %.3f | %.1fx | %.3f | %.2fx |\n",
                S.Name[0] == 'v' ? "x86-64-v3" : "native", Powf, V, Powf / V, Sc, Powf / Sc);
  }
  benchmark::Shutdown();
  return 0;
}
