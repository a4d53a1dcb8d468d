//===- lib/Planner.h - Deciding what to do with a pow call -------*- C++ -*-===//

#ifndef FASTPOW_PLANNER_H
#define FASTPOW_PLANNER_H

#include "Lowering.h"
#include "Options.h"
#include "Plan.h"
#include "PowCall.h"

#include "llvm/ADT/STLFunctionalExtras.h"
#include "llvm/ADT/StringMap.h"
#include "llvm/Analysis/SimplifyQuery.h"
#include "llvm/Analysis/TargetTransformInfo.h"

namespace fastpow {

/// What a plan's code costs on a target, per plan, call type, vector width
/// and CPU: a file's calls mostly share a few plans, and each cost is
/// otherwise built as scratch IR and summed (Lowering.h's loweringCost).
/// One per pass instance, across the functions of a module.
class CostCache {
public:
  LoweringCost get(const PowCall &P, const Plan &Pl, const llvm::TargetTransformInfo &TTI,
                   unsigned VF);

private:
  llvm::StringMap<LoweringCost> Rows;
};

/// Every decision about one call, in the order SimplifyLibCalls would take
/// them: is it the math pow, is the type one we compute, what is the
/// exponent, what do the facts say of the base, and what the policy does
/// with what they leave open.
/// \p OptedIn: the function is annotated FASTPOW_ENABLE, so the user, not
/// the cost model, decides (unless a min-gain is given). \p ScalarLoop: in
/// a loop, why the vectorizer surely leaves it (LoopShape.h; asked only where
/// the answer decides, "" where it may widen it). \p Costs, where given,
/// answers costs already built.
Decision planPow(const PowCall &P, const llvm::TargetLibraryInfo &TLI,
                 const llvm::TargetTransformInfo &TTI, const llvm::SimplifyQuery &SQ,
                 const FastpowOptions &Opts, bool InLoop, bool OptedIn,
                 llvm::function_ref<std::string()> ScalarLoop = {},
                 CostCache *Costs = nullptr);

} // namespace fastpow

#endif // FASTPOW_PLANNER_H
