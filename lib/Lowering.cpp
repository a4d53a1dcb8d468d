//===- lib/Lowering.cpp - Carrying out a Plan ------------------------------===//
//
// Every numeric step comes from fastpow/Datapath.h or fastpow/Chain.h through
// IRBuilderOps; this file only adapts types and builds the guard's CFG.
//
//===----------------------------------------------------------------------===//

#include "Lowering.h"
#include "Marks.h"
#include "XFastpowInsn.h"
#include "Compat.h"
#include "IRBuilderOps.h"

#include "fastpow/Chain.h"
#include "fastpow/ScalarOps.h"
#include "fastpow/XFastpow.h"

#include "llvm/ADT/DenseMap.h"
#include "llvm/Analysis/InstSimplifyFolder.h"
#include "llvm/IR/IRBuilder.h"
#include "llvm/IR/Instructions.h"
#include "llvm/IR/MDBuilder.h"
#include "llvm/IR/Operator.h"
#include "llvm/Transforms/Utils/BasicBlockUtils.h"
#include "llvm/Transforms/Utils/Local.h"

#include <cmath>

using namespace llvm;

namespace fastpow {

uint32_t exponentToFixed(const APFloat &S, uint32_t FixedMax) {
  APFloat Single = S;
  bool LosesInfo;
  Single.convert(APFloat::IEEEsingle(), APFloat::rmNearestTiesToEven,
                 &LosesInfo);
  ScalarOps O;
  return exponentToFixed(
      O, static_cast<uint32_t>(Single.bitcastToAPInt().getZExtValue()), FixedMax);
}

namespace {

/// \p Scalar with the shape of \p Like (a scalar or a fixed vector).
Type *withShapeOf(Type *Scalar, Type *Like) {
  if (auto *VT = dyn_cast<VectorType>(Like))
    return VectorType::get(Scalar, VT->getElementCount());
  return Scalar;
}

/// The high and low 32-bit words of a double (or of each lane).
std::pair<Value *, Value *> splitDouble(IRBuilderBase &B, Value *D, Type *WordTy,
                                        const Twine &Name) {
  Value *Bits = B.CreateBitCast(D, withShapeOf(B.getInt64Ty(), D->getType()), Name);
  Value *Hi = B.CreateTrunc(B.CreateLShr(Bits, 32), WordTy, Name + ".hi");
  Value *Lo = B.CreateTrunc(Bits, WordTy, Name + ".lo");
  return {Hi, Lo};
}

/// The exponent's register value at run time: 8.16 from a float or double
/// s (converted through float, like the runtime), or n << 16 for powi.
Value *runtimeFixed(IRBuilderBase &B, IRBuilderOps &O, Value *S, Type *WordTy) {
  if (S->getType()->isIntOrIntVectorTy()) {
    // powi's exponent is a scalar even for a vector base.
    Type *Lane = WordTy->getScalarType();
    Value *N = B.CreateZExtOrTrunc(S, withShapeOf(Lane, S->getType()));
    if (auto *VT = dyn_cast<VectorType>(WordTy); VT && !N->getType()->isVectorTy())
      N = B.CreateVectorSplat(VT->getElementCount(), N);
    return B.CreateShl(N, 16, "fastpow.s16");
  }
  Type *FloatTy = withShapeOf(B.getFloatTy(), S->getType());
  if (S->getType()->getScalarType()->isFloatTy()) {
    Value *Bits = B.CreateBitCast(S, WordTy);
    return O.name(exponentToFixed(O, Bits, PaperCore.FixedMax), "fastpow.s16");
  }
  // A double exponent goes through float, as in the runtime.
  Value *Bits = B.CreateBitCast(B.CreateFPTrunc(S, FloatTy), WordTy);
  auto [Hi, Lo] = splitDouble(B, S, WordTy, "fastpow.s");
  return O.name(doubleExponentToFixed(O, Bits, Hi, Lo), "fastpow.s16");
}

/// A run-time float exponent of the instruction converted by the core's
/// float unit, which a RISC-V core with F (or Zfinx) has: the guard (or the
/// scene) keeps s in [0, 256), where that equals the integer conversion.
bool convertsInFloat(const PowCall &P, const Plan &Pl) {
  if (!Pl.usesInstruction() || !P.exponent()->getType()->isFloatTy())
    return false;
  SmallVector<StringRef, 64> Features;
  P.Call->getFunction()->getFnAttribute("target-features").getValueAsString().split(Features, ',');
  return is_contained(Features, "+f") || is_contained(Features, "+zfinx");
}

/// The fmul core's exponent: s itself, as float lanes shaped like \p FloatTy
/// (powi's integer, converted; a scalar one splatted for a vector base).
Value *floatExponent(IRBuilderBase &B, const PowCall &P, const Plan &Pl,
                     Type *FloatTy) {
  if (Pl.ExponentIsConstant)
    return ConstantFP::get(FloatTy, float(Pl.Exponent));
  Value *S = P.exponent();
  if (S->getType()->isIntOrIntVectorTy()) {
    S = B.CreateSIToFP(S, withShapeOf(B.getFloatTy(), S->getType()), "fastpow.s");
    if (auto *VT = dyn_cast<VectorType>(FloatTy); VT && !S->getType()->isVectorTy())
      S = B.CreateVectorSplat(VT->getElementCount(), S);
  }
  return S;
}

/// The GPU rung: the hardware's approximate units around the multiply,
/// ex2(s * lg2(x)), with the paper's saturation where the units do not give
/// it already (lg2(0) = -inf gives 0, lg2(1) = 0 gives 1; s = 0 needs its
/// case, 0 * -inf being NaN). AMDGPU's v_log_f32 flushes subnormals, so
/// those are scaled by 2^32 first where the facts leave them open.
Value *emitHardware(IRBuilderBase &B, const PowCall &P, const Plan &Pl) {
  Value *X = P.base();
  bool NVPTX = compat::targetTriple(*P.Call->getModule()).isNVPTX();
  Value *S = floatExponent(B, P, Pl, X->getType());
  Value *Log;
  if (!NVPTX && Pl.Facts.BaseMayBeSubnormal) {
    Value *Tiny = B.CreateFCmpOLT(X, ConstantFP::get(X->getType(), 0x1p-126));
    Value *Scaled = B.CreateSelect(Tiny, B.CreateFMul(X, ConstantFP::get(X->getType(), 0x1p32)), X);
    Value *Unscale = B.CreateSelect(Tiny, ConstantFP::get(X->getType(), 32.0),
                                    ConstantFP::get(X->getType(), 0.0));
    Log = B.CreateFSub(compat::gpuLog2Approx(B, NVPTX, Scaled), Unscale);
  } else {
    Log = compat::gpuLog2Approx(B, NVPTX, X);
  }
  Value *R = compat::gpuExp2Approx(B, NVPTX, B.CreateFMul(S, Log, "fastpow.product"));
  if (Pl.Facts.ExponentMayBeZero)
    R = B.CreateSelect(B.CreateFCmpOEQ(S, ConstantFP::get(S->getType(), 0.0)),
                       ConstantFP::get(X->getType(), 1.0), R);
  R->setName("fastpow");
  return R;
}

Value *emitDatapath(IRBuilderBase &B, const PowCall &P, const Plan &Pl) {
  if (Pl.row().Needs == RungNeeds::GPU)
    return emitHardware(B, P, Pl);
  Value *X = P.base();
  Type *WordTy = withShapeOf(B.getInt32Ty(), X->getType());
  IRBuilderOps O(B, WordTy);
  if (!Pl.fixedPoint()) { // A float multiply: fmul and the polynomials.
    Value *Bits = B.CreateBitCast(X, WordTy, "fastpow.x");
    Value *S = floatExponent(B, P, Pl, X->getType());
    const PolyRung *Poly = Pl.row().Poly;
    SiteFacts Facts = Pl.Facts;
    if (!Poly && Pl.ExponentIsConstant)
      Facts.UnderflowLog = fmulUnderflowLog(float(Pl.Exponent));
    Value *R = Poly ? fastpowPolyBits(O, Bits, S, *Poly, Facts, Pl.Fused)
                    : fastpowFmulBits(O, Bits, S, Facts);
    return B.CreateBitCast(R, X->getType(), "fastpow");
  }
  Value *S = Pl.ExponentIsConstant ? O.lit(Pl.Fixed)
             : convertsInFloat(P, Pl)
                 ? O.name(exponentToFixedInRange(O, P.exponent()), "fastpow.s16")
                 : runtimeFixed(B, O, P.exponent(), WordTy);
  if (!Pl.IsDouble) {
    Value *Bits = B.CreateBitCast(X, WordTy, "fastpow.x");
    Value *R = Pl.usesInstruction() ? emitXFastpow(B, Bits, S, Pl.Wide)
                                              : fastpowBits(O, Bits, S, Pl.Facts, Pl.core());
    return B.CreateBitCast(R, X->getType(), "fastpow");
  }
  auto [Hi, Lo] = splitDouble(B, X, WordTy, "fastpow.x");
  Value *R = fastpowDoubleBits(O, Hi, Lo, S, Pl.Facts);
  Value *Single = B.CreateBitCast(R, withShapeOf(B.getFloatTy(), X->getType()));
  return B.CreateFPExt(Single, X->getType(), "fastpow");
}

Value *emitTotal(IRBuilderBase &B, const PowCall &P, const Plan &Pl) {
  Value *X = P.base();
  Type *WordTy = withShapeOf(B.getInt32Ty(), X->getType());
  IRBuilderOps O(B, WordTy);
  Value *XBits = B.CreateBitCast(X, WordTy, "fastpow.x");
  // The plan's constant, also where the exponent arrives as an argument
  // (a shared helper's vector variant).
  Value *S = floatExponent(B, P, Pl, X->getType());
  Value *SBits = B.CreateBitCast(S, WordTy, "fastpow.s");
  Value *R = fastpowTotalBits(O, XBits, SBits, Pl.Facts);
  return B.CreateBitCast(R, X->getType(), "fastpow");
}

Value *emitChain(IRBuilderBase &B, const PowCall &P, const Plan &Pl) {
  // The multiplies stand for the call: they keep its fast-math flags.
  IRBuilderBase::FastMathFlagGuard Guard(B);
  if (auto *FPOp = dyn_cast<FPMathOperator>(P.Call))
    B.setFastMathFlags(FPOp->getFastMathFlags());
  return powByChain(P.base(), Pl.ChainN, [&](Value *A, Value *C) {
    return B.CreateFMul(A, C, "fastpow.chain");
  });
}

} // namespace

Value *emitFastPath(IRBuilderBase &B, const PowCall &P, const Plan &Pl) {
  switch (Pl.How) {
  case Strategy::FoldToOne:
    return ConstantFP::get(P.Call->getType(), 1.0);
  case Strategy::Chain:
    return emitChain(B, P, Pl);
  case Strategy::Total:
    return emitTotal(B, P, Pl);
  case Strategy::Datapath:
    return emitDatapath(B, P, Pl);
  }
  llvm_unreachable("unknown strategy");
}

LaneChecks emitLaneChecks(IRBuilderBase &B, const PowCall &P, const Plan &Pl) {
  // A poison operand made the call's result poison; branching on it would
  // be immediate UB, so the checks read frozen copies.
  Value *X = B.CreateFreeze(P.base());
  SmallVector<Value *, 4> Checks;
  if (Pl.GuardLow) { // Sign bit clear: +0 and up (and NaNs, see GuardNaN).
    Type *IntTy = X->getType()->getScalarType()->isDoubleTy() ? B.getInt64Ty()
                                                                : B.getInt32Ty();
    Value *Bits = B.CreateBitCast(X, withShapeOf(IntTy, X->getType()));
    Checks.push_back(B.CreateICmpSGT(Bits, Constant::getAllOnesValue(Bits->getType())));
  }
  if (Pl.GuardHigh) // Ordered: false for NaN.
    Checks.push_back(B.CreateFCmpOLE(X, ConstantFP::get(X->getType(), 1.0)));
  if (Pl.GuardNaN)
    Checks.push_back(B.CreateFCmpORD(X, X));
  if (Pl.GuardExponent) {
    // 0 <= s < the rung's limit (8.16 holds below 256; the polynomials take
    // any s, so only the sign is checked).
    double Limit = Pl.runtimeExponentLimit();
    Value *S = B.CreateFreeze(P.exponent());
    if (S->getType()->isIntOrIntVectorTy()) {
      // Signed n, narrow types widened first so the limit fits.
      if (S->getType()->getScalarSizeInBits() < 32)
        S = B.CreateSExt(S, withShapeOf(B.getInt32Ty(), S->getType()));
      if (std::isinf(Limit))
        Checks.push_back(B.CreateICmpSGE(S, Constant::getNullValue(S->getType())));
      else
        Checks.push_back(B.CreateICmpULT(S, ConstantInt::get(S->getType(), uint64_t(Limit))));
    } else {
      // Ordered: a NaN exponent takes the call.
      double Low = Pl.GuardExponentAtLeastOne ? 1.0 : 0.0;
      Checks.push_back(Pl.GuardExponentAboveZero
                           ? B.CreateFCmpOGT(S, ConstantFP::get(S->getType(), 0.0))
                           : B.CreateFCmpOGE(S, ConstantFP::get(S->getType(), Low)));
      if (!std::isinf(Limit))
        Checks.push_back(B.CreateFCmpOLT(S, ConstantFP::get(S->getType(), Limit)));
    }
  }
  // Lane checks are and-ed as vectors; a scalar check (a powi exponent next
  // to a vector base) apart.
  LaneChecks C;
  for (Value *Check : Checks) {
    Value *&Acc = Check->getType()->isVectorTy() ? C.Lanes : C.Scalar;
    Acc = Acc ? B.CreateAnd(Acc, Check) : Check;
  }
  return C;
}

namespace {

/// True where the fast path's domain holds: each check the facts did not
/// settle, over every lane of a vector call (reduced once).
Value *emitGuardCondition(IRBuilderBase &B, const PowCall &P, const Plan &Pl) {
  LaneChecks C = emitLaneChecks(B, P, Pl);
  Value *Cond = C.Scalar;
  if (C.Lanes) {
    Value *All = B.CreateAndReduce(C.Lanes);
    Cond = Cond ? B.CreateAnd(All, Cond) : All;
  }
  Cond->setName("fastpow.in.domain");
  return Cond;
}

} // namespace

/// The sum of reciprocal throughputs of \p BB's instructions, and its
/// longest chain of dependent latencies.
static LoweringCost sumCosts(BasicBlock &BB, const TargetTransformInfo &TTI) {
  LoweringCost Cost;
  DenseMap<const Instruction *, double> Ready; // When each result is ready.
  for (Instruction &I : BB) {
    // TTI costs inline asm as a call; the unit issues one a cycle.
    bool Unit = isXFastpow(I);
    Cost.Throughput += Unit ? 1.0 : compat::costValue(TTI.getInstructionCost(
                                        &I, TargetTransformInfo::TCK_RecipThroughput));
    double Start = 0;
    for (const Value *Op : I.operands())
      if (auto *OpI = dyn_cast<Instruction>(Op))
        Start = std::max(Start, Ready.lookup(OpI));
    double Done = Start + (Unit ? double(xfastpow::LatencyCycles)
                                : compat::costValue(TTI.getInstructionCost(
                                      &I, TargetTransformInfo::TCK_Latency)));
    Ready[&I] = Done;
    Cost.Latency = std::max(Cost.Latency, Done);
    ++Cost.Instructions;
  }
  return Cost;
}

LoweringCost loweringCost(const PowCall &P, const Plan &Pl,
                          const TargetTransformInfo &TTI, unsigned VF) {
  Function &F = *P.Call->getFunction();
  BasicBlock *Scratch = BasicBlock::Create(F.getContext(), "", &F);
  IRBuilder<InstSimplifyFolder> B(Scratch, InstSimplifyFolder(F.getDataLayout()));
  if (VF > 1) {
    // What the vectorizer makes of a loop's call: the sequence on VF lanes,
    // and for a guard the lane checks, one test of them all and a select.
    auto Splat = [&](Value *V) {
      return V->getType()->isIntegerTy() ? V : B.CreateVectorSplat(VF, V);
    };
    Value *X = Splat(P.base()), *S = Splat(P.exponent());
    Intrinsic::ID ID = S->getType()->isIntegerTy() ? Intrinsic::powi : Intrinsic::pow;
    SmallVector<Type *, 2> Tys{X->getType()};
    if (ID == Intrinsic::powi)
      Tys.push_back(S->getType());
    auto *Lanes = cast<CallInst>(B.CreateIntrinsic(ID, Tys, {X, S}));
    std::optional<PowCall> VP = recognizePow(*Lanes);
    BasicBlock *Costed = BasicBlock::Create(F.getContext(), "", &F);
    B.SetInsertPoint(Costed);
    Value *R = emitFastPath(B, *VP, Pl);
    if (Pl.guarded()) {
      LaneChecks C = emitLaneChecks(B, *VP, Pl);
      if (C.Lanes) {
        Value *Fail = B.CreateNot(C.Lanes);
        B.CreateOrReduce(Fail);
        B.CreateSelect(Fail, Lanes, R);
      }
    }
    LoweringCost Cost = sumCosts(*Costed, TTI);
    Function *Stand = Lanes->getCalledFunction();
    for (BasicBlock *BB : {Costed, Scratch}) {
      for (Instruction &I : *BB)
        I.dropAllReferences();
    }
    Costed->eraseFromParent();
    Scratch->eraseFromParent();
    if (Stand->use_empty()) // Declared for the scratch call only.
      Stand->eraseFromParent();
    return Cost;
  }
  emitFastPath(B, P, Pl);
  if (Pl.guarded())
    emitGuardCondition(B, P, Pl);
  LoweringCost Cost = sumCosts(*Scratch, TTI);
  for (Instruction &I : *Scratch)
    I.dropAllReferences();
  Scratch->eraseFromParent();
  return Cost;
}

SiteEmitter::SiteEmitter(const PowCall &P, const Plan &Pl)
    : P(P), Pl(Pl),
      B(P.Call->getContext(), InstSimplifyFolder(P.Call->getDataLayout()),
        IRBuilderCallbackInserter([this](Instruction *I) { Emitted.push_back(I); })) {
  // InstSimplify folds what the facts and a constant exponent settle (a
  // select on a known condition, x & ~0, ...); what is left unused after
  // that is deleted at the end, so only the pieces the site needs remain.
  B.SetInsertPoint(P.Call); // Every emitted instruction takes the call's location.
  if (Pl.usesInstruction())
    referenceEmulation(*P.Call->getModule());
}

SiteEmitter::~SiteEmitter() {
  for (Instruction *I : reverse(Emitted))
    if (isInstructionTriviallyDead(I))
      I->eraseFromParent();
}

Value *SiteEmitter::fastPath() { return emitFastPath(B, P, Pl); }

void SiteEmitter::replaceCall(Value *V) {
  CallInst *CI = P.Call;
  if (is_contained(Emitted, V)) // Not x itself, for x^1.
    V->takeName(CI);
  CI->replaceAllUsesWith(V);
  CI->eraseFromParent();
}

PHINode *SiteEmitter::guard() {
  // Head: the check; Then: the fast path; Else: the original call, cold.
  CallInst *CI = P.Call;
  Value *InDomain = emitGuardCondition(B, P, Pl);
  MDNode *Weights = MDBuilder(CI->getContext()).createBranchWeights(1u << 20, 1);
  Instruction *ThenTerm, *ElseTerm;
  SplitBlockAndInsertIfThenElse(InDomain, CI, &ThenTerm, &ElseTerm, Weights);
  BasicBlock *Tail = CI->getParent();
  Tail->setName("fastpow.join");
  ThenTerm->getParent()->setName("fastpow.fast");
  ElseTerm->getParent()->setName("fastpow.libcall");
  CI->moveBefore(*ElseTerm->getParent(), ElseTerm->getIterator());
  markColdCall(*CI);

  B.SetInsertPoint(ThenTerm);
  Value *Fast = emitFastPath(B, P, Pl);
  B.SetInsertPoint(Tail, Tail->begin());
  PHINode *Phi = B.CreatePHI(CI->getType(), 2);
  CI->replaceAllUsesWith(Phi);
  Phi->addIncoming(Fast, ThenTerm->getParent());
  Phi->addIncoming(CI, ElseTerm->getParent());
  Phi->takeName(CI);
  return Phi;
}

void emitInPlace(const PowCall &P, const Plan &Pl) {
  SiteEmitter E(P, Pl);
  if (Pl.guarded())
    E.guard();
  else
    E.replaceCall(E.fastPath());
}

} // namespace fastpow
