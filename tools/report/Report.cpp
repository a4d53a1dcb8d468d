//===- tools/report/Report.cpp - Error against run time, beside the peers --===//
//
// Every rung of the accuracy ladder (compiled by clang with the plugin) and
// every peer (compiled without it), on the same inputs in the same run:
// accuracy against double pow, the worst-case search, the stiff and extreme
// suite, and speed as ratios to glibc's powf. Writes report.md, report.json
// and report.csv, then the plots (plot.py, matplotlib).
//
//===----------------------------------------------------------------------===//

#include "StiffSuite.h"
#include "runtime_simd_kernels.h"
#include "sleef_kernels.h"

#include "fastpow/Rungs.h"
#include "fastpow/Scene.h"
#include "fastpow/fastpow.h"

#include "llvm/Support/CommandLine.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

using namespace fastpow;
using Json = nlohmann::json;

using LoopFn = void (*)(const float *, float, float *, int);
using ChainFn = float (*)(float, float, int);
using PrepareFn = void (*)(float);

// The kernels: <rung>_<set>_loop / _chain from rung_kernels.c (rungs.inc
// lists the rungs, from fastpow/Rungs.h), peers_<set>_loop_<peer> from
// peer_kernels.c, libmvec_<set>_loop_powf, and sleef_kernels.c.
#define DECLARE_RUNG_SET(r, set)                                               \
  void r##_##set##_loop(const float *, float, float *, int);                   \
  float r##_##set##_chain(float, float, int);
#define DECLARE_PEER_SET(set, p)                                               \
  void peers_##set##_loop_##p(const float *, float, float *, int);             \
  float peers_##set##_chain_##p(float, float, int);
#define PEERS(X)                                                               \
  X(powf) X(exp2log2) X(mineiro_fastpow) X(mineiro_fasterpow) X(schraudolph)   \
  X(schlick) X(squaring4) X(squaring8) X(table512)
#define DECLARE_PEER(p)                                                        \
  DECLARE_PEER_SET(O3, p) DECLARE_PEER_SET(native, p) DECLARE_PEER_SET(novec, p)
extern "C" {
#define FASTPOW_RUNG(r)                                                        \
  DECLARE_RUNG_SET(r, O3) DECLARE_RUNG_SET(r, native) DECLARE_RUNG_SET(r, novec) \
  DECLARE_RUNG_SET(r, facts)
#include "rungs.inc"
#undef FASTPOW_RUNG
PEERS(DECLARE_PEER)
void peers_O3_prepare_table512(float);
void peers_native_prepare_table512(float);
void peers_novec_prepare_table512(float);
void libmvec_O3_loop_powf(const float *, float, float *, int);
void libmvec_native_loop_powf(const float *, float, float *, int);
// peer_kernels_cxx.cpp: the C++ peers, where their packages are installed.
#define DECLARE_CXX_PEER_SET(set, p)                                           \
  void cxxpeers_##set##_loop_##p(const float *, float, float *, int);          \
  float cxxpeers_##set##_chain_##p(float, float, int);
#define DECLARE_CXX_PEER(p)                                                    \
  DECLARE_CXX_PEER_SET(O3, p) DECLARE_CXX_PEER_SET(native, p) DECLARE_CXX_PEER_SET(novec, p)
DECLARE_CXX_PEER(xsimd)
DECLARE_CXX_PEER(eigen)
DECLARE_CXX_PEER(oiio_fast_pow_pos)
DECLARE_CXX_PEER(oiio_fast_safe_pow)
DECLARE_CXX_PEER(hwy)
}

namespace {

llvm::cl::OptionCategory Category("fastpow-report options");
llvm::cl::opt<std::string> OutDir("out", llvm::cl::desc("Directory for the report"),
                                  llvm::cl::value_desc("DIR"), llvm::cl::init("report"),
                                  llvm::cl::cat(Category));
llvm::cl::opt<std::string> SceneFile("scene",
                                     llvm::cl::desc("Restrict every metric to this scene's "
                                                    "exponents and base range"),
                                     llvm::cl::value_desc("FILE"), llvm::cl::cat(Category));
llvm::cl::opt<bool> Quick("quick",
                          llvm::cl::desc("Fewer inputs and a shorter search (the tests' run)"),
                          llvm::cl::cat(Category));
llvm::cl::opt<std::string> WidestISA(
    "widest-isa",
    llvm::cl::desc("Time SLEEF's loops at no wider an ISA than this one, as on a CPU "
                   "without the wider ones: avx512f, avx2, sse4.1 or sse2 (default: "
                   "the widest this CPU has)"),
    llvm::cl::value_desc("ISA"), llvm::cl::init(""), llvm::cl::cat(Category));
llvm::cl::opt<bool> NoPlots("no-plots", llvm::cl::desc("Skip the PNGs"),
                            llvm::cl::cat(Category));

float floatOf(uint32_t B) { return stiff::floatOfBits(B); }
uint32_t bitsOf(float F) { return stiff::bitsOfFloat(F); }

void progress(const char *Fmt, const std::string &A) {
  std::fprintf(stderr, Fmt, A.c_str());
  std::fflush(stderr);
}

/// VecFacts: the vectorized -O3 -march=native loop at equal facts: the
/// peers as they are, the rungs built with scenes/equal-facts.scene (no
/// exponent guard, which the peers do not have either).
struct Speed {
  double ScalarThroughput = 0, ScalarLatency = 0, VecO3 = 0, VecNative = 0, VecFacts = 0;
};

struct Accuracy {
  double MaxAbs = 0, AtS = 0, AtX = 0, MaxRel = 0, SumSq = 0, MaxStep = 0;
  size_t Count = 0, MonotoneViolations = 0, SpecialFailures = 0;
  double rms() const { return Count ? std::sqrt(SumSq / double(Count)) : 0; }
};

struct Worst {
  double Err = 0, S = 0, X = 0;
};

struct Method {
  std::string Name, Kind, Note;
  LoopFn Loop[3] = {}; // -O3, -O3 -march=native, -O3 without vectorizing.
  LoopFn Facts = nullptr; // -O3 -march=native at equal facts (rungs).
  PrepareFn Prepare[3] = {};
  ChainFn Chain = nullptr; // Without vectorizing.
  int Rung = -1;
  double Limit = 256; // Exponents it is asked for.
  std::vector<uint32_t> Boundaries;

