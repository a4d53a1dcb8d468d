//===- lib/Placement.cpp - Where a call's code goes -----------------------===//

#include "Placement.h"
#include "ColdCalls.h"
#include "LoopChoice.h"
#include "Lowering.h"
#include "SharedSequences.h"

#include "llvm/IR/IRBuilder.h"
#include "llvm/IR/Instructions.h"

using namespace llvm;

namespace fastpow {

/// Why a choice puts the call back (LoopChoice.h).
static std::string putBackReason(const Plan &Pl) {
  return "the loop did not vectorize, and " + scalarCostText(Pl);
}

CallInst *placePow(const PowCall &P, const Plan &Pl, bool InLoop) {
  CallInst *CI = P.Call;
  SiteEmitter E(P, Pl);
  IRBuilderBase &B = E.builder();
  // A shared helper holds the guard too: at the call site it is one call.
  if (!Pl.guarded() || Pl.Shared) {
    Value *Result = Pl.Shared ? emitSharedSequence(B, P, Pl) : E.fastPath();
    CallInst *Choice = nullptr;
    if (Pl.OnlyIfVectorized)
      Result = Choice = wrapLoopChoice(B, *CI, Result, putBackReason(Pl));
    E.replaceCall(Result);
    return Choice;
  }
  PHINode *Phi = E.guard(); // The call is now the guard's cold call.
  if (InLoop)
    markWidenable(*CI);
  if (!Pl.OnlyIfVectorized)
    return nullptr;
  BasicBlock *Join = Phi->getParent();
  B.SetInsertPoint(Join, Join->getFirstInsertionPt());
  B.SetCurrentDebugLocation(CI->getDebugLoc()); // The call's, not the next one's.
  CallInst *Choice = wrapLoopChoice(B, *CI, Phi, putBackReason(Pl));
  Phi->replaceUsesWithIf(Choice, [&](Use &U) { return U.getUser() != Choice; });
  return Choice;
}

} // namespace fastpow
