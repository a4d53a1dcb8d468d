//===- lib/PowCall.cpp - Recognizing pow calls and their gates -------------===//

#include "PowCall.h"

#include "llvm/ADT/STLExtras.h"
#include "llvm/Analysis/TargetLibraryInfo.h"
#include "llvm/IR/Function.h"
#include "llvm/IR/IntrinsicInst.h"

using namespace llvm;

namespace fastpow {

static const char *const LibdevicePows[] = {"__nv_powf", "__nv_fast_powf", "__nv_pow"};

ArrayRef<const char *> libdevicePowNames() { return LibdevicePows; }

std::optional<PowCall> recognizePow(CallInst &CI) {
  Function *Callee = CI.getCalledFunction();
  if (!Callee || CI.arg_size() != 2)
    return std::nullopt;
  Intrinsic::ID ID = Callee->getIntrinsicID();
  if (ID == Intrinsic::pow || ID == Intrinsic::powi)
    return PowCall{&CI, true, Callee->getName()};
  StringRef Name = Callee->getName();
  if (Name == "pow" || Name == "powf" || Name == "powl")
    return PowCall{&CI, false, Name};
  struct GPUPow {
    const char *Name;
    bool BaseNonNegative;
  };
  // OpenCL C's, mangled; powr and native_powr are defined for x >= 0 only.
  static const GPUPow OpenCLPows[] = {
      {"_Z3powff", false},  {"_Z3powdd", false},          {"_Z4powrff", true},
      {"_Z4powrdd", true},  {"_Z11native_powrff", true}, {"_Z11native_powrdd", true}};
  Type *Ty = CI.getType();
  if (!Ty->isFloatingPointTy() || CI.getArgOperand(0)->getType() != Ty ||
      CI.getArgOperand(1)->getType() != Ty)
    return std::nullopt;
  auto GPULibrary = [&](bool BaseNonNegative) {
    PowCall P{&CI, false, Name};
    P.IsGPULibrary = true;
    P.BaseNonNegative = BaseNonNegative;
    return P;
  };
  if (is_contained(LibdevicePows, Name))
    return GPULibrary(false);
  for (const GPUPow &G : OpenCLPows)
    if (Name == G.Name)
      return GPULibrary(G.BaseNonNegative);
  return std::nullopt;
}

const char *whyNotMathPow(const PowCall &P, const TargetLibraryInfo &TLI) {
  const CallInst &CI = *P.Call;
  const Function &Caller = *CI.getFunction();
  if (Caller.hasOptNone())
    return "the function is optnone";
  if (Caller.hasFnAttribute(Attribute::StrictFP) || CI.isStrictFP())
    return "strictfp: the floating-point environment must be preserved";
  if (CI.isMustTailCall())
    return "the call is musttail";
  if (P.IsIntrinsic)
    return nullptr;
  if (CI.isNoBuiltin())
    return "the call is nobuiltin";
  // libdevice is linked into the module before optimization, so its pow is
  // defined here; the target's library info does not list these names.
  if (P.IsGPULibrary)
    return nullptr;
  const Function &Callee = *CI.getCalledFunction();
  if (!Callee.isDeclaration())
    return "it calls a pow defined in this module, not the library's";
  LibFunc Func;
  if (!TLI.getLibFunc(Callee, Func) || !TLI.has(Func))
    return "it is not the library pow here (-fno-builtin, or a prototype "
           "that does not match)";
  return nullptr;
}

} // namespace fastpow
