//===- lib/VectorVariants.h - Vector variants the vectorizer widens to -*- C++ -*-===//
//
// The loop vectorizer widens a call to a function with declared vector
// variants (the "vector-function-abi-variant" attribute, VFABI names) into
// a call of the variant for its width. Fastpow declares such variants for
// its own internal functions: a guard's cold call (masked), a loop choice
// and a shared sequence (unmasked); fastpow-finalize replaces or defines
// each one the vectorizer used.
//
// Where the target has scalable vectors (AArch64 SVE, RISC-V V), each also
// gets one scalable variant, always masked: a loop the vectorizer predicates
// (SVE's tail folding, RVV's vector length) passes its active lanes, and no
// inactive lane reaches the library. Without one, the vectorizer finds no
// valid cost for the call at any scalable width and falls back to NEON's
// 4 lanes, or on RVV leaves the loop scalar.
//
//===----------------------------------------------------------------------===//

#ifndef FASTPOW_VECTORVARIANTS_H
#define FASTPOW_VECTORVARIANTS_H

#include "llvm/ADT/ArrayRef.h"
#include "llvm/ADT/STLFunctionalExtras.h"
#include "llvm/ADT/SmallVector.h"
#include "llvm/ADT/StringRef.h"

#include <string>

namespace llvm {
class BasicBlock;
class CallInst;
class Function;
class IRBuilderBase;
class Value;
} // namespace llvm

namespace fastpow {

/// What code generation reads of a function (its target, unwind tables,
/// frame pointer, denormals): a function fastpow writes for a caller takes
/// the caller's, and a shared one is keyed by them.
extern const char *const CodeGenAttrs[8];
void copyCodeGenAttributes(const llvm::Function &From, llvm::Function &To);

/// The scalable vector ISA whose VFABI names the vectorizer reads, for code
/// compiled as \p F is ("target-features"): SVE, RVV (V, or Zve64d), or none.
enum class ScalableISA { None, SVE, RVV };
ScalableISA scalableISAOf(const llvm::Function &F);

/// Declares \p Scalar's variants for 2 to 32 lanes, named <Scalar>.M<VF>
/// (\p Masked: a <VF x i1> mask after the arguments) or .N<VF>, and where
/// \p Caller's target has scalable vectors one masked <Scalar>.Mx of the
/// ISA's width for the widest element (vscale x 4 floats, vscale x 2
/// doubles), with \p Scalar's memory, unwind and code generation
/// attributes and the attribute \p Tag naming \p Scalar. Returns their
/// VFABI mappings, for the calls' attribute.
std::string declareVectorVariants(llvm::Function &Scalar, const llvm::Function &Caller,
                                  bool Masked, llvm::StringRef Tag);

/// Fills \p Lanes, an empty block entered from \p Head only, with a loop
/// over the lanes of \p Mask (fixed or scalable) that, for each set lane,
/// inserts \p LaneCall's value for that lane index into \p Into, and
/// leaves for \p Done. Returns the result and the block it leaves from.
struct LaneLoop {
  llvm::Value *Result;
  llvm::BasicBlock *Exit;
};
LaneLoop emitLaneLoop(llvm::BasicBlock *Head, llvm::BasicBlock *Lanes, llvm::BasicBlock *Done,
                      llvm::Value *Mask, llvm::Value *Into,
                      llvm::function_ref<llvm::Value *(llvm::IRBuilderBase &, llvm::Value *)> LaneCall);

/// \p Fast, or where any lane of \p Mask is set, what \p Slow builds (an
/// out-of-line call) in a block of its own behind a branch weighted as a
/// guard's cold path (1 : 2^20); the phi of the two. \p B is left after
/// the phi.
llvm::Value *emitRarely(llvm::IRBuilderBase &B, llvm::Value *Mask, llvm::Value *Fast,
                        llvm::function_ref<llvm::Value *(llvm::IRBuilderBase &)> Slow);

/// \p Fast, with the lanes of \p Fail (a mask, fixed or scalable) through
/// \p Cold (a scalar call of x and s, taken as a template) on those lanes of
/// \p X and \p S: a rarely taken branch to a cold, noinline function
/// <V>.lanes(x, s, mask, fast) that \p V's calls share the form of. Out of
/// line, so that a loop keeps its constants in registers and spills around
/// this one call only, not around each library call.
llvm::Value *emitFailingLanes(llvm::IRBuilderBase &B, llvm::Function &V, llvm::CallInst &Cold,
                              llvm::Value *X, llvm::Value *S, llvm::Value *Fail,
                              llvm::Value *Fast);

/// The direct calls of \p F.
llvm::SmallVector<llvm::CallInst *, 8> callsTo(llvm::Function &F);

/// Erases those of \p Fs that nothing uses any more (wrappers and variants
/// once finalize has replaced their calls).
void eraseUnused(llvm::ArrayRef<llvm::Function *> Fs);

} // namespace fastpow

#endif // FASTPOW_VECTORVARIANTS_H
