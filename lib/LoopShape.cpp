//===- lib/LoopShape.cpp - Loops the vectorizer will not widen -------------===//

#include "LoopShape.h"
#include "DeclaredVariants.h"
#include "PowCall.h"

#include "llvm/Analysis/IVDescriptors.h"
#include "llvm/Analysis/LoopInfo.h"
#include "llvm/Analysis/TargetLibraryInfo.h"
#include "llvm/Analysis/TargetTransformInfo.h"
#include "llvm/Analysis/VectorUtils.h"
#include "llvm/Demangle/Demangle.h"
#include "llvm/IR/Instructions.h"
#include "llvm/IR/IntrinsicInst.h"

using namespace llvm;

namespace fastpow {

/// Whether the vectorizer can widen \p CB, as its legality check asks: an
/// intrinsic, a library call with a vector intrinsic or a vector library
/// form, a declared vector variant (or one fastpow-declared-variants will
/// declare: DeclaredVariants.h), or a pow call (which this pass lowers).
static bool isWidenable(CallBase &CB, const TargetLibraryInfo &TLI) {
  if (isa<IntrinsicInst>(CB))
    return true;
  const Function *F = CB.getCalledFunction();
  if (!F)
    return false;
  if (auto *CI = dyn_cast<CallInst>(&CB)) {
    if (getVectorIntrinsicIDForCall(CI, &TLI) != Intrinsic::not_intrinsic ||
        !VFDatabase::getMappings(*CI).empty() || recognizePow(*CI))
      return true;
  }
  return TLI.isFunctionVectorizable(F->getName()) || F->getName().starts_with("fastpow.") ||
         hasDeclaredVariants(*F);
}

/// Whether the user's loop hints speak to the vectorizer (a pragma's width,
/// interleave or enable), which can let it reorder what it otherwise keeps.
static bool hasVectorizeHints(const Loop &L) {
  MDNode *ID = L.getLoopID();
  if (!ID)
    return false;
  for (const MDOperand &Op : drop_begin(ID->operands()))
    if (auto *Hint = dyn_cast<MDNode>(Op))
      if (auto *Name = dyn_cast_or_null<MDString>(Hint->getOperand(0)))
        if (Name->getString().starts_with("llvm.loop.vectorize."))
          return true;
  return false;
}

std::string whyLoopStaysScalar(Loop &L, const CallInst &Pow, const TargetLibraryInfo &TLI,
                               const TargetTransformInfo &TTI) {
  if (hasVectorizeHints(L))
    return "";
  if (!L.isInnermost())
    return "the call is in a loop that holds other loops, and the vectorizer widens "
           "innermost loops only";
  for (BasicBlock *BB : L.blocks())
    for (Instruction &I : *BB) {
      auto *CB = dyn_cast<CallBase>(&I);
      if (!CB || CB == &Pow || isWidenable(*CB, TLI))
        continue;
      const Function *F = CB->getCalledFunction();
      if (!F)
        return "the loop makes an indirect call, which the vectorizer cannot widen";
      return "the loop calls '" + demangle(F->getName()) +
             "', which the vectorizer cannot widen";
    }
  // A float reduction that must keep C's order vectorizes only where the
  // target reduces in order (AArch64's fadda, RVV's vfredosum). The
  // reduction analysis needs a preheader and one latch, as the vectorizer
  // has them; before LoopSimplify (the early run) a loop may lack them, and
  // it is not asked (it once crashed on such a loop: loop-shape-recurrence.c).
  if (!L.getLoopPreheader() || !L.getLoopLatch())
    return "";
  for (PHINode &Phi : L.getHeader()->phis()) {
    RecurrenceDescriptor Red;
    if (Phi.getType()->isFloatingPointTy() &&
        RecurrenceDescriptor::isReductionPHI(&Phi, &L, Red) && Red.getExactFPMathInst() &&
        !(TTI.enableOrderedReductions() && Red.isOrdered()))
      return "the loop sums floats in C's order (no reassociation), which the vectorizer "
             "keeps scalar on this target";
  }
  return "";
}

} // namespace fastpow
