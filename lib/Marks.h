//===- lib/Marks.h - What the pass leaves on the IR for later -----*- C++ -*-===//
//
// The metadata one pass of fastpow leaves for another, in one place below
// them all: a guard's cold call (the original call, never transformed
// again), and the emitted sequence's landmarks (read by fastpow-finalize).
//
//===----------------------------------------------------------------------===//

#ifndef FASTPOW_MARKS_H
#define FASTPOW_MARKS_H

namespace llvm {
class CallInst;
class Instruction;
} // namespace llvm

namespace fastpow {

/// The cold path of a guard keeps the original call, marked so that later
/// runs of the pass leave it be.
void markColdCall(llvm::CallInst &CI);
bool isColdCall(const llvm::CallInst &CI);

/// Tags an instruction of the emitted sequence, for fastpow-finalize; the
/// tag is read and cleared there.
void markEmitted(llvm::Instruction &I);
bool takeEmittedMark(llvm::Instruction &I);

} // namespace fastpow

#endif // FASTPOW_MARKS_H
