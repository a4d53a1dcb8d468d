//===- lib/Compat.h - The one place LLVM versions differ ---------*- C++ -*-===//
//
// Fastpow builds against LLVM 19 to 22. Every API difference between those
// releases is absorbed here, so the rest of the plugin reads as plain LLVM.
//
//===----------------------------------------------------------------------===//

#ifndef FASTPOW_COMPAT_H
#define FASTPOW_COMPAT_H

#include "llvm/Analysis/SimplifyQuery.h"
#include "llvm/Support/InstructionCost.h"
#include "llvm/Analysis/ValueTracking.h"
#include "llvm/Config/llvm-config.h"
#include "llvm/IR/IRBuilder.h"
#include "llvm/IR/Module.h"
#include "llvm/TargetParser/Triple.h"
#include "llvm/IR/IntrinsicInst.h"
#include "llvm/IR/DiagnosticInfo.h"
#include "llvm/IR/IntrinsicsAMDGPU.h"
#include "llvm/IR/IntrinsicsNVPTX.h"
#include "llvm/Passes/PassBuilder.h"
#include "llvm/Support/CommandLine.h"
#include "llvm/Support/raw_ostream.h"

#if LLVM_VERSION_MAJOR < 19 || LLVM_VERSION_MAJOR > 22
#error "Fastpow supports LLVM 19 to 22"
#endif

#if LLVM_VERSION_MAJOR >= 22
#include "llvm/Plugins/PassPlugin.h"
#else
#include "llvm/Passes/PassPlugin.h"
#endif

#if LLVM_VERSION_MAJOR >= 21
#include "llvm/Support/KnownFPClass.h"
#endif

#include <cmath>
#include <functional>

