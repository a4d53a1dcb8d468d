//===- lib/LoopChoice.h - Sequences that pay only vectorized -----*- C++ -*-===//
//
// A scalar pow call in a loop is costed per vector lane, since the sequence
// is what lets the loop vectorize. Whether the loop does is known only after
// the vectorizer: -fno-vectorize, -Os, a float reduction without
// reassociation or a call elsewhere in the body keep it scalar, and there
// the scalar sequence is no faster than the call on every CPU. So the
// sequence's value goes through a choice: a call of a per-site wrapper
// whose body is the original call, with vector variants the vectorizer
// widens. fastpow-finalize then keeps the sequence where the site was
// widened (its vector calls, and the scalar remainder's, which must compute
// the same bits), and puts the original call back everywhere else, deleting
// the sequence and its guard.
//
//===----------------------------------------------------------------------===//

#ifndef FASTPOW_LOOPCHOICE_H
#define FASTPOW_LOOPCHOICE_H

#include "llvm/ADT/SmallPtrSet.h"
#include "llvm/ADT/StringRef.h"

namespace llvm {
class CallInst;
class Function;
class IRBuilderBase;
class Loop;
class Module;
class TargetTransformInfo;
class Value;
} // namespace llvm

namespace fastpow {

/// How many vectors loop \p L, whose call \p Call pays only vectorized,
/// asks the vectorizer to interleave (0: the vectorizer decides). On x86,
/// several sequences in flight fill what one leaves idle (Zen 5, against
/// one: AVX-512 4 vectors, a clamped base 1.14x and a gathered exponent
/// 1.63x, where 2 gave 1.08x and 1.49x; AVX2 2 vectors, 1.01x to 1.04x, a
/// gathered exponent 0.99x, and 4 lose), for a small loop body (a large
/// one loses to the registers the vectors take), where the user gave no
/// interleave or vectorize hint and the function is not optimized for
/// size. (The vectorizer's own model counts the variant as a call and
/// interleaves none; a loop that does not vectorize is not interleaved.)
unsigned interleaveCount(const llvm::Loop &L, const llvm::CallInst &Call,
                         const llvm::TargetTransformInfo &TTI);
/// Sets \p L's interleave count to \p Count.
void requestInterleave(llvm::Loop &L, unsigned Count);

/// Routes \p Fast, the emitted value that replaces \p Call, through a choice
/// call inserted at \p B's insertion point, and returns the choice. \p Why
/// is the missed remark's reason should the call be put back.
llvm::CallInst *wrapLoopChoice(llvm::IRBuilderBase &B, llvm::CallInst &Call, llvm::Value *Fast,
                               llvm::StringRef Why);

/// The remark the choice \p Choice gets should its site be widened (the
/// "replaced" text the pass wrote for it): each source call gets one final
/// remark, "replaced" or "left", once finalize knows which.
void setTakenRemark(llvm::CallInst &Choice, llvm::StringRef Text);

/// After the vectorizer: resolves every choice as above, adding to \p PutBack
/// the functions where a call went back, and emits each site's one remark.
/// True if anything changed.
bool resolveLoopChoices(llvm::Module &M, llvm::SmallPtrSetImpl<llvm::Function *> &PutBack);

} // namespace fastpow

#endif // FASTPOW_LOOPCHOICE_H
