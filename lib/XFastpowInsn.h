//===- lib/XFastpowInsn.h - Emitting the Fastpow instruction -----*- C++ -*-===//
//
// The xfastpow rung (docs/XFASTPOW.md): one custom-0 instruction on RISC-V.
// An out-of-tree extension has no intrinsic, so it is inline asm (`.insn`)
// that touches no memory and has no side effects: the optimizer may hoist,
// sink, merge or delete it like any arithmetic.
//
//===----------------------------------------------------------------------===//

#ifndef FASTPOW_XFASTPOWINSN_H
#define FASTPOW_XFASTPOWINSN_H

#include "llvm/IR/IRBuilder.h"

namespace fastpow {

/// `fastpow rd, rs1, rs2` on the base's bits \p Bits and the exponent
/// register \p Fixed (8.16, or 16.16 when \p Wide): the result's bits.
llvm::Value *emitXFastpow(llvm::IRBuilderBase &B, llvm::Value *Bits, llvm::Value *Fixed,
                          bool Wide);

/// Makes \p M reference the runtime's emulation of the instruction, which
/// links it in: a program without the runtime then fails to link, naming
/// EmulationSymbol, instead of stopping at the first instruction.
void referenceEmulation(llvm::Module &M);

/// Removes that reference where later passes deleted every instruction
/// (fastpow-finalize); true when it did.
bool dropUnusedEmulationReference(llvm::Module &M);

/// Whether \p I is an instruction emitXFastpow made.
bool isXFastpow(const llvm::Instruction &I);

/// The symbol every module with the instruction references.
constexpr const char *EmulationSymbol = "fastpow_xfastpow_emulation";

} // namespace fastpow

#endif // FASTPOW_XFASTPOWINSN_H
