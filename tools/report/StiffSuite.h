//===- tools/report/StiffSuite.h - The stiff and extreme cases ---*- C++ -*-===//
//
// Named cases with a pass/fail verdict each, run on any pow approximation
// given as a function of (x, s). The unit tests run it on every rung's
// reference (test/unit/LadderTest.cpp); the report runs it on every rung and
// peer through their compiled loops.
//
//===----------------------------------------------------------------------===//

#ifndef FASTPOW_REPORT_STIFFSUITE_H
#define FASTPOW_REPORT_STIFFSUITE_H

#include "fastpow/FloatBits.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

namespace fastpow {
namespace stiff {

struct Case {
  std::string Name;
  bool Passed;
  std::string Detail; // Where it failed.
};

using PowFn = std::function<float(float, float)>;

inline float floatOfBits(uint32_t B) { return floatOf(B); }
inline uint32_t bitsOfFloat(float F) { return bitsOf(F); }

struct NamedBase {
  const char *Name;
  float X;
};

inline std::vector<NamedBase> stiffBases() {
  return {{"0", 0.0f},
          {"-0", -0.0f},
          {"smallest subnormal", floatOfBits(1)},
          {"largest subnormal", floatOfBits(0x007FFFFF)},
          {"smallest normal", floatOfBits(0x00800000)},
          {"1 - 2^-24", 1.0f - 0x1p-24f},
          {"1 - 2^-12", 1.0f - 0x1p-12f},
          {"1", 1.0f},
          {"1 + 2^-23 (clamped to 1)", 1.0f + 0x1p-23f}};
}

/// The exponents of the suite: \p Limit is the approximation's own (s at
/// or above it is not asked of it).
inline std::vector<float> stiffExponents(double Limit) {
  std::vector<float> S;
  for (float V : {0x1p-16f, 1.0f, 2.0f, 255.99998f, 256.0f, 65535.0f, 24.6f, 4.2052f})
    if (V < Limit)
      S.push_back(V);
  if (std::isinf(Limit)) // Any s at all: infinity too.
    S.push_back(INFINITY);
  return S;
}

/// Runs every case on \p F, meant for x in [0, 1] (the caller clamps, as a
/// shader does), with absolute bound \p Bound, exponents below \p Limit,
/// and \p Boundaries the bit patterns of x where its segments change.
inline std::vector<Case> runStiffSuite(const PowFn &F, double Bound, double Limit,
                                       const std::vector<uint32_t> &Boundaries) {
  std::vector<Case> Cases;
  auto Add = [&](std::string Name, bool OK, std::string Detail = "") {
    Cases.push_back({std::move(Name), OK, std::move(Detail)});
  };
  auto Clamp = [](float X) { return X > 1.0f ? 1.0f : (X > 0.0f ? X : 0.0f); };
  char Buf[160];

  // Every stiff base with every stiff exponent: within the bound, finite,
  // never negative.
  for (const NamedBase &B : stiffBases())
    for (float S : stiffExponents(Limit)) {
      float X = Clamp(B.X);
      float Got = F(X, S);
      double Want = std::pow(double(X), double(S));
      bool OK = std::isfinite(Got) && Got >= 0 && std::fabs(Got - Want) <= Bound;
      std::snprintf(Buf, sizeof Buf, "got %a, want %a", double(Got), Want);
      Add("base " + std::string(B.Name) + ", s = " + std::to_string(S), OK, OK ? "" : Buf);
    }

  // Results that must be exact.
  bool ZeroExponent = true, UnitBase = true, ZeroBase = true;
  std::string Where;
  for (const NamedBase &B : stiffBases()) {
    float Got = F(Clamp(B.X), 0.0f);
    if (Got != 1.0f) {
      ZeroExponent = false;
      Where = std::string("x = ") + B.Name;
    }
  }
  Add("pow(x, 0) = 1", ZeroExponent, Where);
  Where.clear();
  for (float S : stiffExponents(Limit)) {
    if (F(1.0f, S) != 1.0f) {
      UnitBase = false;
      Where = "s = " + std::to_string(S);
    }
    if (F(0.0f, S) != 0.0f) {
      ZeroBase = false;
      Where += " (pow(0, s))";
    }
  }
  Add("pow(1, s) = 1", UnitBase, UnitBase ? "" : Where);
  Add("pow(0, s > 0) = 0", ZeroBase, ZeroBase ? "" : Where);

  // Underflow: s * log2(x) below -126 and below -149 gives a tiny
  // non-negative result (0 or the subnormal), never a wrapped exponent.
  struct Deep {
    const char *Name;
    float X, S;
  };
  for (Deep D : {Deep{"s log2 x = -130", 0.5f, 130.0f}, Deep{"s log2 x = -150", 0.5f, 150.0f},
                 Deep{"s log2 x = -255", 0.5f, 255.0f}, Deep{"s log2 x = -1000", 0.25f, 500.0f},
                 Deep{"s log2 x = -2^16", 0.5f, 65535.0f}}) {
    if (D.S >= Limit)
      continue;
    float Got = F(D.X, D.S);
    bool OK = Got >= 0.0f && Got <= 0x1p-126f;
    std::snprintf(Buf, sizeof Buf, "got %a", double(Got));
    Add(std::string("underflow: ") + D.Name, OK, OK ? "" : Buf);
  }

  // Monotone across every segment boundary (64 floats either side), for
  // specular exponents: the log's boundaries in x, and the 2^y segments'
  // (the product's fraction at 0, 1/4 and 3/4), which lie where
  // x = 2^(-T / s).
  struct Edge {
    uint32_t Bits;
    float S;
  };
  std::vector<Edge> Edges;
  for (float S : {1.0f, 10.0f, 60.0f, 255.99998f}) {
    if (S >= Limit)
      continue;
    for (uint32_t B : Boundaries)
      Edges.push_back({B, S});
    for (double T : {0.25, 0.75, 1.0, 1.25, 1.75, 2.0, 3.25})
      Edges.push_back({bitsOfFloat(float(std::exp2(-T / S))), S});
  }
  for (auto [Edge, S] : Edges) {
      bool OK = true;
      float Prev = F(floatOfBits(Edge - 64), S);
      for (uint32_t B = Edge - 63; B <= Edge + 64 && B <= 0x3F800000u; ++B) {
        float Got = F(floatOfBits(B), S);
        if (Got < Prev) {
          OK = false;
          std::snprintf(Buf, sizeof Buf, "f(%a) = %a < f(previous) = %a",
                        double(floatOfBits(B)), double(Got), double(Prev));
        }
        Prev = Got;
      }
      char Name[96];
      std::snprintf(Name, sizeof Name, "monotone across x = %a, s = %g",
                    double(floatOfBits(Edge)), double(S));
      Add(Name, OK, OK ? "" : Buf);
    }
  return Cases;
}

/// The boundaries of the segment rungs' log (the fraction's two MSBs) in
/// the binades next to 1, and of the polynomial rungs' reduction.
inline std::vector<uint32_t> segmentBoundaries() {
  std::vector<uint32_t> B;
  for (uint32_t Exp : {124u, 125u, 126u})
    for (uint32_t Frac : {0u, 1u << 21, 3u << 21})
      B.push_back((Exp << 23) | Frac);
  return B;
}

inline std::vector<uint32_t> polyBoundaries() {
  return {0x3F3504F3u, 0x3EB504F3u, 0x3E3504F3u, 0x3F000000u, 0x3E800000u};
}

} // namespace stiff
} // namespace fastpow

#endif // FASTPOW_REPORT_STIFFSUITE_H
