//===- lib/VectorVariants.cpp - Vector variants the vectorizer widens to ---===//

#include "VectorVariants.h"

#include "llvm/ADT/SmallVector.h"
#include "llvm/ADT/Twine.h"
#include "llvm/IR/DerivedTypes.h"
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

std::string declareVectorVariants(Function &Scalar, bool Masked, StringRef Tag) {
  Module &M = *Scalar.getParent();
  FunctionType *FT = Scalar.getFunctionType();
  std::string Mappings;
  for (unsigned VF : VectorWidths) {
    SmallVector<Type *, 4> Params;
    for (Type *T : FT->params())
      Params.push_back(FixedVectorType::get(T, VF));
    if (Masked)
      Params.push_back(FixedVectorType::get(Type::getInt1Ty(M.getContext()), VF));
    auto *VT = FunctionType::get(FixedVectorType::get(FT->getReturnType(), VF), Params, false);
    std::string Name = (Scalar.getName() + (Masked ? ".M" : ".N") + Twine(VF)).str();
    Function *V = Function::Create(VT, GlobalValue::ExternalLinkage, Name, M);
    V->addFnAttr(Tag, Scalar.getName());
    copyCodeGenAttributes(Scalar, *V);
    V->setMemoryEffects(Scalar.getMemoryEffects());
    if (Scalar.doesNotThrow())
      V->setDoesNotThrow();
    if (Scalar.willReturn())
      V->setWillReturn();
    if (!Mappings.empty())
      Mappings += ",";
    Mappings += (Twine("_ZGV_LLVM_") + (Masked ? "M" : "N") + Twine(VF) +
                 std::string(FT->getNumParams(), 'v') + "_" + Scalar.getName() + "(" + Name + ")")
                    .str();
  }
  return Mappings;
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
