//===- lib/Lowering.h - Carrying out a Plan ----------------------*- C++ -*-===//

#ifndef FASTPOW_LOWERING_H
#define FASTPOW_LOWERING_H

#include "Plan.h"
#include "PowCall.h"

#include "llvm/ADT/APFloat.h"
#include "llvm/Analysis/TargetTransformInfo.h"
#include "llvm/ADT/SmallVector.h"
#include "llvm/Analysis/InstSimplifyFolder.h"
#include "llvm/IR/IRBuilder.h"

namespace fastpow {

/// The register value of a constant exponent, exactly as the runtime
/// converts it (through single precision, then to fixed point).
uint32_t exponentToFixed(const llvm::APFloat &S, uint32_t FixedMax);

/// What lowerPow would emit for \p P (the guard's checks included) costs on
/// this target, measured on that very IR, built in a scratch block and
/// deleted again: the sum of reciprocal throughputs, and the longest chain
/// of dependent latencies. With \p VF > 1, what the vectorizer makes of a
/// scalar call: the sequence on VF lanes, and for a guard the lane checks,
/// their test and the select of the failing lanes.
struct LoweringCost {
  double Throughput = 0, Latency = 0;
  unsigned Instructions = 0;
};
LoweringCost loweringCost(const PowCall &P, const Plan &Pl,
                          const llvm::TargetTransformInfo &TTI, unsigned VF = 1);

/// The fast path's value for \p P's operands (no guard), at \p B.
llvm::Value *emitFastPath(llvm::IRBuilderBase &B, const PowCall &P, const Plan &Pl);

/// The guard's checks, not reduced: per lane (a vector of i1, or null) and
/// for the whole call (a powi exponent beside a vector base, or null).
struct LaneChecks {
  llvm::Value *Lanes = nullptr, *Scalar = nullptr;
};
LaneChecks emitLaneChecks(llvm::IRBuilderBase &B, const PowCall &P, const Plan &Pl);

/// The code of one call site, emitted where the call is: every instruction
/// takes the call's location and folds through InstSimplify, and those left
/// unused are deleted when the emitter goes. It knows nothing of where the
/// site's code is placed (inline, a shared helper, a loop choice):
/// Placement.h decides and asks it for the pieces.
class SiteEmitter {
public:
  SiteEmitter(const PowCall &P, const Plan &Pl);
  ~SiteEmitter();
  SiteEmitter(const SiteEmitter &) = delete;
  SiteEmitter &operator=(const SiteEmitter &) = delete;

  /// At the call; placement's own calls (a helper, a choice) go here too.
  llvm::IRBuilderBase &builder() { return B; }
  /// The fast path (no guard) at the builder.
  llvm::Value *fastPath();
  /// \p V takes the call's uses (and name, if emitted here); the call goes.
  void replaceCall(llvm::Value *V);
  /// Splits the call's block for the guard: the fast path in fastpow.fast,
  /// the call itself moved to fastpow.libcall (marked cold), and their phi
  /// in fastpow.join, which takes the call's uses. Returns the phi.
  llvm::PHINode *guard();

private:
  const PowCall &P;
  const Plan &Pl;
  llvm::SmallVector<llvm::Instruction *, 64> Emitted;
  llvm::IRBuilder<llvm::InstSimplifyFolder, llvm::IRBuilderCallbackInserter> B;
};

/// \p Pl's code in place of \p P's call, its guard included.
void emitInPlace(const PowCall &P, const Plan &Pl);

} // namespace fastpow

#endif // FASTPOW_LOWERING_H
