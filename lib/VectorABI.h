//===- lib/VectorABI.h - The vector function ABIs' rules --------*- C++ -*-===//
//
// What the x86-64 and AArch64 vector function ABIs say of a variant named
// by VFABI (`_ZGV<isa><mask><lanes><params>_<name>`) beyond what LLVM's
// demangler gives: the ISA's name and the target features its body needs,
// the characteristic data type, and how a masked variant takes its mask.
// DeclaredVariants.cpp maps calls to such variants; DeclaredDefinitions.cpp
// defines those clang's `declare simd` promises and does not make.
//
//===----------------------------------------------------------------------===//

#ifndef FASTPOW_VECTORABI_H
#define FASTPOW_VECTORABI_H

#include "llvm/ADT/StringRef.h"
#include "llvm/IR/VFABIDemangler.h"

#include <string>

namespace llvm {
class FunctionType;
class LLVMContext;
class Triple;
class Type;
} // namespace llvm

namespace fastpow {

/// "SSE2", "AVX", "AVX2", "AVX-512", "Advanced SIMD", "SVE".
const char *isaName(llvm::VFISAKind ISA);

/// Whether \p ISA is an ISA of \p T's architecture.
bool isaOfTarget(llvm::VFISAKind ISA, const llvm::Triple &T);

/// The target features a body of \p ISA is compiled with ("+avx2").
const char *isaFeatures(llvm::VFISAKind ISA);

/// The characteristic data type (the ABIs' CDT): the return type, else the
/// first vector parameter's, else int.
llvm::Type *characteristicType(const llvm::VFInfo &Info, const llvm::FunctionType &ScalarFT);

/// How a masked variant of \p Info takes its mask: "i<bits>" (x86 'e': one
/// bit a lane in an integer register), "v<bits>" (lanes as wide as the
/// characteristic type, all ones or zero: x86 'b', 'c', 'd', Advanced SIMD),
/// or "" where LLVM's <VF x i1> is the ABI's (SVE's predicate).
std::string abiMaskForm(const llvm::VFInfo &Info, const llvm::FunctionType &ScalarFT);

/// The type of a mask of form \p Form (abiMaskForm, not "") for \p VF lanes.
llvm::Type *abiMaskType(llvm::StringRef Form, llvm::ElementCount VF, llvm::LLVMContext &Ctx);

} // namespace fastpow

#endif // FASTPOW_VECTORABI_H
