//===- lib/FastpowPass.cpp - The fastpow function pass ---------------------===//
//
// For each pow call: plan (Planner.cpp), report, lower (Lowering.cpp).
//
//===----------------------------------------------------------------------===//

#include "FastpowPass.h"
#include "Compat.h"
#include "FunctionOptIn.h"
#include "Marks.h"
#include "Placement.h"
#include "Planner.h"
#include "PowCall.h"
#include "LoopChoice.h"
#include "LoopShape.h"
#include "Remarks.h"

#include "llvm/ADT/SmallString.h"
#include "llvm/ADT/StringExtras.h"
#include "llvm/ADT/StringMap.h"
#include "llvm/IR/DebugInfoMetadata.h"
#include "llvm/Analysis/AssumptionCache.h"
#include "llvm/Analysis/LoopInfo.h"
#include "llvm/Analysis/OptimizationRemarkEmitter.h"
#include "llvm/Analysis/TargetLibraryInfo.h"
#include "llvm/Analysis/TargetTransformInfo.h"
#include "llvm/IR/Dominators.h"
#include "llvm/IR/InstIterator.h"
#include "llvm/Support/Format.h"

#include <cmath>

#include <memory>
#include <string>
#include <vector>

using namespace llvm;

#define DEBUG_TYPE "fastpow"

