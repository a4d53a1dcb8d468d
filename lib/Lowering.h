//===- lib/Lowering.h - Emitting the Fastpow sequence ------------*- C++ -*-===//

#ifndef FASTPOW_LOWERING_H
#define FASTPOW_LOWERING_H

#include "fastpow/Datapath.h"

#include "llvm/ADT/APFloat.h"
#include "llvm/IR/IRBuilder.h"

namespace fastpow {

/// The 8.16 value of a constant exponent, exactly as the runtime converts it.
uint32_t exponentToFixed(const llvm::APFloat &S);

/// Emits base^(S16 / 2^16) for a float (or <N x float>) \p Base as integer
/// IR at \p B's insertion point. \p S16 is an i32 of Base's shape.
llvm::Value *emitFastpow(llvm::IRBuilderBase &B, llvm::Value *Base,
                         llvm::Value *S16, const SiteFacts &Facts);

} // namespace fastpow

#endif // FASTPOW_LOWERING_H
