//===- tools/bench/frontends_bench.cpp - Every frontend's specular loop ---===//
//
// The same clamped specular loop as a user of each frontend writes it, at
// -march=x86-64-v3 and native, timed in one run (tools/bench/CMakeLists.txt
// builds them): glibc's powf from clang's -O3 loop and one element at a
// time (the faster of the two is the baseline of every ratio); the
// runtime's fastpowf_fmul and fastpowf_total called by hand from GCC's and
// from clang's loops, with and without the plugin, and one element at a
// time; the plugin's own sequence (-fast-specular); and flang's and rustc's
// loops without and with the plugin. Prints ns per
// element and each loop's speed-up, then per frontend the plugin's
// speed-up over the same loop without it (docs/FRONTENDS.md).
//
//===----------------------------------------------------------------------===//

#include <benchmark/benchmark.h>

#include <dlfcn.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <vector>

using Loop = void (*)(float *, const float *, float, int);

extern "C" {
#define CALL_ROWS(P)                                                           \
  void P##_powf(float *, const float *, float, int);                           \
  void P##_fmul(float *, const float *, float, int);                           \
  void P##_total(float *, const float *, float, int);
#define CALL_ROWS_OF(SET)                                                      \
  CALL_ROWS(gcc_##SET) CALL_ROWS(clang_##SET) CALL_ROWS(scalar_##SET)          \
  CALL_ROWS(plugin_##SET) CALL_ROWS(fast_##SET)
CALL_ROWS_OF(v3)
CALL_ROWS_OF(native)
#ifdef FASTPOW_BENCH_FLANG
void flang_plain_v3_row(int, const float *, float, float *);
void flang_fast_v3_row(int, const float *, float, float *);
void flang_plain_native_row(int, const float *, float, float *);
void flang_fast_native_row(int, const float *, float, float *);
#endif
}

namespace {

constexpr int N = 4096;

struct Reporter : benchmark::ConsoleReporter {
  std::map<std::string, double> Ns;
  void ReportRuns(const std::vector<Run> &Runs) override {
    ConsoleReporter::ReportRuns(Runs);
    for (const Run &R : Runs)
      if (R.run_type == Run::RT_Iteration || R.aggregate_name == "median")
        Ns[R.run_name.function_name] = R.GetAdjustedRealTime() / N;
  }
};

/// Fortran's and Rust's loops behind the C loop's signature.
#ifdef FASTPOW_BENCH_FLANG
template <void (*Row)(int, const float *, float, float *)>
void fortranLoop(float *Out, const float *In, float S, int Count) {
  Row(Count, In, S, Out);
}
#endif
using RustRow = void (*)(float *, const float *, float, size_t);
RustRow RustRows[4];
template <int I> void rustLoop(float *Out, const float *In, float S, int Count) {
  RustRows[I](Out, In, S, size_t(Count));
}

/// A Rust cdylib's row (each carries its own copy of Rust's std, so two
/// builds of the crate load side by side).
RustRow loadRust(const char *Path) {
  void *Lib = dlopen(Path, RTLD_NOW | RTLD_LOCAL);
  if (!Lib) {
    std::fprintf(stderr, "frontends_bench: %s\n", dlerror());
    return nullptr;
  }
  return reinterpret_cast<RustRow>(dlsym(Lib, "fastpow_example_row"));
}

struct Row {
  std::string Name;
  Loop L;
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
#ifdef FASTPOW_BENCH_RUST
  const char *RustPaths[4] = {FASTPOW_BENCH_RUST_plain_v3, FASTPOW_BENCH_RUST_fast_v3,
                              FASTPOW_BENCH_RUST_plain_native, FASTPOW_BENCH_RUST_fast_native};
  for (int I = 0; I < 4; ++I)
    RustRows[I] = loadRust(RustPaths[I]);
#endif
  __builtin_cpu_init();
  struct Set {
    const char *Name, *March;
    bool Runs;
    std::vector<Row> Rows;
  };
#define C_ROWS(SET)                                                                           \
  {"clang powf", clang_##SET##_powf}, {"GCC fastpowf_fmul", gcc_##SET##_fmul},                \
      {"clang fastpowf_fmul", clang_##SET##_fmul},                                            \
      {"clang+plugin fastpowf_fmul", plugin_##SET##_fmul},                                    \
      {"GCC fastpowf_total", gcc_##SET##_total}, {"clang fastpowf_total", clang_##SET##_total}, \
      {"clang+plugin fastpowf_total", plugin_##SET##_total},                                  \
      {"clang+plugin -fast-specular powf", fast_##SET##_powf},                                \
      {"one at a time: powf", scalar_##SET##_powf},                                           \
      {"one at a time: fastpowf_fmul", scalar_##SET##_fmul},                                  \
      {"one at a time: fastpowf_total", scalar_##SET##_total}
  std::vector<Set> Sets = {
      {"v3", "x86-64-v3", bool(__builtin_cpu_supports("avx2")), {C_ROWS(v3)}},
      {"native", "native", true, {C_ROWS(native)}}};
#ifdef FASTPOW_BENCH_FLANG
  Sets[0].Rows.push_back({"flang", fortranLoop<flang_plain_v3_row>});
  Sets[0].Rows.push_back({"flang+plugin -fast-specular", fortranLoop<flang_fast_v3_row>});
  Sets[1].Rows.push_back({"flang", fortranLoop<flang_plain_native_row>});
  Sets[1].Rows.push_back({"flang+plugin -fast-specular", fortranLoop<flang_fast_native_row>});
#endif
  if (RustRows[0] && RustRows[1]) {
    Sets[0].Rows.push_back({"rustc", rustLoop<0>});
    Sets[0].Rows.push_back({"rustc+plugin -fast-specular", rustLoop<1>});
  }
  if (RustRows[2] && RustRows[3]) {
    Sets[1].Rows.push_back({"rustc", rustLoop<2>});
    Sets[1].Rows.push_back({"rustc+plugin -fast-specular", rustLoop<3>});
  }
  for (const Set &S : Sets) {
    if (!S.Runs)
      continue;
    for (const Row &R : S.Rows)
      benchmark::RegisterBenchmark((std::string(S.Name) + "/" + R.Name).c_str(),
                                   [L = R.L](benchmark::State &State) {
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
  for (const Set &S : Sets) {
    std::string P = std::string(S.Name) + "/";
    if (!R.Ns.count(P + "clang powf") || !R.Ns.count(P + "one at a time: powf"))
      continue;
    // glibc's powf the faster way clang calls it: from the -O3 loop (which
    // vectorizes around the calls) or one element at a time.
    double Base = std::min(R.Ns[P + "clang powf"], R.Ns[P + "one at a time: powf"]);
    std::printf("\n| -march=%s loop | ns/element | speed-up over glibc powf (the faster powf row) |\n"
                "|---|---|---|\n",
                S.March);
    for (const Row &Rw : S.Rows)
      if (R.Ns.count(P + Rw.Name))
        std::printf("| %s | %.3f | %.2fx |\n", Rw.Name.c_str(), R.Ns[P + Rw.Name],
                    Base / R.Ns[P + Rw.Name]);
    std::printf("\n| -march=%s | without the plugin ns | with it ns | speed-up |\n|---|---|---|---|\n",
                S.March);
    for (auto [Plain, Fast] :
         {std::pair<const char *, const char *>{"clang powf", "clang+plugin -fast-specular powf"},
          {"clang fastpowf_fmul", "clang+plugin fastpowf_fmul"},
          {"clang fastpowf_total", "clang+plugin fastpowf_total"},
          {"flang", "flang+plugin -fast-specular"},
          {"rustc", "rustc+plugin -fast-specular"}})
      if (R.Ns.count(P + Plain) && R.Ns.count(P + Fast))
        std::printf("| %s | %.3f | %.3f | %.2fx |\n", Fast, R.Ns[P + Plain], R.Ns[P + Fast],
                    R.Ns[P + Plain] / R.Ns[P + Fast]);
  }
  benchmark::Shutdown();
  return 0;
}
