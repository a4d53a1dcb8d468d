//===- lib/BaseRange.cpp - What the IR proves about pow's base -------------===//

#include "BaseRange.h"
#include "Compat.h"

#include "llvm/ADT/DenseMap.h"
#include "llvm/Analysis/AssumptionCache.h"
#include "llvm/IR/Constants.h"
#include "llvm/IR/InstrTypes.h"
#include "llvm/IR/Instructions.h"
#include "llvm/IR/IntrinsicInst.h"
#include "llvm/IR/PatternMatch.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>

using namespace llvm;
using namespace llvm::PatternMatch;

namespace fastpow {

FPRange FPRange::exactly(double V) {
  FPRange R;
  if (std::isnan(V))
    return R;
  R.Lo = R.Hi = V;
  R.MayBeNaN = false;
  R.KnownNotSubnormal = V == 0.0 || std::fabs(V) >= 0x1p-126;
  return R;
}

FPRange FPRange::empty() {
  FPRange R;
  R.Lo = std::numeric_limits<double>::infinity();
  R.Hi = -std::numeric_limits<double>::infinity();
  R.MayBeNaN = false;
  R.KnownNotSubnormal = true;
  return R;
}

FPRange FPRange::unionWith(const FPRange &O) const {
  FPRange R;
  R.Lo = std::min(Lo, O.Lo);
  R.Hi = std::max(Hi, O.Hi);
  R.MayBeNaN = MayBeNaN || O.MayBeNaN;
  R.KnownNotSubnormal = KnownNotSubnormal && O.KnownNotSubnormal;
  return R;
}

FPRange FPRange::intersectWith(const FPRange &O) const {
  FPRange R;
  R.Lo = std::max(Lo, O.Lo);
  R.Hi = std::min(Hi, O.Hi);
  R.MayBeNaN = MayBeNaN && O.MayBeNaN;
  R.KnownNotSubnormal = KnownNotSubnormal || O.KnownNotSubnormal;
  return R;
}

static double toDouble(const APFloat &F) {
  APFloat D = F;
  bool LosesInfo;
  D.convert(APFloat::IEEEdouble(), APFloat::rmNearestTiesToEven, &LosesInfo);
  return D.convertToDouble();
}

static FPRange rangeOfConstant(const Constant *C) {
  const APFloat *F;
  if (match(C, m_APFloat(F)))
    return FPRange::exactly(toDouble(*F));
  auto *VT = dyn_cast<FixedVectorType>(C->getType());
  if (!VT)
    return FPRange();
  FPRange R;
  for (unsigned I = 0, E = VT->getNumElements(); I != E; ++I) {
    auto *Elt = dyn_cast_or_null<ConstantFP>(C->getAggregateElement(I));
    if (!Elt)
      return FPRange();
    FPRange Lane = FPRange::exactly(toDouble(Elt->getValueAPF()));
    R = I == 0 ? Lane : R.unionWith(Lane);
  }
  return R;
}

/// What `fcmp Pred X, C` being true says about X.
static FPRange rangeWhenTrue(CmpInst::Predicate Pred, double C) {
  FPRange R;
  R.MayBeNaN = !CmpInst::isOrdered(Pred);
  switch (Pred) {
  case CmpInst::FCMP_OGT:
  case CmpInst::FCMP_OGE:
  case CmpInst::FCMP_UGT:
  case CmpInst::FCMP_UGE:
    R.Lo = C;
    break;
  case CmpInst::FCMP_OLT:
  case CmpInst::FCMP_OLE:
  case CmpInst::FCMP_ULT:
  case CmpInst::FCMP_ULE:
    R.Hi = C;
    break;
  case CmpInst::FCMP_OEQ:
  case CmpInst::FCMP_UEQ:
    R.Lo = R.Hi = C;
    break;
  case CmpInst::FCMP_UNO:
  case CmpInst::FCMP_TRUE:
    R.MayBeNaN = true;
    break;
  default: // ONE, UNE, ORD, FALSE: no bound on X.
    break;
  }
  return R;
}

/// The constraint a select's condition puts on \p Arm when that arm is
/// chosen (\p Taken is the condition's value for it).
static FPRange armConstraint(const Value *Cond, const Value *Arm, bool Taken) {
  auto *Cmp = dyn_cast<FCmpInst>(Cond);
  if (!Cmp)
    return FPRange();
  const Value *LHS = Cmp->getOperand(0), *RHS = Cmp->getOperand(1);
  CmpInst::Predicate P = Cmp->getPredicate();
  const APFloat *C;
  if (LHS == Arm && match(RHS, m_APFloat(C))) {
    // X pred C
  } else if (RHS == Arm && match(LHS, m_APFloat(C))) {
    P = CmpInst::getSwappedPredicate(P);
  } else {
    return FPRange();
  }
  if (!Taken)
    P = CmpInst::getInversePredicate(P);
  double Bound = toDouble(*C);
  if (std::isnan(Bound)) // Every compare with NaN has a fixed outcome.
    return FPRange();
  return rangeWhenTrue(P, Bound);
}

/// A + B. inf + -inf is the only new NaN.
static FPRange arithmetic(const FPRange &A, const FPRange &B) {
  FPRange R;
  R.Lo = A.Lo + B.Lo;
  R.Hi = A.Hi + B.Hi;
  bool OppositeInfinities = (std::isinf(A.Lo) && std::isinf(B.Hi)) ||
                            (std::isinf(A.Hi) && std::isinf(B.Lo));
  R.MayBeNaN = A.MayBeNaN || B.MayBeNaN || OppositeInfinities ||
               std::isnan(R.Lo) || std::isnan(R.Hi);
  if (std::isnan(R.Lo) || std::isnan(R.Hi))
    return FPRange();
  return R;
}

/// A * B. 0 * inf is the only new NaN.
static FPRange product(const FPRange &A, const FPRange &B) {
  FPRange R;
  const double Products[] = {A.Lo * B.Lo, A.Lo * B.Hi, A.Hi * B.Lo, A.Hi * B.Hi};
  for (double P : Products)
    if (std::isnan(P))
      return FPRange();
  R.Lo = *std::min_element(std::begin(Products), std::end(Products));
  R.Hi = *std::max_element(std::begin(Products), std::end(Products));
  auto HasZero = [](const FPRange &X) { return X.Lo <= 0 && X.Hi >= 0; };
  auto HasInf = [](const FPRange &X) { return std::isinf(X.Lo) || std::isinf(X.Hi); };
  R.MayBeNaN = A.MayBeNaN || B.MayBeNaN || (HasZero(A) && HasInf(B)) ||
               (HasInf(A) && HasZero(B));
  return R;
}

/// What llvm.assume(fcmp ...) calls valid at the query's context say of V.
static FPRange rangeFromAssumes(const Value *V, const SimplifyQuery &SQ) {
  FPRange R;
  if (!SQ.AC || !SQ.CxtI)
    return R;
  for (auto &Elt : SQ.AC->assumptionsFor(V)) {
    auto *Assume = dyn_cast_or_null<AssumeInst>(Elt.Assume);
    if (!Assume || !isValidAssumeForContext(Assume, SQ.CxtI, SQ.DT))
      continue;
    R = R.intersectWith(armConstraint(Assume->getArgOperand(0), V, true));
  }
  return R;
}

/// Rounds \p R's bounds outward to \p Ty's format: the bounds are computed in
/// double, and a float operation may overflow to infinity, round up to 1.0,
/// or underflow (or flush) to zero where the double bound does not.
static FPRange roundTo(FPRange R, Type *Ty) {
  const fltSemantics &Sem = Ty->getScalarType()->getFltSemantics();
  bool IsDouble = &Sem == &APFloat::IEEEdouble();
  auto Round = [&](double V, bool Up) {
    if (std::isinf(V) || std::isnan(V))
      return V;
    if (IsDouble) // Already rounded once, to nearest: step outward.
      return std::nextafter(V, Up ? INFINITY : -INFINITY);
    APFloat F(V);
    bool LosesInfo;
    F.convert(Sem, Up ? APFloat::rmTowardPositive : APFloat::rmTowardNegative,
              &LosesInfo);
    return toDouble(F);
  };
  R.Lo = Round(R.Lo, /*Up=*/false);
  R.Hi = Round(R.Hi, /*Up=*/true);
  double MinNormal = toDouble(APFloat::getSmallestNormalized(Sem));
  if (R.Lo > 0 && R.Lo < MinNormal) // May underflow or flush to zero.
    R.Lo = 0;
  if (R.Hi < 0 && R.Hi > -MinNormal)
    R.Hi = 0;
  R.KnownNotSubnormal = false;
  return R;
}

namespace {

/// The recursive walk, memoized per (value, context) and bounded in work, so
/// that it stays linear on any IR (nested phis with many entries included).
class RangeWalk {
public:
  FPRange rangeOf(const Value *V, const SimplifyQuery &SQ, unsigned Depth);

private:
  FPRange rangeOfOpenCLCall(const llvm::CallInst *CI, const SimplifyQuery &SQ,
                            unsigned Depth);
  FPRange rangeOfIntrinsic(const IntrinsicInst *II, const SimplifyQuery &SQ,
                           unsigned Depth);
  FPRange rangeOfInstruction(const Instruction *I, const SimplifyQuery &SQ,
                             unsigned Depth);

