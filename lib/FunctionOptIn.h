//===- lib/FunctionOptIn.h - Per-function opt-in from source -----*- C++ -*-===//
//
// C and C++ users opt a function in or out with
//   __attribute__((annotate("fastpow")))     (FASTPOW_ENABLE in fastpow.h)
//   __attribute__((annotate("no-fastpow")))  (FASTPOW_DISABLE)
// which clang records in @llvm.global.annotations.
//
//===----------------------------------------------------------------------===//

#ifndef FASTPOW_FUNCTIONOPTIN_H
#define FASTPOW_FUNCTIONOPTIN_H

namespace llvm {
class Function;
} // namespace llvm

namespace fastpow {

enum class OptIn { Unspecified, On, Off };

/// The function's own annotation; "no-fastpow" wins over "fastpow".
OptIn functionOptIn(const llvm::Function &F);

} // namespace fastpow

#endif // FASTPOW_FUNCTIONOPTIN_H
