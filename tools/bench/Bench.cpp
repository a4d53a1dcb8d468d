//===- tools/bench/Bench.cpp - Every shading row, with and without fastpow ===//
//
// Times each loop of rows.c as compiled plainly (libm), with -fast-specular
// (fast) and with -fast-specular-policy=total (total), under every flag set,
// in one run, and prints every row's speed-up over the plain build of the
// same flags: libm time / fast time, from the medians of repetitions.
//
//===----------------------------------------------------------------------===//

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <vector>

struct material {
  float kd, ks, shininess;
};
struct hit {
  float ndotl, ndoth;
  const material *m;
};
// rows_cxx.cpp's.
struct Vec3 {
  float X, Y, Z;
};
struct Material {
  float Kd, Ks, Shininess;
};
struct Hit {
  Vec3 Normal, Light, Half;
  const Material *M;
};

extern "C" {
#define ROWS(P)                                                                \
  void P##_clamped(float *, const float *, int);                               \
  void P##_invariant(float *, const float *, int, float);                      \
  void P##_below_only(float *, const float *, int);                            \
  void P##_per_element(float *, const float *, const int *, const float *, int); \
  void P##_integer(float *, const float *, int);                               \
  void P##_unknown(float *, const float *, int);                               \
  void P##_ray_tracer(float *, const hit *, int);                              \
  void P##_cxx_hits(float *, const Hit *, int);                                \
  void P##_cxx_trace(float *, const Vec3 *, int);
#ifdef FASTPOW_BENCH_V3
#define FLAGSET_V3(X, B) X(B##_v3)
#else
#define FLAGSET_V3(X, B)
#endif
#define FLAGSETS(X, B)                                                         \
  X(B##_O3) X(B##_O3_novec) X(B##_native) X(B##_native_novec) X(B##_fastmath)  \
  X(B##_fastmath_novec) X(B##_O3_fastmath) X(B##_Os) FLAGSET_V3(X, B)
FLAGSETS(ROWS, libm)
FLAGSETS(ROWS, fast)
FLAGSETS(ROWS, total)
FLAGSETS(ROWS, inline)
}

namespace {

constexpr int N = 4096;

struct Build {
  void (*Clamped)(float *, const float *, int);
  void (*Invariant)(float *, const float *, int, float);
  void (*BelowOnly)(float *, const float *, int);
  void (*PerElement)(float *, const float *, const int *, const float *, int);
  void (*Integer)(float *, const float *, int);
  void (*Unknown)(float *, const float *, int);
  void (*RayTracer)(float *, const hit *, int);
  void (*CxxHits)(float *, const Hit *, int);
  void (*CxxTrace)(float *, const Vec3 *, int);
};
#define BUILD(P)                                                               \
  Build{P##_clamped, P##_invariant, P##_below_only, P##_per_element,           \
        P##_integer, P##_unknown, P##_ray_tracer, P##_cxx_hits, P##_cxx_trace},

const char *const FlagSets[] = {"-O3", "-O3 novec", "-O3 -march=native",
                                "-O3 -march=native novec",
                                "-O3 -march=native -ffast-math",
                                "-O3 -march=native -ffast-math novec", "-O3 -ffast-math",
                                "-Os",
#ifdef FASTPOW_BENCH_V3
                                "-O3 -march=x86-64-v3",
#endif
};
const Build LibmBuilds[] = {FLAGSETS(BUILD, libm)};
const Build FastBuilds[] = {FLAGSETS(BUILD, fast)};
const Build TotalBuilds[] = {FLAGSETS(BUILD, total)};
const Build InlineBuilds[] = {FLAGSETS(BUILD, inline)};
static_assert(std::size(FlagSets) == std::size(LibmBuilds), "a name for every flag set");

/// Whether this CPU runs the code of flag set \p Set (x86-64-v3's needs
/// AVX2, FMA, BMI2, F16C and MOVBE).
bool runsHere(int Set) {
#ifdef FASTPOW_BENCH_V3
  if (std::string(FlagSets[Set]).find("x86-64-v3") != std::string::npos)
    return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
           __builtin_cpu_supports("bmi2") && __builtin_cpu_supports("f16c") &&
           __builtin_cpu_supports("movbe");
#endif
  (void)Set;
  return true;
}

struct Inputs {
  std::vector<float> Unit, Mixed, Out;
  std::vector<int> Mat;
  std::vector<hit> Hits;
  std::vector<Hit> CxxHits;
  std::vector<Vec3> Rays; // Camera rays over the recursive tracer's scene.
  const float Shininess[8] = {6.35f, 10.5f, 23.7f, 47.3f, 60.0f, 128.0f, 200.5f, 1425.0f};
  const material Materials[4] = {{0.6f, 0.4f, 10.5f}, {0.5f, 0.5f, 47.3f},
                                 {0.3f, 0.7f, 255.9f}, {0.1f, 0.9f, 1425.0f}};
  const Material CxxMaterials[4] = {{0.6f, 0.4f, 10.5f}, {0.5f, 0.5f, 47.3f},
                                    {0.3f, 0.7f, 255.9f}, {0.1f, 0.9f, 1425.0f}};
  Inputs() : Unit(N), Mixed(N), Out(N), Mat(N), Hits(N), CxxHits(N), Rays(N) {
    for (int I = 0; I < N; ++I) { // A 64 x 64 image plane at z = -1.
      Vec3 D{(I % 64 - 31.5f) / 32.f, (31.5f - I / 64) / 32.f, -1.f};
      float Len = std::sqrt(D.X * D.X + D.Y * D.Y + D.Z * D.Z);
      Rays[I] = {D.X / Len, D.Y / Len, D.Z / Len};
    }
    std::mt19937 Rng(1);
    std::uniform_real_distribution<float> U(0.0f, 1.0f), M(-0.2f, 1.2f), D(-0.3f, 1.0f);
    for (int I = 0; I < N; ++I) {
      Unit[I] = U(Rng);
      Mixed[I] = M(Rng); // 29% outside [0, 1]: the guard's cold path.
      Mat[I] = int(Rng() % 8);
      Hits[I] = {D(Rng), D(Rng), &Materials[Rng() % 4]};
    }
    // Unit normals, light and half vectors: the dots fall in [-1, 1].
    auto unit = [&] {
      Vec3 V{M(Rng) - 0.5f, M(Rng) - 0.5f, M(Rng)};
      float Len = std::sqrt(V.X * V.X + V.Y * V.Y + V.Z * V.Z);
      return Vec3{V.X / Len, V.Y / Len, V.Z / Len};
    };
    for (Hit &H : CxxHits)
      H = {unit(), unit(), unit(), &CxxMaterials[Rng() % 4]};
  }
};
Inputs &inputs() {
  static Inputs In;
  return In;
}

struct Row {
  const char *Name, *Source;
  void (*Run)(const Build &, Inputs &);
};
const Row Rows[] = {
    {"clamped", "powf(clamp01(x), 6.35f)",
     [](const Build &B, Inputs &I) { B.Clamped(I.Out.data(), I.Unit.data(), N); }},
    {"invariant", "powf(clamp01(x), s), s loop-invariant (23.7)",
     [](const Build &B, Inputs &I) { B.Invariant(I.Out.data(), I.Unit.data(), N, 23.7f); }},
    {"below_only", "powf(fmaxf(x, 0), 23.7f), x in [0, 1)",
     [](const Build &B, Inputs &I) { B.BelowOnly(I.Out.data(), I.Unit.data(), N); }},
    {"per_element", "powf(clamp01(x), shininess[mat[i]])",
     [](const Build &B, Inputs &I) {
       B.PerElement(I.Out.data(), I.Unit.data(), I.Mat.data(), I.Shininess, N);
     }},
    {"integer", "powf(fmaxf(x, 0), 35.f)",
     [](const Build &B, Inputs &I) { B.Integer(I.Out.data(), I.Unit.data(), N); }},
    {"unknown", "powf(x, 20.3f), x in [0, 1)",
     [](const Build &B, Inputs &I) { B.Unknown(I.Out.data(), I.Unit.data(), N); }},
    {"unknown_mixed", "powf(x, 20.3f), 29% of x outside [0, 1]",
     [](const Build &B, Inputs &I) { B.Unknown(I.Out.data(), I.Mixed.data(), N); }},
    {"ray_tracer", "one hit at a time, material exponent",
     [](const Build &B, Inputs &I) { B.RayTracer(I.Out.data(), I.Hits.data(), N); }},
    {"cxx_hits", "C++: std::pow(std::max(0.f, dot(n, h)), material exponent), one hit at a time",
     [](const Build &B, Inputs &I) { B.CxxHits(I.Out.data(), I.CxxHits.data(), N); }},
    {"cxx_trace", "C++: a recursive ray tracer, std::pow(std::max(0.f, dot(n, h)), material "
                  "exponent) in the hit shader, one camera ray per element",
     [](const Build &B, Inputs &I) { B.CxxTrace(I.Out.data(), I.Rays.data(), N); }},
};

std::string benchName(const Row &R, int Set, const char *Build) {
  return std::string(R.Name) + "/" + std::to_string(Set) + "/" + Build;
}

/// Console output as usual, then a table of this run's ratios.
class RatioReporter : public benchmark::ConsoleReporter {
public:
  void ReportRuns(const std::vector<Run> &Runs) override {
    ConsoleReporter::ReportRuns(Runs);
    for (const Run &R : Runs) {
      bool Median = R.run_type == Run::RT_Aggregate && R.aggregate_name == "median";
      if (!R.error_occurred && (R.run_type == Run::RT_Iteration || Median))
        Seconds[R.run_name.function_name] = R.GetAdjustedCPUTime();
    }
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    std::printf("\nSpeed-up of -fast-specular over the plain build of the same flags "
                "(plain time / fast time, this run; 'total': -fast-specular-policy=total)\n\n");
    printHeader(" libm ns/elt (-O3) |");
    for (const Row &R : Rows)
      for (const char *Build : {"fast", "total"}) {
        std::printf("| %s%s | %.2f |", R.Name, Build[0] == 't' ? " (total)" : "",
                    Seconds[benchName(R, 0, "libm")] / N); // ns per element
        for (int Set = 0; Set < int(std::size(FlagSets)); ++Set) {
          double Plain = Seconds[benchName(R, Set, "libm")];
          double Fast = Seconds[benchName(R, Set, Build)];
          std::printf(Fast > 0 ? " %.2fx |" : " - |", Plain / Fast);
        }
        std::printf("\n");
      }
    std::printf("\nThe shared helpers against the same sequences inline (inline time / fast time, "
                "this run; 'inline': -fast-specular-cost-model=false; 1.00x: as fast)\n\n");
    printHeader("");
    for (const Row &R : Rows) {
      std::printf("| %s |", R.Name);
      for (int Set = 0; Set < int(std::size(FlagSets)); ++Set) {
        double Inline = Seconds[benchName(R, Set, "inline")];
        double Fast = Seconds[benchName(R, Set, "fast")];
        std::printf(Fast > 0 && Inline > 0 ? " %.2fx |" : " - |", Inline / Fast);
      }
      std::printf("\n");
    }
  }

private:
  /// A table's header: the row, \p Extra columns, then one per flag set.
  static void printHeader(const char *Extra) {
    std::printf("| row |%s", Extra);
    for (const char *F : FlagSets)
      std::printf(" %s |", F);
    std::printf("\n|---|%s", *Extra ? "---|" : "");
    for (size_t I = 0; I < std::size(FlagSets); ++I)
      std::printf("---|");
    std::printf("\n");
  }

  std::map<std::string, double> Seconds;
};

} // namespace

int main(int argc, char **argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv))
    return 1;
  for (const Row &R : Rows)
    for (int Set = 0; Set < int(std::size(FlagSets)); ++Set) {
      const std::pair<const char *, const Build *> Builds[] = {
          {"libm", &LibmBuilds[Set]},
          {"fast", &FastBuilds[Set]},
          {"total", &TotalBuilds[Set]},
          {"inline", &InlineBuilds[Set]}};
      if (!runsHere(Set))
        continue;
      for (auto [Name, B] : Builds)
        benchmark::RegisterBenchmark(benchName(R, Set, Name).c_str(),
                                     [&R, B = B](benchmark::State &State) {
                                       Inputs &In = inputs();
                                       for (auto _ : State) {
                                         R.Run(*B, In);
                                         benchmark::ClobberMemory();
                                       }
                                       State.SetItemsProcessed(State.iterations() * N);
                                     })
            ->MinTime(0.02);
    }
  RatioReporter Reporter;
  benchmark::RunSpecifiedBenchmarks(&Reporter);
  benchmark::Shutdown();
  return 0;
}
