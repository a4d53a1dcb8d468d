//===- lib/DeclaredVariants.h - Calling declared vector variants -*- C++ -*-===//
//
// The loop vectorizer (and the SLP vectorizer) widens a call into a call of
// a vector variant only where the call carries a
// "vector-function-abi-variant" mapping naming a function the module
// declares. Two kinds of variants exist that no LLVM pass maps:
//  - those of a function declared `#pragma omp declare simd`: clang writes
//    only their names, one "_ZGV..." attribute each, on the declaration;
//  - the runtime's (fastpow/VectorVariants.def: every float entry point a
//    loop calls, on x86-64 SSE2, AVX, AVX2 and AVX-512 and AArch64 Advanced
//    SIMD, masked and unmasked), which clang knows nothing of.
//
// fastpow-declared-variants, at the vectorizer's start, maps each call to
// the variants that its caller's target runs, the best ISA for each shape.
// A masked variant goes through a stand-in declared with LLVM's <VF x i1>
// mask: the ABIs pass the mask as a vector of the characteristic type's
// width (x86 'b', 'c', 'd'; Advanced SIMD) or as an integer of lane bits
// (x86 'e'), which a <VF x i1> argument does not lower to.
// fastpow-finalize (finishDeclaredVariants) then passes each stand-in's
// mask in the ABI's form, says for each call what the vectorizer made of
// it, and puts back the mappings and declarations it did not use.
//
//===----------------------------------------------------------------------===//

#ifndef FASTPOW_DECLAREDVARIANTS_H
#define FASTPOW_DECLAREDVARIANTS_H

#include "llvm/IR/PassManager.h"

namespace llvm {
class Function;
class Module;
} // namespace llvm

namespace fastpow {

class FastpowDeclaredVariantsPass
    : public llvm::PassInfoMixin<FastpowDeclaredVariantsPass> {
public:
  llvm::PreservedAnalyses run(llvm::Function &F, llvm::FunctionAnalysisManager &FAM);
};

/// Whether calls of \p Callee get vector variants here (the runtime's entry
/// points; a declaration with `declare simd`'s names), whatever the target.
bool hasDeclaredVariants(const llvm::Function &Callee);

/// After the vectorizers: the stand-ins' calls become calls of the ABI
/// variants, one remark per source call says which forms it was called in
/// (or why it stayed scalar), and what was added and not used is removed.
/// Returns whether \p M changed.
bool finishDeclaredVariants(llvm::Module &M, llvm::FunctionAnalysisManager &FAM);

} // namespace fastpow

#endif // FASTPOW_DECLAREDVARIANTS_H
