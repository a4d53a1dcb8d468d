//===- lib/VectorABI.cpp - The vector function ABIs' rules ----------------===//

#include "VectorABI.h"

#include "llvm/IR/DerivedTypes.h"
#include "llvm/TargetParser/Triple.h"

#include <algorithm>

using namespace llvm;

namespace fastpow {

const char *isaName(VFISAKind ISA) {
  switch (ISA) {
  case VFISAKind::SSE:
    return "SSE2";
  case VFISAKind::AVX:
    return "AVX";
  case VFISAKind::AVX2:
    return "AVX2";
  case VFISAKind::AVX512:
    return "AVX-512";
  case VFISAKind::AdvancedSIMD:
    return "Advanced SIMD";
  case VFISAKind::SVE:
    return "SVE";
  default:
    return "an unknown ISA";
  }
}

bool isaOfTarget(VFISAKind ISA, const Triple &T) {
  switch (ISA) {
  case VFISAKind::SSE:
  case VFISAKind::AVX:
  case VFISAKind::AVX2:
  case VFISAKind::AVX512:
    return T.isX86();
  case VFISAKind::AdvancedSIMD:
  case VFISAKind::SVE:
    return T.isAArch64();
  default:
    return false;
  }
}

const char *isaFeatures(VFISAKind ISA) {
  switch (ISA) {
  case VFISAKind::SSE:
    return "+sse2";
  case VFISAKind::AVX:
    return "+avx";
  case VFISAKind::AVX2:
    return "+avx2";
  case VFISAKind::AVX512:
    return "+avx512f,+evex512"; // LLVM 18 to 21 need EVEX512 for zmm registers.
  case VFISAKind::AdvancedSIMD:
    return "+neon";
  case VFISAKind::SVE:
    return "+sve";
  default:
    return "";
  }
}

Type *characteristicType(const VFInfo &Info, const FunctionType &ScalarFT) {
  if (!ScalarFT.getReturnType()->isVoidTy())
    return ScalarFT.getReturnType();
  for (const VFParameter &P : Info.Shape.Parameters)
    if (P.ParamKind == VFParamKind::Vector)
      return ScalarFT.getParamType(P.ParamPos);
  return Type::getInt32Ty(ScalarFT.getContext());
}

std::string abiMaskForm(const VFInfo &Info, const FunctionType &ScalarFT) {
  if (Info.ISA == VFISAKind::SVE)
    return "";
  if (Info.ISA == VFISAKind::AVX512)
    return "i" + std::to_string(std::max(32u, unsigned(Info.Shape.VF.getFixedValue())));
  return "v" + std::to_string(characteristicType(Info, ScalarFT)->getPrimitiveSizeInBits());
}

Type *abiMaskType(StringRef Form, ElementCount VF, LLVMContext &Ctx) {
  unsigned Bits = 0;
  Form.drop_front().getAsInteger(10, Bits);
  Type *Int = IntegerType::get(Ctx, Bits);
  return Form.front() == 'i' ? Int : VectorType::get(Int, VF);
}

} // namespace fastpow
