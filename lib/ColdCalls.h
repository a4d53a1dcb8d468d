//===- lib/ColdCalls.h - Guards' cold calls, kept vectorizable ---*- C++ -*-===//
//
// A guard keeps the original call on a cold path. In a loop that call would
// stop the loop vectorizer (or, speculated under fast-math, run for every
// element). So a cold call in a loop is marked, and before the vectorizer
// fastpow-widen-cold moves it into an internal wrapper whose masked vector
// variants are declared through the VFABI attribute: the vectorizer then
// widens the guard into the vector fast path plus one masked variant call,
// whose mask is the lanes that failed the guard. At the end of the pipeline
// fastpow-finalize expands each variant call into "if any lane failed, call
// the original for each failed lane" and inlines the wrappers back, so no
// wrapper or variant survives and each failed lane gets exactly libm's value.
// errno is then as under -fno-math-errno: libm may still set it, but the
// optimizer no longer assumes that it does.
//
//===----------------------------------------------------------------------===//

#ifndef FASTPOW_COLDCALLS_H
#define FASTPOW_COLDCALLS_H

#include "llvm/IR/PassManager.h"

namespace llvm {
class CallInst;
} // namespace llvm

namespace fastpow {

/// Marks a guard's cold call inside a loop for fastpow-widen-cold.
void markWidenable(llvm::CallInst &Cold);

/// Moves every marked cold call into a wrapper with masked vector variants.
class FastpowWidenColdPass : public llvm::PassInfoMixin<FastpowWidenColdPass> {
public:
  llvm::PreservedAnalyses run(llvm::Module &M, llvm::ModuleAnalysisManager &);
  static bool isRequired() { return true; }
};

/// Expands the vectorizer's variant calls and inlines the wrappers back (in
/// fastpow-finalize); true if the module had any.
bool expandColdCalls(llvm::Module &M);

} // namespace fastpow

#endif // FASTPOW_COLDCALLS_H
