//===- lib/Finalize.h - fastpow's last pass in the pipeline ------*- C++ -*-===//
//
// At the optimizer's end, after the vectorizer and the last InstCombine:
//  - expands the guards' widened cold calls (ColdCalls.h);
//  - writes the shared sequences' vector variants, and inlines them where
//    the module has few (SharedSequences.h);
//  - keeps the emitted sequence branch-free in scalar loops. x86's
//    cmov-to-branch conversion turns the segment maxima and the underflow
//    select into branches, which mispredict on shading data (the segment of
//    each base is as good as random): the integer selects and min/max of a
//    loop that holds the sequence are marked !unpredictable, which both
//    keeps them cmov and is true of them.
//
//===----------------------------------------------------------------------===//

#ifndef FASTPOW_FINALIZE_H
#define FASTPOW_FINALIZE_H

#include "SharedSequences.h"

#include "llvm/IR/PassManager.h"

namespace llvm {
class Instruction;
} // namespace llvm

namespace fastpow {

class FastpowFinalizePass : public llvm::PassInfoMixin<FastpowFinalizePass> {
public:
  /// \p UnrollLevel: the pipeline's speed-up level (2 or 3; 0 in opt's
  /// own pipelines): a loop whose call was put back is unrolled as the
  /// pipeline would have unrolled it with the call (LoopChoice.h).
  /// \p MaxInlinedSites: shared vector variants are inlined into modules
  /// with at most this many calls of them (SharedSequences.h).
  /// \p DefineDeclaredVariants: the `declare simd` variants of the
  /// module's definitions are defined (DeclaredDefinitions.h).
  explicit FastpowFinalizePass(unsigned UnrollLevel = 0,
                               unsigned MaxInlinedSites = DefaultMaxInlinedSites,
                               bool DefineDeclaredVariants = true)
      : UnrollLevel(UnrollLevel), MaxInlinedSites(MaxInlinedSites),
        DefineDeclaredVariants(DefineDeclaredVariants) {}
  llvm::PreservedAnalyses run(llvm::Module &M, llvm::ModuleAnalysisManager &MAM);
  // Wrappers and variant declarations must never reach code generation.
  static bool isRequired() { return true; }

private:
  unsigned UnrollLevel;
  unsigned MaxInlinedSites;
  bool DefineDeclaredVariants;
};

} // namespace fastpow

#endif // FASTPOW_FINALIZE_H
