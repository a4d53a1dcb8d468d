//===- lib/Placement.h - Where a call's code goes -----------------*- C++ -*-===//
//
// The one layer that decides where a planned call's code goes, and asks the
// emitter (Lowering.h) for it: inline at the call, or a call of the
// module's shared helper for the plan (SharedSequences.h); through a loop
// choice where it pays only vectorized (LoopChoice.h); with the guard's cold
// call marked for widening in a loop (ColdCalls.h). The emitter below knows
// nothing of loops, helpers or cold calls.
//
//===----------------------------------------------------------------------===//

#ifndef FASTPOW_PLACEMENT_H
#define FASTPOW_PLACEMENT_H

#include "Plan.h"
#include "PowCall.h"

namespace llvm {
class CallInst;
} // namespace llvm

namespace fastpow {

/// Replaces \p P's call as \p Pl says, unless a guard keeps it on the cold
/// path. Returns the loop choice the value goes through
/// (Plan::OnlyIfVectorized), or null.
llvm::CallInst *placePow(const PowCall &P, const Plan &Pl, bool InLoop);

} // namespace fastpow

#endif // FASTPOW_PLACEMENT_H