namespace fastpow {
namespace compat {

/// Parses the LLVM options in environment variable \p EnvVar, errors to
/// \p Errs; LLVM 22 added a file system parameter before it.
inline bool parseOptionsFrom(const char *EnvVar, const char *ProgramName,
                             llvm::raw_ostream &Errs) {
  const char *Argv[] = {ProgramName};
#if LLVM_VERSION_MAJOR >= 22
  return llvm::cl::ParseCommandLineOptions(1, Argv, "", &Errs, nullptr, EnvVar);
#else
  return llvm::cl::ParseCommandLineOptions(1, Argv, "", &Errs, EnvVar);
#endif
}

/// ValueTracking's FP class query; LLVM 21 moved Depth behind the query.
/// Before LLVM 22 it is asked without assumptions: LLVM 19 concludes from
/// llvm.assume(fabs(minnum(x, c)) >= 0) that the value is never positive
/// (found by the differential fuzzer); the range analysis reads assumes
/// itself.
inline llvm::KnownFPClass knownFPClass(const llvm::Value *V,
                                       const llvm::SimplifyQuery &SQ) {
#if LLVM_VERSION_MAJOR >= 22
  return llvm::computeKnownFPClass(V, llvm::fcAllFlags, SQ);
#else
  llvm::SimplifyQuery WithoutAssumes = SQ;
  WithoutAssumes.AC = nullptr;
#if LLVM_VERSION_MAJOR >= 21
  return llvm::computeKnownFPClass(V, llvm::fcAllFlags, WithoutAssumes);
#else
  return llvm::computeKnownFPClass(V, llvm::fcAllFlags, /*Depth=*/0, WithoutAssumes);
#endif
#endif
}

/// The IEEE-754-2019 maximumNumber/minimumNumber intrinsics (LLVM 20+)
/// have maxnum/minnum's NaN behaviour.
inline bool isMaxNumLike(llvm::Intrinsic::ID ID) {
#if LLVM_VERSION_MAJOR >= 20
  if (ID == llvm::Intrinsic::maximumnum)
    return true;
#endif
  return ID == llvm::Intrinsic::maxnum;
}

inline bool isMinNumLike(llvm::Intrinsic::ID ID) {
#if LLVM_VERSION_MAJOR >= 20
  if (ID == llvm::Intrinsic::minimumnum)
    return true;
#endif
  return ID == llvm::Intrinsic::minnum;
}

/// The module-level extension points fastpow uses gained an LTO-phase
/// argument in LLVM 20; the plugin's callbacks ignore it.
using ModuleCallback =
    std::function<void(llvm::ModulePassManager &, llvm::OptimizationLevel)>;

#if LLVM_VERSION_MAJOR >= 20
inline auto ignoringPhase(ModuleCallback Callback) {
  return [Callback](llvm::ModulePassManager &MPM, llvm::OptimizationLevel Level,
                    llvm::ThinOrFullLTOPhase) { Callback(MPM, Level); };
}
#else
inline ModuleCallback ignoringPhase(ModuleCallback Callback) { return Callback; }
#endif

inline void registerEarlySimplification(llvm::PassBuilder &PB, ModuleCallback Callback) {
  PB.registerPipelineEarlySimplificationEPCallback(ignoringPhase(Callback));
}

/// The optimizer's start, told whether this is an LTO pre-link compile
/// (the link's pipeline decides about vectorizing); LLVM 19 does not say
/// (false).
using PhaseCallback = std::function<void(llvm::ModulePassManager &, llvm::OptimizationLevel,
                                         bool LTOPreLink)>;
inline void registerOptimizerEarly(llvm::PassBuilder &PB, PhaseCallback Callback) {
#if LLVM_VERSION_MAJOR >= 20
  PB.registerOptimizerEarlyEPCallback([Callback](llvm::ModulePassManager &MPM,
                                                 llvm::OptimizationLevel Level,
                                                 llvm::ThinOrFullLTOPhase Phase) {
    Callback(MPM, Level,
             Phase == llvm::ThinOrFullLTOPhase::FullLTOPreLink ||
                 Phase == llvm::ThinOrFullLTOPhase::ThinLTOPreLink);
  });
#else
  PB.registerOptimizerEarlyEPCallback(
      [Callback](llvm::ModulePassManager &MPM, llvm::OptimizationLevel Level) {
        Callback(MPM, Level, false);
      });
#endif
}

inline void registerOptimizerLast(llvm::PassBuilder &PB, ModuleCallback Callback) {
  PB.registerOptimizerLastEPCallback(ignoringPhase(Callback));
}

/// An InstructionCost as a number (invalid: infinite); LLVM 22 dropped the
/// std::optional around it.
inline double costValue(const llvm::InstructionCost &C) {
  if (!C.isValid())
    return HUGE_VAL;
#if LLVM_VERSION_MAJOR >= 22
  return double(C.getValue());
#else
  return double(*C.getValue());
#endif
}

/// The GPUs' approximate base-2 log and exponential of a float. LLVM 22
/// made NVPTX's ex2.approx overloaded (llvm.nvvm.ex2.approx.f32).
inline llvm::Value *gpuLog2Approx(llvm::IRBuilderBase &B, bool NVPTX, llvm::Value *X) {
  if (NVPTX)
    return B.CreateIntrinsic(llvm::Intrinsic::nvvm_lg2_approx_f, {}, {X});
  return B.CreateIntrinsic(llvm::Intrinsic::amdgcn_log, {X->getType()}, {X});
}

inline llvm::Value *gpuExp2Approx(llvm::IRBuilderBase &B, bool NVPTX, llvm::Value *X) {
  if (!NVPTX)
    return B.CreateIntrinsic(llvm::Intrinsic::amdgcn_exp2, {X->getType()}, {X});
#if LLVM_VERSION_MAJOR >= 22
  return B.CreateIntrinsic(llvm::Intrinsic::nvvm_ex2_approx, {X->getType()}, {X});
#else
  return B.CreateIntrinsic(llvm::Intrinsic::nvvm_ex2_approx_f, {}, {X});
#endif
}

/// A one-line error with no source location. LLVM 20 added
/// DiagnosticInfoGeneric; before, the inline-asm kind prints the same line.
inline void diagnoseError(llvm::LLVMContext &Ctx, const llvm::Twine &Msg) {
#if LLVM_VERSION_MAJOR >= 20
  Ctx.diagnose(llvm::DiagnosticInfoGeneric(Msg));
#else
  Ctx.diagnose(llvm::DiagnosticInfoInlineAsm(Msg));
#endif
}

/// The module's target; LLVM 21 made Module::getTargetTriple a Triple.
inline llvm::Triple targetTriple(const llvm::Module &M) {
  return llvm::Triple(M.getTargetTriple());
}

/// Whether the VFABI demangler knows RISC-V's vector ISA ("_ZGVr"), and so
/// whether scalable variants can be declared for RVV (LLVM 22; the
/// demangler of LLVM 19 has SVE only and would reject the names).
constexpr bool HasRVVVectorABI = LLVM_VERSION_MAJOR >= 22;

/// The GPUs whose approximate units the hw rung uses.
inline bool isGPU(const llvm::Module &M) {
  llvm::Triple T = targetTriple(M);
  return T.isNVPTX() || T.isAMDGPU();
}

} // namespace compat
} // namespace fastpow

#endif // FASTPOW_COMPAT_H
