//===- lib/FastpowPass.h - The fastpow function pass -------------*- C++ -*-===//

#ifndef FASTPOW_FASTPOWPASS_H
#define FASTPOW_FASTPOWPASS_H

#include "Options.h"

#include "llvm/IR/PassManager.h"

namespace fastpow {

/// Replaces pow calls by the Fastpow sequence where the options and the
/// call site's facts allow it (see docs/DESIGN.md), and says so in remarks.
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
