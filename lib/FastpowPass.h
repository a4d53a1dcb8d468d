//===- lib/FastpowPass.h - The fastpow function pass -------------*- C++ -*-===//

#ifndef FASTPOW_FASTPOWPASS_H
#define FASTPOW_FASTPOWPASS_H

#include "Options.h"
#include "Planner.h"
#include "Remarks.h"

#include "llvm/IR/PassManager.h"

#include <memory>

namespace fastpow {

/// Replaces pow calls by the Fastpow sequence where the options and the
/// call site's facts allow it (see docs/DESIGN.md), and says so in remarks.
class FastpowPass : public llvm::PassInfoMixin<FastpowPass> {
public:
  /// With \p Shared, remarks go to that queue (emitted by
  /// FastpowEmitRemarksPass once every function has run) instead of being
  /// emitted function by function.
  explicit FastpowPass(FastpowOptions Opts = {},
                       std::shared_ptr<RemarkQueue> Shared = nullptr)
      : Opts(Opts), Shared(std::move(Shared)), Costs(std::make_shared<CostCache>()) {}
  llvm::PreservedAnalyses run(llvm::Function &F,
                              llvm::FunctionAnalysisManager &FAM);
  // Run on optnone functions too, so that leaving them alone is reported.
  static bool isRequired() { return true; }

private:
  FastpowOptions Opts;
  std::shared_ptr<RemarkQueue> Shared;
  std::shared_ptr<CostCache> Costs; // Shared by the pass manager's copies.
};

} // namespace fastpow

#endif // FASTPOW_FASTPOWPASS_H
