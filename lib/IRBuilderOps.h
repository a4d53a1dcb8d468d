//===- lib/IRBuilderOps.h - IR backend for Datapath.h ------------*- C++ -*-===//
//
// Emits the Fastpow datapath as integer IR through an IRBuilder. Works on
// scalars and fixed-width vectors alike: constants are splatted to the lane
// type, so the same description yields a vector sequence for vector calls.
// IRBuilder's constant folder folds every step whose inputs are constants,
// which is how a constant exponent becomes a constant 8.16 value.
//
//===----------------------------------------------------------------------===//

#ifndef FASTPOW_IRBUILDEROPS_H
#define FASTPOW_IRBUILDEROPS_H

#include "Marks.h"

#include "llvm/IR/Constants.h"
#include "llvm/IR/DerivedTypes.h"
#include "llvm/IR/IRBuilder.h"

namespace fastpow {

class IRBuilderOps {
public:
  using Word = llvm::Value *;
  using Wide = llvm::Value *;
  using Bool = llvm::Value *;
  using Real = llvm::Value *;

  /// \p WordTy is i32 or <N x i32>; the wide type has the same shape.
  IRBuilderOps(llvm::IRBuilderBase &B, llvm::Type *WordTy)
      : B(B), WordTy(WordTy),
        WideTy(llvm::Type::getIntNTy(WordTy->getContext(), 64)) {
    if (auto *VT = llvm::dyn_cast<llvm::VectorType>(WordTy))
      WideTy = llvm::VectorType::get(WideTy, VT->getElementCount());
  }

