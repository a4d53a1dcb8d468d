//===- lib/Lowering.h - Carrying out a Plan ----------------------*- C++ -*-===//

#ifndef FASTPOW_LOWERING_H
#define FASTPOW_LOWERING_H

#include "Plan.h"
#include "PowCall.h"

#include "llvm/ADT/APFloat.h"
#include "llvm/Analysis/TargetTransformInfo.h"

namespace fastpow {

/// The register value of a constant exponent, exactly as the runtime
/// converts it (through single precision, then to fixed point).
uint32_t exponentToFixed(const llvm::APFloat &S, uint32_t FixedMax);

/// What lowerPow would emit for \p P (the guard's checks included) costs on
/// this target, measured on that very IR, built in a scratch block and
/// deleted again: the sum of reciprocal throughputs, and the longest chain
/// of dependent latencies.
struct LoweringCost {
  double Throughput = 0, Latency = 0;
  unsigned Instructions = 0;
};
LoweringCost loweringCost(const PowCall &P, const Plan &Pl,
                          const llvm::TargetTransformInfo &TTI);

/// Replaces \p P's call as \p Pl says (splitting its block for a guard) and
/// erases it, unless a guard keeps it on the cold path. A cold call \p InLoop
/// is marked for fastpow-widen-cold.
void lowerPow(const PowCall &P, const Plan &Pl, bool InLoop);

/// The cold path of a guard keeps the original call, marked so that later
/// runs of the pass leave it be.
void markColdCall(llvm::CallInst &CI);
bool isColdCall(const llvm::CallInst &CI);

} // namespace fastpow

#endif // FASTPOW_LOWERING_H
