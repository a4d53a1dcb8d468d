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
#include "llvm/IR/Module.h"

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
