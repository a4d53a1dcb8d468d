//===- lib/Finalize.cpp - fastpow's last pass in the pipeline --------------===//

#include "Finalize.h"
#include "DeclaredDefinitions.h"
#include "DeclaredVariants.h"
#include "Marks.h"
#include "XFastpowInsn.h"
#include "GPULibrary.h"
#include "ColdCalls.h"
#include "LoopChoice.h"
#include "SharedSequences.h"

#include "llvm/ADT/SmallPtrSet.h"
#include "llvm/Analysis/LoopInfo.h"
#include "llvm/IR/IRBuilder.h"
#include "llvm/IR/InstIterator.h"
#include "llvm/IR/IntrinsicInst.h"
#include "llvm/IR/Module.h"
#include "llvm/Transforms/InstCombine/InstCombine.h"
#include "llvm/Transforms/Scalar/EarlyCSE.h"
#include "llvm/Transforms/Scalar/LICM.h"
#include "llvm/Transforms/Scalar/LoopUnrollPass.h"
#include "llvm/Transforms/Scalar/LoopPassManager.h"
#include "llvm/Transforms/Scalar/SimplifyCFG.h"

using namespace llvm;

namespace fastpow {
namespace {

/// A scalar integer min/max as the compare and select it stands for.
SelectInst *expandMinMax(MinMaxIntrinsic &MM) {
  IRBuilder<> B(&MM);
  Value *L = MM.getLHS(), *R = MM.getRHS();
  Value *Cmp = B.CreateICmp(MM.getPredicate(), L, R);
  auto *Sel = cast<SelectInst>(B.CreateSelect(Cmp, L, R));
  Sel->takeName(&MM);
  MM.replaceAllUsesWith(Sel);
  MM.eraseFromParent();
  return Sel;
}

/// Marks the scalar integer selects (and min/max, expanded) of every
/// innermost loop that holds emitted code !unpredictable.
bool keepLoopsBranchFree(Function &F, LoopInfo &LI) {
  SmallPtrSet<Loop *, 4> Loops;
  for (Instruction &I : instructions(F))
    if (takeEmittedMark(I))
      if (Loop *L = LI.getLoopFor(I.getParent()); L && L->isInnermost())
        Loops.insert(L);
  MDNode *Unpredictable = MDNode::get(F.getContext(), {});
  bool Changed = false;
  for (Loop *L : Loops)
    for (BasicBlock *BB : L->blocks())
      for (Instruction &I : make_early_inc_range(*BB)) {
        if (!I.getType()->isIntegerTy())
          continue;
        SelectInst *Sel = dyn_cast<SelectInst>(&I);
        if (auto *MM = dyn_cast<MinMaxIntrinsic>(&I))
          Sel = expandMinMax(*MM);
        if (Sel) {
          Sel->setMetadata(LLVMContext::MD_unpredictable, Unpredictable);
          Changed = true;
        }
      }
  return Changed;
}

} // namespace

PreservedAnalyses FastpowFinalizePass::run(Module &M, ModuleAnalysisManager &MAM) {
  auto &FAM = MAM.getResult<FunctionAnalysisManagerModuleProxy>(M).getManager();
  bool Changed = finishDeclaredVariants(M, FAM);
  if (DefineDeclaredVariants)
    Changed |= defineDeclaredVariants(M);
  // Choices first: a call put back takes its guard's cold call with it.
  SmallPtrSet<Function *, 8> PutBack;
  Changed |= resolveLoopChoices(M, PutBack);
  SmallVector<Function *, 8> Variants;
  Changed |= defineSharedVariants(M, Variants);
  Changed |= expandColdCalls(M);
  Changed |= releaseGPULibraryPows(M);
  Changed |= dropUnusedEmulationReference(M);
  // The variants were written after the optimizer: what it would have done
  // to the sequence (and does to it inline) is done here.
  FunctionPassManager Tidy;
  Tidy.addPass(InstCombinePass());
  Tidy.addPass(EarlyCSEPass());
  Tidy.addPass(SimplifyCFGPass());
  for (Function *V : Variants) {
    FAM.invalidate(*V, PreservedAnalyses::none());
    Tidy.run(*V, FAM);
  }
  // Inlined into their loops, what the pipeline's LICM did to the inline
  // form (the exponent's splat and conversion out of the loop) is done here.
  SmallVector<Function *, 8> Callers;
  if (inlineSharedVariants(Variants, MaxInlinedSites, Callers)) {
    Changed = true;
    FunctionPassManager Hoist;
    Hoist.addPass(InstCombinePass());
    Hoist.addPass(createFunctionToLoopPassAdaptor(LICMPass(LICMOptions()),
                                                  /*UseMemorySSA=*/true));
    Hoist.addPass(SimplifyCFGPass());
    for (Function *F : Callers) {
      FAM.invalidate(*F, PreservedAnalyses::none());
      Hoist.run(*F, FAM);
    }
  }
  Variants.clear(); // Those inlined are gone.
  // A loop whose call went back is what the pipeline's unroller saw with
  // the sequence in it, too big to unroll; with the call it would have been
  // (a plain build's runtime unrolling): that is done here, in module order.
  if (UnrollLevel >= 2 && !PutBack.empty()) {
    FunctionPassManager Unroll;
    Unroll.addPass(LoopUnrollPass(LoopUnrollOptions(int(UnrollLevel), /*OnlyWhenForced=*/false,
                                                    /*ForgetSCEV=*/false)));
    Unroll.addPass(InstCombinePass());
    Unroll.addPass(SimplifyCFGPass());
    for (Function &F : M)
      if (PutBack.contains(&F)) {
        FAM.invalidate(F, PreservedAnalyses::none());
        Unroll.run(F, FAM);
      }
  }
  // Last, as InstCombine would fold the selects back into min/max.
  for (Function &F : M) {
    if (F.isDeclaration())
      continue;
    if (Changed)
      FAM.invalidate(F, PreservedAnalyses::none());
    Changed |= keepLoopsBranchFree(F, FAM.getResult<LoopAnalysis>(F));
  }
  return Changed ? PreservedAnalyses::none() : PreservedAnalyses::all();
}

} // namespace fastpow
