//===- lib/Marks.cpp - What the pass leaves on the IR for later ------------===//

#include "Marks.h"

#include "llvm/IR/Instructions.h"
#include "llvm/IR/Metadata.h"

using namespace llvm;

namespace fastpow {

static constexpr const char *ColdCallKind = "fastpow.cold";
static constexpr const char *EmittedKind = "fastpow.emitted";

void markColdCall(CallInst &CI) {
  CI.setMetadata(ColdCallKind, MDNode::get(CI.getContext(), {}));
}

bool isColdCall(const CallInst &CI) { return CI.getMetadata(ColdCallKind); }

void markEmitted(Instruction &I) {
  I.setMetadata(EmittedKind, MDNode::get(I.getContext(), {}));
}

bool takeEmittedMark(Instruction &I) {
  if (!I.getMetadata(EmittedKind))
    return false;
  I.setMetadata(EmittedKind, nullptr);
  return true;
}

} // namespace fastpow
