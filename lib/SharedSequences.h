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
// their bits).
//
// A call a vector costs little at 16 lanes, but at 8 (AVX2) the variant
// reloads its constants on every call: 10 to 20% of the loop. So where a
// module has few vector call sites, finalize inlines the variants into
// their loops, which is the inline form's code with the sequence written
// once; where it has many, or the caller is optimized for size, they stay
// shared, which keeps compile time and code size those of a vector libm.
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
class CallBase;
class Function;
class IRBuilderBase;
class Module;
class Value;
} // namespace llvm

namespace fastpow {

/// A call, at \p B, of the module's helper for \p Pl (created on first use)
/// on \p P's operands.
llvm::Value *emitSharedSequence(llvm::IRBuilderBase &B, const PowCall &P, const Plan &Pl);

/// After the vectorizer: defines the vector variants that are called (into
/// \p Defined, for the caller to tidy), and deletes what is not. True if
/// anything changed.
bool defineSharedVariants(llvm::Module &M,
                          llvm::SmallVectorImpl<llvm::Function *> &Defined);

/// The most vector call sites of shared variants a module may have for
/// them to be inlined (-fast-specular-inline-sites).
constexpr unsigned DefaultMaxInlinedSites = 64;

/// Inlines every call of the vector variants \p Defined if the module has at
/// most \p MaxSites of them in functions not optimized for size; the callers
/// changed go to \p Callers. True if anything changed.
bool inlineSharedVariants(llvm::ArrayRef<llvm::Function *> Defined, unsigned MaxSites,
                          llvm::SmallVectorImpl<llvm::Function *> &Callers);

} // namespace fastpow

#endif // FASTPOW_SHAREDSEQUENCES_H
