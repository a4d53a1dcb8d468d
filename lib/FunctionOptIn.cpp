//===- lib/FunctionOptIn.cpp - Per-function opt-in from source -------------===//

#include "FunctionOptIn.h"

#include "llvm/IR/Constants.h"
#include "llvm/IR/Function.h"
#include "llvm/IR/GlobalVariable.h"
#include "llvm/IR/Module.h"

using namespace llvm;

namespace fastpow {

OptIn functionOptIn(const Function &F) {
  const GlobalVariable *Annotations =
      F.getParent()->getNamedGlobal("llvm.global.annotations");
  if (!Annotations || !Annotations->hasInitializer())
    return OptIn::Unspecified;
  auto *Entries = dyn_cast<ConstantArray>(Annotations->getInitializer());
  if (!Entries)
    return OptIn::Unspecified;
  OptIn Result = OptIn::Unspecified;
  // Each entry is { ptr annotated, ptr string, ptr file, i32 line, ptr args }.
  for (const Use &U : Entries->operands()) {
    auto *Entry = dyn_cast<ConstantStruct>(U.get());
    if (!Entry || Entry->getNumOperands() < 2 ||
        Entry->getOperand(0)->stripPointerCasts() != &F)
      continue;
    auto *Str = dyn_cast<GlobalVariable>(Entry->getOperand(1)->stripPointerCasts());
    auto *Data = Str && Str->hasInitializer()
                     ? dyn_cast<ConstantDataArray>(Str->getInitializer())
                     : nullptr;
    if (!Data || !Data->isCString())
      continue;
    StringRef Text = Data->getAsCString();
    if (Text == "no-fastpow")
      return OptIn::Off;
    if (Text == "fastpow")
      Result = OptIn::On;
  }
  return Result;
}

} // namespace fastpow
