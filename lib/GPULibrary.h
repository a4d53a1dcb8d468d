//===- lib/GPULibrary.h - Keeping libdevice's pow a call ---------*- C++ -*-===//
//
// CUDA links libdevice into the module before optimization, and the inliner
// folds __nv_powf into its wrapper and the wrapper into the kernel, so no
// run of fastpow would see the call next to the kernel's clamp. On NVPTX
// and AMDGPU the library's pow definitions are held noinline from the start
// of the pipeline; the late run then sees the call in the kernel, and
// fastpow-finalize inlines whatever calls are left (the guards' cold ones).
//
//===----------------------------------------------------------------------===//

#ifndef FASTPOW_GPULIBRARY_H
#define FASTPOW_GPULIBRARY_H

#include "llvm/IR/PassManager.h"

namespace fastpow {

class FastpowHoldGPULibraryPass : public llvm::PassInfoMixin<FastpowHoldGPULibraryPass> {
public:
  llvm::PreservedAnalyses run(llvm::Module &M, llvm::ModuleAnalysisManager &);
  static bool isRequired() { return true; }
};

/// Inlines the calls left to held definitions and lets them go; true when
/// it changed the module.
bool releaseGPULibraryPows(llvm::Module &M);

} // namespace fastpow

#endif // FASTPOW_GPULIBRARY_H
