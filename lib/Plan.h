//===- lib/Plan.h - What fastpow will do with one call -----------*- C++ -*-===//
//
// The planner (Planner.cpp) turns a pow call and the options into a Plan;
// the lowering (Lowering.cpp) carries it out; the pass reports it.
//
//===----------------------------------------------------------------------===//

#ifndef FASTPOW_PLAN_H
#define FASTPOW_PLAN_H

#include "fastpow/Datapath.h"
#include "fastpow/Rungs.h"

#include "llvm/ADT/SmallVector.h"
#include "llvm/ADT/StringRef.h"

#include <optional>
#include <string>

namespace fastpow {

enum class Strategy {
  FoldToOne, // s == 0: pow(x, 0) is 1 for every x.
  Chain,     // Small integer s: a multiply chain, valid for every x.
  Datapath,  // The Fastpow sequence, guarded where facts are missing.
  Total,     // The branch-free form for every x (float only).
};

struct Plan {
  Strategy How = Strategy::Datapath;
  bool IsDouble = false;

  // The exponent.
  bool ExponentIsConstant = true;
  double Exponent = 0;  // When constant.
  uint32_t Fixed = 0;   // Its register value, when constant.
  unsigned ChainN = 0;  // Strategy::Chain.
  /// The rung of the accuracy ladder (Strategy::Datapath; double calls
  /// always take the paper's). The paper's rung uses the wide core (8.23
  /// log times 16.16) for a constant s in [256, 65536).
  RungId Rung = RungId::Fmul;
  bool Wide = false;
  /// A polynomial rung's fused form (one FMA a Horner term), where the
  /// target has fast FMA (fastpowf_rung_fused is its reference).
  bool Fused = false;

  // Run-time checks the facts did not settle (Strategy::Datapath); any of
  // them failing takes the original call on a cold path.
  bool GuardLow = false;      // x >= 0
  bool GuardHigh = false;     // x <= 1
  bool GuardNaN = false;      // x is not NaN (when both bounds are proven)
  bool GuardExponent = false; // 0 <= s < the rung's RuntimeLimit, run-time s
  /// The exponent guard's lower bound is 1, not 0: a select or phi can give
  /// the exponent a constant below 1 (gamma), which keeps libm's exact value.
  bool GuardExponentAtLeastOne = false;
  // A float exponent's guard is 0 < s: libm's pow(x, +-0) is 1, as the
  // datapath's s == 0 case would give, so that case is left to the call.
  bool GuardExponentAboveZero = false;

  SiteFacts Facts;
  bool FromScene = false; // The scene file settled the base or exponent range.

  /// The total form's fast path (Strategy::Total, in vector variants): a
  /// vector whose lanes all pass the checks above (the guard the fmul
  /// datapath would have had) takes that datapath alone, with these facts;
  /// on its domain the total form has its bits (Datapath.h). Other vectors,
  /// and scalar code, take the branch-free form.
  bool DomainFastPath = false;
  SiteFacts DomainFacts;

  // The cost model (Strategy::Datapath and Total): reciprocal throughput of
  // the emitted code per call, and of the library call it replaces.
  double FastCost = 0, CallCost = 0;
  unsigned Instructions = 0; // IR instructions of the sequence and its guard.
  // Outside loops, where a call's result is waited for: the longest chain
  // of dependent latencies, against the library call's.
  double FastLatency = 0, CallLatency = 0;
  bool LatencyCosted = false;
  /// The margin the cost model asked for, whether the CPU family whose call
  /// cost it used is calibrated by timing, and that family (CallCost.h).
  double MinGain = 1;
  bool CostCalibrated = true;
  const char *CostFamily = "";
  /// A scalar call in a loop whose sequence pays only once the loop
  /// vectorizes: kept where the vectorizer widens it, and the call put back
  /// where it does not (LoopChoice.h; clang's pipeline only).
  bool OnlyIfVectorized = false;
  /// Where the Fastpow instruction and a multiply chain competed for a
  /// constant integer exponent: both costs, for the remark (no effect on
  /// the code).
  std::string ChainCostText;
  /// Such a call goes through the module's shared helper for its plan
  /// (SharedSequences.h): the guard and the sequence out of line.
  bool Shared = false;

  /// A float call lowered to the Fastpow instruction (xfastpow rung).
  bool usesInstruction() const {
    return How == Strategy::Datapath && !IsDouble && Rung == RungId::Instruction;
  }
  /// The fixed-point core (the paper's rung, the instruction's exponent
  /// register and double calls).
  const Core &core() const { return Wide ? WideCore : PaperCore; }
  bool fixedPoint() const {
    return IsDouble || Rung == RungId::Paper || Rung == RungId::Instruction;
  }
  /// What the guard of a run-time exponent checks: 0 <= s < this (8.16
  /// holds s below 256; inf: the sign only).
  double runtimeExponentLimit() const {
    return fixedPoint() ? PaperCore.ExponentLimit : row().RuntimeLimit;
  }
  /// The bounds the remark quotes: the rung's (double calls, the paper's).
  /// (The total form runs on the fmul rung's segments, with its bound.)
  const fastpow::Rung &row() const {
    if (How == Strategy::Total)
      return rung(RungId::Fmul);
    return rung(IsDouble ? RungId::Paper : Rung);
  }

  /// Whether the fast path has a guard (the total form's checks choose
  /// between two forms with the same bits on the checks' domain instead).
  bool guarded() const {
    return How != Strategy::Total && (GuardLow || GuardHigh || GuardNaN || GuardExponent);
  }
  /// Takes \p Guarded's checks and facts as the total form's fast path.
  void takeDomainOf(const Plan &Guarded) {
    DomainFastPath = true;
    GuardLow = Guarded.GuardLow;
    GuardHigh = Guarded.GuardHigh;
    GuardNaN = Guarded.GuardNaN;
    GuardExponent = Guarded.GuardExponent;
    GuardExponentAtLeastOne = Guarded.GuardExponentAtLeastOne;
    GuardExponentAboveZero = Guarded.GuardExponentAboveZero;
    DomainFacts = Guarded.Facts;
  }
  /// The total form's fast path as a plan of its own: the fmul datapath
  /// behind the same checks.
  Plan domainPlan() const {
    Plan D = *this;
    D.How = Strategy::Datapath;
    D.Rung = RungId::Fmul;
    D.Facts = DomainFacts;
    D.Wide = D.Fused = D.DomainFastPath = false;
    return D;
  }
};

/// A plan, or why there is none.
struct Decision {
  Plan P;
  const char *MissedName = nullptr; // Set when the call is left alone.
  std::string Reason;

  static Decision take(Plan P) {
    Decision D;
    D.P = std::move(P);
    return D;
  }
  static Decision leave(const char *Name, std::string Why) {
    Decision D;
    D.MissedName = Name;
    D.Reason = std::move(Why);
    return D;
  }
};

/// "the scalar sequence would cost ... against the call's ... on <family>
/// (reciprocal throughput); it must be predicted ...": why a costed scalar
/// call is left (a loop that stays scalar, a choice put back).
std::string scalarCostText(const Plan &Pl);

/// The plan as text (a shared helper's attribute, a cost's key), and back:
/// every field that shapes the emitted code.
std::string encodePlan(const Plan &Pl);
std::optional<Plan> decodePlan(llvm::StringRef Text);

} // namespace fastpow

#endif // FASTPOW_PLAN_H
