//===- lib/FastpowPass.h - The fastpow function pass -------------*- C++ -*-===//

#ifndef FASTPOW_FASTPOWPASS_H
#define FASTPOW_FASTPOWPASS_H

#include "llvm/IR/PassManager.h"

namespace fastpow {

struct FastpowOptions {
  /// Emit missed remarks. Off for the early run in clang's pipeline, where
  /// the late run reports what is still left.
  bool ReportMissed = true;
};

/// Replaces pow calls whose base is proven to lie in [0, 1] and whose
/// exponent fits 8.16 fixed point by the Fastpow integer sequence.
class FastpowPass : public llvm::PassInfoMixin<FastpowPass> {
public:
  explicit FastpowPass(FastpowOptions Opts = {}) : Opts(Opts) {}
  llvm::PreservedAnalyses run(llvm::Function &F,
                              llvm::FunctionAnalysisManager &FAM);
  // Run on optnone functions too, so that leaving them alone is reported.
  static bool isRequired() { return true; }

private:
  FastpowOptions Opts;
};

} // namespace fastpow

#endif // FASTPOW_FASTPOWPASS_H