  Accuracy Acc;
  Speed Time, Ratio; // ns per element; glibc powf's time over it.
  std::vector<stiff::Case> Suite;
  Worst Search;
  double PaperGrid = -1;

  void run(int Set, const float *X, float S, float *Y, int N) const {
    if (Prepare[Set])
      Prepare[Set](S);
    Loop[Set](X, S, Y, N);
  }
  float eval(float X, float S) const {
    float Y;
    run(0, &X, S, &Y, 1);
    return Y;
  }
};

/// The widest vector ISA this CPU has, as SLEEF's loops run it; the
/// compiled loops of the native column take what -march=native gives.
std::string vectorWidth() {
  const sleef_entry E = sleef_select(WidestISA.c_str());
  return std::string(E.isa) + " (" + std::to_string(E.lanes) + " float lanes)";
}

/// The peers whose packages this build did not find (said in report.md).
std::vector<std::string> MissingPeers;

std::vector<Method> methods() {
  std::vector<Method> Ms;
#define FASTPOW_RUNG(r)                                                        \
  {                                                                            \
    Method M;                                                                  \
    M.Name = #r;                                                               \
    M.Kind = "rung";                                                           \
    M.Rung = fastpow_rung_find(#r);                                            \
    M.Note = Rungs[M.Rung].Summary;                                            \
    M.Loop[0] = r##_O3_loop, M.Loop[1] = r##_native_loop, M.Loop[2] = r##_novec_loop; \
    M.Facts = r##_facts_loop;                                                  \
    M.Chain = r##_novec_chain;                                                 \
    M.Limit = Rungs[M.Rung].ExponentLimit;                                     \
    M.Boundaries = Rungs[M.Rung].Poly ? stiff::polyBoundaries() : stiff::segmentBoundaries(); \
    Ms.push_back(M);                                                           \
  }
#include "rungs.inc"
#undef FASTPOW_RUNG
  auto Peer = [&](const char *Name, const char *Note, LoopFn O3, LoopFn Native,
                  LoopFn Novec, ChainFn Chain, double Limit) {
    Method M;
    M.Name = Name, M.Kind = "peer", M.Note = Note;
    M.Loop[0] = O3, M.Loop[1] = Native, M.Loop[2] = Novec, M.Chain = Chain;
    M.Limit = Limit;
    M.Boundaries = stiff::segmentBoundaries();
    Ms.push_back(M);
    return &Ms.back();
  };
  const double Any = INFINITY;
#define PEER(p, note, limit)                                                   \
  Peer(#p, note, peers_O3_loop_##p, peers_native_loop_##p, peers_novec_loop_##p, \
       peers_novec_chain_##p, limit)
  PEER(powf, "glibc powf (the baseline; errno keeps its loops scalar)", Any);
  PEER(exp2log2, "exp2f(s * log2f(x)), glibc", Any);
  Peer("libmvec", "glibc's vector powf (-fno-math-errno -fveclib=libmvec)",
       libmvec_O3_loop_powf, libmvec_native_loop_powf, peers_novec_loop_powf,
       peers_novec_chain_powf, Any);
  // SLEEF at the widest width this CPU has (both vector columns).
  const sleef_entry Sleef = sleef_select(WidestISA.c_str());
  const std::string Width = vectorWidth();
  Peer("sleef_u10", ("SLEEF powf, 1 ulp, at " + Width + "; scalar columns Sleef_powf_u10").c_str(),
       Sleef.loop_u10, Sleef.loop_u10, Sleef.scalar_loop_u10, Sleef.chain_u10, Any);
  Peer("sleef_fast_u3500",
       ("SLEEF fastpowf, 350 ulp, at " + Width + "; scalar columns Sleef_fastpowf_u3500").c_str(),
       Sleef.loop_fast_u3500, Sleef.loop_fast_u3500, Sleef.scalar_loop_fast_u3500,
       Sleef.chain_fast_u3500, Any);
  PEER(mineiro_fastpow, "Mineiro's fastpow (fastapprox, 2011)", 256);
  PEER(mineiro_fasterpow, "Mineiro's fasterpow (fastapprox, 2011)", 256);
  PEER(schraudolph, "Schraudolph's single-segment bit trick (1999)", 256);
  PEER(schlick, "Schlick's rational t / (n - n t + t) (1994)", 256);
  PEER(squaring4, "(1 - s (1 - x) / 16)^16, repeated squaring", 256);
  PEER(squaring8, "(1 - s (1 - x) / 256)^256, repeated squaring", 256);
  // The runtime's vector variant as a GCC-vectorized loop calls it.
  const runtime_simd_entry Simd = runtime_simd_select(WidestISA.c_str());
  Peer("runtime_simd",
       ("this runtime's fastpowf_fmul through its vector-function ABI variant, at " +
        std::string(Simd.isa) + " (" + std::to_string(Simd.lanes) +
        " lanes; what a GCC loop calls); scalar columns the scalar entry point")
           .c_str(),
       Simd.loop, Simd.loop, Simd.scalar_loop, Simd.chain, 65536);
#define CXX_PEER(p, note, limit)                                               \
  Peer(#p, note, cxxpeers_O3_loop_##p, cxxpeers_native_loop_##p, cxxpeers_novec_loop_##p, \
       cxxpeers_novec_chain_##p, limit)
#ifdef FASTPOW_HAVE_XSIMD
  CXX_PEER(xsimd, "xsimd::pow on xsimd::batch<float> (libxsimd-dev 8)", Any);
#else
  MissingPeers.push_back("xsimd (libxsimd-dev)");
#endif
#ifdef FASTPOW_HAVE_EIGEN
  CXX_PEER(eigen, "Eigen's array pow, ArrayXf::pow(s) (libeigen3-dev 3.4)", Any);
#else
  MissingPeers.push_back("eigen (libeigen3-dev)");
#endif
#ifdef FASTPOW_HAVE_OIIO
  CXX_PEER(oiio_fast_pow_pos, "OpenImageIO's fast_pow_pos, fast_exp2(y * fast_log2(x)) "
                              "(OpenImageIO/fmath.h, 2.4)", Any);
  CXX_PEER(oiio_fast_safe_pow, "OpenImageIO's fast_safe_pow: special cases, then the same "
                               "(OpenImageIO/fmath.h, 2.4)", Any);
#else
  MissingPeers.push_back("oiio_fast_pow_pos and oiio_fast_safe_pow (libopenimageio-dev)");
#endif
#ifdef FASTPOW_HAVE_HWY
  CXX_PEER(hwy, "Highway's Exp(d, Mul(Log(d, x), s)), hwy/contrib/math (libhwy-dev 1.0), "
                "at the static target of each column's flags", Any);
#else
  MissingPeers.push_back("hwy (libhwy-dev)");
#endif
  Method *Table = PEER(table512, "512-entry table, linear interpolation (the paper's "
                                 "comparison; built per exponent, untimed)",
                       256);
  Table->Prepare[0] = peers_O3_prepare_table512;
  Table->Prepare[1] = peers_native_prepare_table512;
  Table->Prepare[2] = peers_novec_prepare_table512;
  return Ms;
}

/// The inputs every method is measured on: the exponents and bases a scene
/// needs (by default the paper's domain, s in [0, 256) and x in [0, 1]).
struct Domain {
  std::vector<float> S;
  std::vector<float> X;        // Ascending.
  size_t ContiguousFrom = 0;   // X[ContiguousFrom..] are adjacent floats.
  std::string Description;
};

Domain makeDomain(const std::optional<Scene> &Sc, bool Quick) {
  Domain D;
  double Lo = 0, Hi = 1;
  if (Sc) {
    for (const SceneMaterial &M : Sc->Materials) {
      if (M.Lo == M.Hi) {
        D.S.push_back(float(M.Lo));
        continue;
      }
      double A = std::max(M.Lo, 1.0 / 64);
      for (int I = 0; I < 12; ++I)
        D.S.push_back(float(A * std::pow(M.Hi / A, I / 11.0)));
    }
    Lo = std::max(0.0, Sc->BaseLo), Hi = std::min(1.0, Sc->BaseHi);
    D.Description = "the scene's " + std::to_string(Sc->Materials.size()) +
                    " materials, base in [" + std::to_string(Lo) + ", " +
                    std::to_string(Hi) + "]";
  } else {
    for (int I = 0; I < 40; ++I)
      D.S.push_back(float(0.25 * std::pow(255.99998 / 0.25, I / 39.0)));
    for (float S : {1.0f, 2.0f, 4.2052f, 10.0f, 24.6f, 60.0f})
      D.S.push_back(S);
    D.Description = "s in [0.25, 256), x in [0, 1] (the paper's domain)";
  }
  std::sort(D.S.begin(), D.S.end());
  D.S.erase(std::unique(D.S.begin(), D.S.end()), D.S.end());
  uint32_t LoBits = bitsOf(float(Lo)), HiBits = bitsOf(float(Hi));
  uint32_t Step = Quick ? 8192 : 1024;
  // Every float of the last 2^-12 below the top, where Mach bands show.
  uint32_t Dense = std::max(LoBits, bitsOf(float(Hi) - 0x1p-12f * float(Hi)));
  for (uint32_t B = LoBits; B < Dense; B += Step)
    D.X.push_back(floatOf(B));
  D.ContiguousFrom = D.X.size();
  for (uint32_t B = Dense; B <= HiBits; ++B)
    D.X.push_back(floatOf(B));
  return D;
}

void measureAccuracy(Method &M, const Domain &D) {
  std::vector<float> Y(D.X.size());
  std::vector<double> Want(D.X.size());
  Accuracy &A = M.Acc;
  for (float S : D.S) {
    if (S >= M.Limit)
      continue;
    M.run(0, D.X.data(), S, Y.data(), int(Y.size()));
    for (size_t I = 0; I < Y.size(); ++I) {
      double W = std::pow(double(D.X[I]), double(S));
      double Err = std::fabs(double(Y[I]) - W);
      if (!(Err <= A.MaxAbs)) // (NaN counts as the worst.)
        A.MaxAbs = std::isnan(Err) ? INFINITY : Err, A.AtS = S, A.AtX = D.X[I];
      if (W > 1e-3)
        A.MaxRel = std::max(A.MaxRel, Err / W);
      A.SumSq += Err * Err;
      ++A.Count;
      if (I > 0 && Y[I] < Y[I - 1])
        ++A.MonotoneViolations;
      if (I > D.ContiguousFrom)
        A.MaxStep = std::max(A.MaxStep, double(std::fabs(Y[I] - Y[I - 1])));
    }
  }
  // Results that must be exact.
  for (float X : {0.0f, 0x1p-149f, 0.5f, 1.0f})
    A.SpecialFailures += M.eval(X, 0.0f) != 1.0f;
  for (float S : D.S)
    if (S < M.Limit)
      A.SpecialFailures += (M.eval(1.0f, S) != 1.0f) + (M.eval(0.0f, S) != 0.0f);
}

/// The worst case of a rung over s in [1/32, 256): first every s on a 1/32
/// grid against every 32nd float (128th for the smooth polynomials) where
/// x^s > 1/4 of the bound (below that no rung errs by more); then around the
/// 16 worst, the exponents between grid points in steps of 2^-14 against
/// every 4th float within 4096; then climbing from the best along the ridge
/// the worst x follows as s changes, while it rises; last, around the best,
/// every 8.16 exponent (steps of 2^-16) within 64 against every float
/// within 4096.
Worst searchWorst(const Method &M, bool Quick) {
  const double Floor = Rungs[M.Rung].MaxAbsError / 4;
  const int PerUnit = 32, Top = int(256 * PerUnit);
  const bool Smooth = Rungs[M.Rung].Poly != nullptr;
  std::vector<Worst> PerS(Top);
  auto Scan = [&](int First, int Stride) {
    std::vector<float> X, Y;
    for (int K = First; K < Top; K += Stride) {
      double S = double(K) / PerUnit;
      if (Quick && K % 32 != 0)
        continue;
      // x^s > Floor for x > Floor^(1/s); every 32nd float from there to 1
      // (every 2048th below s = 1, where that range is all of [0, 1]).
      uint32_t From = bitsOf(float(std::pow(Floor, 1.0 / S)));
      uint32_t Step = (S < 1 ? 2048 : 32) * (Smooth ? 4 : 1);
      X.clear();
      for (uint32_t B = 0x3F800000u; B > From + Step; B -= Step)
        X.push_back(floatOf(B));
      Y.resize(X.size());
      M.run(0, X.data(), float(S), Y.data(), int(X.size()));
      Worst &W = PerS[K];
      for (size_t I = 0; I < X.size(); ++I) {
        double Err = std::fabs(Y[I] - std::exp2(S * std::log2(double(X[I]))));
        if (Err > W.Err)
          W = {Err, S, X[I]};
      }
    }
  };
  std::thread Other(Scan, 2, 2);
  Scan(1, 2);
  Other.join();

  std::vector<Worst> Best(PerS.begin(), PerS.end());
  std::sort(Best.begin(), Best.end(), [](const Worst &A, const Worst &B) { return A.Err > B.Err; });
  Best.resize(Quick ? 2 : 16);
  Worst Overall = Best.front();
  // Around (S, X): exponents S + j * SStep for |j| <= Reach, and every
  // XStride-th float within 4096 of X.
  auto Refine = [&](const Worst &C, double SStep, int Reach, int XStride) {
    const int Width = 8192 / XStride + 1;
    std::vector<float> X(Width), Y(Width);
    std::vector<double> Log(Width);
    uint32_t Mid = bitsOf(float(C.X));
    for (int I = 0; I < Width; ++I) {
      X[I] = floatOf(std::min<uint32_t>(Mid - 4096 + uint32_t(I * XStride), 0x3F800000u));
      Log[I] = std::log2(double(X[I]));
    }
    Worst W = C;
    for (int J = -Reach; J <= Reach; ++J) {
      float S = float(C.S + J * SStep);
      M.run(0, X.data(), S, Y.data(), Width);
      for (int I = 0; I < Width; ++I) {
        double Err = std::fabs(Y[I] - std::exp2(double(S) * Log[I]));
        if (Err > W.Err)
          W = {Err, S, X[I]};
      }
    }
    return W;
  };
  // Between the grid's exponents (1/32 apart) at 2^-14, every 4th float;
  // then around the best, every 8.16 exponent and every float.
  for (const Worst &C : Best) {
    Worst W = Refine(C, 0x1p-14, Quick ? 16 : 512, 4);
    if (W.Err > Overall.Err)
      Overall = W;
  }
  // The worst x moves with s along a ridge: climb it while it rises.
  for (int Step = 0; Step < (Quick ? 1 : 12); ++Step) {
    Worst W = Refine(Overall, 0x1p-14, 64, 4);
    if (W.Err <= Overall.Err)
      break;
    Overall = W;
  }
  Worst Final = Refine(Overall, 0x1p-16, Quick ? 8 : 64, 1);
  if (Final.Err > Overall.Err)
    Overall = Final;
  return Overall;
}

/// The paper's kind of figure: integer S from 1 to 255, cos alpha in steps
/// of 0.001.
double paperGrid(const Method &M) {
  std::vector<float> X(1001), Y(1001);
  for (int I = 0; I <= 1000; ++I)
    X[I] = float(I / 1000.0);
  double Worst = 0;
  for (int S = 1; S < 256; ++S) {
    M.run(0, X.data(), float(S), Y.data(), 1001);
    for (int I = 0; I <= 1000; ++I)
      Worst = std::max(Worst, std::fabs(Y[I] - std::pow(double(X[I]), double(S))));
  }
  return Worst;
}

/// ns per element of one run of at least 2 ms.
double timeOnce(const std::function<void()> &Once, int Elements) {
  using Clock = std::chrono::steady_clock;
  long Reps = 0;
  auto Start = Clock::now();
  double Elapsed = 0;
  do {
    Once();
    ++Reps;
    Elapsed = std::chrono::duration<double, std::nano>(Clock::now() - Start).count();
  } while (Elapsed < 2e6);
  return Elapsed / (double(Reps) * Elements);
}

volatile float Sink;

double median(std::vector<double> V) {
  std::sort(V.begin(), V.end());
  return V[V.size() / 2];
}

/// Every method's four columns, timed round-robin so that a busy moment of
/// this shared machine falls on all of them alike; each figure is the
/// median over the rounds, and each ratio the median of the per-round
/// ratios to glibc powf (\p Baseline).
void measureSpeed(std::vector<Method> &Ms, size_t Baseline, bool Quick) {
  const int N = 4096, Steps = Quick ? 256 : 1024;
  const float S = 24.6f; // A run-time exponent, the same for every method.
  std::vector<float> X(N), Y(N);
  std::mt19937 Rng(20261215);
  std::uniform_real_distribution<float> U(0.0f, 1.0f);
  for (float &V : X)
    V = U(Rng);
  const int Rounds = Quick ? 3 : 11;
  // [method][column][round]
  std::vector<std::array<std::vector<double>, 5>> T(Ms.size());
  for (int R = 0; R < Rounds; ++R) {
    progress("  speed, round %s\n", std::to_string(R + 1) + "/" + std::to_string(Rounds));
    for (size_t I = 0; I < Ms.size(); ++I) {
      Method &M = Ms[I];
      for (int Set = 0; Set < 3; ++Set) {
        if (M.Prepare[Set])
          M.Prepare[Set](S);
        M.Loop[Set](X.data(), S, Y.data(), N); // Warm.
      }
      T[I][0].push_back(timeOnce([&] { M.Loop[2](X.data(), S, Y.data(), N); }, N));
      T[I][1].push_back(timeOnce([&] { Sink = M.Chain(0.5f, S, Steps); }, Steps));
      T[I][2].push_back(timeOnce([&] { M.Loop[0](X.data(), S, Y.data(), N); }, N));
      T[I][3].push_back(timeOnce([&] { M.Loop[1](X.data(), S, Y.data(), N); }, N));
      LoopFn AtFacts = M.Facts ? M.Facts : M.Loop[1];
      AtFacts(X.data(), S, Y.data(), N); // Warm.
      T[I][4].push_back(timeOnce([&] { AtFacts(X.data(), S, Y.data(), N); }, N));
    }
  }
  for (size_t I = 0; I < Ms.size(); ++I) {
    double *Time[5] = {&Ms[I].Time.ScalarThroughput, &Ms[I].Time.ScalarLatency,
                       &Ms[I].Time.VecO3, &Ms[I].Time.VecNative, &Ms[I].Time.VecFacts};
    double *Ratio[5] = {&Ms[I].Ratio.ScalarThroughput, &Ms[I].Ratio.ScalarLatency,
                        &Ms[I].Ratio.VecO3, &Ms[I].Ratio.VecNative, &Ms[I].Ratio.VecFacts};
    for (int C = 0; C < 5; ++C) {
      std::vector<double> Ratios;
      for (int R = 0; R < Rounds; ++R)
        Ratios.push_back(T[Baseline][C][R] / T[I][C][R]);
      *Time[C] = median(T[I][C]);
      *Ratio[C] = median(Ratios);
    }
  }
}

/// Heat map of |error| over (s, cos alpha), as the paper's Fig. 10.
Json heatmap(const Method &M) {
  const int NS = 128, NC = 128;
  Json J;
  J["method"] = M.Name;
  std::vector<float> Cos(NC), Y(NC);
  for (int I = 0; I < NC; ++I)
    Cos[I] = float(I) / (NC - 1);
  std::vector<double> SVals;
  for (int K = 0; K < NS; ++K)
    SVals.push_back(1.0 + 254.0 * K / (NS - 1));
  std::vector<std::vector<double>> Err(NC, std::vector<double>(NS));
  for (int K = 0; K < NS; ++K) {
    M.run(0, Cos.data(), float(SVals[K]), Y.data(), NC);
    for (int I = 0; I < NC; ++I)
      Err[I][K] = std::fabs(Y[I] - std::pow(double(Cos[I]), double(float(SVals[K]))));
  }
  J["s"] = SVals;
  J["cos"] = std::vector<double>(Cos.begin(), Cos.end());
  J["abs_error"] = Err;
  return J;
}

/// Points that no other point beats in both time (at equal facts) and error.
std::vector<const Method *> paretoFront(const std::vector<Method> &Ms) {
  std::vector<const Method *> Front;
  for (const Method &A : Ms) {
    bool Dominated = false;
    for (const Method &B : Ms)
      if (&A != &B && B.Time.VecFacts <= A.Time.VecFacts && B.Acc.MaxAbs <= A.Acc.MaxAbs &&
          (B.Time.VecFacts < A.Time.VecFacts || B.Acc.MaxAbs < A.Acc.MaxAbs))
        Dominated = true;
    if (!Dominated)
      Front.push_back(&A);
  }
  std::sort(Front.begin(), Front.end(), [](const Method *A, const Method *B) {
    return A->Time.VecFacts < B->Time.VecFacts;
  });
  return Front;
}

/// The CPU's model name (Linux), for the plots' title.
std::string cpuName() {
  std::ifstream In("/proc/cpuinfo");
  std::string Line;
  while (std::getline(In, Line))
    if (Line.rfind("model name", 0) == 0 && Line.find(':') != std::string::npos)
      return Line.substr(Line.find(':') + 2);
  return "unknown CPU";
}

std::string fmt(const char *F, double V) {
  char Buf[64];
  std::snprintf(Buf, sizeof Buf, F, V);
  return Buf;
}

std::string timeAndRatio(double T, double R) { return fmt("%.2f", T) + " (" + fmt("%.2fx", R) + ")"; }

} // namespace

int main(int argc, char **argv) {
  llvm::cl::HideUnrelatedOptions(Category);
  llvm::cl::ParseCommandLineOptions(
      argc, argv,
      "fastpow-report: every rung of the Fastpow accuracy ladder beside the peers "
      "a user would pick instead, on the same inputs in the same run. Writes "
      "DIR/report.md, report.json, report.csv, error_vs_time.png and heatmap.png.\n");
  if (!WidestISA.empty() && WidestISA != "avx512f" && WidestISA != "avx2" &&
      WidestISA != "sse4.1" && WidestISA != "sse2") {
    std::fprintf(stderr, "fastpow-report: --widest-isa=%s: not avx512f, avx2, sse4.1 or sse2\n",
                 WidestISA.c_str());
    return 1;
  }
  std::optional<Scene> Sc;
  if (!SceneFile.empty()) {
    std::string Error;
    Sc = readSceneFile(SceneFile, Error);
    if (!Sc) {
      std::fprintf(stderr, "fastpow-report: %s: %s\n", SceneFile.c_str(), Error.c_str());
      return 1;
    }
  }
  std::string Mkdir = "mkdir -p '" + OutDir + "'";
  if (std::system(Mkdir.c_str()) != 0) {
    std::fprintf(stderr, "fastpow-report: cannot create '%s'\n", OutDir.c_str());
    return 1;
  }

  std::vector<Method> Ms = methods();
  Domain D = makeDomain(Sc, Quick);
  std::fprintf(stderr, "fastpow-report: %zu methods; %zu exponents x %zu bases (%s)\n",
               Ms.size(), D.S.size(), D.X.size(), D.Description.c_str());
  for (size_t I = 0; I < Ms.size(); ++I) {
    Method &M = Ms[I];
    progress(("[" + std::to_string(I + 1) + "/" + std::to_string(Ms.size()) +
              "] %s: accuracy").c_str(), M.Name);
    measureAccuracy(M, D);
    double Bound = M.Rung >= 0 ? Rungs[M.Rung].MaxAbsError : M.Acc.MaxAbs;
    progress(", stiff suite", "");
    M.Suite = stiff::runStiffSuite([&](float X, float S) { return M.eval(X, S); }, Bound,
                                   M.Limit, M.Boundaries);
    if (M.Rung >= 0 && !Sc) {
      progress(", worst-case search", "");
      M.Search = searchWorst(M, Quick);
      M.PaperGrid = paperGrid(M);
    }
    progress("\n", "");
  }
  size_t Baseline = std::find_if(Ms.begin(), Ms.end(),
                                 [](const Method &M) { return M.Name == "powf"; }) -
                    Ms.begin();
  measureSpeed(Ms, Baseline, Quick);
  std::vector<const Method *> Front = paretoFront(Ms);

  // JSON (plot.py reads it), CSV and Markdown.
  Json J;
  J["machine"] = cpuName() + "; times are medians over rounds of the same run";
  J["vector_isa"] = vectorWidth();
  J["time_key"] = "vec_facts";
  J["domain"] = D.Description;
  for (const Method &M : Ms) {
    Json E;
    E["name"] = M.Name, E["kind"] = M.Kind, E["note"] = M.Note;
    E["max_abs"] = M.Acc.MaxAbs, E["max_abs_at"] = {M.Acc.AtS, M.Acc.AtX};
    E["max_rel"] = M.Acc.MaxRel, E["rms"] = M.Acc.rms(), E["max_step"] = M.Acc.MaxStep;
    E["monotone_violations"] = M.Acc.MonotoneViolations;
    E["special_failures"] = M.Acc.SpecialFailures;
    size_t Passed = std::count_if(M.Suite.begin(), M.Suite.end(),
                                  [](const stiff::Case &C) { return C.Passed; });
    E["stiff_passed"] = Passed, E["stiff_total"] = M.Suite.size();
    for (const stiff::Case &C : M.Suite)
      if (!C.Passed)
        E["stiff_failed"].push_back(C.Name + ": " + C.Detail);
    E["ns"] = {{"scalar_throughput", M.Time.ScalarThroughput},
               {"scalar_latency", M.Time.ScalarLatency},
               {"vec_O3", M.Time.VecO3},
               {"vec_native", M.Time.VecNative},
               {"vec_facts", M.Time.VecFacts}};
    E["ratio_to_powf"] = {{"scalar_throughput", M.Ratio.ScalarThroughput},
                          {"scalar_latency", M.Ratio.ScalarLatency},
                          {"vec_O3", M.Ratio.VecO3},
                          {"vec_native", M.Ratio.VecNative},
                          {"vec_facts", M.Ratio.VecFacts}};
    if (M.Rung >= 0) {
      E["bound_abs"] = Rungs[M.Rung].MaxAbsError;
      if (std::isfinite(Rungs[M.Rung].MaxRelError))
        E["bound_rel"] = Rungs[M.Rung].MaxRelError;
      if (M.Search.Err > 0)
        E["worst_search"] = {{"error", M.Search.Err}, {"s", M.Search.S}, {"x", M.Search.X}};
      if (M.PaperGrid >= 0)
        E["paper_grid"] = M.PaperGrid;
    }
    J["methods"].push_back(E);
  }
  for (const Method *M : Front)
    J["pareto_front"].push_back(M->Name);
  const Method &Paper = Ms[0];
  J["heatmap"] = heatmap(Paper);
  std::ofstream(OutDir + "/report.json") << J.dump(1) << "\n";

  std::ofstream Csv(OutDir + "/report.csv");
  Csv << "method,kind,max_abs,max_rel,rms,max_step,monotone_violations,special_failures,"
         "stiff_passed,stiff_total,scalar_ns,latency_ns,vec_O3_ns,vec_native_ns,"
         "vec_facts_ns\n";
  for (const Json &E : J["methods"])
    Csv << E["name"].get<std::string>() << "," << E["kind"].get<std::string>() << ","
        << E["max_abs"] << "," << E["max_rel"] << "," << E["rms"] << "," << E["max_step"]
        << "," << E["monotone_violations"] << "," << E["special_failures"] << ","
        << E["stiff_passed"] << "," << E["stiff_total"] << "," << E["ns"]["scalar_throughput"]
        << "," << E["ns"]["scalar_latency"] << "," << E["ns"]["vec_O3"] << ","
        << E["ns"]["vec_native"] << "," << E["ns"]["vec_facts"] << "\n";

  std::ostringstream Md;
  Md << "# Fastpow: error against run time\n\n"
     << "Machine: " << cpuName() << "; vector ISA " << vectorWidth() << ". Domain: " << D.Description << ". Errors against double-precision pow; "
     << "max rel for results above 1e-3; max step between adjacent floats in the top "
     << "2^-12 of the base range. Times in ns per element (ratio to glibc powf in "
     << "the same run, higher is faster): scalar throughput and latency without "
     << "vectorizing, and the vectorized loop at -O3 and -O3 -march=native; "
     << "s = 24.6 at run time, the base clamped to [0, 1]. The rungs' columns carry "
     << "the run-time exponent's guard, which no peer has; the last column is at equal "
     << "facts: the rungs built with scenes/equal-facts.scene (no guard; the polynomial "
     << "rungs' fused form where the CPU has FMA), the peers as they are.\n\n"
     << "| method | max abs | max rel | RMS | max step | non-monotone | exact cases | stiff "
        "suite | scalar ns | latency ns | vec -O3 ns | vec native ns | vec native, equal facts |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const Method &M : Ms) {
    size_t Passed = std::count_if(M.Suite.begin(), M.Suite.end(),
                                  [](const stiff::Case &C) { return C.Passed; });
    bool OnFront = std::find(Front.begin(), Front.end(), &M) != Front.end();
    bool Stiff = Passed == M.Suite.size();
    Md << "| " << (M.Kind == "rung" ? "**" + M.Name + "**" : M.Name)
       << (OnFront ? (Stiff ? " *" : " * (!)") : "")
       << " | " << fmt("%.3g", M.Acc.MaxAbs) << " | " << fmt("%.3g", M.Acc.MaxRel) << " | "
       << fmt("%.3g", M.Acc.rms()) << " | " << fmt("%.3g", M.Acc.MaxStep) << " | "
       << M.Acc.MonotoneViolations << " | "
       << (M.Acc.SpecialFailures ? std::to_string(M.Acc.SpecialFailures) + " wrong" : "all")
       << " | " << Passed << "/" << M.Suite.size() << " | "
       << timeAndRatio(M.Time.ScalarThroughput, M.Ratio.ScalarThroughput) << " | "
       << timeAndRatio(M.Time.ScalarLatency, M.Ratio.ScalarLatency) << " | "
       << timeAndRatio(M.Time.VecO3, M.Ratio.VecO3) << " | "
       << timeAndRatio(M.Time.VecNative, M.Ratio.VecNative) << " | "
       << timeAndRatio(M.Time.VecFacts, M.Ratio.VecFacts) << " |\n";
  }
  Md << "\nRungs in bold; * marks the Pareto front (vectorized -O3 -march=native time at "
        "equal facts against max abs error); (!) marks a method on it that fails part of "
        "the stiff suite.\n";
  if (!Sc) {
    Md << "\n## Worst cases of the rungs\n\n"
       << "Found by searching every exponent s = k/32 in (0, 256) against every 32nd "
          "float (128th for the polynomials) where x^s exceeds a quarter of the bound, "
          "then, around the 16 worst, the exponents between grid points in steps of 2^-14 "
          "against every 4th float within 4096 ulps, then climbing from the best along "
          "the ridge the worst x follows while it rises, then around the best every "
          "8.16 exponent within 64 steps and every float within 4096 ulps. "
          "The paper reports 0.019217 from a grid; its kind of grid (integer S from 1 "
          "to 255, cos alpha in steps of 0.001) is the last column.\n\n"
       << "| rung | bound | worst found | at s | at x | paper-style grid |\n|---|---|---|---|---|---|\n";
    for (const Method &M : Ms)
      if (M.Rung >= 0)
        Md << "| " << M.Name << " | " << fmt("%.3g", Rungs[M.Rung].MaxAbsError) << " | "
           << fmt("%.7f", M.Search.Err) << " | " << fmt("%.6g", M.Search.S) << " | "
           << fmt("%.7g", M.Search.X) << " | " << fmt("%.6f", M.PaperGrid) << " |\n";
  }
  if (!MissingPeers.empty()) {
    Md << "\nLeft out, their packages not installed when this report was built:";
    for (size_t I = 0; I < MissingPeers.size(); ++I)
      Md << (I ? ", " : " ") << MissingPeers[I];
    Md << ".\n";
  }
  Md << "\n## Stiff and extreme cases\n\n";
  for (const Method &M : Ms) {
    std::vector<std::string> Failed;
    for (const stiff::Case &C : M.Suite)
      if (!C.Passed)
        Failed.push_back(C.Name + " (" + C.Detail + ")");
    Md << "- " << M.Name << ": " << (M.Suite.size() - Failed.size()) << "/" << M.Suite.size()
       << " pass";
    for (size_t I = 0; I < Failed.size() && I < 4; ++I)
      Md << (I ? "; " : ": fails ") << Failed[I];
    if (Failed.size() > 4)
      Md << "; and " << Failed.size() - 4 << " more";
    Md << "\n";
  }
  Md << "\n## Pareto front\n\n";
  Md << "At equal facts (vectorized, -O3 -march=native):\n\n";
  for (const Method *M : Front) {
    size_t Passed = std::count_if(M->Suite.begin(), M->Suite.end(),
                                  [](const stiff::Case &C) { return C.Passed; });
    Md << "- " << M->Name << " (" << M->Kind << "): " << fmt("%.3g", M->Acc.MaxAbs) << " at "
       << fmt("%.3g", M->Time.VecFacts) << " ns"
       << (Passed == M->Suite.size()
               ? std::string("")
               : "; fails " + std::to_string(M->Suite.size() - Passed) + " of " +
                     std::to_string(M->Suite.size()) + " stiff cases")
       << "\n";
  }
  // Does a peer beat every rung at once?
  for (const Method *P : Front) {
    if (P->Kind != "peer")
      continue;
    std::vector<std::string> Beaten;
    for (const Method &R : Ms)
      if (R.Kind == "rung" && P->Time.VecFacts < R.Time.VecFacts && P->Acc.MaxAbs < R.Acc.MaxAbs)
        Beaten.push_back(R.Name);
    Md << "\n" << P->Name << " is on the front; it is both faster and more accurate than "
       << (Beaten.empty() ? std::string("no rung") : std::to_string(Beaten.size()) + " rung(s)");
    for (size_t I = 0; I < Beaten.size(); ++I)
      Md << (I ? ", " : ": ") << Beaten[I];
    Md << ".\n";
  }
  std::ofstream(OutDir + "/report.md") << Md.str();
  std::printf("%s", Md.str().c_str());

  if (!NoPlots) {
    std::string Plot = std::string(FASTPOW_PYTHON) + " '" + FASTPOW_PLOT_SCRIPT + "' '" +
                       OutDir + "/report.json' '" + OutDir + "'";
    if (std::system(Plot.c_str()) != 0) {
      std::fprintf(stderr, "fastpow-report: the plots failed (%s)\n", Plot.c_str());
      return 1;
    }
  }
  std::fprintf(stderr, "fastpow-report: wrote %s/report.{md,json,csv}%s\n", OutDir.c_str(),
               NoPlots ? "" : ", error_vs_time.png, heatmap.png");
  return 0;
}
