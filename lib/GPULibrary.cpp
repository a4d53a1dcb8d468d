//===- lib/GPULibrary.cpp - Keeping libdevice's pow a call -----------------===//

#include "GPULibrary.h"
#include "Compat.h"
#include "PowCall.h"

#include "llvm/ADT/STLExtras.h"
#include "llvm/IR/Instructions.h"
#include "llvm/IR/Module.h"
#include "llvm/Transforms/Utils/Cloning.h"

using namespace llvm;

namespace fastpow {

static constexpr const char *HeldAttr = "fastpow-held";

PreservedAnalyses FastpowHoldGPULibraryPass::run(Module &M, ModuleAnalysisManager &) {
  if (!compat::isGPU(M))
    return PreservedAnalyses::all();
  bool Changed = false;
  for (const char *Name : libdevicePowNames()) {
    Function *F = M.getFunction(Name);
    if (!F || F->isDeclaration() || F->hasFnAttribute(Attribute::NoInline))
      continue;
    // Neither inlined, nor (being internal) specialized by IPSCCP or cut
    // down by dead-argument elimination: the call keeps its two operands.
    F->removeFnAttr(Attribute::AlwaysInline);
    F->addFnAttr(Attribute::NoInline);
    F->addFnAttr(HeldAttr, F->hasLocalLinkage() ? "internal" : "");
    if (F->hasLocalLinkage())
      F->setLinkage(GlobalValue::ExternalLinkage);
    Changed = true;
  }
  return Changed ? PreservedAnalyses::none() : PreservedAnalyses::all();
}

bool releaseGPULibraryPows(Module &M) {
  bool Changed = false;
  for (Function &F : make_early_inc_range(M)) {
    if (!F.hasFnAttribute(HeldAttr))
      continue;
    if (F.getFnAttribute(HeldAttr).getValueAsString() == "internal")
      F.setLinkage(GlobalValue::InternalLinkage);
    F.removeFnAttr(HeldAttr);
    F.removeFnAttr(Attribute::NoInline);
    SmallVector<CallBase *, 4> Calls;
    for (User *U : F.users())
      if (auto *CB = dyn_cast<CallBase>(U); CB && CB->getCalledFunction() == &F)
        Calls.push_back(CB);
    for (CallBase *CB : Calls) {
      InlineFunctionInfo IFI;
      InlineFunction(*CB, IFI);
    }
    if (F.use_empty() && F.hasLocalLinkage())
      F.eraseFromParent();
    Changed = true;
  }
  return Changed;
}

} // namespace fastpow
