//===- lib/Remarks.h - One remark per source call ----------------*- C++ -*-===//
//
// Inlining copies one source call (a helper's std::pow, say) into many
// places. Remarks are queued by location and text, so the copies that got
// the same decision give one remark, which counts them.
//
//===----------------------------------------------------------------------===//

#ifndef FASTPOW_REMARKS_H
#define FASTPOW_REMARKS_H

#include "llvm/ADT/StringMap.h"
#include "llvm/Analysis/OptimizationRemarkEmitter.h"
#include "llvm/IR/DiagnosticInfo.h"
#include "llvm/IR/Function.h"
#include "llvm/IR/Instructions.h"
#include "llvm/IR/LLVMContext.h"
#include "llvm/IR/PassManager.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace fastpow {

/// Where a remark about \p I goes: its own location, or where it was
/// inlined from, outward, until one lies outside the system's headers.
llvm::DiagnosticLocation userLocation(const llvm::Instruction *I);

class RemarkQueue {
public:
  /// \p Call tells apart calls without a location, which never merge.
  template <class RemarkT> void add(RemarkT R, const llvm::CallInst *Call) {
    const llvm::DiagnosticLocation &L = R.getLocation();
    std::string Key = "call " + std::to_string(reinterpret_cast<uintptr_t>(Call));
    if (L.isValid())
      Key = std::string(L.getRelativePath()) + ":" + std::to_string(L.getLine()) + ":" +
            std::to_string(L.getColumn());
    Key += "|" + R.getRemarkName().str() + "|" + R.getMsg();
    auto [It, New] = Index.try_emplace(Key, Remarks.size());
    if (New)
      Remarks.push_back({std::make_unique<RemarkT>(std::move(R)), 0});
    ++Remarks[It->second].Copies;
  }

  /// Emits every queued remark, in the order of first appearance.
  void emit() {
    for (Pending &P : Remarks) {
      if (P.Copies > 1)
        *P.Remark << " (" << llvm::ore::NV("Copies", P.Copies)
                  << " inlined copies of one source call)";
      P.Remark->getFunction().getContext().diagnose(*P.Remark);
    }
    Remarks.clear();
    Index.clear();
  }

private:
  struct Pending {
    std::unique_ptr<llvm::DiagnosticInfoOptimizationBase> Remark;
    unsigned Copies;
  };
  std::vector<Pending> Remarks;
  llvm::StringMap<size_t> Index;
};

/// Emits a shared queue once the function passes that fill it have run.
class FastpowEmitRemarksPass : public llvm::PassInfoMixin<FastpowEmitRemarksPass> {
public:
  explicit FastpowEmitRemarksPass(std::shared_ptr<RemarkQueue> Queue)
      : Queue(std::move(Queue)) {}
  llvm::PreservedAnalyses run(llvm::Module &, llvm::ModuleAnalysisManager &) {
    Queue->emit();
    return llvm::PreservedAnalyses::all();
  }
  static bool isRequired() { return true; }

private:
  std::shared_ptr<RemarkQueue> Queue;
};

} // namespace fastpow

#endif // FASTPOW_REMARKS_H
