//===- lib/Planner.h - Deciding what to do with a pow call -------*- C++ -*-===//

#ifndef FASTPOW_PLANNER_H
#define FASTPOW_PLANNER_H

#include "Options.h"
#include "Plan.h"
#include "PowCall.h"

#include "llvm/Analysis/SimplifyQuery.h"
#include "llvm/Analysis/TargetTransformInfo.h"

namespace fastpow {

/// Every decision about one call, in the order SimplifyLibCalls would take
/// them: is it the math pow, is the type one we compute, what is the
/// exponent, what do the facts say of the base, and what the policy does
/// with what they leave open.
Decision planPow(const PowCall &P, const llvm::TargetLibraryInfo &TLI,
                 const llvm::TargetTransformInfo &TTI, const llvm::SimplifyQuery &SQ,
                 const FastpowOptions &Opts, bool InLoop);

/// What a library pow costs per element, in TargetTransformInfo's
/// reciprocal-throughput units (see docs/DESIGN.md for the calibration).
double libmPowCost(const llvm::Type *Elt);

/// Its latency in cycles, where its result is waited for (glibc's powf
/// measured 21 ns a call in a dependent chain at 2.6 GHz).
double libmPowLatency(const llvm::Type *Elt);

} // namespace fastpow

#endif // FASTPOW_PLANNER_H