namespace fastpow {
namespace {

template <typename Formatted> std::string str(const Formatted &F) {
  SmallString<32> S;
  raw_svector_ostream OS(S);
  OS << F;
  return std::string(S);
}

std::string loweringName(const Plan &Pl) {
  switch (Pl.How) {
  case Strategy::FoldToOne:
    return "constant-one";
  case Strategy::Chain:
    return "multiply-chain";
  case Strategy::Total:
    return "total-branch-free";
  case Strategy::Datapath:
    break;
  }
  if (Pl.IsDouble)
    return Pl.guarded() ? "guarded-inline-integer-double" : "inline-integer-double";
  StringRef Name = Pl.usesInstruction()                         ? (Pl.Wide ? "xfastpow-wide" : "xfastpow")
                   : Pl.Wide                  ? "integer-wide"
                   : Pl.Rung == RungId::Paper ? "integer"
                                              : Pl.row().Name;
  return (Pl.guarded() ? "guarded-inline-" : "inline-") + Name.str() +
         (Pl.Fused ? "-fma" : "");
}

std::string exponentText(const Plan &Pl) {
  bool Wide = Pl.Wide;
  bool Fixed = Pl.How == Strategy::Datapath && Pl.fixedPoint();
  if (!Pl.ExponentIsConstant)
    return !Fixed ? "run-time exponent, multiplied in float"
           : Wide ? "run-time exponent converted to 16.16"
                  : "run-time exponent converted to 8.16";
  std::string Text = "exponent " + str(format("%g", Pl.Exponent));
  if (Fixed)
    Text += " = " + str(format_hex(Pl.Fixed, Wide ? 10 : 8)) +
            (Wide ? " in 16.16" : " in 8.16");
  return Text;
}

std::string checksText(const Plan &Pl) {
  SmallVector<std::string, 4> Checks;
  if (Pl.GuardLow)
    Checks.push_back("x >= 0");
  if (Pl.GuardHigh)
    Checks.push_back("x <= 1");
  if (Pl.GuardNaN)
    Checks.push_back("x not NaN");
  if (Pl.GuardExponent) {
    double Limit = Pl.runtimeExponentLimit();
    StringRef Low = Pl.GuardExponentAtLeastOne ? "1" : "0";
    StringRef LowOp = Pl.GuardExponentAboveZero ? " < s" : " <= s";
    Checks.push_back(std::isinf(Limit)
                         ? ((Pl.GuardExponentAboveZero ? "s > " : "s >= ") + Low).str()
                         : (Low + LowOp + " < " + str(format("%g", Limit))).str());
  }
  return join(Checks, ", ");
}

std::string guardText(const Plan &Pl) {
  return "guarded by " + checksText(Pl) + "; the original call otherwise";
}

/// The pieces the emitted code leaves out because the facts settle them.
SmallVector<StringRef, 8> leftOut(const Plan &Pl) {
  SmallVector<StringRef, 8> Pieces;
  const SiteFacts &F = Pl.Facts;
  if (Pl.How == Strategy::Total) {
    if (!F.BaseMayBeNegative)
      Pieces.push_back("negative-base handling");
    if (!F.BaseMayBeAboveOne)
      Pieces.push_back("|x| > 1 and infinite-base cases");
    if (!F.BaseMayBeNaN)
      Pieces.push_back("NaN-base check");
    if (!F.BaseMayBeSubnormal)
      Pieces.push_back("subnormal renormalization");
    return Pieces;
  }
  if (Pl.How != Strategy::Datapath)
    return Pieces;
  if (!Pl.guarded())
    Pieces.push_back("range guard");
  if (Pl.ExponentIsConstant && Pl.fixedPoint())
    Pieces.push_back("exponent conversion");
  if (Pl.usesInstruction())
    return Pieces; // The unit handles every case itself.
  if (!F.BaseMayBeSubnormal)
    Pieces.push_back("subnormal renormalization");
  if (!F.BaseMayBeZero)
    Pieces.push_back("x == 0 case");
  if (!F.BaseMayBeOne)
    Pieces.push_back("x == 1 case");
  if (!F.ExponentMayBeZero)
    Pieces.push_back("s == 0 case");
  return Pieces;
}

OptimizationRemark transformedRemark(const PowCall &P, const Plan &Pl, bool InLoop) {
  {
    OptimizationRemark R(DEBUG_TYPE, "Transformed", userLocation(P.Call),
                         P.Call->getParent());
    R << "replaced '" << ore::NV("Callee", P.Name) << "' (lowering "
      << ore::NV("Lowering", loweringName(Pl)) << ", "
      << ore::NV("ExponentKind", exponentText(Pl));
    if (Pl.How == Strategy::Datapath || Pl.How == Strategy::Total) {
      const Rung &Row = Pl.row();
      R << ", max abs error "
        << ore::NV("MaxAbsError", str(format("%.3g", Row.MaxAbsError)));
      if (!std::isinf(Row.MaxRelError))
        R << ", max rel error "
          << ore::NV("MaxRelError", str(format("%.3g", Row.MaxRelError)));
    }
    if (Pl.guarded())
      R << "; " << ore::NV("Guard", guardText(Pl));
    SmallVector<StringRef, 8> Omitted = leftOut(Pl);
    if (!Omitted.empty())
      R << "; left out: " << ore::NV("LeftOut", join(Omitted, ", "));
    if (Pl.FromScene)
      R << "; the scene file's base and exponent ranges taken as facts";
    R << ")";
    if (Pl.guarded() && InLoop)
      R << ". In a loop the cold call stays vectorizable: a vectorized loop "
           "checks each vector once and calls '"
        << P.Name << "' only for the lanes outside the domain";
    if (Pl.How == Strategy::Total && Pl.DomainFastPath && Pl.Shared)
      R << ". Vectorized, a vector whose lanes all pass "
        << ore::NV("FastPathChecks", checksText(Pl))
        << " takes the inline-fmul sequence alone (the same bits there)";
    if (Pl.How == Strategy::Datapath || Pl.How == Strategy::Total)
      R << ". " << ore::NV("Instructions", Pl.Instructions) << " instructions; cost "
        << ore::NV("Cost", unsigned(Pl.FastCost)) << " against the call's "
        << ore::NV("CallCost", unsigned(Pl.CallCost)) << " on "
        << ore::NV("CPUFamily", Pl.CostFamily);
    if (Pl.LatencyCosted)
      R << ", latency " << ore::NV("Latency", unsigned(Pl.FastLatency)) << " against "
        << ore::NV("CallLatency", unsigned(Pl.CallLatency));
    if (!Pl.ChainCostText.empty())
      R << "; " << ore::NV("ChainCost", Pl.ChainCostText);
    // (A call that pays only vectorized gets its remark from finalize,
    // which knows whether the loop vectorized: LoopChoice.h.)
    return R;
  }
}

bool enabledFor(const Function &F, const FastpowOptions &Opts) {
  OptIn Annotated = functionOptIn(F);
  if (Annotated == OptIn::Off)
    return false;
  return !Opts.OptInOnly || Annotated == OptIn::On;
}

} // namespace

/// Headers of the system and the compiler (libstdc++'s cmath, clang's own):
/// a remark there says nothing about the user's code.
static bool isSystemHeader(const DIFile *File) {
  if (!File)
    return false;
  SmallString<128> Path = File->getFilename();
  if (!Path.starts_with("/")) {
    Path = File->getDirectory();
    Path += "/";
    Path += File->getFilename();
  }
  StringRef P = Path;
  // Rust's standard library is compiled in with its sources remapped to
  // /rustc/<commit>/library (f32::powf's body, say).
  return P.starts_with("/usr/include/") || P.starts_with("/usr/lib/") ||
         P.starts_with("/usr/local/include/") || P.starts_with("/rustc/");
}

/// Where a remark about \p I goes: its own location, or where it was
/// inlined from, outward, until one lies in the user's code (std::pow's
/// call, not the wrapper in cmath that made the call).
DiagnosticLocation userLocation(const Instruction *I) {
  const DILocation *L = I->getDebugLoc().get();
  for (const DILocation *Outer = L; Outer; Outer = Outer->getInlinedAt())
    if (!isSystemHeader(Outer->getFile()))
      return DiagnosticLocation(DebugLoc(Outer));
  return DiagnosticLocation(DebugLoc(L));
}

/// -fast-specular-isa=xfastpow names a RISC-V extension: on another target
/// it is an error, said once per module (at its first definition).
static void checkTarget(const Function &F, const FastpowOptions &Opts) {
  if (!Opts.XFastpow || !Opts.CheckTarget)
    return;
  const Module &M = *F.getParent();
  Triple T = compat::targetTriple(M);
  if (T.isRISCV())
    return;
  for (const Function &First : M)
    if (!First.isDeclaration()) {
      if (&First != &F)
        return;
      break;
    }
  std::string Msg = "fastpow: -fast-specular-isa=xfastpow (fastpow<isa=xfastpow>) is a "
                    "RISC-V extension, but this module's target is '" +
                    T.str() + "'; build for riscv64 or riscv32, or drop the option";
  compat::diagnoseError(F.getContext(), Msg);
}

PreservedAnalyses FastpowPass::run(Function &F, FunctionAnalysisManager &FAM) {
  checkTarget(F, Opts);
  if (!enabledFor(F, Opts))
    return PreservedAnalyses::all();
  SmallVector<PowCall, 8> Calls;
  for (Instruction &I : instructions(F))
    if (auto *CI = dyn_cast<CallInst>(&I))
      if (!isColdCall(*CI))
        if (auto P = recognizePow(*CI))
          Calls.push_back(*P);
  if (Calls.empty())
    return PreservedAnalyses::all();

  auto &TLI = FAM.getResult<TargetLibraryAnalysis>(F);
  auto &ORE = FAM.getResult<OptimizationRemarkEmitterAnalysis>(F);
  auto &AC = FAM.getResult<AssumptionAnalysis>(F);
  auto &DT = FAM.getResult<DominatorTreeAnalysis>(F);
  auto &LI = FAM.getResult<LoopAnalysis>(F);
  SimplifyQuery SQ(F.getDataLayout(), &TLI, &DT, &AC);

  // Plan and report every call before changing the IR: guards split blocks,
  // which would leave the analyses the planner and the remarks read stale.
  struct Lowering {
    PowCall P;
    Plan Pl;
    bool InLoop; // Read before any guard splits a block (LoopInfo goes stale).
    std::string TakenRemark; // A loop choice's, for finalize to emit.
  };
  SmallVector<Lowering, 8> Lowerings;
  // One remark per source call: in this function, or, in clang's pipeline,
  // in the whole module (the queue is emitted after the last function).
  RemarkQueue Local;
  RemarkQueue &Remarks = Shared ? *Shared : Local;
  auto &TTI = FAM.getResult<TargetIRAnalysis>(F);
  bool OptedIn = functionOptIn(F) == OptIn::On;
  for (const PowCall &P : Calls) {
    Loop *L = LI.getLoopFor(P.Call->getParent());
    bool InLoop = L != nullptr;
    auto ScalarLoop = [&] { return whyLoopStaysScalar(*L, *P.Call, TLI, TTI); };
    Decision D = planPow(P, TLI, TTI, SQ, Opts, InLoop, OptedIn,
                         L ? function_ref<std::string()>(ScalarLoop) : nullptr, Costs.get());
    if (D.MissedName) {
      if (Opts.ReportMissed) {
        OptimizationRemarkMissed R(DEBUG_TYPE, D.MissedName, userLocation(P.Call),
                                   P.Call->getParent());
        R << "left '" << ore::NV("Callee", P.Name) << "' alone: "
          << ore::NV("Reason", D.Reason);
        if (ORE.enabled())
          Remarks.add(std::move(R), P.Call);
      }
      continue;
    }
    // (Before any guard splits a block: the loop's latch keeps its ID.)
    unsigned Interleave = D.P.OnlyIfVectorized ? interleaveCount(*L, *P.Call, TTI) : 0;
    if (Interleave)
      requestInterleave(*L, Interleave);
    std::string Taken;
    if (ORE.enabled()) {
      OptimizationRemark R = transformedRemark(P, D.P, InLoop);
      if (Interleave)
        R << "; the loop asks the vectorizer to interleave " << ore::NV("Interleave", Interleave)
          << " vectors";
      if (D.P.OnlyIfVectorized)
        Taken = R.getMsg();
      else
        Remarks.add(std::move(R), P.Call);
    }
    Lowerings.push_back({P, D.P, InLoop, std::move(Taken)});
  }
  if (!Shared)
    Remarks.emit();

  bool ChangedCFG = false;
  for (const Lowering &L : Lowerings) {
    ChangedCFG |= L.Pl.guarded();
    if (CallInst *Choice = placePow(L.P, L.Pl, L.InLoop); Choice && !L.TakenRemark.empty())
      setTakenRemark(*Choice, L.TakenRemark);
  }
  bool Changed = !Lowerings.empty();
  if (!Changed)
    return PreservedAnalyses::all();
  if (ChangedCFG)
    return PreservedAnalyses::none();
  PreservedAnalyses PA;
  PA.preserveSet<CFGAnalyses>();
  return PA;
}

} // namespace fastpow
