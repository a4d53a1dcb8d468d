//===- lib/LoopShape.h - Loops the vectorizer will not widen ------*- C++ -*-===//
//
// A scalar call in a loop pays only once the loop vectorizes (LoopChoice.h),
// and only the vectorizer knows for sure. Some loops it surely leaves, and
// those are cheap to see before anything is emitted: an outer loop, or a
// body that calls a function with no vector form (the scene's intersection
// test, a recursive trace), or a float sum in C's order on a target that
// does not vectorize ordered reductions (x86). There the call is left at once, with that
// reason, and the code is the plain build's: no choice, no sequence, no
// guard to be put back later.
//
//===----------------------------------------------------------------------===//

#ifndef FASTPOW_LOOPSHAPE_H
#define FASTPOW_LOOPSHAPE_H

#include <string>

namespace llvm {
class CallInst;
class Loop;
class TargetLibraryInfo;
class TargetTransformInfo;
} // namespace llvm

namespace fastpow {

/// Why loop \p L, which holds \p Pow, stays scalar whatever the pass does,
/// or empty where the vectorizer may widen it (or the user's loop hints ask
/// it to, which this leaves to the vectorizer).
std::string whyLoopStaysScalar(llvm::Loop &L, const llvm::CallInst &Pow,
                               const llvm::TargetLibraryInfo &TLI,
                               const llvm::TargetTransformInfo &TTI);

} // namespace fastpow

#endif // FASTPOW_LOOPSHAPE_H
