//===- lib/LoopChoice.cpp - Sequences that pay only vectorized -------------===//

#include "LoopChoice.h"
#include "Compat.h"
#include "Marks.h"
#include "Remarks.h"
#include "VectorVariants.h"

#include "llvm/ADT/SmallPtrSet.h"
#include "llvm/ADT/SmallVector.h"
#include "llvm/Analysis/LoopInfo.h"
#include "llvm/Analysis/OptimizationRemarkEmitter.h"
#include "llvm/Analysis/TargetTransformInfo.h"
#include "llvm/IR/IRBuilder.h"
#include "llvm/IR/Instructions.h"
#include "llvm/IR/Module.h"
#include "llvm/Transforms/Utils/BasicBlockUtils.h"
#include "llvm/Transforms/Utils/Local.h"
#include "llvm/Transforms/Utils/LoopUtils.h"

using namespace llvm;

namespace fastpow {
namespace {

constexpr const char *ChoiceAttr = "fastpow-choice";            // = the remark's reason
constexpr const char *TakenAttr = "fastpow-choice-taken";       // = the taken remark
constexpr const char *VariantAttr = "fastpow-choice-variant";   // = wrapper name

/// The wrapper: (fast, the call's arguments...) -> the original call.
Function *createChoiceWrapper(CallInst &Call, Type *FastTy, StringRef Why) {
  Module &M = *Call.getModule();
  SmallVector<Type *, 4> Params{FastTy};
  for (Value *A : Call.args())
    Params.push_back(A->getType());
  auto *FT = FunctionType::get(Call.getType(), Params, false);
  Function *W = Function::Create(FT, GlobalValue::InternalLinkage,
                                 "fastpow.choice." + Call.getCalledFunction()->getName(), M);
  W->addFnAttr(Attribute::NoInline);
  W->addFnAttr(ChoiceAttr, Why);
  // As the cold wrapper: the vectorizer widens no call that writes memory,
  // and the library's pow writes only errno (see ColdCalls.cpp).
  W->setDoesNotAccessMemory();
  W->setDoesNotThrow();
  W->setWillReturn();
  BasicBlock *Body = BasicBlock::Create(M.getContext(), "", W);
  auto *Inner = cast<CallInst>(Call.clone());
  for (unsigned I = 0; I < Call.arg_size(); ++I)
    Inner->setArgOperand(I, W->getArg(I + 1));
  Inner->setDebugLoc(DebugLoc()); // The wrapper has no subprogram.
  Inner->setMetadata("fastpow.widen", nullptr);
  markColdCall(*Inner); // The pass never transforms it again.
  Inner->insertInto(Body, Body->end());
  ReturnInst::Create(M.getContext(), Inner, Body);
  return W;
}

/// The guard that chose between the sequence and the cold call, when
/// \p Fast is its join: the fast path's result and the cold call's, met in
/// a phi below a conditional branch.
struct Guard {
  BranchInst *Branch = nullptr;
  BasicBlock *ColdBB = nullptr, *FastSucc = nullptr;
};

bool isColdPath(const Value *V) {
  auto *Cold = dyn_cast<CallInst>(V);
  if (!Cold)
    return false;
  const Function *Callee = Cold->getCalledFunction();
  return isColdCall(*Cold) || (Callee && Callee->getName().starts_with("fastpow.cold."));
}

Guard findGuard(Value *Fast) {
  auto *Phi = dyn_cast<PHINode>(Fast);
  if (!Phi || Phi->getNumIncomingValues() != 2)
    return {};
  for (unsigned ColdIdx = 0; ColdIdx < 2; ++ColdIdx) {
    BasicBlock *ColdBB = Phi->getIncomingBlock(ColdIdx);
    BasicBlock *FastBB = Phi->getIncomingBlock(1 - ColdIdx);
    Value *Cold = Phi->getIncomingValue(ColdIdx);
    if (!isColdPath(Cold) || cast<Instruction>(Cold)->getParent() != ColdBB ||
        !ColdBB->hasNPredecessors(1) || !Cold->hasOneUse())
      continue;
    BasicBlock *Head = ColdBB->getSinglePredecessor();
    auto *Br = dyn_cast<BranchInst>(Head->getTerminator());
    if (!Br || !Br->isConditional())
      continue;
    BasicBlock *Other = Br->getSuccessor(Br->getSuccessor(0) == ColdBB ? 1 : 0);
    if (Other == FastBB || (FastBB == Head && Other == Phi->getParent()))
      return {Br, ColdBB, Other};
  }
  return {};
}

/// Makes the guard's branch take the fast side (whose sequence is already
/// deleted) and deletes the cold block.
void foldGuard(const Guard &G) {
  BasicBlock *Head = G.Branch->getParent();
  Value *Cond = G.Branch->getCondition();
  G.ColdBB->removePredecessor(Head);
  BranchInst::Create(G.FastSucc, G.Branch->getIterator());
  G.Branch->eraseFromParent();
  RecursivelyDeleteTriviallyDeadInstructions(Cond);
  DeleteDeadBlock(G.ColdBB);
}

/// The wrapper's original call, or null where something reshaped the
/// wrapper (then the sequence, which the user opted into, stays).
CallInst *originalCall(Function &W, const CallInst &Choice) {
  auto *Ret = dyn_cast<ReturnInst>(W.getEntryBlock().getTerminator());
  auto *Inner = Ret ? dyn_cast_or_null<CallInst>(Ret->getReturnValue()) : nullptr;
  if (!Inner || Choice.arg_size() != Inner->arg_size() + 1)
    return nullptr;
  for (unsigned I = 0; I < Inner->arg_size(); ++I)
    if (Inner->getArgOperand(I) != W.getArg(I + 1))
      return nullptr;
  return Inner;
}

/// Puts the original call back in place of the choice \p Choice, and
/// deletes the sequence and its guard.
void putCallBack(CallInst &Choice, Function &W) {
  CallInst *Inner = originalCall(W, Choice);
  if (!Inner) {
    Choice.replaceAllUsesWith(Choice.getArgOperand(0));
    Choice.eraseFromParent();
    return;
  }
  auto *Call = cast<CallInst>(Inner->clone());
  for (unsigned I = 0; I < Call->arg_size(); ++I)
    Call->setArgOperand(I, Choice.getArgOperand(I + 1));
  Call->setMetadata("fastpow.cold", nullptr);
  Call->setDebugLoc(Choice.getDebugLoc());
  Call->insertBefore(Choice.getIterator());
  Call->takeName(&Choice);
  Value *Fast = Choice.getArgOperand(0);
  Guard G = findGuard(Fast);
  Choice.replaceAllUsesWith(Call);
  Choice.eraseFromParent();
  RecursivelyDeleteTriviallyDeadInstructions(Fast);
  if (G.Branch)
    foldGuard(G);
}

void reportPutBack(CallInst &Choice, Function &W, unsigned Copies) {
  Function &F = *Choice.getFunction();
  OptimizationRemarkEmitter ORE(&F);
  CallInst *Inner = originalCall(W, Choice);
  if (!Inner)
    return;
  ORE.emit([&] {
    OptimizationRemarkMissed R("fastpow", "NotVectorized", userLocation(&Choice),
                               Choice.getParent());
    R << "left '" << ore::NV("Callee", Inner->getCalledFunction()->getName())
      << "' alone: " << ore::NV("Reason", W.getFnAttribute(ChoiceAttr).getValueAsString());
    if (Copies > 1)
      R << " (" << ore::NV("Copies", Copies) << " copies)";
    return R;
  });
}

/// The widened site's remark, at \p Site (a choice or a variant call).
void reportKept(CallInst &Site, Function &W) {
  StringRef Text = W.getFnAttribute(TakenAttr).getValueAsString();
  if (Text.empty())
    return;
  OptimizationRemarkEmitter ORE(Site.getFunction());
  ORE.emit([&] {
    OptimizationRemark R("fastpow", "Transformed", userLocation(&Site), Site.getParent());
    R << Text << "; the loop vectorized, and per vector lane the sequence costs a "
                 "fraction of that: kept in its vector body and its remainder";
    return R;
  });
}

} // namespace

/// The largest loop (IR instructions, the pow call included) whose
/// vectors are interleaved: the shading rows of tools/bench/rows.c have 10
/// to 16.
constexpr unsigned MaxInterleavedLoopSize = 24;

unsigned interleaveCount(const Loop &L, const CallInst &Call, const TargetTransformInfo &TTI) {
  const Function &F = *Call.getFunction();
  if (!L.isInnermost() || F.hasOptSize() || !compat::targetTriple(*F.getParent()).isX86())
    return 0;
  unsigned Bits =
      TTI.getRegisterBitWidth(TargetTransformInfo::RGK_FixedWidthVector).getFixedValue();
  unsigned Count = Bits >= 512 ? 4 : Bits >= 256 ? 2 : 0;
  for (const char *Hint : {"llvm.loop.interleave.count", "llvm.loop.vectorize.width",
                           "llvm.loop.vectorize.enable"})
    if (findStringMetadataForLoop(&L, Hint))
      return 0;
  // Only a small body: one with much else (a deferred lighting loop's dozen
  // streams) loses more to the registers the vectors take (0.85x at two).
  unsigned Size = 0;
  for (const BasicBlock *BB : L.blocks())
    Size += BB->sizeWithoutDebug();
  return Size <= MaxInterleavedLoopSize ? Count : 0;
}

void requestInterleave(Loop &L, unsigned Count) {
  addStringMetadataToLoop(&L, "llvm.loop.interleave.count", Count);
}

CallInst *wrapLoopChoice(IRBuilderBase &B, CallInst &Call, Value *Fast, StringRef Why) {
  Function *W = createChoiceWrapper(Call, Fast->getType(), Why);
  std::string Mappings = declareVectorVariants(*W, *Call.getFunction(), /*Masked=*/false, VariantAttr);
  SmallVector<Value *, 4> Args{Fast};
  for (Value *A : Call.args())
    Args.push_back(A);
  CallInst *Choice = B.CreateCall(W, Args);
  Choice->addFnAttr(Attribute::get(Call.getContext(), "vector-function-abi-variant", Mappings));
  return Choice;
}

void setTakenRemark(CallInst &Choice, StringRef Text) {
  if (Function *W = Choice.getCalledFunction(); W && W->hasFnAttribute(ChoiceAttr))
    W->addFnAttr(TakenAttr, Text);
}

bool resolveLoopChoices(Module &M, SmallPtrSetImpl<Function *> &PutBack) {
  SmallVector<Function *, 8> Wrappers;
  SmallPtrSet<Function *, 8> Widened; // Wrappers the vectorizer widened.
  SmallVector<Function *, 16> Variants;
  for (Function &F : M) {
    if (F.hasFnAttribute(ChoiceAttr))
      Wrappers.push_back(&F);
    if (F.hasFnAttribute(VariantAttr))
      Variants.push_back(&F);
  }
  for (Function *V : Variants) {
    Function *W = M.getFunction(V->getFnAttribute(VariantAttr).getValueAsString());
    for (CallInst *VC : callsTo(*V)) {
      if (W && Widened.insert(W).second) // One remark a site.
        reportKept(*VC, *W);
      VC->replaceAllUsesWith(VC->getArgOperand(0));
      VC->eraseFromParent();
    }
  }
  for (Function *W : Wrappers) {
    SmallVector<CallInst *, 8> Choices = callsTo(*W);
    if (Widened.contains(W)) { // The remainder computes what the vector body does.
      for (CallInst *C : Choices) {
        C->replaceAllUsesWith(C->getArgOperand(0));
        C->eraseFromParent();
      }
      continue;
    }
    if (!Choices.empty())
      reportPutBack(*Choices.front(), *W, Choices.size());
    for (CallInst *C : Choices) {
      PutBack.insert(C->getFunction());
      putCallBack(*C, *W);
    }
  }
  eraseUnused(Variants);
  eraseUnused(Wrappers);
  return !Wrappers.empty() || !Variants.empty();
}

} // namespace fastpow
