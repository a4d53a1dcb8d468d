//===- lib/FastpowPass.cpp - The fastpow function pass ---------------------===//
//
// For each pow call: is it the math pow (PowCall), is its type and exponent
// one the datapath takes, is its base proven in [0, 1] (BaseRange)? Then the
// call is replaced (Lowering) and a remark says what happened either way.
//
//===----------------------------------------------------------------------===//

#include "FastpowPass.h"
#include "BaseRange.h"
#include "Lowering.h"
#include "PowCall.h"

#include "llvm/ADT/SmallString.h"
#include "llvm/ADT/StringExtras.h"
#include "llvm/Analysis/AssumptionCache.h"
#include "llvm/Analysis/OptimizationRemarkEmitter.h"
#include "llvm/Analysis/SimplifyQuery.h"
#include "llvm/Analysis/TargetLibraryInfo.h"
#include "llvm/IR/Dominators.h"
#include "llvm/IR/InstIterator.h"
#include "llvm/IR/PatternMatch.h"
#include "llvm/Support/Format.h"

#include <string>

using namespace llvm;
using namespace llvm::PatternMatch;

#define DEBUG_TYPE "fastpow"

namespace fastpow {
namespace {

/// What the pass will do with one call: a plan, or the reason it won't.
struct Decision {
  const char *RemarkName = nullptr; // Set when the call is left alone.
  std::string Reason;
  uint32_t S16 = 0;
  double Exponent = 0;
  SiteFacts Facts;

  static Decision leave(const char *Name, std::string Why) {
    Decision D;
    D.RemarkName = Name;
    D.Reason = std::move(Why);
    return D;
  }
};

bool isSingleOrVectorOfSingle(Type *Ty) {
  if (isa<ScalableVectorType>(Ty))
    return false;
  return Ty->getScalarType()->isFloatTy();
}

Decision decide(const PowCall &P, const TargetLibraryInfo &TLI,
                const SimplifyQuery &SQ) {
  if (const char *Why = whyNotMathPow(P, TLI))
    return Decision::leave("NotMathPow", Why);

  Type *Ty = P.Call->getType();
  if (isa<ScalableVectorType>(Ty))
    return Decision::leave("UnsupportedType", "scalable vectors are not supported");
  if (!isSingleOrVectorOfSingle(Ty))
    return Decision::leave("UnsupportedType",
                           "only single-precision pow is transformed");

  const APFloat *S;
  if (!match(P.exponent(), m_APFloat(S)))
    return Decision::leave("ExponentNotConstant",
                           "the exponent is not a compile-time constant");
  double Exponent = S->convertToFloat();
  if (!(Exponent >= 0.0 && Exponent < 256.0))
    return Decision::leave("ExponentOutOfRange",
                           "the exponent is outside [0, 256), the 8.16 range");

  // InstCombine rewrites these exactly and more cheaply (x, x * x).
  if (Exponent == 1.0 || Exponent == 2.0)
    return Decision::leave("ExactFormExists",
                           "pow(x, 1) and pow(x, 2) are exact as x and x * x");

  FPRange Base = computeFPRange(P.base(), SQ.getWithInstruction(P.Call));
  if (!Base.inUnitInterval()) {
    SmallVector<StringRef, 3> Gaps;
    if (Base.MayBeNaN)
      Gaps.push_back("NaN");
    if (Base.Lo < 0.0)
      Gaps.push_back("below 0");
    if (Base.Hi > 1.0)
      Gaps.push_back("above 1");
    return Decision::leave("BaseNotInUnitInterval",
                           "the base is not proven to lie in [0, 1] (it may "
                           "be " + join(Gaps, ", ") + ")");
  }

  Decision D;
  D.Exponent = Exponent;
  D.S16 = exponentToFixed(*S);
  D.Facts.BaseMayBeSubnormal = Base.mayBeSubnormal();
  D.Facts.BaseMayBeZero = Base.mayBeZero();
  D.Facts.BaseMayBeOne = Base.mayBeOne();
  D.Facts.ExponentMayBeZero = D.S16 == 0;
  return D;
}

void lower(const PowCall &P, const Decision &D) {
  CallInst *CI = P.Call;
  IRBuilder<> B(CI);
  if (D.S16 == 0) { // x^0 = 1 for every x, 0 included: nothing to compute.
    CI->replaceAllUsesWith(ConstantFP::get(CI->getType(), 1.0));
    CI->eraseFromParent();
    return;
  }
  Value *S16 = B.getInt32(D.S16);
  if (auto *VT = dyn_cast<VectorType>(CI->getType()))
    S16 = B.CreateVectorSplat(VT->getElementCount(), S16);
  Value *Result = emitFastpow(B, P.base(), S16, D.Facts);
  Result->takeName(CI);
  CI->replaceAllUsesWith(Result);
  CI->eraseFromParent();
}

template <typename Formatted> std::string str(const Formatted &F) {
  SmallString<16> S;
  raw_svector_ostream OS(S);
  OS << F;
  return std::string(S);
}

} // namespace

PreservedAnalyses FastpowPass::run(Function &F, FunctionAnalysisManager &FAM) {
  SmallVector<PowCall, 8> Calls;
  for (Instruction &I : instructions(F))
    if (auto *CI = dyn_cast<CallInst>(&I))
      if (auto P = recognizePow(*CI))
        Calls.push_back(*P);
  if (Calls.empty())
    return PreservedAnalyses::all();

  auto &TLI = FAM.getResult<TargetLibraryAnalysis>(F);
  auto &ORE = FAM.getResult<OptimizationRemarkEmitterAnalysis>(F);
  auto &AC = FAM.getResult<AssumptionAnalysis>(F);
  auto &DT = FAM.getResult<DominatorTreeAnalysis>(F);
  SimplifyQuery SQ(F.getDataLayout(), &TLI, &DT, &AC);

  bool Changed = false;
  for (const PowCall &P : Calls) {
    Decision D = decide(P, TLI, SQ);
    if (D.RemarkName) {
      if (Opts.ReportMissed)
        ORE.emit([&] {
          return OptimizationRemarkMissed(DEBUG_TYPE, D.RemarkName, P.Call)
                 << "left '" << ore::NV("Callee", P.Name) << "' alone: "
                 << ore::NV("Reason", D.Reason);
        });
      continue;
    }
    ORE.emit([&] {
      return OptimizationRemark(DEBUG_TYPE, "Transformed", P.Call)
             << "replaced '" << ore::NV("Callee", P.Name)
             << "' with the Fastpow integer sequence (lowering "
             << ore::NV("Lowering", "inline-integer") << ", exponent "
             << ore::NV("Exponent", str(format("%g", D.Exponent))) << " = "
             << ore::NV("Fixed8_16", str(format_hex(D.S16, 8))) << " in 8.16, max abs error "
             << ore::NV("MaxAbsError", str(format("%.4f", k::MaxAbsError))) << ")";
    });
    lower(P, D);
    Changed = true;
  }
  if (!Changed)
    return PreservedAnalyses::all();
  PreservedAnalyses PA;
  PA.preserveSet<CFGAnalyses>();
  return PA;
}

} // namespace fastpow
