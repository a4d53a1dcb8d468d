//===- lib/DeclaredVariants.cpp - Calling declared vector variants --------===//

#include "DeclaredVariants.h"
#include "Compat.h"
#include "Remarks.h"
#include "VectorABI.h"

#include "llvm/ADT/MapVector.h"
#include "llvm/ADT/SmallVector.h"
#include "llvm/ADT/StringExtras.h"
#include "llvm/Analysis/LoopInfo.h"
#include "llvm/Analysis/OptimizationRemarkEmitter.h"
#include "llvm/Analysis/TargetTransformInfo.h"
#include "llvm/IR/IRBuilder.h"
#include "llvm/IR/InstIterator.h"
#include "llvm/IR/Instructions.h"
#include "llvm/IR/Module.h"
#include "llvm/IR/VFABIDemangler.h"
#include "llvm/Transforms/Utils/LoopUtils.h"

#include <map>

#define DEBUG_TYPE "fastpow"

using namespace llvm;

namespace fastpow {
namespace {

/// On a variant declared here: the scalar function's name.
constexpr const char *VariantOfKind = "fastpow-variant-of";
/// On a masked variant's stand-in: the ABI's mask form and the variant's
/// name ("i32:_ZGVeM16vv_f": an integer of lane bits; "v32:_ZGVdM8vv_f":
/// lanes of that many bits).
constexpr const char *AbiMaskKind = "fastpow-abi-mask";
/// On a call given mappings: those it had before (an empty string: none).
constexpr const char *MappedKind = "fastpow.mapped";

constexpr const char *RuntimeEntryPoints[] = {
#define FASTPOW_ENTRY_POINT(NAME, BODY) #NAME,
#include "fastpow/VectorVariants.def"
};

struct RuntimeVariantISA {
  const char *Letter;
  unsigned Lanes;
};
constexpr RuntimeVariantISA RuntimeISAs[] = {
#define FASTPOW_VARIANT_ISA(LETTER, LANES) {#LETTER, LANES},
#include "fastpow/VectorVariants.def"
};

/// One of the runtime's entry points with vector variants, as fastpow.h
/// declares it (a definition in the module is somebody else's function).
bool isRuntimeEntryPoint(const Function &Callee) {
  if (!Callee.isDeclaration() || !llvm::is_contained(RuntimeEntryPoints, Callee.getName()))
    return false;
  FunctionType *FT = Callee.getFunctionType();
  Type *Float = Type::getFloatTy(Callee.getContext());
  return FT->getReturnType() == Float && FT->getNumParams() == 2 && !FT->isVarArg() &&
         FT->getParamType(0) == Float && FT->getParamType(1) == Float;
}

/// The VFABI names of the variants \p Callee has: the runtime's, or those
/// `declare simd` gave it ("_ZGV..." attributes without a value). Not those
/// of a function this module defines: clang makes no variants of it, and
/// those fastpow-finalize defines for other modules (lane by lane) are no
/// faster than the calls here.
SmallVector<std::string, 16> declaredNames(const Function &Callee) {
  SmallVector<std::string, 16> Names;
  if (!Callee.isDeclaration())
    return Names;
  if (isRuntimeEntryPoint(Callee))
    for (const RuntimeVariantISA &ISA : RuntimeISAs)
      for (const char *Mask : {"N", "M"})
        Names.push_back((Twine("_ZGV") + ISA.Letter + Mask + Twine(ISA.Lanes) + "vv_" +
                         Callee.getName())
                            .str());
  for (const Attribute &A : Callee.getAttributes().getFnAttrs())
    if (A.isStringAttribute() && A.getKindAsString().starts_with("_ZGV") &&
        !llvm::is_contained(Names, A.getKindAsString()))
      Names.push_back(A.getKindAsString().str());
  return Names;
}

/// How \p Caller's target ranks \p ISA for a variant of \p VectorBits: 0
/// where it cannot run it. A 512-bit 'e' variant also needs the vectorizer
/// to use 512-bit registers: with 256 preferred, the backend passes such
/// vectors in pairs of ymm registers, which is not the ABI.
unsigned isaRank(VFISAKind ISA, uint64_t VectorBits, const Function &Caller,
                 const TargetTransformInfo &TTI) {
  Triple T = compat::targetTriple(*Caller.getParent());
  SmallVector<StringRef, 64> Features;
  SplitString(Caller.getFnAttribute("target-features").getValueAsString(), Features, ",");
  auto Has = [&](StringRef F) { return llvm::is_contained(Features, F); };
  if (T.isX86()) {
    switch (ISA) {
    case VFISAKind::SSE:
      return T.isArch64Bit() || Has("+sse2") ? 1 : 0;
    case VFISAKind::AVX:
      return Has("+avx") ? 2 : 0;
    case VFISAKind::AVX2:
      return Has("+avx2") ? 3 : 0;
    case VFISAKind::AVX512: {
      uint64_t Registers =
          TTI.getRegisterBitWidth(TargetTransformInfo::RGK_FixedWidthVector).getFixedValue();
      return Has("+avx512f") && (VectorBits <= 256 || Registers >= 512) ? 4 : 0;
    }
    default:
      return 0;
    }
  }
  if (T.isAArch64()) {
    if (ISA == VFISAKind::AdvancedSIMD)
      return Has("-neon") ? 0 : 1;
    if (ISA == VFISAKind::SVE)
      return Has("+sve") || Has("+sve2") ? 2 : 0;
  }
  return 0;
}

/// A variant of \p Scalar the vectorizer may call, under \p Name.
Function *declareVariant(Module &M, StringRef Name, FunctionType *FT, const Function &Scalar) {
  if (Function *Existing = M.getFunction(Name))
    return Existing->getFunctionType() == FT ? Existing : nullptr;
  Function *V = Function::Create(FT, GlobalValue::ExternalLinkage, Name, M);
  V->setMemoryEffects(Scalar.getMemoryEffects());
  if (Scalar.doesNotThrow())
    V->setDoesNotThrow();
  if (Scalar.willReturn())
    V->setWillReturn();
  return V;
}

/// Gives \p Call the mappings of its callee's variants that \p Caller's
/// target runs. Returns the ISAs declared where none runs, else "".
std::string mapCall(CallInst &Call, Function &Callee, const TargetTransformInfo &TTI,
                    bool &Changed) {
  Function &Caller = *Call.getFunction();
  Module &M = *Caller.getParent();
  FunctionType *ScalarFT = Callee.getFunctionType();
  // The best ISA for each shape (width, masking, parameter kinds).
  struct Choice {
    VFInfo Info;
    std::string Name;
    unsigned Rank;
  };
  SmallVector<Choice, 8> Chosen;
  SmallVector<const char *, 8> Declared;
  for (const std::string &Name : declaredNames(Callee)) {
    std::optional<VFInfo> Info = VFABI::tryDemangleForVFABI(Name, ScalarFT);
    if (!Info)
      continue;
    if (!llvm::is_contained(Declared, isaName(Info->ISA)))
      Declared.push_back(isaName(Info->ISA));
    uint64_t Bits = Info->Shape.VF.getKnownMinValue() *
                    characteristicType(*Info, *ScalarFT)->getPrimitiveSizeInBits();
    unsigned Rank = isaRank(Info->ISA, Bits, Caller, TTI);
    if (!Rank)
      continue;
    auto Same = llvm::find_if(Chosen, [&](const Choice &C) { return C.Info.Shape == Info->Shape; });
    if (Same == Chosen.end())
      Chosen.push_back({*Info, Name, Rank});
    else if (Same->Rank < Rank)
      *Same = {*Info, Name, Rank};
  }
  if (Chosen.empty())
    return Declared.empty() ? "" : join(Declared, ", ");
  // The vectorizer takes the first variant of a width that fits: unmasked
  // ones first, as a masked one (GCC's clones: a loop over the lanes) may
  // cost more where every lane is active.
  llvm::stable_sort(Chosen, [](const Choice &L, const Choice &R) {
    return !L.Info.isMasked() && R.Info.isMasked();
  });

  SmallVector<std::string, 8> Mappings;
  VFABI::getVectorVariantNames(Call, Mappings);
  std::string Before = join(Mappings, ",");
  bool Added = false;
  for (const Choice &C : Chosen) {
    FunctionType *VectorFT = VFABI::createFunctionType(C.Info, ScalarFT);
    std::string Form = C.Info.isMasked() ? abiMaskForm(C.Info, *ScalarFT) : "";
    std::string Target = Form.empty() ? C.Name : "fastpow.abi." + C.Name;
    Function *V = declareVariant(M, Target, VectorFT, Callee);
    if (!V)
      continue; // The module has a function of that name with another type.
    V->addFnAttr(VariantOfKind, Callee.getName());
    if (!Form.empty())
      V->addFnAttr(AbiMaskKind, Form + ":" + C.Name);
    std::string Mapping = C.Name + "(" + Target + ")";
    if (!llvm::is_contained(Mappings, Mapping)) {
      Mappings.push_back(Mapping);
      Added = true;
    }
  }
  if (!Added)
    return "";
  if (!Call.getMetadata(MappedKind))
    Call.setMetadata(MappedKind,
                     MDNode::get(Call.getContext(), MDString::get(Call.getContext(), Before)));
  Call.addFnAttr(Attribute::get(Call.getContext(), VFABI::MappingsAttrName, join(Mappings, ",")));
  Changed = true;
  return "";
}

} // namespace

bool hasDeclaredVariants(const Function &Callee) { return !declaredNames(Callee).empty(); }

PreservedAnalyses FastpowDeclaredVariantsPass::run(Function &F, FunctionAnalysisManager &FAM) {
  if (F.hasOptNone() || F.isDeclaration())
    return PreservedAnalyses::all();
  const TargetTransformInfo &TTI = FAM.getResult<TargetIRAnalysis>(F);
  OptimizationRemarkEmitter *ORE = nullptr;
  bool Changed = false;
  for (Instruction &I : instructions(F)) {
    auto *Call = dyn_cast<CallInst>(&I);
    Function *Callee = Call ? Call->getCalledFunction() : nullptr;
    if (!Callee || Callee->isIntrinsic() || Call->isStrictFP() || Call->isNoBuiltin())
      continue;
    std::string NoneRuns = mapCall(*Call, *Callee, TTI, Changed);
    if (NoneRuns.empty())
      continue;
    if (!ORE)
      ORE = &FAM.getResult<OptimizationRemarkEmitterAnalysis>(F);
    ORE->emit([&] {
      return OptimizationRemarkMissed(DEBUG_TYPE, "NoVectorVariant", userLocation(Call),
                                      Call->getParent())
             << "'" << ore::NV("Callee", Callee->getName())
             << "' stays a scalar call: none of its vector variants (declared for "
             << NoneRuns << ") runs on this target";
    });
  }
  // Only attributes and declarations: the code and the CFG are as they were.
  return Changed ? PreservedAnalyses::allInSet<CFGAnalyses>() : PreservedAnalyses::all();
}

namespace {

/// The call of a stand-in as the call of its ABI variant, the mask in the
/// ABI's form.
void passMaskAsTheABIDoes(CallInst &Call, StringRef Form, StringRef Name) {
  IRBuilder<> B(&Call);
  SmallVector<Value *, 4> Args(Call.args());
  Value *Mask = Args.back();
  ElementCount Lanes = cast<VectorType>(Mask->getType())->getElementCount();
  Type *ABIMask = abiMaskType(Form, Lanes, Call.getContext());
  if (ABIMask->isIntegerTy())
    Mask = B.CreateZExtOrTrunc(B.CreateBitCast(Mask, B.getIntNTy(Lanes.getFixedValue())), ABIMask);
  else
    Mask = B.CreateSExt(Mask, ABIMask);
  Args.back() = Mask;
  SmallVector<Type *, 4> Params;
  for (Value *A : Args)
    Params.push_back(A->getType());
  FunctionType *FT = FunctionType::get(Call.getType(), Params, false);
  Module &M = *Call.getModule();
  bool Existed = M.getFunction(Name);
  FunctionCallee Variant = M.getOrInsertFunction(Name, FT);
  if (auto *V = dyn_cast<Function>(Variant.getCallee()); V && !Existed) {
    V->copyAttributesFrom(Call.getCalledFunction());
    V->removeFnAttr(AbiMaskKind);
  }
  CallInst *ABICall = B.CreateCall(Variant, Args);
  ABICall->setTailCallKind(Call.getTailCallKind());
  ABICall->copyMetadata(Call);
  ABICall->takeName(&Call);
  Call.replaceAllUsesWith(ABICall);
  Call.eraseFromParent();
}

/// Whether \p I lies in a loop the vectorizer has widened (its vector body,
/// or the scalar remainder it left, which it marks alike).
bool inVectorizedLoop(const Instruction &I, const LoopInfo &LI) {
  const Loop *L = LI.getLoopFor(I.getParent());
  return L && getBooleanLoopAttribute(L, "llvm.loop.isvectorized");
}

std::string remarkKey(const Instruction &I, StringRef Scalar) {
  DiagnosticLocation L = userLocation(&I);
  if (!L.isValid())
    return (I.getFunction()->getName() + "|" + Scalar).str();
  return (L.getRelativePath() + ":" + Twine(L.getLine()) + ":" + Twine(L.getColumn()) + "|" +
          Scalar)
      .str();
}

} // namespace

bool finishDeclaredVariants(Module &M, FunctionAnalysisManager &FAM) {
  bool Changed = false;
  // Per source call: the first call seen and the vector forms it was called in.
  struct Outcome {
    CallInst *First = nullptr;
    std::string Scalar;
    SmallVector<std::string, 2> Forms;
    bool OutsideVectorLoops = false; // A scalar call outside any widened loop.
    bool LaneByLane = false;         // One inside a loop the vectorizer widened.
  };
  MapVector<std::string, Outcome, std::map<std::string, unsigned>> Outcomes;
  for (Function &F : M) {
    if (F.isDeclaration())
      continue;
    const LoopInfo *LI = nullptr;
    for (Instruction &I : instructions(F)) {
      auto *Call = dyn_cast<CallInst>(&I);
      Function *Callee = Call ? Call->getCalledFunction() : nullptr;
      if (!Callee)
        continue;
      if (Callee->hasFnAttribute(VariantOfKind)) {
        StringRef Scalar = Callee->getFnAttribute(VariantOfKind).getValueAsString();
        Outcome &O = Outcomes[remarkKey(*Call, Scalar)];
        std::string Form = Callee->getName().str();
        if (Callee->hasFnAttribute(AbiMaskKind))
          Form = Callee->getFnAttribute(AbiMaskKind).getValueAsString().split(':').second.str();
        if (!O.First)
          O = {Call, Scalar.str(), {}, false, false};
        if (!llvm::is_contained(O.Forms, Form))
          O.Forms.push_back(Form);
        continue;
      }
      MDNode *Mapped = Call->getMetadata(MappedKind);
      if (!Mapped)
        continue;
      // Put the mappings back as they were.
      StringRef Before = cast<MDString>(Mapped->getOperand(0))->getString();
      Call->removeFnAttr(VFABI::MappingsAttrName);
      if (!Before.empty())
        Call->addFnAttr(Attribute::get(M.getContext(), VFABI::MappingsAttrName, Before));
      Call->setMetadata(MappedKind, nullptr);
      Changed = true;
      if (!LI)
        LI = &FAM.getResult<LoopAnalysis>(F);
      Outcome &O = Outcomes[remarkKey(*Call, Callee->getName())];
      if (!O.First)
        O = {Call, Callee->getName().str(), {}, false, false};
      (inVectorizedLoop(*Call, *LI) ? O.LaneByLane : O.OutsideVectorLoops) = true;
    }
  }

  RemarkQueue Remarks;
  for (auto &[Key, O] : Outcomes) {
    if (!O.Forms.empty()) {
      OptimizationRemark R(DEBUG_TYPE, "VectorVariant", userLocation(O.First),
                           O.First->getParent());
      R << "called '" << ore::NV("Callee", O.Scalar) << "' in its vector form"
        << (O.Forms.size() > 1 ? "s " : " ") << ore::NV("Variants", join(O.Forms, " and "));
      Remarks.add(std::move(R), O.First);
    } else {
      // A widened loop's scalar remainder holds the call too: lane by lane
      // only where no vector form was called.
      OptimizationRemarkMissed R(DEBUG_TYPE, "ScalarCall", userLocation(O.First),
                                 O.First->getParent());
      R << "'" << ore::NV("Callee", O.Scalar) << "' stays a scalar call: it has vector "
        << "variants for this target, but "
        << (O.OutsideVectorLoops ? "no vectorizer widened the code around it"
                                 : "the vectorizer calls it lane by lane (its cost model "
                                   "found that cheaper than the variants)")
        << " (-Rpass-missed=loop-vectorize says why)";
      Remarks.add(std::move(R), O.First);
    }
  }
  Remarks.emit();

  // The stand-ins' calls in the ABI's form, then what nothing calls goes.
  for (Function &StandIn : make_early_inc_range(M)) {
    if (!StandIn.hasFnAttribute(AbiMaskKind))
      continue;
    auto [Form, Name] = StandIn.getFnAttribute(AbiMaskKind).getValueAsString().split(':');
    for (User *U : make_early_inc_range(StandIn.users()))
      if (auto *Call = dyn_cast<CallInst>(U); Call && Call->getCalledFunction() == &StandIn)
        passMaskAsTheABIDoes(*Call, Form, Name);
    StandIn.removeFnAttr(AbiMaskKind);
    Changed = true;
  }
  for (Function &V : make_early_inc_range(M)) {
    if (!V.hasFnAttribute(VariantOfKind))
      continue;
    V.removeFnAttr(VariantOfKind);
    if (V.isDeclaration() && V.use_empty())
      V.eraseFromParent();
    Changed = true;
  }
  return Changed;
}

} // namespace fastpow