  // Deep enough for clamp-of-clamp through a phi and a vector lane.
  static constexpr unsigned MaxDepth = 8;
  unsigned Budget = 256; // Values analysed before the rest count as unknown.
  DenseMap<std::pair<const Value *, const Instruction *>, FPRange> Cache;
};

} // namespace

/// The range of max(A, B) or min(A, B): maximum/minimum propagate NaN;
/// maxnum/minnum (and C's and OpenCL's fmax/fmin) return the other operand
/// when one is NaN. (Whether a signaling NaN is quieted instead is
/// target-dependent; LLVM treats NaNs as quiet outside constrained FP, and
/// so does this analysis.)
static FPRange minMaxRange(const FPRange &A, const FPRange &B, bool IsMax,
                           bool NaNPropagates) {
  FPRange R;
  R.Lo = IsMax ? std::max(A.Lo, B.Lo) : std::min(A.Lo, B.Lo);
  R.Hi = IsMax ? std::max(A.Hi, B.Hi) : std::min(A.Hi, B.Hi);
  R.KnownNotSubnormal = A.KnownNotSubnormal && B.KnownNotSubnormal;
  if (NaNPropagates) {
    R.MayBeNaN = A.MayBeNaN || B.MayBeNaN;
    return R;
  }
  R.MayBeNaN = A.MayBeNaN && B.MayBeNaN;
  if (A.MayBeNaN)
    R = R.unionWith(FPRange{B.Lo, B.Hi, R.MayBeNaN, B.KnownNotSubnormal});
  if (B.MayBeNaN)
    R = R.unionWith(FPRange{A.Lo, A.Hi, R.MayBeNaN, A.KnownNotSubnormal});
  return R;
}

FPRange RangeWalk::rangeOfOpenCLCall(const CallInst *CI, const SimplifyQuery &SQ,
                                     unsigned Depth) {
  // OpenCL C's fmin, fmax and clamp (= fmin(fmax(x, lo), hi)), which stay
  // calls on targets without a device library (NVPTX).
  const Function *Callee = CI->getCalledFunction();
  if (!Callee || !CI->getType()->isFloatTy())
    return FPRange();
  StringRef Name = Callee->getName();
  auto Arg = [&](unsigned I) { return rangeOf(CI->getArgOperand(I), SQ, Depth + 1); };
  if (Name == "_Z4fminff" || Name == "_Z4fmaxff")
    return minMaxRange(Arg(0), Arg(1), Name == "_Z4fmaxff", false);
  if (Name == "_Z5clampfff")
    return minMaxRange(minMaxRange(Arg(0), Arg(1), true, false), Arg(2), false, false);
  return FPRange();
}

FPRange RangeWalk::rangeOfIntrinsic(const IntrinsicInst *II,
                                    const SimplifyQuery &SQ, unsigned Depth) {
  Intrinsic::ID ID = II->getIntrinsicID();
  auto Arg = [&](unsigned I) { return rangeOf(II->getArgOperand(I), SQ, Depth + 1); };
  if (compat::isMaxNumLike(ID) || compat::isMinNumLike(ID) ||
      ID == Intrinsic::maximum || ID == Intrinsic::minimum) {
    bool IsMax = compat::isMaxNumLike(ID) || ID == Intrinsic::maximum;
    bool NaNPropagates = ID == Intrinsic::maximum || ID == Intrinsic::minimum;
    return minMaxRange(Arg(0), Arg(1), IsMax, NaNPropagates);
  }
  if (ID == Intrinsic::fma || ID == Intrinsic::fmuladd) {
    // a * b + c, rounded once or twice: the product's range rounded outward
    // holds both (clang's default -ffp-contract=on makes x * k + c of this).
    Type *Ty = II->getType();
    return roundTo(arithmetic(roundTo(product(Arg(0), Arg(1)), Ty), Arg(2)), Ty);
  }
  if (ID == Intrinsic::fabs) {
    FPRange A = Arg(0);
    FPRange R = A;
    if (A.Lo < 0.0) {
      R.Lo = A.Hi < 0.0 ? -A.Hi : 0.0;
      R.Hi = std::max(-A.Lo, A.Hi);
    }
    return R;
  }
  return FPRange();
}

FPRange RangeWalk::rangeOfInstruction(const Instruction *I,
                                      const SimplifyQuery &SQ, unsigned Depth) {
  if (auto *II = dyn_cast<IntrinsicInst>(I))
    return rangeOfIntrinsic(II, SQ, Depth);
  if (auto *CI = dyn_cast<CallInst>(I))
    return rangeOfOpenCLCall(CI, SQ, Depth);
  if (auto *Sel = dyn_cast<SelectInst>(I)) {
    const Value *Cond = Sel->getCondition();
    FPRange T = rangeOf(Sel->getTrueValue(), SQ, Depth + 1)
                    .intersectWith(armConstraint(Cond, Sel->getTrueValue(), true));
    FPRange F = rangeOf(Sel->getFalseValue(), SQ, Depth + 1)
                    .intersectWith(armConstraint(Cond, Sel->getFalseValue(), false));
    return T.unionWith(F);
  }
  if (auto *Phi = dyn_cast<PHINode>(I)) {
    // Each incoming value is what held at the end of its predecessor, not at
    // the query's context (a back edge brings the previous iteration's).
    FPRange R = FPRange::empty();
    for (unsigned K = 0, E = Phi->getNumIncomingValues(); K != E; ++K) {
      const Instruction *End = Phi->getIncomingBlock(K)->getTerminator();
      R = R.unionWith(rangeOf(Phi->getIncomingValue(K),
                              SQ.getWithInstruction(End), Depth + 1));
    }
    return R;
  }
  auto Op = [&](unsigned K) { return rangeOf(I->getOperand(K), SQ, Depth + 1); };
  Type *Ty = I->getType();
  switch (I->getOpcode()) {
  case Instruction::FNeg: {
    FPRange A = Op(0);
    return FPRange{-A.Hi, -A.Lo, A.MayBeNaN, A.KnownNotSubnormal};
  }
  case Instruction::FSub: {
    FPRange A = Op(0), B = Op(1);
    return roundTo(arithmetic(A, FPRange{-B.Hi, -B.Lo, B.MayBeNaN, false}), Ty);
  }
  case Instruction::FAdd:
    return roundTo(arithmetic(Op(0), Op(1)), Ty);
  case Instruction::FMul:
    return roundTo(product(Op(0), Op(1)), Ty);
  case Instruction::FPTrunc:
    return roundTo(Op(0), Ty);
  case Instruction::FPExt: {
    // Exact. A narrower format's value is normal in float only when that
    // format's smallest normal is itself normal in float: half's (2^-14)
    // is, bfloat's (2^-126, float's own exponent range) is not.
    FPRange R = Op(0);
    const fltSemantics &From =
        I->getOperand(0)->getType()->getScalarType()->getFltSemantics();
    if (APFloat::semanticsMinExponent(From) - 1 >=
        APFloat::semanticsMinExponent(APFloat::IEEEsingle()))
      R.KnownNotSubnormal = true;
    return R;
  }
  case Instruction::ExtractElement:
    return Op(0);
  case Instruction::InsertElement:
    return Op(0).unionWith(Op(1));
  case Instruction::ShuffleVector:
    // Lanes come from either source (poison ones add nothing).
    return Op(0).unionWith(Op(1));
  default:
    return FPRange();
  }
}

FPRange RangeWalk::rangeOf(const Value *V, const SimplifyQuery &SQ,
                           unsigned Depth) {
  if (isa<PoisonValue>(V))
    return FPRange::empty();
  if (auto *C = dyn_cast<Constant>(V))
    return rangeOfConstant(C);
  auto Key = std::make_pair(V, SQ.CxtI);
  if (auto It = Cache.find(Key); It != Cache.end())
    return It->second;
  FPRange R;
  if (Depth < MaxDepth && Budget > 0)
    if (auto *I = dyn_cast<Instruction>(V)) {
      --Budget;
      R = rangeOfInstruction(I, SQ, Depth);
    }
  R = R.intersectWith(rangeFromAssumes(V, SQ));
  // ValueTracking adds what it knows of NaN and sign (nofpclass, assumes,
  // known-bits of the producing operations).
  KnownFPClass Known = compat::knownFPClass(V, SQ);
  FPRange VT;
  VT.MayBeNaN = !Known.isKnownNeverNaN();
  if (Known.cannotBeOrderedLessThanZero())
    VT.Lo = 0.0;
  if (Known.isKnownNever(fcPosInf | fcPosNormal | fcPosSubnormal))
    VT.Hi = 0.0;
  VT.KnownNotSubnormal = Known.isKnownNever(fcSubnormal);
  R = R.intersectWith(VT);
  Cache[Key] = R;
  return R;
}

FPRange computeFPRange(const Value *V, const SimplifyQuery &SQ) {
  RangeWalk Walk;
  return Walk.rangeOf(V, SQ, 0);
}

} // namespace fastpow
