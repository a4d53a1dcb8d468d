//===- lib/Lowering.cpp - Emitting the Fastpow sequence --------------------===//

#include "Lowering.h"
#include "IRBuilderOps.h"

#include "fastpow/ScalarOps.h"

using namespace llvm;

namespace fastpow {

uint32_t exponentToFixed(const APFloat &S) {
  APFloat Single = S;
  bool LosesInfo;
  Single.convert(APFloat::IEEEsingle(), APFloat::rmNearestTiesToEven,
                 &LosesInfo);
  ScalarOps O;
  return exponentToFixed(
      O, static_cast<uint32_t>(Single.bitcastToAPInt().getZExtValue()));
}

Value *emitFastpow(IRBuilderBase &B, Value *Base, Value *S16,
                   const SiteFacts &Facts) {
  Type *WordTy = B.getInt32Ty();
  if (auto *VT = dyn_cast<VectorType>(Base->getType()))
    WordTy = VectorType::get(WordTy, VT->getElementCount());
  IRBuilderOps O(B, WordTy);
  Value *Bits = B.CreateBitCast(Base, WordTy, "fastpow.x");
  Value *Result = fastpowBits(O, Bits, S16, Facts);
  return B.CreateBitCast(Result, Base->getType(), "fastpow");
}

} // namespace fastpow
