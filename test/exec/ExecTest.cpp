//===- test/exec/ExecTest.cpp - Compiled code == runtime reference ---------===//
//
// Kernels compiled by clang with -fast-specular must return exactly the
// reference's bits inside the transformed domain and exactly libm's outside
// it (the guard's cold path); compiled without the flag, exactly libm's.
// Inputs: every float in [0, 1] through the vectorized loops, and over 10^7
// chosen inputs (every segment boundary, the underflow edge of each
// exponent, values the clamp folds, random bits) through the scalar ones.
//
//===----------------------------------------------------------------------===//

#include "fastpow/Chain.h"
#include "fastpow/FloatBits.h"
#include "fastpow/fastpow.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <iterator>
#include <random>
#include <string>
#include <tuple>
#include <vector>

using fastpow::bitsOf;
using fastpow::floatOf;

#define EXPONENTS(X)                                                           \
  X(s0, 0.0f) X(shalf, 0.5f) X(s3, 3.0f) X(s635, 6.35f) X(s10, 10.0f)          \
  X(s60, 60.0f) X(s255, 255.99998f) X(s1000, 1000.0f)

struct material {
  float kd, shininess;
};

// kernels.c and kernels_std.cpp, compiled with -fast-specular (prefix fast_:
// the default fmul core; paper_: -fast-specular-variant=paper) and without
// (libm_).
#define BUILD_KERNELS(P)                                                       \
  EXPONENTS(P##_DECLARE)                                                       \
  float P##_clamp(float);                                                      \
  float P##_max0(float);                                                       \
  float P##_below_only(float);                                                 \
  float P##_material(const material *, float);                                 \
  double P##_dbl(double);                                                      \
  float P##_powi1000(float);                                                   \
  float P##_std_pow(float);                                                    \
  float P##_std_material(const material *, float);                            \
  void P##_row_below_only(float *, const float *, int);                        \
  void P##_row_raw(float *, const float *, int);                               \
  void P##_row_invariant(float *, const float *, int, float);                  \
  void P##_row_per_element(float *, const float *, const int *, const float *, int);
#define fast_DECLARE(name, s)                                                  \
  float fast_##name(float);                                                    \
  void fast_row_##name(float *, const float *, int);
#define paper_DECLARE(name, s)                                                 \
  float paper_##name(float);                                                   \
  void paper_row_##name(float *, const float *, int);
#define poly3_DECLARE(name, s) float poly3_##name(float); void poly3_row_##name(float *, const float *, int);
#define poly4_DECLARE(name, s) float poly4_##name(float); void poly4_row_##name(float *, const float *, int);
#define poly5_DECLARE(name, s) float poly5_##name(float); void poly5_row_##name(float *, const float *, int);
#define poly6_DECLARE(name, s) float poly6_##name(float); void poly6_row_##name(float *, const float *, int);
#define poly5fma_DECLARE(name, s) float poly5fma_##name(float); void poly5fma_row_##name(float *, const float *, int);
#define libm_DECLARE(name, s)                                                  \
  float libm_##name(float);                                                    \
  void libm_row_##name(float *, const float *, int);

extern "C" {
BUILD_KERNELS(fast)
BUILD_KERNELS(paper)
BUILD_KERNELS(poly3)
BUILD_KERNELS(poly4)
BUILD_KERNELS(poly5)
BUILD_KERNELS(poly6)
#ifndef FASTPOW_EXEC_FUSED
BUILD_KERNELS(poly5fma)
#endif
BUILD_KERNELS(libm)
#define CHOICE_DECLARE(P)                                                      \
  void P##_clamped(float *, const float *, int);                               \
  void P##_below_only(float *, const float *, int);                            \
  void P##_invariant(float *, const float *, int, float);                      \
  float P##_reduction(const float *, int);
#define SCOPE_DECLARE(P)                                                       \
  float P##_gamma_branches(float, int);                                        \
  float P##_gamma_select(float, int);                                          \
  float P##_gamma_or_specular(float, float, int);
SCOPE_DECLARE(scope_O2)
SCOPE_DECLARE(scope_O3)
CHOICE_DECLARE(choice_vec)
CHOICE_DECLARE(choice_scalar)
float fast_total_any(float);
float fast_total_runtime(float, float);
#define TOTAL_LOOPS_DECLARE(P)                                                 \
  void P##_unclamped(float *, const float *, int);                             \
  void P##_below_only(float *, const float *, int);                            \
  void P##_invariant(float *, const float *, int, float);                      \
  void P##_per_element(float *, const float *, const float *, int);
TOTAL_LOOPS_DECLARE(total_loops)
#ifndef FASTPOW_EXEC_FUSED
TOTAL_LOOPS_DECLARE(total_loops_v3)
#endif
}

namespace {

unsigned Passed = 0, Failed = 0;
// The step through (0, 1)'s floats of the error-bound check (--inputs: a
// coarser one, about 170,000 points).
uint32_t BoundStride = 61;

void report(bool OK, const char *What, const char *Name, const char *Detail) {
  (OK ? Passed : Failed)++;
  std::printf("%s %-34s %-12s %s\n", OK ? "PASS" : "FAIL", What, Name, Detail);
  std::fflush(stdout); // A crash under qemu shows where it happened.
}

/// Compares Got(x) and Want(x) bit for bit over \p In; NaNs match any NaN.
void expectSameBits(const char *What, const char *Name, const std::vector<float> &In,
                    const std::function<float(float)> &Got,
                    const std::function<float(float)> &Want) {
  for (float X : In) {
    float G = Got(X), W = Want(X);
    if (bitsOf(G) != bitsOf(W) && !(std::isnan(G) && std::isnan(W))) {
      char Detail[160];
      std::snprintf(Detail, sizeof Detail, "input %a (bits %08x): got %a, want %a",
                    X, bitsOf(X), G, W);
      return report(false, What, Name, Detail);
    }
  }
  char Detail[64];
  std::snprintf(Detail, sizeof Detail, "%zu inputs", In.size());
  report(true, What, Name, Detail);
}

/// Over 10^7 inputs that exercise every decision in the datapath (\p Total
/// in all: the sanitizer build runs fewer random ones).
std::vector<float> chosenInputs(size_t Total) {
  std::vector<float> In;
  // Each segment boundary of the 23-bit fraction, +-3 ulps, every exponent.
  const uint32_t Fracs[] = {0, 1u << 21, 2u << 21, 3u << 21, (1u << 23)};
  for (uint32_t Exp = 0; Exp <= 127; ++Exp)
    for (uint32_t F : Fracs)
      for (int D = -3; D <= 3; ++D) {
        int64_t B = int64_t(Exp << 23) + F + D;
        if (B >= 0 && B <= 0x3F800000)
          In.push_back(floatOf(uint32_t(B)));
      }
  // The underflow edge x = 2^(-126/s) of several exponents, +-2000 ulps.
  for (float S : {0.5f, 6.35f, 47.3f, 60.0f, 100.0f, 255.99998f, 1000.0f}) {
    uint32_t Edge = bitsOf(std::pow(2.0f, -126.0f / S));
    for (int D = -2000; D <= 2000; ++D)
      In.push_back(floatOf(Edge + D));
  }
  // What a clamp or guard folds: 0, -0, 1, beyond, NaN, infinities, ...
  for (float F : {0.0f, -0.0f, 1.0f, 1.0000001f, 1.0000002f, 2.0f, -1e-30f,
                  -1.0f, 1e10f, 1e30f, INFINITY, -INFINITY, NAN, -NAN, 1e-45f,
                  1e-40f, 1.1754942e-38f})
    In.push_back(F);
  // Random bit patterns in [0, 1] and anywhere, to 10^7 in total.
  std::mt19937 Rng(20261214);
  std::uniform_int_distribution<uint32_t> Unit(0, 0x3F800000), Any;
  size_t Random = Total - In.size();
  while (In.size() < Total - Random / 10)
    In.push_back(floatOf(Unit(Rng)));
  while (In.size() < Total)
    In.push_back(floatOf(Any(Rng)));
  return In;
}

/// \p N, or all of \p In where it has fewer (a run with --inputs).
std::ptrdiff_t upTo(const std::vector<float> &In, size_t N) {
  return std::ptrdiff_t(std::min(In.size(), N));
}

struct ConstantKernel {
  const char *Name;
  float S;
  float (*Fast)(float), (*Libm)(float);
  void (*FastRow)(float *, const float *, int), (*LibmRow)(float *, const float *, int);
};

/// One -fast-specular build of the kernels and the reference it must match.
struct Build {
  const char *Variant;
  int Rung;    // Its row of the ladder (fastpow/Rungs.h).
  bool Budget; // Built with an error budget: exponents below 1 are in scope.
  std::vector<ConstantKernel> Kernels;
  float (*BelowOnly)(float), (*Material)(const material *, float);
  double (*Dbl)(double);
  float (*Powi1000)(float), (*StdPow)(float), (*StdMaterial)(const material *, float);
  void (*RowBelowOnly)(float *, const float *, int), (*RowRaw)(float *, const float *, int);
  void (*RowInvariant)(float *, const float *, int, float);
  void (*RowPerElement)(float *, const float *, const int *, const float *, int);
  bool Fused = false; // Built for a CPU with FMA: the polynomials' fused form.

  /// The reference of the datapath this build uses, s in its range.
  float datapath(float X, float S) const {
    return Fused ? fastpowf_rung_fused(Rung, X, S) : fastpowf_rung(Rung, X, S);
  }
  /// Whether a run-time exponent takes the fast path (8.16 below 256 for
  /// the paper's rung; the polynomials only check the sign).
  bool exponentInRange(float S) const {
    double Limit = fastpow_rung_exponent_limit(Rung);
    if (std::strcmp(Variant, "paper") == 0)
      Limit = 256;
    return S >= 0 && (std::isinf(Limit) || S < Limit);
  }
  /// Whether the bound of this build's rung holds.
  double bound() const { return fastpow_rung_max_abs_error(Rung); }
};

// A Build of the kernels compiled with prefix P (fast_ or paper_).
#define KERNEL_ENTRY(P, name, s) {#name, s, P##_##name, libm_##name, P##_row_##name, libm_row_##name},
#define fast_ENTRY(name, s) KERNEL_ENTRY(fast, name, s)
#define paper_ENTRY(name, s) KERNEL_ENTRY(paper, name, s)
#define poly3_ENTRY(name, s) KERNEL_ENTRY(poly3, name, s)
#define poly4_ENTRY(name, s) KERNEL_ENTRY(poly4, name, s)
#define poly5_ENTRY(name, s) KERNEL_ENTRY(poly5, name, s)
#ifndef FASTPOW_EXEC_FUSED
#define poly5fma_ENTRY(name, s) KERNEL_ENTRY(poly5fma, name, s)
#endif
#define poly6_ENTRY(name, s) KERNEL_ENTRY(poly6, name, s)
#define BUILD(P, Variant, Budget)                                              \
  Build {                                                                      \
    Variant, fastpow_rung_find(Variant), Budget, {EXPONENTS(P##_ENTRY)},       \
        P##_below_only, P##_material,                                          \
        P##_dbl, P##_powi1000, P##_std_pow, P##_std_material,                  \
        P##_row_below_only, P##_row_raw, P##_row_invariant, P##_row_per_element \
  }

/// The default build (fmul, no budget), and one per named rung with a budget;
/// on an x86-64 CPU with FMA also poly5 built for one (-march=haswell),
/// which emits the fused form. A cross build for a target whose FMA is as
/// cheap as a multiply (AArch64, RISC-V with F) has the polynomials fused
/// throughout (FASTPOW_EXEC_FUSED) and no separate fused build.
std::vector<Build> builds() {
  std::vector<Build> All = {BUILD(fast, "fmul", false),  BUILD(paper, "paper", true),
          BUILD(poly3, "poly3", true), BUILD(poly4, "poly4", true),
          BUILD(poly5, "poly5", true), BUILD(poly6, "poly6", true)};
#ifdef FASTPOW_EXEC_FUSED
  for (Build &B : All)
    B.Fused = B.Rung > 1; // The polynomial rungs (paper and fmul have no fused form).
  return All;
#else
  if (__builtin_cpu_supports("fma") && __builtin_cpu_supports("avx2")) {
    Build Fused = BUILD(poly5fma, "poly5", true);
    Fused.Fused = true;
    All.push_back(Fused);
  } else {
    std::printf("-- no FMA on this CPU: the fused build is not run\n");
  }
  return All;
#endif
}

/// The reference for powf(clamp01(x), s) as the pass lowers it: a multiply
/// chain for small integers, else the build's datapath.
float referenceFor(const Build &B, float S, float X) {
  if (!B.Budget && S > 0 && S < 1) // Not specular: left alone.
    return ::powf(X, S);
  if (S == std::floor(S) && S >= 1 &&
      fastpow::chainMultiplies(unsigned(S)) <= fastpow::DefaultMaxChainMultiplies)
    return fastpow_chain_f32(X, unsigned(S));
  return B.datapath(X, S);
}

void checkConstantKernel(const Build &B, const ConstantKernel &K,
                         const std::vector<float> &In) {
  expectSameBits("clamped, fast == reference", K.Name, In, K.Fast,
                 [&](float X) { return referenceFor(B, K.S, fast_clamp(X)); });
  // fmaxf(-0, +0) may be either zero, and powf(+-0, s) differs in sign only
  // for odd integer s: zeros compare by value there.
  expectSameBits("without flag == libm powf", K.Name, In, K.Libm, [&](float X) {
    float Got = K.Libm(X), Want = ::powf(fast_clamp(X), K.S);
    return Got == 0 && Want == 0 ? Got : Want;
  });
}

void checkRowExhaustive(const Build &B, const ConstantKernel &K) {
  // Every float in [0, 1], in chunks, through the vectorized loop.
  const uint32_t Chunk = 1u << 20, End = 0x3F800001;
  std::vector<float> In(Chunk), Out(Chunk);
  for (uint32_t Begin = 0; Begin < End; Begin += Chunk) {
    int N = int(std::min(Chunk, End - Begin));
    for (int I = 0; I < N; ++I)
      In[I] = floatOf(Begin + I);
    K.FastRow(Out.data(), In.data(), N);
    for (int I = 0; I < N; ++I)
      if (bitsOf(Out[I]) != bitsOf(referenceFor(B, K.S, In[I]))) {
        char Detail[96];
        std::snprintf(Detail, sizeof Detail, "input %a: got %a", In[I], Out[I]);
        return report(false, "vector loop == reference", K.Name, Detail);
      }
  }
  report(true, "vector loop == reference", K.Name, "every float in [0, 1]");
}

void checkErrorBound(const char *Name, const std::function<float(float)> &Fast,
                     float S, double Bound) {
  // Over (0, 1): within the bound of docs/ACCURACY.md.
  double Worst = 0;
  for (uint32_t B = 1; B < 0x3F800000; B += BoundStride) {
    float X = floatOf(B);
    Worst = std::max(Worst, std::fabs(double(Fast(X)) - std::pow(double(X), double(S))));
  }
  char Detail[64];
  std::snprintf(Detail, sizeof Detail, "max abs error %.6f", Worst);
  report(Worst <= Bound, "vs double pow, within bound", Name, Detail);
}

void checkCallForms(const Build &B, const std::vector<float> &In) {
  // std::max(0.f, d): the fast path in [0, 1], libm's powf above 1.
  auto BelowOnly = [&](float D) {
    float C = D > 0.f ? D : 0.f;
    return C <= 1.f ? B.datapath(C, 47.3f) : ::powf(C, 47.3f);
  };
  expectSameBits("guarded: reference in, libm out", "below_only", In, B.BelowOnly, BelowOnly);
  expectSameBits("guarded: std::pow", "std_pow", In, B.StdPow, BelowOnly);
  checkErrorBound("below_only", B.BelowOnly, 47.3f, B.bound());

  // A run-time exponent: the fast path where it is in range, libm outside.
  for (float S : {0.0f, 0.5f, 6.35f, 47.3f, 255.9f, 256.0f, 1000.0f, 1425.0f,
                  1e6f, INFINITY, -1.0f, -0.0f, NAN}) {
    material M{0.5f, S};
    char Name[32];
    std::snprintf(Name, sizeof Name, "material %g", S);
    std::vector<float> Some(In.begin(), In.begin() + upTo(In, 1000000));
    expectSameBits("runtime exponent", Name, Some,
                   [&](float D) { return B.Material(&M, D); },
                   [&](float D) {
                     float C = fast_clamp(D);
                     return B.exponentInRange(S) ? B.datapath(C, S) : ::powf(C, S);
                   });
  }
  // The case: std::pow(std::max(0.f, d), m->shininess).
  for (float S : {0.0f, 6.35f, 47.3f, 255.9f, 256.0f, 1000.0f, 1425.0f, -2.0f}) {
    material M{0.5f, S};
    char Name[32];
    std::snprintf(Name, sizeof Name, "std_material %g", S);
    std::vector<float> Some(In.begin(), In.begin() + upTo(In, 1000000));
    Some.insert(Some.end(), In.end() - upTo(In, 200000), In.end());
    expectSameBits("guarded: base and exponent", Name, Some,
                   [&](float D) { return B.StdMaterial(&M, D); },
                   [&](float D) {
                     float C = D > 0.f ? D : 0.f;
                     bool Fast = C <= 1.f && B.exponentInRange(S);
                     return Fast ? B.datapath(C, S) : ::powf(C, S);
                   });
  }
  // pow(0, 0) = 1 through the run-time path too.
  material Zero{0.5f, 0.0f};
  report(B.Material(&Zero, 0.0f) == 1.0f, "runtime exponent 0, base 0", "material", "");

  // double pow, computed in single precision (always the paper's core).
  expectSameBits("double: reference", "dbl", In,
                 [&](float D) { return float(B.Dbl(D)); },
                 [](float D) {
                   double C = std::fmax(std::fmin(double(D), 1.0), 0.0);
                   return float(fastpow_f64(C, 47.3));
                 });
  checkErrorBound("dbl", [&](float D) { return float(B.Dbl(D)); }, 47.3f,
                  fastpow_max_abs_error());

  // __builtin_powif(x, 1000): the datapath (the chain would be too long).
  expectSameBits("powi: reference", "powi1000", In, B.Powi1000,
                 [&](float D) { return B.datapath(fast_clamp(D), 1000.0f); });
}

/// Runs \p Row over \p In in one call (so the vector body sees every kind
/// of lane side by side) and compares each element with \p Want.
void expectRowBits(const char *What, const char *Name, const std::vector<float> &In,
                   const std::function<void(float *, const float *, int)> &Row,
                   const std::function<float(size_t, float)> &Want) {
  std::vector<float> Out(In.size());
  Row(Out.data(), In.data(), int(In.size()));
  for (size_t I = 0; I < In.size(); ++I) {
    float W = Want(I, In[I]);
    if (bitsOf(Out[I]) != bitsOf(W) && !(std::isnan(Out[I]) && std::isnan(W))) {
      char Detail[160];
      std::snprintf(Detail, sizeof Detail, "element %zu, input %a: got %a, want %a",
                    I, In[I], Out[I], W);
      return report(false, What, Name, Detail);
    }
  }
  char Detail[64];
  std::snprintf(Detail, sizeof Detail, "%zu elements", In.size());
  report(true, What, Name, Detail);
}

/// Guarded loops, vectorized with a masked cold call: the reference where
/// the lane is in the domain, libm's powf for the lanes that are not.
void checkGuardedLoops(const Build &B, const std::vector<float> &In) {
  expectRowBits("vector guard: ref in, libm out", "row_below_only", In,
                B.RowBelowOnly, [&](size_t, float X) {
                  float C = fast_max0(X); // As compiled (any NaN gives 0).
                  return C <= 1.f ? B.datapath(C, 23.7f) : ::powf(C, 23.7f);
                });
  expectRowBits("vector guard: ref in, libm out", "row_raw", In, B.RowRaw,
                [&](size_t, float X) {
                  bool In01 = !std::signbit(X) && X <= 1.f;
                  return In01 ? B.datapath(X, 20.3f) : ::powf(X, 20.3f);
                });
  for (float S : {0.0f, 6.35f, 300.0f, 1425.0f, -1.0f, NAN}) {
    char Name[48];
    std::snprintf(Name, sizeof Name, "row_invariant s=%g", S);
    std::vector<float> Some(In.begin(), In.begin() + upTo(In, 1000000));
    expectRowBits("vector guard: run-time s", Name, Some,
                  [&](float *O, const float *I, int N) { B.RowInvariant(O, I, N, S); },
                  [&](size_t, float X) {
                    float C = fast_clamp(X);
                    return B.exponentInRange(S) ? B.datapath(C, S) : ::powf(C, S);
                  });
  }
  // A material table with an exponent out of every range among the rest.
  const float Shininess[] = {6.35f, 47.3f, 0.5f, 1425.0f, -2.0f, 255.9f, 0.0f};
  std::vector<int> Mat(In.size());
  std::mt19937 Rng(7);
  for (int &M : Mat)
    M = int(Rng() % 7);
  expectRowBits("vector guard: per-element s", "row_per_element", In,
                [&](float *O, const float *I, int N) {
                  B.RowPerElement(O, I, Mat.data(), Shininess, N);
                },
                [&](size_t K, float X) {
                  float C = fast_clamp(X), S = Shininess[Mat[K]];
                  return B.exponentInRange(S) ? B.datapath(C, S) : ::powf(C, S);
                });
}

/// Loops built with the cost model on (kernels_choice.c): vectorized, the
/// sequence's bits in every element (the scalar remainder's too: the count
/// is odd); scalar, the call put back, libm's bits.
// Whether choice_vec's loops vectorize on this target: not on a RISC-V
// without V, whose loops stay scalar (the choice then puts the call back, as
// in choice_scalar). And whether a float reduction in C's order does: AArch64
// and RVV vectorize it in order (fadda, vfredosum), so the sequence stays
// and the sum is the reference's in the same order; x86 does not.
#if defined(__riscv) && !defined(__riscv_vector)
constexpr bool VecLoopsVectorize = false;
#else
constexpr bool VecLoopsVectorize = true;
#endif
#if defined(__aarch64__) || defined(__riscv_vector)
constexpr bool OrderedReductionsVectorize = true;
#else
constexpr bool OrderedReductionsVectorize = false;
#endif

void checkLoopChoices(const std::vector<float> &All) {
  std::vector<float> In(All.begin(), All.begin() + upTo(All, 1000003));
  auto Fmul = [](float X, float S) { return fastpowf_rung(fastpow_rung_find("fmul"), X, S); };
  auto Clamped = [&](bool Fast) {
    return [=](size_t, float X) {
      float C = fast_clamp(X);
      return Fast ? Fmul(C, 6.35f) : ::powf(C, 6.35f);
    };
  };
  auto BelowOnly = [&](bool Fast) {
    return [=](size_t, float X) {
      float C = fast_max0(X);
      return Fast && C <= 1.f ? Fmul(C, 23.7f) : ::powf(C, 23.7f);
    };
  };
  const char *Vectorized =
      VecLoopsVectorize ? "loop choice: vectorized, reference" : "loop choice: scalar target, libm";
  expectRowBits(Vectorized, "clamped", In, choice_vec_clamped, Clamped(VecLoopsVectorize));
  expectRowBits(Vectorized, "below_only", In, choice_vec_below_only,
                BelowOnly(VecLoopsVectorize));
  expectRowBits("loop choice: scalar, libm powf", "clamped", In, choice_scalar_clamped,
                Clamped(false));
  expectRowBits("loop choice: scalar, libm powf", "below_only", In, choice_scalar_below_only,
                BelowOnly(false));
  for (float S : {0.0f, 6.35f, 1425.0f, -1.0f}) {
    char Name[48];
    std::snprintf(Name, sizeof Name, "invariant s=%g", S);
    bool InRange = VecLoopsVectorize && S >= 0 && S < 65536;
    expectRowBits(Vectorized, Name, In,
                  [&](float *O, const float *I, int N) { choice_vec_invariant(O, I, N, S); },
                  [&](size_t, float X) {
                    float C = fast_clamp(X);
                    return InRange ? Fmul(C, S) : ::powf(C, S);
                  });
    expectRowBits("loop choice: scalar, libm powf", Name, In,
                  [&](float *O, const float *I, int N) { choice_scalar_invariant(O, I, N, S); },
                  [&](size_t, float X) { return ::powf(fast_clamp(X), S); });
  }
  // A float reduction in C's order: where it stays scalar the call is put
  // back and the sum is libm's to the bit; where it vectorizes in order the
  // sequence stays, and the sum is the reference's in C's order.
  float Libm = 0.f, Fast = 0.f;
  for (float X : In) {
    Libm += ::powf(fast_clamp(X), 6.35f);
    Fast += Fmul(fast_clamp(X), 6.35f);
  }
  for (auto [Name, Reduce, Vectorizes] :
       {std::tuple{"vec", &choice_vec_reduction, OrderedReductionsVectorize},
        std::tuple{"scalar", &choice_scalar_reduction, false}}) {
    float Got = Reduce(In.data(), int(In.size()));
    float Want = Vectorizes ? Fast : Libm;
    char Detail[96];
    std::snprintf(Detail, sizeof Detail, "got %a, want %a", Got, Want);
    report(bitsOf(Got) == bitsOf(Want),
           Vectorizes ? "loop choice: ordered reduction, reference"
                      : "loop choice: reduction, libm powf",
           Name, Detail);
  }
}

/// Exponents below 1 through selects and phis (kernels_scope.c): libm's
/// bits without a budget; a run-time arm of at least 1 the sequence's.
void checkScope(const std::vector<float> &All) {
  std::vector<float> In(All.begin(), All.begin() + upTo(All, 1000000));
  auto Fmul = [](float X, float S) { return fastpowf_rung(fastpow_rung_find("fmul"), X, S); };
  struct Level {
    const char *Name;
    float (*Branches)(float, int), (*Select)(float, int), (*Mixed)(float, float, int);
  };
  for (const Level &L : {Level{"-O2", scope_O2_gamma_branches, scope_O2_gamma_select,
                               scope_O2_gamma_or_specular},
                         Level{"-O3", scope_O3_gamma_branches, scope_O3_gamma_select,
                               scope_O3_gamma_or_specular}}) {
    for (int C : {0, 1}) {
      char Name[48];
      std::snprintf(Name, sizeof Name, "gamma_branches %s c=%d", L.Name, C);
      expectSameBits("scope: select of gammas == libm", Name, In,
                     [&](float X) { return L.Branches(X, C); },
                     [&](float X) { return ::powf(fast_clamp(X), C ? 0.5f : 1 / 2.2f); });
      std::snprintf(Name, sizeof Name, "gamma_select %s linear=%d", L.Name, C);
      expectSameBits("scope: select of gammas == libm", Name, In,
                     [&](float X) { return L.Select(X, C); },
                     [&](float X) { return ::powf(fast_clamp(X), C ? 0.8f : 0.4545f); });
    }
    for (float S : {0.25f, 0.0f, 1.0f, 24.6f}) {
      char Name[48];
      std::snprintf(Name, sizeof Name, "gamma_or_specular %s s=%g", L.Name, S);
      expectSameBits("scope: gamma arm libm, s >= 1 reference", Name, In,
                     [&](float X) { return L.Mixed(X, S, 0); },
                     [&](float X) {
                       float C = fast_clamp(X);
                       return S >= 1 ? Fmul(C, S) : ::powf(C, S);
                     });
      expectSameBits("scope: gamma arm libm, s >= 1 reference", Name, In,
                     [&](float X) { return L.Mixed(X, S, 1); },
                     [&](float X) { return ::powf(fast_clamp(X), 0.4545f); });
    }
  }
}

void checkTotal(const std::vector<float> &In) {
  // The total policy: the reference's bits for every input.
  expectSameBits("total: reference", "total_any", In, fast_total_any,
                 [](float D) { return fastpowf_total(D, 6.35f); });
  for (float S : {0.0f, 0.5f, 6.35f, 1000.0f, -2.5f, -3.0f, 3.0f, INFINITY, NAN}) {
    char Name[32];
    std::snprintf(Name, sizeof Name, "total s=%g", S);
    std::vector<float> Some(In.begin(), In.begin() + upTo(In, 1000000));
    Some.insert(Some.end(), In.end() - upTo(In, 200000), In.end()); // Random bits too.
    expectSameBits("total: reference", Name, Some,
                   [&](float D) { return fast_total_runtime(D, S); },
                   [&](float D) { return fastpowf_total(D, S); });
  }
}

/// One build of kernels_total_loops.c, and whether its loops take the total
/// form (else their calls went back to libm): those with a constant
/// exponent, and those with a run-time one.
struct TotalLoops {
  const char *Name;
  bool ConstantTaken, RuntimeTaken;
  void (*Unclamped)(float *, const float *, int), (*BelowOnly)(float *, const float *, int);
  void (*Invariant)(float *, const float *, int, float);
  void (*PerElement)(float *, const float *, const float *, int);
};
#define TOTAL_LOOPS(P, C, R)                                                   \
  TotalLoops { #P, C, R, P##_unclamped, P##_below_only, P##_invariant, P##_per_element }

/// The builds: the target's default and, on an x86-64 CPU with AVX2, the
/// x86-64-v3 one. At x86's four SSE lanes a run-time exponent's total form
/// does not clear the margin (its lanes carry the model's error), so those
/// loops go back to libm; a RISC-V without V keeps every loop scalar.
std::vector<TotalLoops> totalLoopBuilds() {
#if defined(__x86_64__)
  std::vector<TotalLoops> All = {TOTAL_LOOPS(total_loops, true, false)};
#else
  std::vector<TotalLoops> All = {TOTAL_LOOPS(total_loops, VecLoopsVectorize, VecLoopsVectorize)};
#endif
#ifndef FASTPOW_EXEC_FUSED
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
      __builtin_cpu_supports("bmi2"))
    All.push_back(TOTAL_LOOPS(total_loops_v3, true, true));
  else
    std::printf("-- no AVX2 on this CPU: the x86-64-v3 total loops are not run\n");
#endif
  return All;
}

/// The total form in vectorized loops (kernels_total_loops.c): vectors wholly
/// in the fmul datapath's domain, vectors with one lane outside it (at each
/// position in turn, of every kind: -0, negative, above 1, infinities, NaN),
/// random bits; and per-element exponents likewise. Every element, the
/// scalar remainder's too (the count is odd), has the reference's bits;
/// where the loops stay scalar the calls go back to libm.
void checkTotalLoops(const TotalLoops &L, const std::vector<float> &All) {
  std::mt19937 Rng(20261222);
  std::uniform_int_distribution<uint32_t> Unit(0, 0x3F800000), Any;
  std::uniform_real_distribution<float> Exponent(0.0f, 300.0f);
  const float Outside[] = {-0.0f, -0.5f, -1.0f, -3.0f, 1.0000001f, 2.0f, 1e30f,
                           INFINITY, -INFINITY, NAN, -NAN, -1e-45f};
  const float OddExponents[] = {0.0f, -0.0f, -1.0f, -6.35f, 65536.0f, 1e6f, 1e-45f,
                                INFINITY, -INFINITY, NAN, 3.0f, 1.0f};
  const size_t N = 64 * 3001 + 13;
  std::vector<float> X(N), S(N);
  for (size_t I = 0; I < N; ++I) {
    size_t Block = I / 64;
    X[I] = Block % 3 == 2 ? floatOf(Any(Rng)) : floatOf(Unit(Rng));
    S[I] = Exponent(Rng);
  }
  for (size_t Block = 0; Block * 64 < N; Block += 3) {
    size_t Lane = Block * 64 + 64 + (Block / 3) % 64; // A block of kind 1.
    if (Lane < N) {
      X[Lane] = Outside[(Block / 3) % std::size(Outside)];
      S[Lane] = OddExponents[(Block / 3) % std::size(OddExponents)];
    }
  }
  X.insert(X.end(), All.begin(), All.begin() + upTo(All, 200001));
  S.resize(X.size(), 6.35f);
  std::uniform_int_distribution<size_t> Pick(0, std::size(OddExponents) - 1);
  for (size_t I = N; I < S.size(); I += 97)
    S[I] = OddExponents[Pick(Rng)];
  auto Want = [](bool Taken) {
    return [=](float Base, float E) { return Taken ? fastpowf_total(Base, E) : ::powf(Base, E); };
  };
  auto Constant = Want(L.ConstantTaken), Runtime = Want(L.RuntimeTaken);
  const char *ConstantWhat = L.ConstantTaken ? "total loops: reference" : "total loops: libm";
  const char *RuntimeWhat = L.RuntimeTaken ? "total loops: reference" : "total loops: libm";
  auto Named = [&](const char *Row) { return std::string(L.Name) + " " + Row; };
  expectRowBits(ConstantWhat, Named("unclamped").c_str(), X, L.Unclamped,
                [&](size_t, float V) { return Constant(V, 20.3f); });
  // fmaxf(x, 0) is taken for never NaN, as LLVM takes NaNs for quiet
  // (BaseRange.cpp): AArch64's fmaxnm quiets a signaling NaN instead of
  // returning 0, so its bases here are quiet NaNs.
  std::vector<float> Quiet(X);
  for (float &V : Quiet)
    if (std::isnan(V))
      V = floatOf(bitsOf(V) | 0x00400000u);
  expectRowBits(ConstantWhat, Named("below_only").c_str(), Quiet, L.BelowOnly,
                [&](size_t, float V) { return Constant(fast_max0(V), 23.7f); });
  for (float E : {6.35f, 0.5f, 65535.99f, 65536.0f, 0.0f, -2.5f, NAN}) {
    char Row[40];
    std::snprintf(Row, sizeof Row, "invariant s=%.9g", E);
    expectRowBits(RuntimeWhat, Named(Row).c_str(), X,
                  [&](float *O, const float *I, int Count) { L.Invariant(O, I, Count, E); },
                  [&](size_t, float V) { return Runtime(V, E); });
  }
  expectRowBits(RuntimeWhat, Named("per_element").c_str(), X,
                [&](float *O, const float *I, int Count) { L.PerElement(O, I, S.data(), Count); },
                [&](size_t K, float V) { return Runtime(V, S[K]); });
}

void checkErrno() {
  // A transformed call does not set errno; the guard's cold call (libm)
  // still does where it runs.
  errno = 0;
  volatile float R = fast_s60(1e-10f); // Underflows to 0 in the fast path.
  report(R == 0.0f && errno == 0, "errno: fast path leaves it", "s60", "");
  errno = 0;
  R = libm_s60(1e-10f);
  report(R == 0.0f && errno == ERANGE, "errno: libm sets ERANGE", "s60", "");
  errno = 0;
  R = fast_below_only(1e10f); // Out of the domain: powf overflows.
  report(std::isinf(R) && errno == ERANGE, "errno: cold call sets ERANGE", "below_only", "");
}

/// The scalable vector length this runs at, in bits (0: none).
unsigned long scalableVectorBits() {
  unsigned long Bytes = 0;
#if defined(__ARM_FEATURE_SVE)
  __asm__("cntb %0" : "=r"(Bytes));
#elif defined(__riscv_vector)
  __asm__("csrr %0, vlenb" : "=r"(Bytes));
#endif
  return Bytes * 8;
}

void checkVectorBits(unsigned long Want) {
  char Detail[64];
  unsigned long Got = scalableVectorBits();
  std::snprintf(Detail, sizeof Detail, "%lu bits, want %lu", Got, Want);
  report(Got == Want, "scalable vector length", "", Detail);
}

} // namespace

int main(int argc, char **argv) {
  // --quick: the sanitizer build's run, 10^6 inputs and no exhaustive rows;
  // what it is for is the host code's memory and UB, not more inputs.
  // --inputs=N: the same with N inputs (the cross builds under qemu).
  // --vector-bits=N: fails unless the scalable vector length is N (a qemu
  // -cpu that did not take would test another length than it names).
  bool Quick = false;
  size_t Inputs = 10000000, FewerInputs = 2000000;
  for (int I = 1; I < argc; ++I) {
    if (std::strcmp(argv[I], "--quick") == 0)
      Quick = true, Inputs = FewerInputs = 1000000;
    else if (std::strncmp(argv[I], "--vector-bits=", 14) == 0)
      checkVectorBits(std::strtoul(argv[I] + 14, nullptr, 10));
    else if (std::strncmp(argv[I], "--inputs=", 9) == 0)
      Quick = true, BoundStride = 6101,
      Inputs = FewerInputs = std::max<size_t>(std::strtoul(argv[I] + 9, nullptr, 10), 100000);
  }
  std::vector<float> All = chosenInputs(Inputs);
  // The polynomial rungs share one template: 2 * 10^6 inputs each.
  std::vector<float> Fewer = chosenInputs(FewerInputs);
  for (const Build &B : builds()) {
    bool Segments = B.Rung <= 1; // paper and fmul.
    const std::vector<float> &In = Segments ? All : Fewer;
    std::printf("-- -fast-specular-variant=%s%s%s\n", B.Variant,
                B.Budget ? " with an error budget" : "", B.Fused ? ", -march=haswell (fused)" : "");
    for (const ConstantKernel &K : B.Kernels) {
      checkConstantKernel(B, K, In);
      if (K.S != 0 && (B.Budget || K.S >= 1)) // (Else left to libm.)
        checkErrorBound(K.Name, K.Fast, K.S, B.bound());
    }
    // Every float through the vector loops: four exponents for the segment
    // rungs, two for poly5 (the polynomial rungs share one template).
    bool Exhaustive = Segments || std::strcmp(B.Variant, "poly5") == 0;
    for (const ConstantKernel &K : B.Kernels)
      if (!Quick && Exhaustive &&
          (K.S == 6.35f || K.S == 1000.0f || (Segments && (K.S == 60.0f || K.S == 0.5f))))
        checkRowExhaustive(B, K);
    checkCallForms(B, In);
    checkGuardedLoops(B, In);
  }
  const std::vector<float> &In = All;
  expectSameBits("without flag == libm powf", "std_pow", In, libm_std_pow,
                 [](float D) { return ::powf(D > 0.f ? D : 0.f, 47.3f); });
  checkTotal(In);
  for (const TotalLoops &L : totalLoopBuilds())
    checkTotalLoops(L, In);
  checkLoopChoices(In);
  checkScope(In);
  checkErrno();
  std::printf("exec: %u passed, %u failed\n", Passed, Failed);
  return Failed ? 1 : 0;
}