  Word lit(uint32_t V) { return llvm::ConstantInt::get(WordTy, V); }
  Wide litWide(uint64_t V) { return llvm::ConstantInt::get(WideTy, V); }
  Word add(Word A, Word C) { return B.CreateAdd(A, C); }
  Word sub(Word A, Word C) { return B.CreateSub(A, C); }
  Word band(Word A, Word C) { return B.CreateAnd(A, C); }
  Word bor(Word A, Word C) { return B.CreateOr(A, C); }
  Word bxor(Word A, Word C) { return B.CreateXor(A, C); }
  Word ashr(Word A, unsigned N) { return B.CreateAShr(A, N); }
  Bool andB(Bool A, Bool C) { return B.CreateAnd(A, C); }
  Bool orB(Bool A, Bool C) { return B.CreateOr(A, C); }
  Bool xorB(Bool A, Bool C) { return B.CreateXor(A, C); }
  Bool notB(Bool A) { return B.CreateNot(A); }
  Word lshr(Word A, unsigned N) { return B.CreateLShr(A, N); }
  Word shl(Word A, unsigned N) { return B.CreateShl(A, N); }
  Word lshrVar(Word A, Word N) { return B.CreateLShr(A, N); }
  Word shlVar(Word A, Word N) { return B.CreateShl(A, N); }
  Word umin(Word A, Word C) {
    return B.CreateBinaryIntrinsic(llvm::Intrinsic::umin, A, C);
  }
  Word smax(Word A, Word C) {
    return B.CreateBinaryIntrinsic(llvm::Intrinsic::smax, A, C);
  }
  Word sabs(Word A) {
    // Never given INT_MIN, so the abs may say it is poison there.
    return B.CreateBinaryIntrinsic(llvm::Intrinsic::abs, A, B.getTrue());
  }
  Bool ult(Word A, Word C) { return B.CreateICmpULT(A, C); }
  Bool slt(Word A, Word C) { return B.CreateICmpSLT(A, C); }
  Bool eq(Word A, Word C) { return B.CreateICmpEQ(A, C); }
  Word select(Bool C, Word T, Word F) { return B.CreateSelect(C, T, F); }
  Wide mulWide(Word A, Word C) {
    // Two zero-extended 32-bit factors never wrap 64 bits.
    llvm::Value *WideA = B.CreateZExt(A, WideTy);
    llvm::Value *WideC = B.CreateZExt(C, WideTy);
    return B.CreateNUWMul(WideA, WideC);
  }
  Wide lshrWide(Wide A, unsigned N) { return B.CreateLShr(A, N); }
  Bool ultWide(Wide A, Wide C) { return B.CreateICmpULT(A, C); }
  Word trunc(Wide A) { return B.CreateTrunc(A, WordTy); }
  /// Names a landmark of the sequence and tags it for fastpow-finalize.
  llvm::Value *name(llvm::Value *V, const char *Name) {
    if (auto *I = llvm::dyn_cast<llvm::Instruction>(V)) {
      I->setName(Name);
      markEmitted(*I);
    }
    return V;
  }
  Word intToFloatBits(Word A) {
    // The operand is below 2^31, so the signed conversion (one instruction
    // on most targets) is exact where the datapath uses it.
    return B.CreateBitCast(B.CreateSIToFP(A, floatTy()), WordTy);
  }
  Real litReal(float V) { return llvm::ConstantFP::get(floatTy(), V); }
  Real toReal(Word A) { return B.CreateSIToFP(A, floatTy()); }
  Real bitsToReal(Word A) { return B.CreateBitCast(A, floatTy()); }
  Real fmul(Real A, Real C) { return B.CreateFMul(A, C); }
  Real fabs(Real A) { return B.CreateUnaryIntrinsic(llvm::Intrinsic::fabs, A); }
  Real minReal(Real A, float C) {
    // a < c ? a : c: one minss/minps on x86, c for a NaN a.
    Real Limit = litReal(C);
    return B.CreateSelect(B.CreateFCmpOLT(A, Limit), A, Limit);
  }
  Real maxReal(Real A, float C) {
    Real Limit = litReal(C);
    return B.CreateSelect(B.CreateFCmpOGT(A, Limit), A, Limit);
  }
  Word realToBits(Real A) { return B.CreateBitCast(A, WordTy); }
  Real fsubFrom(float C, Real A) { return B.CreateFSub(litReal(C), A); }
  Real fsub(Real A, Real C) { return B.CreateFSub(A, C); }
  Real faddConst(Real A, float C) { return B.CreateFAdd(A, litReal(C)); }
  Real fmaConst(Real A, Real X, float C) {
    return B.CreateIntrinsic(llvm::Intrinsic::fma, {A->getType()}, {A, X, litReal(C)});
  }
  Real fmulConst(Real A, float C) { return B.CreateFMul(A, litReal(C)); }
  Bool realAbsBelow(Real A, float C) {
    // Two ordered compares, as the reference spells it (false for NaN).
    llvm::Value *Below = B.CreateFCmpOLT(A, litReal(C));
    llvm::Value *Above = B.CreateFCmpOGT(A, litReal(-C));
    return B.CreateAnd(Below, Above);
  }
  Real selectReal(Bool C, Real T, Real F) { return B.CreateSelect(C, T, F); }
  Word truncToWord(Real A) { return B.CreateFPToSI(A, WordTy); }
  Word roundToWord(Real A) {
    return B.CreateFPToSI(B.CreateUnaryIntrinsic(llvm::Intrinsic::round, A), WordTy);
  }
  Bool realIsZero(Real A) {
    return B.CreateFCmpOEQ(A, llvm::ConstantFP::get(A->getType(), 0.0));
  }
  Bool bitsAreZero(Word A) { return realIsZero(bitsToReal(A)); }
  Word recipBits(Word A) {
    llvm::Value *One = llvm::ConstantFP::get(floatTy(), 1.0);
    return B.CreateBitCast(B.CreateFDiv(One, B.CreateBitCast(A, floatTy())),
                           WordTy);
  }

private:
  llvm::Type *floatTy() const {
    llvm::Type *FloatTy = llvm::Type::getFloatTy(WordTy->getContext());
    if (auto *VT = llvm::dyn_cast<llvm::VectorType>(WordTy))
      return llvm::VectorType::get(FloatTy, VT->getElementCount());
    return FloatTy;
  }

  llvm::IRBuilderBase &B;
  llvm::Type *WordTy;
  llvm::Type *WideTy;
};

} // namespace fastpow

#endif // FASTPOW_IRBUILDEROPS_H
