//===- lib/SharedSequences.cpp - One copy of each sequence per module ------===//

#include "SharedSequences.h"
#include "Lowering.h"
#include "Marks.h"
#include "VectorVariants.h"

#include "llvm/ADT/SmallPtrSet.h"
#include "llvm/ADT/SmallString.h"
#include "llvm/ADT/SmallVector.h"
#include "llvm/ADT/StringExtras.h"
#include "llvm/Analysis/InstSimplifyFolder.h"
#include "llvm/IR/IRBuilder.h"
#include "llvm/IR/Instructions.h"
#include "llvm/IR/Intrinsics.h"
#include "llvm/IR/Module.h"
#include "llvm/Support/Format.h"
#include "llvm/Support/raw_ostream.h"
#include "llvm/Support/xxhash.h"
#include "llvm/Transforms/Utils/Cloning.h"
#include "llvm/Transforms/Utils/Local.h"
#include "llvm/Transforms/Utils/ModuleUtils.h"


using namespace llvm;

namespace fastpow {
namespace {

constexpr const char *PlanAttr = "fastpow-plan";       // On the scalar helper.
constexpr const char *KeyAttr = "fastpow-shared";      // The helper's key.
constexpr const char *MappingAttr = "fastpow-variants"; // Its VFABI mappings.
constexpr const char *VariantAttr = "fastpow-shared-variant"; // = helper name

/// The scalar helper's cold call (the original callee, on its arguments).
CallInst *coldCallOf(Function &H) {
  for (BasicBlock &BB : H)
    for (Instruction &I : BB)
      if (auto *CI = dyn_cast<CallInst>(&I); CI && isColdCall(*CI))
        return CI;
  return nullptr;
}

/// The helper for a plan and a call's shape: its body is the plan lowered
/// on a copy of the call, the guard's cold path included.
Function *createHelper(const PowCall &P, const Plan &Pl, StringRef Key, StringRef Name) {
  Module &M = *P.Call->getModule();
  Type *Ty = P.Call->getType();
  auto *FT = FunctionType::get(Ty, {P.base()->getType(), P.exponent()->getType()}, false);
  Function *H = Function::Create(FT, GlobalValue::InternalLinkage, Name, M);
  // Compiled for the caller's target, so that its variants take vector
  // arguments in the registers the caller passes them in (a
  // target("avx2") caller's ymm), and as the caller is (unwind tables,
  // frame pointer, denormals).
  copyCodeGenAttributes(*P.Call->getFunction(), *H);
  // The vectorizer widens only calls that touch no memory; the library's
  // pow on the cold path writes only errno (as for ColdCalls' wrapper).
  H->setDoesNotAccessMemory();
  H->setDoesNotThrow();
  H->setWillReturn();
  H->addFnAttr(Attribute::NoInline);
  H->addFnAttr(KeyAttr, Key);
  H->addFnAttr(PlanAttr, encodePlan(Pl));
  BasicBlock *Entry = BasicBlock::Create(M.getContext(), "", H);
  auto *Copy = cast<CallInst>(P.Call->clone());
  Copy->setArgOperand(0, H->getArg(0));
  Copy->setArgOperand(1, H->getArg(1));
  Copy->setDebugLoc(DebugLoc()); // The helper has no subprogram.
  Copy->dropUnknownNonDebugMetadata();
  Copy->insertInto(Entry, Entry->end());
  ReturnInst::Create(M.getContext(), Copy, Entry);
  std::optional<PowCall> Inner = recognizePow(*Copy);
  Plan Here = Pl;
  Here.OnlyIfVectorized = false;
  Here.Shared = false;
  emitInPlace(*Inner, Here);

  // Its vector variants, declared; finalize defines those the vectorizer used.
  std::string Mappings = declareVectorVariants(*H, *P.Call->getFunction(), /*Masked=*/false, VariantAttr);
  H->addFnAttr(MappingAttr, Mappings);
  // Kept until finalize even where the vectorizer left no scalar call (a
  // trip count the vector loop covers): its variants are written from it.
  appendToCompilerUsed(M, {H});
  return H;
}

/// \p Emit's value for a vector pow of \p X and \p S at the end of \p B's
/// block: an intrinsic call stands for the site while the lowering reads
/// its operands, and goes again; \p B is left at the end of the block the
/// emitted code ends in.
Value *emitOnOperands(IRBuilderBase &B, Value *X, Value *S,
                      function_ref<Value *(const PowCall &)> Emit) {
  auto *Stand = cast<CallInst>(B.CreateIntrinsic(Intrinsic::pow, {X->getType()}, {X, S}));
  std::optional<PowCall> P = recognizePow(*Stand);
  B.SetInsertPoint(Stand);
  Value *R = Emit(*P);
  BasicBlock *End = Stand->getParent(); // Split blocks move it to the last.
  Stand->eraseFromParent();
  B.SetInsertPoint(End);
  return R;
}

/// The total form on the lanes of \p Outside, into \p Fast, out of line:
/// <V>.total(x, s, outside, fast), noinline, called once a vector when a
/// lane lies outside the fmul datapath's domain. Out of line, as a guard's
/// failing lanes: inline, its constants and temporaries crowd the loop's
/// registers, and codegen sinks the datapath's tail (and the next
/// vector's loads) past the branch, which keeps two interleaved vectors
/// from overlapping (AVX-512, a gathered exponent: 10x against 15x).
Value *emitTotalLanes(IRBuilderBase &B, Function &V, const Plan &Pl, Value *X, Value *S,
                      Value *Outside, Value *Fast) {
  Module &M = *V.getParent();
  auto *FT = FunctionType::get(Fast->getType(),
                               {X->getType(), S->getType(), Outside->getType(), Fast->getType()},
                               false);
  Function *T = Function::Create(FT, GlobalValue::InternalLinkage, V.getName() + ".total", M);
  copyCodeGenAttributes(V, *T);
  T->addFnAttr(Attribute::NoInline);
  T->setDoesNotThrow();
  T->setDoesNotAccessMemory();
  T->setWillReturn();
  BasicBlock *Body = BasicBlock::Create(M.getContext(), "", T);
  IRBuilder<InstSimplifyFolder> TB(Body, InstSimplifyFolder(M.getDataLayout()));
  Value *Total = emitOnOperands(TB, T->getArg(0), T->getArg(1), [&](const PowCall &TP) {
    return emitFastPath(TB, TP, Pl); // The branch-free form.
  });
  TB.CreateRet(TB.CreateSelect(T->getArg(2), Total, T->getArg(3)));
  for (Instruction &I : make_early_inc_range(reverse(*Body)))
    if (isInstructionTriviallyDead(&I))
      I.eraseFromParent();
  return emitRarely(B, Outside, Fast, [&](IRBuilderBase &CB) -> Value * {
    return CB.CreateCall(T, {X, S, Outside, Fast});
  });
}

/// Writes the body of the variant \p V of helper \p H: the plan's sequence
/// on vectors (for the total form with its fast path, the fmul datapath)
/// and, for the lanes that fail the checks (of a masked variant, its
/// active lanes only), the original call, or the total form, which has the
/// datapath's bits on the checks' domain.
bool defineVariant(Function &V, Function &H) {
  std::optional<Plan> Pl = decodePlan(H.getFnAttribute(PlanAttr).getValueAsString());
  CallInst *Cold = coldCallOf(H);
  if (!Pl || (Pl->guarded() && !Cold))
    return false;
  bool TotalLanes = Pl->How == Strategy::Total && Pl->DomainFastPath;
  Module &M = *V.getParent();
  V.setLinkage(GlobalValue::InternalLinkage);
  V.addFnAttr(Attribute::NoInline);
  IRBuilder<> B(BasicBlock::Create(M.getContext(), "", &V));
  Value *X = V.getArg(0), *S = V.getArg(1);
  Value *Active = V.arg_size() == 3 ? V.getArg(2) : nullptr;
  Value *R = emitOnOperands(B, X, S, [&](const PowCall &P) -> Value * {
    Value *Fast = emitFastPath(B, P, TotalLanes ? Pl->domainPlan() : *Pl);
    if (!Pl->guarded() && !TotalLanes)
      return Fast;
    LaneChecks C = emitLaneChecks(B, P, *Pl);
    if (!C.Lanes)
      return Fast;
    Value *Fail = B.CreateNot(C.Lanes, "fastpow.fail");
    if (Active)
      Fail = B.CreateAnd(Fail, Active, "fastpow.fail.active");
    return TotalLanes ? emitTotalLanes(B, V, *Pl, X, S, Fail, Fast)
                      : emitFailingLanes(B, V, *Cold, X, S, Fail, Fast);
  });
  B.CreateRet(R);
  return true;
}

} // namespace

Value *emitSharedSequence(IRBuilderBase &B, const PowCall &P, const Plan &Pl) {
  Module &M = *P.Call->getModule();
  std::string Key;
  raw_string_ostream OS(Key);
  OS << encodePlan(Pl) << ";callee=" << P.Call->getCalledFunction()->getName()
     << ";fmf=";
  cast<FPMathOperator>(P.Call)->getFastMathFlags().print(OS);
  OS << ";type=";
  P.Call->getType()->print(OS);
  const Function &Caller = *P.Call->getFunction();
  for (const char *Kind : CodeGenAttrs)
    OS << ";" << Kind << "=" << Caller.getFnAttribute(Kind).getValueAsString();
  OS.flush();
  // One helper per key; a collision of the hashed names gets a suffix.
  std::string Base = ("fastpow.seq." + P.Call->getCalledFunction()->getName() + "." +
                      utohexstr(xxh3_64bits(Key)))
                         .str();
  Function *H = nullptr;
  for (unsigned K = 0; !H; ++K) {
    std::string Name = K ? Base + "." + std::to_string(K) : Base;
    Function *F = M.getFunction(Name);
    if (!F)
      H = createHelper(P, Pl, Key, Name);
    else if (F->getFnAttribute(KeyAttr).getValueAsString() == Key)
      H = F;
  }
  CallInst *Call = B.CreateCall(H, {P.base(), P.exponent()});
  Call->addFnAttr(Attribute::get(M.getContext(), "vector-function-abi-variant",
                                 H->getFnAttribute(MappingAttr).getValueAsString()));
  return Call;
}

bool defineSharedVariants(Module &M, SmallVectorImpl<Function *> &Defined) {
  SmallVector<Function *, 16> Variants, Helpers;
  for (Function &F : M) {
    if (F.hasFnAttribute(VariantAttr))
      Variants.push_back(&F);
    if (F.hasFnAttribute(KeyAttr))
      Helpers.push_back(&F);
  }
  bool Changed = !Variants.empty() || !Helpers.empty();
  removeFromUsedLists(M, [](Constant *C) {
    auto *F = dyn_cast<Function>(C->stripPointerCasts());
    return F && F->hasFnAttribute(KeyAttr);
  });
  for (Function *V : Variants) {
    if (V->use_empty()) {
      V->eraseFromParent();
      continue;
    }
    Function *H = M.getFunction(V->getFnAttribute(VariantAttr).getValueAsString());
    if (H && defineVariant(*V, *H))
      Defined.push_back(V);
    else
      M.getContext().emitError("fastpow: cannot define '" + V->getName() +
                               "' from its helper; the module is left inconsistent");
    V->removeFnAttr(VariantAttr);
  }
  for (Function *H : Helpers) {
    if (H->use_empty()) {
      H->eraseFromParent();
      continue;
    }
    // The cold path calls the library: from here on (code generation) the
    // helpers are what they are.
    H->setMemoryEffects(MemoryEffects::unknown());
    H->removeFnAttr(KeyAttr);
    H->removeFnAttr(PlanAttr);
    H->removeFnAttr(MappingAttr);
  }
  // (The total form's out-of-line lanes call nothing: they stay
  // memory(none), so that a loop they are called from keeps its LICM.)
  for (Function &F : M)
    if (F.getName().starts_with("fastpow.seq.") && !F.getName().ends_with(".total") &&
        !F.isDeclaration())
      F.setMemoryEffects(MemoryEffects::unknown());
  return Changed;
}

bool inlineSharedVariants(ArrayRef<Function *> Defined, unsigned MaxSites,
                          SmallVectorImpl<Function *> &Callers) {
  SmallVector<CallInst *, 16> Sites;
  for (Function *V : Defined)
    for (CallInst *CI : callsTo(*V))
      if (!CI->getFunction()->hasOptSize())
        Sites.push_back(CI);
  if (Sites.empty() || Sites.size() > MaxSites)
    return false;
  SmallPtrSet<Function *, 8> Seen;
  for (CallInst *CI : Sites) {
    Function *Caller = CI->getFunction();
    InlineFunctionInfo IFI;
    if (InlineFunction(*CI, IFI).isSuccess() && Seen.insert(Caller).second)
      Callers.push_back(Caller);
  }
  eraseUnused(Defined);
  return !Callers.empty();
}

} // namespace fastpow
