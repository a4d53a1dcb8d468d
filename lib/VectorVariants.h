//===- lib/VectorVariants.h - Vector variants the vectorizer widens to -*- C++ -*-===//
//
// The loop vectorizer widens a call to a function with declared vector
// variants (the "vector-function-abi-variant" attribute, VFABI names) into
// a call of the variant for its width. Fastpow declares such variants for
// its own internal functions: a guard's cold call (masked), a loop choice
// and a shared sequence (unmasked); fastpow-finalize replaces or defines
// each one the vectorizer used.
//
//===----------------------------------------------------------------------===//

#ifndef FASTPOW_VECTORVARIANTS_H
#define FASTPOW_VECTORVARIANTS_H

#include "llvm/ADT/ArrayRef.h"
#include "llvm/ADT/SmallVector.h"
#include "llvm/ADT/StringRef.h"

#include <string>

namespace llvm {
class CallInst;
class Function;
} // namespace llvm

namespace fastpow {

/// What code generation reads of a function (its target, unwind tables,
/// frame pointer, denormals): a function fastpow writes for a caller takes
/// the caller's, and a shared one is keyed by them.
extern const char *const CodeGenAttrs[8];
void copyCodeGenAttributes(const llvm::Function &From, llvm::Function &To);

/// Declares \p Scalar's variants for 2 to 32 lanes, named <Scalar>.M<VF>
/// (\p Masked: a <VF x i1> mask after the arguments) or .N<VF>, with
/// \p Scalar's memory, unwind and code generation attributes and the
/// attribute \p Tag naming \p Scalar. Returns their VFABI mappings, for
/// the calls' attribute.
std::string declareVectorVariants(llvm::Function &Scalar, bool Masked, llvm::StringRef Tag);

/// The direct calls of \p F.
llvm::SmallVector<llvm::CallInst *, 8> callsTo(llvm::Function &F);

/// Erases those of \p Fs that nothing uses any more (wrappers and variants
/// once finalize has replaced their calls).
void eraseUnused(llvm::ArrayRef<llvm::Function *> Fs);

} // namespace fastpow

#endif // FASTPOW_VECTORVARIANTS_H
