//===- lib/SharedSequences.h - One copy of each sequence per module -*- C++ -*-===//
//
// A file of many shading loops would get one inline copy of the sequence in
// every vector body and another in every scalar remainder, with the guard's
// lane loop beside each: several hundred bytes a call, and the vectorizer
// and the back end working through each copy. Where a loop's call pays only
// vectorized (Plan::OnlyIfVectorized), the pass instead calls a shared
// helper, one per plan per module, whose vector variants the vectorizer
// widens: the loop holds one call a vector, the remainder one scalar call.
// fastpow-finalize writes each variant the vectorizer used (the vector
// sequence, and for a guard, libm on the failing lanes only, one loop over
// their bits). The call's overhead hides behind the sequence's throughput.
//
//===----------------------------------------------------------------------===//

#ifndef FASTPOW_SHAREDSEQUENCES_H
#define FASTPOW_SHAREDSEQUENCES_H

#include "Plan.h"
#include "PowCall.h"

#include "llvm/ADT/SmallVector.h"

#include <optional>
#include <string>

namespace llvm {
class Function;
class IRBuilderBase;
class Module;
class Value;
} // namespace llvm

namespace fastpow {

/// The plan as text (a function attribute), and back.
std::string encodePlan(const Plan &Pl);
std::optional<Plan> decodePlan(llvm::StringRef Text);

/// A call, at \p B, of the module's helper for \p Pl (created on first use)
/// on \p P's operands.
llvm::Value *emitSharedSequence(llvm::IRBuilderBase &B, const PowCall &P, const Plan &Pl);

/// After the vectorizer: defines the vector variants that are called (into
/// \p Defined, for the caller to tidy), and deletes what is not. True if
/// anything changed.
bool defineSharedVariants(llvm::Module &M,
                          llvm::SmallVectorImpl<llvm::Function *> &Defined);

} // namespace fastpow

#endif // FASTPOW_SHAREDSEQUENCES_H
