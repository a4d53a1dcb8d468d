//===- lib/ColdCalls.cpp - Guards' cold calls, kept vectorizable -----------===//

#include "ColdCalls.h"
#include "VectorVariants.h"

#include "llvm/ADT/SmallVector.h"
#include "llvm/IR/IRBuilder.h"
#include "llvm/IR/InstIterator.h"
#include "llvm/IR/Instructions.h"
#include "llvm/IR/Module.h"

using namespace llvm;

namespace fastpow {
namespace {

constexpr const char *WidenKind = "fastpow.widen";
constexpr const char *WrapperAttr = "fastpow-cold-wrapper";
constexpr const char *VariantAttr = "fastpow-cold-variant"; // = wrapper name

/// The wrapper's body is one call: the original, with the wrapper's
/// arguments. Returns a copy of it with \p Args, not yet inserted.
CallInst *inlineWrapperCall(Function &Wrapper, ArrayRef<Value *> Args, const DebugLoc &DL) {
  auto *Inner = cast<CallInst>(Wrapper.getEntryBlock().getTerminator()->getOperand(0));
  auto *Copy = cast<CallInst>(Inner->clone());
  for (unsigned I = 0; I < Args.size(); ++I)
    Copy->setArgOperand(I, Args[I]);
  Copy->setDebugLoc(DL);
  return Copy;
}

Function *createWrapper(CallInst &Cold) {
  Module &M = *Cold.getModule();
  Function *Wrapper =
      Function::Create(Cold.getFunctionType(), GlobalValue::InternalLinkage,
                       "fastpow.cold." + Cold.getCalledFunction()->getName(), M);
  Wrapper->addFnAttr(Attribute::NoInline);
  Wrapper->addFnAttr(WrapperAttr);
  // The vectorizer widens no call that writes memory, and the library's pow
  // writes only errno: the wrapper is taken not to, as under
  // -fno-math-errno (the planner made sure this is the library's pow).
  Wrapper->setDoesNotAccessMemory();
  if (Cold.doesNotThrow())
    Wrapper->setDoesNotThrow();
  BasicBlock *Body = BasicBlock::Create(M.getContext(), "", Wrapper);
  auto *Inner = cast<CallInst>(Cold.clone());
  for (unsigned I = 0; I < Cold.arg_size(); ++I)
    Inner->setArgOperand(I, Wrapper->getArg(I));
  Inner->setDebugLoc(DebugLoc()); // The wrapper has no subprogram.
  Inner->insertInto(Body, Body->end());
  ReturnInst::Create(M.getContext(), Inner, Body);
  return Wrapper;
}

/// Replaces a masked variant call by: if any lane is masked on, the
/// original call for each such lane, out of line (emitFailingLanes); the
/// other lanes are poison, which the vectorizer's select discards.
void expandVariantCall(CallInst &VC, Function &Wrapper) {
  auto *Inner = cast<CallInst>(Wrapper.getEntryBlock().getTerminator()->getOperand(0));
  unsigned NumArgs = VC.arg_size() - 1;
  assert(NumArgs == 2 && "a pow call's wrapper takes x and s");
  IRBuilder<> B(&VC);
  Value *Result = emitFailingLanes(B, *VC.getCalledFunction(), *Inner, VC.getArgOperand(0),
                                   VC.getArgOperand(1), VC.getArgOperand(NumArgs),
                                   PoisonValue::get(VC.getType()));
  Result->takeName(&VC);
  VC.replaceAllUsesWith(Result);
  VC.eraseFromParent();
}

} // namespace

void markWidenable(CallInst &Cold) {
  Cold.setMetadata(WidenKind, MDNode::get(Cold.getContext(), {}));
}

PreservedAnalyses FastpowWidenColdPass::run(Module &M, ModuleAnalysisManager &) {
  SmallVector<CallInst *, 8> Marked;
  for (Function &F : M)
    for (Instruction &I : instructions(F))
      if (auto *CI = dyn_cast<CallInst>(&I); CI && CI->getMetadata(WidenKind))
        Marked.push_back(CI);
  for (CallInst *Cold : Marked) {
    Cold->setMetadata(WidenKind, nullptr);
    // Only a scalar call to a known function is widened by the vectorizer.
    if (Cold->getType()->isVectorTy() || !Cold->getCalledFunction())
      continue;
    Function *Wrapper = createWrapper(*Cold);
    std::string Mappings = declareVectorVariants(*Wrapper, *Cold->getFunction(), /*Masked=*/true, VariantAttr);
    SmallVector<Value *, 3> Args(Cold->args());
    CallInst *Call = CallInst::Create(Wrapper, Args, "", Cold->getIterator());
    Call->setDebugLoc(Cold->getDebugLoc());
    Call->addFnAttr(Attribute::get(M.getContext(), "vector-function-abi-variant",
                                   Mappings));
    Call->takeName(Cold);
    Cold->replaceAllUsesWith(Call);
    Cold->eraseFromParent();
  }
  return Marked.empty() ? PreservedAnalyses::all() : PreservedAnalyses::none();
}

bool expandColdCalls(Module &M) {
  SmallVector<Function *, 8> Wrappers, Variants;
  for (Function &F : M) {
    if (F.hasFnAttribute(WrapperAttr))
      Wrappers.push_back(&F);
    if (F.hasFnAttribute(VariantAttr))
      Variants.push_back(&F);
  }
  for (Function *Variant : Variants) {
    StringRef Name = Variant->getFnAttribute(VariantAttr).getValueAsString();
    Function *Wrapper = M.getFunction(Name);
    if (!Wrapper || !Wrapper->hasFnAttribute(WrapperAttr)) {
      M.getContext().emitError("fastpow: '" + Variant->getName() +
                               "' names no fastpow wrapper; left as it is");
      continue;
    }
    for (CallInst *VC : callsTo(*Variant))
      expandVariantCall(*VC, *Wrapper);
  }
  for (Function *Wrapper : Wrappers)
    for (CallInst *Call : callsTo(*Wrapper)) {
      SmallVector<Value *, 3> Args(Call->args());
      CallInst *Inlined = inlineWrapperCall(*Wrapper, Args, Call->getDebugLoc());
      Inlined->insertBefore(Call->getIterator());
      Inlined->takeName(Call);
      Call->replaceAllUsesWith(Inlined);
      Call->eraseFromParent();
    }
  eraseUnused(Variants);
  eraseUnused(Wrappers);
  return !Wrappers.empty() || !Variants.empty();
}

} // namespace fastpow
