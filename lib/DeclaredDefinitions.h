//===- lib/DeclaredDefinitions.h - The variants declare simd promises -*- C++ -*-===//
//
// The vector variants `#pragma omp declare simd` promises of the functions
// a module defines, which clang does not make: fastpow-finalize defines
// them (weak, lane by lane), so that calls mapped to them in other modules
// (DeclaredVariants.h) link.
//
//===----------------------------------------------------------------------===//

#ifndef FASTPOW_DECLAREDDEFINITIONS_H
#define FASTPOW_DECLAREDDEFINITIONS_H

namespace llvm {
class Module;
} // namespace llvm

namespace fastpow {

/// Defines each "_ZGV..." variant of \p M's external definitions, for \p M's
/// architecture, that \p M does not define. Returns whether it defined any.
bool defineDeclaredVariants(llvm::Module &M);

} // namespace fastpow

#endif // FASTPOW_DECLAREDDEFINITIONS_H
