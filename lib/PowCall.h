//===- lib/PowCall.h - Recognizing pow calls and their gates -----*- C++ -*-===//
//
// Which calls are a pow at all, and whether this one may be treated as the
// math function pow (not a user's function, not under strictfp, ...).
// Mirrors how SimplifyLibCalls' optimizePow decides what it may touch.
//
//===----------------------------------------------------------------------===//

#ifndef FASTPOW_POWCALL_H
#define FASTPOW_POWCALL_H

#include "llvm/ADT/ArrayRef.h"
#include "llvm/ADT/StringRef.h"
#include "llvm/IR/Instructions.h"

#include <optional>

namespace llvm {
class TargetLibraryInfo;
} // namespace llvm

namespace fastpow {

struct PowCall {
  llvm::CallInst *Call;
  bool IsIntrinsic;      // llvm.pow.* or llvm.powi.* rather than a libcall.
  llvm::StringRef Name;  // "llvm.pow.f32", "powf", ...
  // A GPU library's pow: CUDA's libdevice (__nv_powf, linked into the module
  // before optimization) or OpenCL C's builtins (_Z3powff, ...).
  bool IsGPULibrary = false;
  bool BaseNonNegative = false; // OpenCL's powr: defined for x >= 0 only.
  bool hasIntegerExponent() const {
    return exponent()->getType()->isIntOrIntVectorTy();
  }
  llvm::Value *base() const { return Call->getArgOperand(0); }
  llvm::Value *exponent() const { return Call->getArgOperand(1); }
};

/// Any call that names pow: llvm.pow.*, llvm.powi.*, a direct call to pow,
/// powf or powl with two arguments, whatever its attributes, or a GPU
/// library's: libdevice's __nv_powf, __nv_fast_powf and __nv_pow, OpenCL's
/// pow, powr and native_powr (float and double, in their mangled names).
std::optional<PowCall> recognizePow(llvm::CallInst &CI);

/// libdevice's pow functions (__nv_powf, __nv_fast_powf, __nv_pow).
llvm::ArrayRef<const char *> libdevicePowNames();

/// Why \p P must keep its exact semantics regardless of what the user opted
/// into, or nullptr when it is the math function pow in a default FP
/// environment.
const char *whyNotMathPow(const PowCall &P, const llvm::TargetLibraryInfo &TLI);

} // namespace fastpow

#endif // FASTPOW_POWCALL_H
