//===- lib/DeclaredDefinitions.cpp - The variants declare simd promises ---===//
//
// `#pragma omp declare simd` on a definition promises its vector variants to
// every unit that sees the declaration, and GCC defines them; clang does
// not. Once the plugin maps calls to declared variants, a project that
// clang builds whole would then call variants nobody defines: the link
// fails. So for each external function this module defines with "_ZGV..."
// attributes, every variant of the module's architecture that nothing
// defines yet is defined here: a loop over the active lanes calling the
// scalar function (VectorVariants.h's emitLaneLoop), compiled for the
// variant's ISA, its mask taken as the ABI passes it. They are weak, so
// that a variant written by hand elsewhere wins. Not faster than the calls,
// but the same bits, and the program links.
//
//===----------------------------------------------------------------------===//

#include "DeclaredDefinitions.h"
#include "Compat.h"
#include "VectorABI.h"
#include "VectorVariants.h"

#include "llvm/ADT/SmallVector.h"
#include "llvm/IR/IRBuilder.h"
#include "llvm/IR/Module.h"
#include "llvm/IR/VFABIDemangler.h"

using namespace llvm;

namespace fastpow {
namespace {

/// Whether a lane loop can pass each parameter of \p Info: vectors, uniform
/// values, integer or pointer linear ones of a constant step, the mask.
bool lanesCanPass(const VFInfo &Info, const FunctionType &ScalarFT) {
  if (ScalarFT.getReturnType()->isVoidTy() || ScalarFT.isVarArg())
    return false;
  for (const VFParameter &P : Info.Shape.Parameters) {
    switch (P.ParamKind) {
    case VFParamKind::Vector:
    case VFParamKind::OMP_Uniform:
    case VFParamKind::GlobalPredicate:
      break;
    case VFParamKind::OMP_Linear: {
      Type *T = ScalarFT.getParamType(P.ParamPos);
      if (!T->isIntegerTy() && !T->isPointerTy())
        return false;
      break;
    }
    default:
      return false;
    }
  }
  return true;
}

/// The scalar call's arguments for lane \p Lane.
SmallVector<Value *, 4> laneArguments(IRBuilderBase &B, Function &V, const VFInfo &Info,
                                      const FunctionType &ScalarFT, Value *Lane) {
  SmallVector<Value *, 4> Args(ScalarFT.getNumParams());
  for (const VFParameter &P : Info.Shape.Parameters) {
    if (P.ParamKind == VFParamKind::GlobalPredicate)
      continue;
    Value *A = V.getArg(P.ParamPos);
    Type *T = ScalarFT.getParamType(P.ParamPos);
    if (P.ParamKind == VFParamKind::Vector) {
      A = B.CreateExtractElement(A, Lane);
    } else if (P.ParamKind == VFParamKind::OMP_Linear) {
      if (T->isPointerTy()) {
        // A pointer's step is in bytes.
        Value *Offset = B.CreateMul(B.CreateZExt(Lane, B.getInt64Ty()),
                                    B.getInt64(P.LinearStepOrPos));
        A = B.CreateGEP(B.getInt8Ty(), A, Offset);
      } else {
        Value *Index = B.CreateZExtOrTrunc(Lane, T);
        A = B.CreateAdd(A, B.CreateMul(Index, ConstantInt::get(T, P.LinearStepOrPos, true)));
      }
    }
    Args[P.ParamPos] = A;
  }
  return Args;
}

/// Variant \p Name of \p Scalar as a lane loop; false where it cannot be.
bool defineLaneLoop(Function &Scalar, const VFInfo &Info, StringRef Name) {
  Module &M = *Scalar.getParent();
  LLVMContext &Ctx = M.getContext();
  FunctionType *ScalarFT = Scalar.getFunctionType();
  if (!lanesCanPass(Info, *ScalarFT))
    return false;
  FunctionType *FT = VFABI::createFunctionType(Info, ScalarFT);
  std::string Form = Info.isMasked() ? abiMaskForm(Info, *ScalarFT) : "";
  if (!Form.empty()) {
    SmallVector<Type *, 4> Params(FT->params());
    Params.back() = abiMaskType(Form, Info.Shape.VF, Ctx);
    FT = FunctionType::get(FT->getReturnType(), Params, false);
  }
  Function *V = M.getFunction(Name);
  if (V && (!V->isDeclaration() || V->getFunctionType() != FT))
    return false; // Defined already, or the module means another function.
  if (!V)
    V = Function::Create(FT, GlobalValue::WeakAnyLinkage, Name, M);
  V->setLinkage(GlobalValue::WeakAnyLinkage);
  copyCodeGenAttributes(Scalar, *V);
  std::string Features = Scalar.getFnAttribute("target-features").getValueAsString().str();
  V->addFnAttr("target-features",
               Features.empty() ? isaFeatures(Info.ISA) : Features + "," + isaFeatures(Info.ISA));
  // So that the backend passes the vectors in registers of their width.
  unsigned Bits = 0;
  for (Type *T : FT->params())
    if (auto *VT = dyn_cast<FixedVectorType>(T))
      Bits = std::max<unsigned>(Bits, VT->getPrimitiveSizeInBits().getFixedValue());
  if (Bits)
    V->addFnAttr("min-legal-vector-width", std::to_string(Bits));
  if (Scalar.doesNotThrow())
    V->setDoesNotThrow();

  BasicBlock *Entry = BasicBlock::Create(Ctx, "entry", V);
  BasicBlock *Lanes = BasicBlock::Create(Ctx, "lanes", V);
  BasicBlock *Done = BasicBlock::Create(Ctx, "done", V);
  IRBuilder<> B(Entry);
  auto *MaskTy = VectorType::get(B.getInt1Ty(), Info.Shape.VF);
  Value *Mask = ConstantInt::getTrue(MaskTy);
  if (Info.isMasked()) {
    Mask = V->getArg(V->arg_size() - 1);
    if (Mask->getType()->isIntegerTy())
      Mask = B.CreateBitCast(B.CreateTrunc(Mask, B.getIntNTy(Info.Shape.VF.getFixedValue())),
                             MaskTy);
    else if (Mask->getType() != MaskTy)
      Mask = B.CreateICmpNE(Mask, Constant::getNullValue(Mask->getType()));
  }
  B.CreateBr(Lanes);
  LaneLoop Loop = emitLaneLoop(
      Entry, Lanes, Done, Mask, PoisonValue::get(FT->getReturnType()),
      [&](IRBuilderBase &LB, Value *Lane) -> Value * {
        CallInst *Call = LB.CreateCall(&Scalar, laneArguments(LB, *V, Info, *ScalarFT, Lane));
        Call->setCallingConv(Scalar.getCallingConv());
        return Call;
      });
  ReturnInst::Create(Ctx, Loop.Result, Done);
  return true;
}

} // namespace

bool defineDeclaredVariants(Module &M) {
  Triple T = compat::targetTriple(M);
  bool Changed = false;
  SmallVector<Function *, 8> Scalars;
  for (Function &F : M)
    if (!F.isDeclaration() && !F.hasLocalLinkage())
      Scalars.push_back(&F);
  for (Function *F : Scalars)
    for (const Attribute &A : F->getAttributes().getFnAttrs()) {
      if (!A.isStringAttribute() || !A.getKindAsString().starts_with("_ZGV"))
        continue;
      StringRef Name = A.getKindAsString();
      std::optional<VFInfo> Info = VFABI::tryDemangleForVFABI(Name, F->getFunctionType());
      if (Info && isaOfTarget(Info->ISA, T))
        Changed |= defineLaneLoop(*F, *Info, Name);
    }
  return Changed;
}

} // namespace fastpow
