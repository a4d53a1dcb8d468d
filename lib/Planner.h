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
/// \p OptedIn: the function is annotated FASTPOW_ENABLE, so the user, not
/// the cost model, decides (unless a min-gain is given). \p ScalarLoop: in
/// a loop, why the vectorizer surely leaves it (LoopShape.h), or empty.
Decision planPow(const PowCall &P, const llvm::TargetLibraryInfo &TLI,
                 const llvm::TargetTransformInfo &TTI, const llvm::SimplifyQuery &SQ,
                 const FastpowOptions &Opts, bool InLoop, bool OptedIn,
                 llvm::StringRef ScalarLoop = "");

} // namespace fastpow

#endif // FASTPOW_PLANNER_H
