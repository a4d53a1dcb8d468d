//===- lib/VectorVariants.cpp - Vector variants the vectorizer widens to ---===//

#include "VectorVariants.h"
#include "Compat.h"

#include "llvm/ADT/SmallVector.h"
#include "llvm/ADT/Twine.h"
#include "llvm/ADT/StringExtras.h"
#include "llvm/IR/DerivedTypes.h"
#include "llvm/IR/IRBuilder.h"
#include "llvm/IR/Function.h"
#include "llvm/IR/Instructions.h"
#include "llvm/IR/Intrinsics.h"
#include "llvm/IR/MDBuilder.h"
#include "llvm/IR/Module.h"
#include "llvm/Transforms/Utils/BasicBlockUtils.h"

#include <algorithm>

using namespace llvm;

namespace fastpow {

const char *const CodeGenAttrs[8] = {
    "target-cpu",         "target-features",        "tune-cpu",
    "min-legal-vector-width", "prefer-vector-width", "denormal-fp-math",
    "denormal-fp-math-f32",   "frame-pointer"};

void copyCodeGenAttributes(const Function &From, Function &To) {
  for (const char *Kind : CodeGenAttrs)
    if (From.hasFnAttribute(Kind))
      To.addFnAttr(From.getFnAttribute(Kind));
  if (From.hasUWTable())
    To.setUWTableKind(From.getUWTableKind());
}

// Every fixed width the vectorizer may pick for a 32- or 64-bit element.
static constexpr unsigned VectorWidths[] = {2, 4, 8, 16, 32};

ScalableISA scalableISAOf(const Function &F) {
  Triple T = compat::targetTriple(*F.getParent());
  SmallVector<StringRef, 64> Features;
  SplitString(F.getFnAttribute("target-features").getValueAsString(), Features, ",");
  auto Has = [&](StringRef Feature) { return llvm::is_contained(Features, Feature); };
  if (T.isAArch64() && (Has("+sve") || Has("+sve2")))
    return ScalableISA::SVE;
  if (compat::HasRVVVectorABI && T.isRISCV64() && (Has("+v") || Has("+zve64d")))
    return ScalableISA::RVV;
  return ScalableISA::None;
}

namespace {

/// Adds to \p Mappings the mapping of variant \p Name.
void addMapping(std::string &Mappings, StringRef ISA, bool Masked, StringRef VLen,
                unsigned NumParams, StringRef Scalar, StringRef Name) {
  if (!Mappings.empty())
    Mappings += ",";
  Mappings += (Twine("_ZGV") + ISA + (Masked ? "M" : "N") + VLen +
               std::string(NumParams, 'v') + "_" + Scalar + "(" + Name + ")")
                  .str();
}

/// The scalable ISAs' lanes: as many of the widest element as fit in 128
/// bits (the VFABI's rule for SVE and RVV alike).
ElementCount scalableLanes(FunctionType *FT) {
  unsigned Widest = FT->getReturnType()->getScalarSizeInBits();
  for (Type *T : FT->params())
    Widest = std::max(Widest, T->getScalarSizeInBits());
  return ElementCount::getScalable(128 / Widest);
}

} // namespace

std::string declareVectorVariants(Function &Scalar, const Function &Caller, bool Masked,
                                  StringRef Tag) {
  Module &M = *Scalar.getParent();
  FunctionType *FT = Scalar.getFunctionType();
  std::string Mappings;
  auto Declare = [&](ElementCount EC, bool WithMask, StringRef Name) {
    SmallVector<Type *, 4> Params;
    for (Type *T : FT->params())
      Params.push_back(VectorType::get(T, EC));
    if (WithMask)
      Params.push_back(VectorType::get(Type::getInt1Ty(M.getContext()), EC));
    auto *VT = FunctionType::get(VectorType::get(FT->getReturnType(), EC), Params, false);
    Function *V = Function::Create(VT, GlobalValue::ExternalLinkage, Name, M);
    V->addFnAttr(Tag, Scalar.getName());
    copyCodeGenAttributes(Scalar, *V);
    V->setMemoryEffects(Scalar.getMemoryEffects());
    if (Scalar.doesNotThrow())
      V->setDoesNotThrow();
    if (Scalar.willReturn())
      V->setWillReturn();
  };
  for (unsigned VF : VectorWidths) {
    std::string Name = (Scalar.getName() + (Masked ? ".M" : ".N") + Twine(VF)).str();
    Declare(ElementCount::getFixed(VF), Masked, Name);
    addMapping(Mappings, "_LLVM_", Masked, std::to_string(VF), FT->getNumParams(),
               Scalar.getName(), Name);
  }
  if (ScalableISA ISA = scalableISAOf(Caller); ISA != ScalableISA::None) {
    std::string Name = (Scalar.getName() + ".Mx").str();
    Declare(scalableLanes(FT), /*WithMask=*/true, Name);
    addMapping(Mappings, ISA == ScalableISA::SVE ? "s" : "r", /*Masked=*/true, "x",
               FT->getNumParams(), Scalar.getName(), Name);
  }
  return Mappings;
}

LaneLoop emitLaneLoop(BasicBlock *Head, BasicBlock *Lanes, BasicBlock *Done, Value *Mask,
                      Value *Into, function_ref<Value *(IRBuilderBase &, Value *)> LaneCall) {
  LLVMContext &Ctx = Head->getContext();
  Function *F = Head->getParent();
  Type *ResultTy = Into->getType();
  BasicBlock *Call = BasicBlock::Create(Ctx, "fastpow.lane.call", F, Done);
  BasicBlock *Next = BasicBlock::Create(Ctx, "fastpow.lane.next", F, Done);
  IRBuilder<> B(Lanes);
  Type *IdxTy = B.getInt32Ty();
  PHINode *Idx = B.CreatePHI(IdxTy, 2, "fastpow.lane");
  PHINode *Acc = B.CreatePHI(ResultTy, 2);
  B.CreateCondBr(B.CreateExtractElement(Mask, Idx), Call, Next);

  B.SetInsertPoint(Call);
  Value *Lane = LaneCall(B, Idx);
  Value *WithLane = B.CreateInsertElement(Acc, Lane, Idx);
  B.CreateBr(Next);

  B.SetInsertPoint(Next);
  PHINode *AccNext = B.CreatePHI(ResultTy, 2);
  AccNext->addIncoming(Acc, Lanes);
  AccNext->addIncoming(WithLane, Call);
  Value *IdxNext = B.CreateAdd(Idx, ConstantInt::get(IdxTy, 1));
  Value *NumLanes =
      B.CreateElementCount(IdxTy, cast<VectorType>(Mask->getType())->getElementCount());
  B.CreateCondBr(B.CreateICmpULT(IdxNext, NumLanes), Lanes, Done);
  Idx->addIncoming(ConstantInt::get(IdxTy, 0), Head);
  Idx->addIncoming(IdxNext, Next);
  Acc->addIncoming(Into, Head);
  Acc->addIncoming(AccNext, Next);
  return {AccNext, Next};
}

namespace {

/// The function <V>.lanes(x, s, mask, fast) of either form, its blocks
/// created: an entry that branches to "fastpow.lanes", and the exit.
struct LanesFunction {
  Function *F;
  BasicBlock *Entry, *Lanes, *Done;
};
LanesFunction declareFailingLanes(Function &V, Type *MaskTy) {
  Module &M = *V.getParent();
  LLVMContext &Ctx = M.getContext();
  Type *X = V.getArg(0)->getType(), *S = V.getArg(1)->getType();
  Type *R = V.getReturnType();
  auto *FT = FunctionType::get(R, {X, S, MaskTy, R}, false);
  Function *L = Function::Create(FT, GlobalValue::InternalLinkage, V.getName() + ".lanes", M);
  copyCodeGenAttributes(V, *L);
  L->addFnAttr(Attribute::NoInline);
  L->addFnAttr(Attribute::Cold);
  L->setDoesNotThrow();
  BasicBlock *Entry = BasicBlock::Create(Ctx, "", L);
  BasicBlock *Lanes = BasicBlock::Create(Ctx, "fastpow.lanes", L);
  BasicBlock *Done = BasicBlock::Create(Ctx, "", L);
  BranchInst::Create(Lanes, Entry);
  return {L, Entry, Lanes, Done};
}

/// \p Cold (a scalar call taken as a template) on lane \p Idx of \p L's x
/// and s. The vectorizer may pass lanes it never executes (poison, say,
/// from a masked load); the library call's arguments are noundef: frozen.
CallInst *emitLaneCall(IRBuilderBase &B, CallInst &Cold, Function &L, Value *Idx) {
  auto *Lane = cast<CallInst>(Cold.clone());
  Lane->setArgOperand(0, B.CreateFreeze(B.CreateExtractElement(L.getArg(0), Idx)));
  Lane->setArgOperand(1, B.CreateFreeze(B.CreateExtractElement(L.getArg(1), Idx)));
  return B.Insert(Lane);
}

/// The failing lanes of variant \p V, out of line: for each set bit of the
/// mask, \p Cold (a scalar call taken as a template) on that lane of x and
/// s, into that lane of the fast result; one loop over the set bits, so its
/// branches follow the number of failing lanes, not each lane's outcome.
/// Out of line and cold, so that a loop the variant is inlined into keeps
/// its constants in registers and spills around this one call only, not
/// around each library call (zmm and ymm registers are all caller-saved).
Function *createFailingLanes(Function &V, CallInst &Cold, IntegerType *MaskTy) {
  auto [L, Entry, Lanes, Done] = declareFailingLanes(V, MaskTy);
  IRBuilder<> B(Lanes);
  PHINode *Left = B.CreatePHI(MaskTy, 2, "fastpow.left");
  PHINode *Acc = B.CreatePHI(V.getReturnType(), 2);
  Value *Idx = B.CreateBinaryIntrinsic(Intrinsic::cttz, Left, B.getTrue());
  CallInst *Lane = emitLaneCall(B, Cold, *L, Idx);
  Value *AccNext = B.CreateInsertElement(Acc, Lane, Idx);
  Value *LeftNext = B.CreateAnd(Left, B.CreateSub(Left, ConstantInt::get(MaskTy, 1)));
  B.CreateCondBr(B.CreateICmpNE(LeftNext, ConstantInt::get(MaskTy, 0)), Lanes, Done);
  Left->addIncoming(L->getArg(2), Entry);
  Left->addIncoming(LeftNext, Lanes);
  Acc->addIncoming(L->getArg(3), Entry);
  Acc->addIncoming(AccNext, Lanes);

  B.SetInsertPoint(Done);
  B.CreateRet(AccNext);
  return L;
}

/// The failing lanes of a scalable variant \p V, out of line as above: its
/// lane count is known only at run time, so one loop over the lanes, each
/// checked against the mask (a vector here).
Function *createScalableFailingLanes(Function &V, CallInst &Cold, Type *MaskTy) {
  auto [L, Entry, Lanes, Done] = declareFailingLanes(V, MaskTy);
  LaneLoop Loop = emitLaneLoop(Entry, Lanes, Done, L->getArg(2), L->getArg(3),
                               [&, L = L](IRBuilderBase &B, Value *Idx) {
                                 return emitLaneCall(B, Cold, *L, Idx);
                               });
  ReturnInst::Create(V.getContext(), Loop.Result, Done);
  return L;
}

} // namespace

Value *emitRarely(IRBuilderBase &B, Value *Mask, Value *Fast,
                  function_ref<Value *(IRBuilderBase &)> Slow) {
  Value *Any = B.CreateOrReduce(Mask);
  Instruction *ThenTerm =
      SplitBlockAndInsertIfThen(Any, &*B.GetInsertPoint(), false,
                                MDBuilder(B.getContext()).createBranchWeights(1, 1u << 20));
  BasicBlock *Head = ThenTerm->getParent()->getSinglePredecessor();
  BasicBlock *Done = ThenTerm->getSuccessor(0);
  B.SetInsertPoint(ThenTerm);
  Value *SlowValue = Slow(B);
  B.SetInsertPoint(Done, Done->getFirstInsertionPt());
  PHINode *Result = B.CreatePHI(Fast->getType(), 2, "fastpow");
  Result->addIncoming(Fast, Head);
  Result->addIncoming(SlowValue, ThenTerm->getParent());
  return Result;
}

/// \p Fast, with the lanes of \p Fail through the library: a rarely taken
/// call of the variant's failing-lanes function (a fixed mask passed as an
/// integer's bits).
Value *emitFailingLanes(IRBuilderBase &B, Function &V, CallInst &Cold, Value *X, Value *S,
                        Value *Fail, Value *Fast) {
  LLVMContext &Ctx = B.getContext();
  auto *FixedFail = dyn_cast<FixedVectorType>(Fail->getType());
  unsigned VF = FixedFail ? FixedFail->getNumElements() : 0;
  IntegerType *MaskTy = IntegerType::get(Ctx, std::max(VF, 8u));
  Function *Lanes = FixedFail ? createFailingLanes(V, Cold, MaskTy)
                              : createScalableFailingLanes(V, Cold, Fail->getType());
  return emitRarely(B, Fail, Fast, [&](IRBuilderBase &CB) -> Value * {
    Value *Bits = FixedFail ? CB.CreateZExt(CB.CreateBitCast(Fail, IntegerType::get(Ctx, VF)),
                                            MaskTy)
                            : Fail;
    return CB.CreateCall(Lanes, {X, S, Bits, Fast});
  });
}

SmallVector<CallInst *, 8> callsTo(Function &F) {
  SmallVector<CallInst *, 8> Calls;
  for (User *U : F.users())
    if (auto *CI = dyn_cast<CallInst>(U); CI && CI->getCalledFunction() == &F)
      Calls.push_back(CI);
  return Calls;
}

void eraseUnused(ArrayRef<Function *> Fs) {
  for (Function *F : Fs)
    if (F->use_empty())
      F->eraseFromParent();
}

} // namespace fastpow
