//===- lib/Lowering.h - Carrying out a Plan ----------------------*- C++ -*-===//

#ifndef FASTPOW_LOWERING_H
#define FASTPOW_LOWERING_H

#include "Plan.h"
#include "PowCall.h"

#include "llvm/ADT/APFloat.h"
#include "llvm/Analysis/TargetTransformInfo.h"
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

/// Replaces \p P's call as \p Pl says (splitting its block for a guard) and
/// erases it, unless a guard keeps it on the cold path. A cold call \p InLoop
/// is marked for fastpow-widen-cold. Returns the loop choice the value goes
/// through (Plan::OnlyIfVectorized), or null.
llvm::CallInst *lowerPow(const PowCall &P, const Plan &Pl, bool InLoop);

/// The cold path of a guard keeps the original call, marked so that later
/// runs of the pass leave it be.
void markColdCall(llvm::CallInst &CI);
bool isColdCall(const llvm::CallInst &CI);

} // namespace fastpow

#endif // FASTPOW_LOWERING_H
