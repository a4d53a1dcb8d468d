//===- lib/PowCall.cpp - Recognizing pow calls and their gates -------------===//

#include "PowCall.h"

#include "llvm/Analysis/TargetLibraryInfo.h"
#include "llvm/IR/Function.h"
#include "llvm/IR/IntrinsicInst.h"

using namespace llvm;

namespace fastpow {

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
