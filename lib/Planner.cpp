//===- lib/Planner.cpp - Deciding what to do with a pow call ---------------===//

#include "Planner.h"
#include "BaseRange.h"
#include "CallCost.h"
#include "Compat.h"
#include "Lowering.h"

#include "fastpow/Scene.h"
#include "fastpow/XFastpow.h"

#include "llvm/ADT/SmallPtrSet.h"
#include "llvm/ADT/StringExtras.h"
#include "llvm/ADT/SmallString.h"
#include "llvm/Support/Format.h"
#include "llvm/Support/FormatVariadic.h"
#include "llvm/Support/raw_ostream.h"
#include "llvm/IR/Constants.h"
#include "llvm/IR/Operator.h"
#include "llvm/IR/PatternMatch.h"

#include <cmath>
#include <optional>

using namespace llvm;
using namespace llvm::PatternMatch;

namespace fastpow {
namespace {

/// The exponent's value when it is a constant (or a splat), as a double.
std::optional<double> constantExponent(const Value *S) {
  const APInt *I;
  if (match(S, m_APInt(I))) { // powi: too wide means out of every range.
    if (I->getSignificantBits() > 64)
      return I->isNegative() ? -HUGE_VAL : HUGE_VAL;
    return double(I->getSExtValue());
  }
  const APFloat *F;
  if (match(S, m_APFloat(F))) {
    APFloat D = *F;
    bool LosesInfo;
    D.convert(APFloat::IEEEdouble(), APFloat::rmNearestTiesToEven, &LosesInfo);
    return D.convertToDouble();
  }
  return std::nullopt;
}

/// What a run-time exponent can be, looking through selects and phis: the
/// constants among the values it may take, and whether one of them is not a
/// constant. (The optimizer sinks `c ? powf(x, 0.5f) : powf(x, 1/2.2f)` into
/// one call on a select of the exponents.)
struct ExponentArms {
  SmallVector<double, 4> Constants;
  bool HasRunTimeArm = false;

  bool anyBelowOne() const {
    return any_of(Constants, [](double C) { return C < 1; });
  }
  bool allBelowOne() const { return !HasRunTimeArm && all_of(Constants, [](double C) { return C < 1; }); }
};

ExponentArms exponentArms(const Value *S) {
  ExponentArms Arms;
  SmallPtrSet<const Value *, 16> Seen;
  SmallVector<const Value *, 16> Work{S};
  while (!Work.empty()) {
    const Value *V = Work.pop_back_val();
    if (!Seen.insert(V).second)
      continue;
    if (Seen.size() > 32) { // Too wide to follow: count it as run-time.
      Arms.HasRunTimeArm = true;
      break;
    }
    if (std::optional<double> C = constantExponent(V)) {
      Arms.Constants.push_back(*C);
    } else if (auto *Sel = dyn_cast<SelectInst>(V)) {
      Work.push_back(Sel->getTrueValue());
      Work.push_back(Sel->getFalseValue());
    } else if (auto *Phi = dyn_cast<PHINode>(V)) {
      for (const Value *In : Phi->incoming_values())
        Work.push_back(In);
    } else if (isa<FPExtInst>(V) || isa<FPTruncInst>(V)) {
      Work.push_back(cast<Instruction>(V)->getOperand(0));
    } else {
      Arms.HasRunTimeArm = true;
    }
  }
  return Arms;
}

/// Whether \p Ty's fused multiply-add costs no more than its multiply on
/// this (known) target: an FMA unit, not a library call.
bool hasFastFMA(const TargetTransformInfo &TTI, Type *Ty, const Module &M) {
  if (compat::targetTriple(M).getArch() == Triple::UnknownArch)
    return false;
  IntrinsicCostAttributes FMA(Intrinsic::fma, Ty, {Ty, Ty, Ty});
  double Fused = compat::costValue(
      TTI.getIntrinsicInstrCost(FMA, TargetTransformInfo::TCK_RecipThroughput));
  double Mul = compat::costValue(
      TTI.getArithmeticInstrCost(Instruction::FMul, Ty, TargetTransformInfo::TCK_RecipThroughput));
  return Fused <= Mul;
}

std::string baseGaps(const FPRange &Base) {
  SmallVector<StringRef, 3> Gaps;
  if (Base.MayBeNaN)
    Gaps.push_back("NaN");
  if (Base.Lo < 0.0)
    Gaps.push_back("below 0");
  if (Base.Hi > 1.0)
    Gaps.push_back("above 1");
  return "the base is not proven to lie in [0, 1] (it may be " +
         join(Gaps, ", ") + ")";
}

/// The branch-free form: only what the base's range leaves open. The total
/// form works on |x|, so the facts come from the magnitude's range; a range
/// that reaches 0 may hold -0, which has the sign of a negative base.
Plan planTotal(Plan Pl, const FPRange &Base) {
  Pl.How = Strategy::Total;
  Pl.Rung = RungId::Fmul;
  double MagLo = Base.Lo >= 0 ? Base.Lo : (Base.Hi < 0 ? -Base.Hi : 0.0);
  double MagHi = std::max(-Base.Lo, Base.Hi);
  SiteFacts &F = Pl.Facts;
  F.BaseMayBeNegative = Base.Lo <= 0.0;
  F.BaseMayBeAboveOne = MagHi > 1.0;
  F.BaseMayBeNaN = Base.MayBeNaN;
  // With a constant |s| >= 1.25 a subnormal base's power is below 2^-150
  // (above 2^128 for s < 0): +-0 (inf) from the raw bits' log as from the
  // renormalized one (VariantsTest proves it for every subnormal).
  bool TinyRounds = Pl.ExponentIsConstant && std::fabs(Pl.Exponent) >= 1.25;
  F.BaseMayBeSubnormal = !Base.KnownNotSubnormal && MagLo < 0x1p-126 && MagHi > 0 && !TinyRounds;
  F.BaseMayBeZero = MagLo <= 0.0;
  F.BaseMayBeOne = MagLo <= 1.0 && MagHi >= 1.0;
  return Pl;
}


std::string number(double D) {
  SmallString<16> S;
  raw_svector_ostream(S) << format("%g", D);
  return std::string(S);
}

bool withinBudget(const Rung &R, const FastpowOptions &Opts) {
  return (Opts.MaxAbsError == 0 || R.MaxAbsError <= Opts.MaxAbsError) &&
         (Opts.MaxRelError == 0 || R.MaxRelError <= Opts.MaxRelError);
}

std::string budgetText(const FastpowOptions &Opts) {
  std::string Text;
  if (Opts.MaxAbsError > 0)
    Text = "max abs error " + number(Opts.MaxAbsError);
  if (Opts.MaxRelError > 0)
    Text += (Text.empty() ? "max rel error " : ", max rel error ") + number(Opts.MaxRelError);
  return Text;
}

/// The rungs a call may take: the one the user named (or the target's
/// default), or with a budget every rung whose bounds meet it. Double calls
/// have the paper's datapath only. Empty, with \p Why, when nothing meets
/// the budget.
SmallVector<RungId, NumRungs> candidateRungs(const FastpowOptions &Opts, bool IsDouble,
                                             const Triple &T, bool Vector, std::string &Why) {
  SmallVector<RungId, NumRungs> Ids;
  bool GPU = T.isNVPTX() || T.isAMDGPU();
  bool XFastpow = Opts.XFastpow && T.isRISCV();
  // The target rungs' units take one value: scalar calls only.
  auto Emittable = [&](const Rung &R) {
    switch (R.Needs) {
    case RungNeeds::Nothing:
      return true;
    case RungNeeds::GPU:
      return GPU && !Vector;
    case RungNeeds::XFastpow:
      return XFastpow && !Vector;
    }
    return false;
  };
  auto NotEmittable = [&](const Rung &R) {
    return R.Needs == RungNeeds::GPU
               ? formatv("rung '{0}' needs a scalar call on an NVPTX or AMDGPU target", R.Name).str()
               : formatv("rung '{0}' needs a scalar call on a RISC-V target with "
                         "-fast-specular-isa=xfastpow (fastpow<isa=xfastpow>)",
                         R.Name)
                     .str();
  };
  RungId Default = Vector    ? RungId::Fmul
                   : GPU      ? RungId::Hardware
                   : XFastpow ? RungId::Instruction
                              : RungId::Fmul;
  if (IsDouble || Opts.Rung || !Opts.hasBudget()) {
    const Rung &R = rung(IsDouble ? RungId::Paper : Opts.Rung.value_or(Default));
    if (!Emittable(R))
      Why = NotEmittable(R);
    else if (withinBudget(R, Opts))
      Ids.push_back(R.Id);
    else
      Why = formatv("{0} rung '{1}' does not meet the budget ({2}); it guarantees "
                    "max abs error {3}",
                    IsDouble ? "double calls have only the paper's datapath: its"
                             : "the",
                    R.Name, budgetText(Opts), number(R.MaxAbsError))
                .str();
    return Ids;
  }
  for (const Rung &R : Rungs)
    if (Emittable(R) && withinBudget(R, Opts))
      Ids.push_back(R.Id);
  if (Ids.empty()) {
    const Rung *Best = &Rungs[0];
    for (const Rung &R : Rungs)
      if (Emittable(R) && R.MaxAbsError < Best->MaxAbsError)
        Best = &R;
    Why = formatv("no rung meets the budget ({0}); the most accurate, '{1}', "
                  "guarantees max abs error {2}, max rel error {3}",
                  budgetText(Opts), Best->Name, number(Best->MaxAbsError),
                  number(Best->MaxRelError))
              .str();
  }
  return Ids;
}

/// The datapath with rung \p R: does the exponent fit it, which guards do
/// the facts leave open, and which pieces do they settle. Under
/// policy=total, what a guard would check goes to the branch-free form.
Decision planWithRung(const PowCall &P, Plan Pl, FPRange Base,
                      std::optional<double> S, bool KeepBelowOneExact,
                      const Scene *Sc, RungId R, const FastpowOptions &Opts,
                      function_ref<Decision(const Plan &)> costedPlan) {
  Pl.Rung = R;
  const Rung &Row = Pl.row();
  // The total form has the fmul rung's bound; a budget below it keeps the
  // guarded datapath.
  // (Nor does the total form keep an exponent below 1 exact.)
  bool TotalAllowed = Opts.Policy == MissingFactPolicy::Total && !Pl.IsDouble &&
                      !P.hasIntegerExponent() && withinBudget(rung(RungId::Fmul), Opts) &&
                      !KeepBelowOneExact;
  // The total form, and where the exponent fits the fmul datapath, that
  // datapath's guarded plan as its vectors' fast path (the same bits on the
  // guard's domain).
  auto TotalPlan = [&] {
    Plan T = planTotal(Pl, Base);
    FastpowOptions Guarded = Opts;
    Guarded.Policy = MissingFactPolicy::Guard;
    Decision D = planWithRung(P, Pl, Base, S, KeepBelowOneExact, Sc, RungId::Fmul, Guarded,
                              [](const Plan &G) { return Decision::take(G); });
    if (!D.MissedName)
      T.takeDomainOf(D.P);
    return costedPlan(T);
  };

  // The exponent must fit the rung: constants below its limit (256 for
  // double), run-time exponents behind a guard. (Beyond 65536 the segment
  // rungs' last-ulp log error next to 1 outgrows the bound: (1 - 2^-23)^5.6e6
  // would be 0.12 off; the polynomial rungs' log is relative, so any s fits.)
  if (S) {
    double Limit = Pl.IsDouble ? PaperCore.ExponentLimit : Row.ExponentLimit;
    if (!(*S > 0 && *S < Limit)) {
      if (TotalAllowed)
        return TotalPlan();
      return Decision::leave(
          "ExponentOutOfRange",
          formatv("the exponent is outside (0, {0}) of rung '{1}'{2}", number(Limit), Row.Name,
                  Pl.IsDouble ? "" : "; policy=total takes it")
              .str());
    }
    if (Pl.fixedPoint()) {
      Pl.Wide = *S >= PaperCore.ExponentLimit;
      Pl.Fixed = exponentToFixed(APFloat(*S), Pl.core().FixedMax);
    }
  } else {
    if (Opts.Policy == MissingFactPolicy::Leave)
      return Decision::leave("ExponentNotConstant",
                             "the exponent is not a compile-time constant "
                             "(policy=leave)");
    // The scene's exponents settle the guard where they fit the rung.
    double Limit = Pl.runtimeExponentLimit();
    bool SceneFits = Sc && Sc->minExponent() >= (KeepBelowOneExact ? 1 : 0) &&
                     Sc->maxExponent() < Limit && !P.hasIntegerExponent();
    if (TotalAllowed && !SceneFits)
      return TotalPlan();
    Pl.GuardExponent = !SceneFits;
    Pl.GuardExponentAtLeastOne = Pl.GuardExponent && KeepBelowOneExact;
    Pl.GuardExponentAboveZero = Pl.GuardExponent && !KeepBelowOneExact && !P.hasIntegerExponent();
  }

  // The base must be in [0, 1].
  if (!Base.inUnitInterval()) {
    if (Opts.Policy == MissingFactPolicy::Leave)
      return Decision::leave("BaseNotInUnitInterval", baseGaps(Base));
    if (TotalAllowed)
      return TotalPlan();
    // The lower check tests the sign bit (so -0 and, under DAZ, negative
    // subnormals take the call too); the upper one is an ordered compare,
    // which also rejects NaN.
    Pl.GuardLow = Base.Lo < 0.0;
    Pl.GuardHigh = Base.Hi > 1.0;
    Pl.GuardNaN = Base.MayBeNaN && !Pl.GuardHigh;
    // Past the guard the base is in [0, 1] and not NaN.
    Base.Lo = std::max(Base.Lo, 0.0);
    Base.Hi = std::min(Base.Hi, 1.0);
    Base.MayBeNaN = false;
  }

  // With s >= 1 a subnormal base has s * -log2(x) >= 126 even without the
  // renormalization (-log2 of the raw bits is at least 126): the datapath
  // underflows to +0 for it as the full one does, and so for +-0 (log 127)
  // in the segment cores, whose products stay non-negative for a -0 that
  // lost its mask (the paper core shifts the log logically; the fmul core
  // takes |product|, SiteFacts::ZeroUnderflows).
  // (A scene's run-time exponents count when they are all >= 1.)
  bool SceneAtLeastOne = !S && !Pl.GuardExponent && Sc && Sc->minExponent() >= 1;
  bool AtLeastOne = SceneAtLeastOne || Pl.GuardExponentAtLeastOne ||
                    (S && (Pl.fixedPoint() ? Pl.Fixed >= (1u << 16) : float(*S) >= 1.0f));
  SiteFacts &F = Pl.Facts;
  F.BaseMayBeSubnormal = Base.mayBeSubnormal() && !AtLeastOne;
  bool SegmentCore = !Pl.IsDouble && (Pl.Rung == RungId::Fmul || Pl.Rung == RungId::Paper);
  F.ZeroUnderflows = Base.mayBeZero() && AtLeastOne && SegmentCore;
  F.BaseMayBeZero = Base.mayBeZero() && !F.ZeroUnderflows;
  F.BaseMayBeOne = Base.mayBeOne();
  // Past the guard the base is in [0, 1], -0 aside, which the x == 0 case or
  // the underflow takes: no sign mask (Datapath.h's magnitude).
  F.BaseMayBeNegative = false;
  // A positive constant is never 0 in the register; nor is a scene's.
  F.ExponentMayBeZero = !S && !Pl.GuardExponentAtLeastOne && !Pl.GuardExponentAboveZero &&
                        !(Sc && !Pl.GuardExponent && Sc->minExponent() > 0);
  return costedPlan(Pl);
}
} // namespace

/// Whether \p S is an integer exponent a multiply chain of at most the
/// options' length computes.
static bool chainExponent(double S, const FastpowOptions &Opts) {
  return S >= 1 && S < 4294967296.0 && std::floor(S) == S &&
         chainMultiplies(unsigned(S)) <= Opts.MaxChainMultiplies;
}

/// What the cost model weighs a candidate against.
struct CostContext {
  CostCache *Costs = nullptr;
  bool InLoop = false;
  function_ref<std::string()> ScalarLoop; // Why the loop surely stays scalar ("": it may not).
  bool Enforce = true;  // The cost model is on.
  bool Defer = false;   // Loop choices are resolved after the vectorizer.
  bool LeaveChoices = false; // ... by a later run of the pass.
  double MinGain = DefaultMinGain;
};

static std::string costText(double Cost) { return std::to_string(int(std::lround(Cost))); }

/// The cost model: the emitted code against the call it replaces, costed
/// for the function's CPU family (CallCost.h), with a margin. A scalar call
/// in a loop whose sequence pays only per vector lane is taken on the
/// condition that the loop vectorizes (Plan::OnlyIfVectorized).
static Decision costed(const PowCall &P, Plan Pl, const TargetTransformInfo &TTI,
                       const CostContext &Ctx) {
  Type *Ty = P.Call->getType();
  Function &F = *P.Call->getFunction();
  unsigned Lanes = 1;
  if (auto *VT = dyn_cast<FixedVectorType>(Ty))
    Lanes = VT->getNumElements();
  auto CostOf = [&](unsigned VF) {
    return Ctx.Costs ? Ctx.Costs->get(P, Pl, TTI, VF) : loweringCost(P, Pl, TTI, VF);
  };
  LoweringCost Cost = CostOf(1);
  const CallCostRow &Row = callCostRow(F);
  Pl.FastCost = Cost.Throughput;
  Pl.Instructions = Cost.Instructions;
  Pl.CallCost = libmPowCost(Row, Ty->getScalarType()) * Lanes;
  Pl.MinGain = Ctx.MinGain;
  Pl.CostCalibrated = Row.Calibrated;
  Pl.CostFamily = Row.Family;
  if (!Ctx.Enforce)
    return Decision::take(Pl);
  // -Oz: a call is the smallest code there is.
  if (F.hasMinSize())
    return Decision::leave("OptimizingForSize",
                           "the function is optimized for size (minsize), and the "
                           "replacement is " + std::to_string(Pl.Instructions) +
                               " instructions against one call");
  // An uncalibrated family's scalar figures carry the model's known error.
  double ScalarGain = scalarMinGain(Row.Calibrated, Ctx.MinGain);
  bool ScalarPays = Pl.FastCost * ScalarGain <= Pl.CallCost && !F.hasOptSize();
  // Per vector lane the plain margin applies; a scalar call's carries the
  // family's calibration (marginText).
  auto NotCheaper = [&](const std::string &PerLane, bool LaneCalibrated = true) {
    return Decision::leave("NotCheaper",
                           "the replacement would cost " + costText(Pl.FastCost) + PerLane +
                               " against the call's " + costText(Pl.CallCost) + " on " +
                               Row.Family + " (reciprocal throughput)" +
                               (PerLane.empty()
                                    ? marginText(Ctx.MinGain, Row.Calibrated)
                                    : marginText(Ctx.MinGain, LaneCalibrated,
                                                 ": the total form's four x86 vector lanes "
                                                 "are not calibrated by timing")));
  };
  if (Ctx.InLoop && Lanes == 1 && !ScalarPays && Ctx.ScalarLoop)
    if (std::string Why = Ctx.ScalarLoop(); !Why.empty())
      return Decision::leave("NotVectorizable", Why + ", and " + scalarCostText(Pl));
  if (Ctx.InLoop && Lanes == 1 && !ScalarPays) {
    // In a loop the sequence is what lets the loop vectorize: per lane of
    // the vector register it costs a fraction.
    unsigned Bits = TTI.getRegisterBitWidth(TargetTransformInfo::RGK_FixedWidthVector)
                        .getFixedValue();
    unsigned VF = Bits / Ty->getScalarSizeInBits();
    // (The target rungs' units are scalar.)
    double PerLane = VF > 1 && !Pl.row().targetOnly()
                         ? CostOf(VF).Throughput / VF
                         : HUGE_VAL;
    // The total form's four x86 lanes carry the model's error too: on SSE2
    // (no min, max or abs instructions) TTI predicts 1.31x to 1.36x where
    // timing gives 1.06x, and 0.83x on inputs whose special cases libm
    // takes quickly (29% outside [0, 1]); at 8 lanes (AVX2) it was within
    // 10%. (NEON and SVE have those instructions; nothing was timed there.)
    bool LaneCalibrated = Pl.How != Strategy::Total || VF > 4 ||
                          !compat::targetTriple(*F.getParent()).isX86();
    if (PerLane * scalarMinGain(LaneCalibrated, Ctx.MinGain) <= Pl.CallCost) {
      if (Ctx.LeaveChoices)
        return Decision::leave("LaterRun", "it pays only if the loop vectorizes, which "
                                           "the optimizer's run of the pass decides");
      Pl.OnlyIfVectorized = Ctx.Defer;
      // powi's scalar exponent has no lane-wise variant: it stays inline, and
      // so does a total form without the fmul datapath's fast path, whose
      // many constants an out-of-line body reloads each call (on SSE2 it
      // then lost to the call: 0.71x against 1.0x inline). With it, only
      // the vector variant can branch on all of a vector's lanes.
      bool Variants = Pl.How == Strategy::Datapath ||
                      (Pl.How == Strategy::Total && Pl.DomainFastPath);
      Pl.Shared = Pl.OnlyIfVectorized && Variants && !P.hasIntegerExponent() &&
                  P.Call->getCalledFunction() != nullptr;
      return Decision::take(Pl);
    }
    return NotCheaper(VF > 1 ? " (" + costText(PerLane) + " per lane of " + std::to_string(VF) + ")"
                             : "",
                      LaneCalibrated);
  }
  if (Ctx.InLoop)
    return ScalarPays ? Decision::take(Pl) : NotCheaper("");
  if (F.hasOptSize())
    return Decision::leave("OptimizingForSize",
                           "the function is optimized for size (optsize), and outside a "
                           "loop the replacement is " + std::to_string(Pl.Instructions) +
                               " instructions against one call");
  if (!ScalarPays)
    return NotCheaper("");
  // Outside loops the result is waited for: the dependent chain counts too
  // (the polynomial rungs' is long; a library call's is about 64 cycles).
  Pl.LatencyCosted = true;
  Pl.FastLatency = Cost.Latency;
  Pl.CallLatency = libmPowLatency(Row, Ty->getScalarType());
  if (Pl.FastLatency * ScalarGain > Pl.CallLatency)
    return Decision::leave("NotCheaper", "the replacement's dependent chain would take " +
                                             costText(Pl.FastLatency) + " cycles against the call's " +
                                             costText(Pl.CallLatency) + " on " + Row.Family +
                                             " (latency)" + marginText(Ctx.MinGain, Row.Calibrated));
  return Decision::take(Pl);
}

LoweringCost CostCache::get(const PowCall &P, const Plan &Pl, const TargetTransformInfo &TTI,
                            unsigned VF) {
  // A constant base folds part of the code away: costed on its own.
  if (isa<Constant>(P.base()))
    return loweringCost(P, Pl, TTI, VF);
  const Function &F = *P.Call->getFunction();
  std::string Key;
  raw_string_ostream OS(Key);
  OS << encodePlan(Pl) << ";callee=" << P.Name << ";vf=" << VF << ";fmf=";
  cast<FPMathOperator>(P.Call)->getFastMathFlags().print(OS);
  OS << ";type=";
  P.Call->getType()->print(OS);
  OS << ";s=";
  P.exponent()->getType()->print(OS);
  OS << ";triple=" << compat::targetTriple(*F.getParent()).str();
  // What TargetTransformInfo reads of the function.
  for (const char *Kind : {"target-cpu", "target-features", "tune-cpu",
                           "prefer-vector-width", "min-legal-vector-width"})
    OS << ";" << F.getFnAttribute(Kind).getValueAsString();
  OS.flush();
  auto [It, New] = Rows.try_emplace(Key);
  if (New)
    It->second = loweringCost(P, Pl, TTI, VF);
  return It->second;
}

/// A constant integer exponent where the Fastpow instruction may take the
/// call: the instruction where the chain's multiplies cost more than its
/// latency by the margin (soft-float multiplies, or a chain longer than the
/// unit's 4 cycles), the chain where they do not (it is exact), and the
/// chain whenever the instruction's plan left the call.
static Decision chainOrInstruction(Plan Chain, Decision Instruction, const Function &F,
                                   const CostContext &Ctx) {
  // clang's early run has no guards yet: the optimizer's run weighs the two.
  if (Instruction.MissedName && Ctx.LeaveChoices)
    return Decision::leave("LaterRun", "the chain and the instruction are weighed by the "
                                       "optimizer's run of the pass");
  if (Instruction.MissedName || !Instruction.P.usesInstruction())
    return Decision::take(std::move(Chain));
  const CallCostRow &Row = callCostRow(F);
  unsigned Multiplies = chainMultiplies(Chain.ChainN);
  double ChainCycles = Multiplies * Row.MultiplyCycles;
  double InsnCycles = std::max<double>(xfastpow::LatencyCycles, Instruction.P.LatencyCosted
                                                                    ? Instruction.P.FastLatency
                                                                    : 0);
  double Margin = Ctx.Enforce ? Ctx.MinGain : 1;
  std::string Costs =
      formatv("a chain of {0} multipl{1} would take {2} cycles ({0} x {3}, {4} on {5}) "
              "against the instruction's {6}",
              Multiplies, Multiplies == 1 ? "y" : "ies", number(ChainCycles),
              number(Row.MultiplyCycles),
              Row.SoftFloat ? "a soft-float __mulsf3" : "fmul.s's latency", Row.Family,
              number(InsnCycles))
          .str();
  if (ChainCycles > InsnCycles * Margin) {
    Instruction.P.ChainCostText = "the instruction, not a multiply chain: " + Costs;
    return Instruction;
  }
  Chain.ChainCostText = "the multiply chain stays: it is exact, and " + Costs;
  if (Margin > 1)
    Chain.ChainCostText += ", which the instruction must beat by " + number(Margin) + "x";
  return Decision::take(std::move(Chain));
}

Decision planPow(const PowCall &P, const TargetLibraryInfo &TLI,
                 const TargetTransformInfo &TTI, const SimplifyQuery &SQ,
                 const FastpowOptions &Opts, bool InLoop, bool OptedIn,
                 function_ref<std::string()> ScalarLoop, CostCache *Costs) {
  if (const char *Why = whyNotMathPow(P, TLI))
    return Decision::leave("NotMathPow", Why);

  Type *Ty = P.Call->getType();
  if (isa<ScalableVectorType>(Ty))
    return Decision::leave("UnsupportedType", "scalable vectors are not supported");
  Type *Elt = Ty->getScalarType();
  if (!Elt->isFloatTy() && !Elt->isDoubleTy())
    return Decision::leave("UnsupportedType",
                           "only float and double pow are transformed");

  // powi's exponent is one integer for every lane (LangRef); a vector of
  // them passes the verifier but is no powi this pass (or LLVM) lowers.
  if (P.hasIntegerExponent() && P.exponent()->getType()->isVectorTy())
    return Decision::leave("UnsupportedType",
                           "powi with a vector exponent is not supported");

  Plan Pl;
  Pl.IsDouble = Elt->isDoubleTy();
  CostContext Ctx;
  Ctx.InLoop = InLoop;
  Ctx.ScalarLoop = ScalarLoop;
  Ctx.Costs = Costs;
  // In a function the user annotated FASTPOW_ENABLE the user has decided:
  // no margin applies unless one is given.
  Ctx.Enforce = Opts.UseCostModel && !(OptedIn && !Opts.MinGain);
  Ctx.Defer = Opts.DeferLoopChoice;
  Ctx.LeaveChoices = Opts.LeaveLoopChoices;
  Ctx.MinGain = Opts.MinGain.value_or(DefaultMinGain);
  auto costedPlan = [&](const Plan &Candidate) { return costed(P, Candidate, TTI, Ctx); };
  FastMathFlags FMF = cast<FPMathOperator>(P.Call)->getFastMathFlags();

  std::optional<double> S = constantExponent(P.exponent());
  Pl.ExponentIsConstant = S.has_value();

  // Everything but the exact forms: the rungs' sequences, costed.
  auto planApproximation = [&]() -> Decision {
    // Without a budget the scope is specular: an exponent below 1 is gamma or
    // tone mapping, where a 2% error shows in every pixel.
    if (S && *S > 0 && *S < 1 && !Opts.hasBudget())
      return Decision::leave(
          "NotSpecular",
          formatv("the exponent {0} is below 1 (gamma or tone mapping, not a "
                  "specular exponent); give an error budget "
                  "(-fast-specular-max-abs-error=E, fastpow<max-abs-error=E>) to "
                  "transform it",
                  number(*S))
              .str());

    // The same for every constant a select or phi can give the exponent: all
    // below 1, the call is left; some, those arms stay exact behind s >= 1.
    bool KeepBelowOneExact = false;
    if (!S && !Opts.hasBudget() && !P.hasIntegerExponent()) {
      ExponentArms Arms = exponentArms(P.exponent());
      if (!Arms.Constants.empty() && Arms.allBelowOne())
        return Decision::leave(
            "NotSpecular",
            "every exponent a select or phi gives this call is below 1 (gamma or "
            "tone mapping, not a specular exponent); give an error budget "
            "(-fast-specular-max-abs-error=E, fastpow<max-abs-error=E>) to "
            "transform it");
      KeepBelowOneExact = Arms.anyBelowOne();
    }

    // Past this point double calls would be computed in single precision. An
    // integer exponent would have been a multiply chain in double: say that.
    if (Pl.IsDouble && !Opts.AllowDouble && !FMF.approxFunc()) {
      if (S && chainExponent(*S, Opts))
        return Decision::leave(
            "DoubleNotAllowed",
            formatv("a double pow with the integer exponent {0} would become {1} multiplies "
                    "in double, which round unlike pow; that needs -fast-specular-double "
                    "(fastpow<double>) or afn on the call",
                    number(*S), chainMultiplies(unsigned(*S)))
                .str());
      return Decision::leave(
          "DoubleNotAllowed",
          "double pow is computed in single precision only with "
          "-fast-specular-double (fastpow<double>) or afn on the call");
    }

    FPRange Base = computeFPRange(P.base(), SQ.getWithInstruction(P.Call));
    if (FMF.noNaNs()) // A NaN argument would make the call poison.
      Base.MayBeNaN = false;
    if (P.BaseNonNegative) // OpenCL's powr: x < 0 is outside its definition.
      Base.Lo = std::max(Base.Lo, 0.0);
    // A scene file is the user's promise about its specular calls: those
    // with a run-time exponent or one of the scene's.
    const Scene *Sc = Opts.SceneFacts ? &*Opts.SceneFacts : nullptr;
    if (Sc && (!S || Sc->hasExponent(*S))) {
      Base.Lo = std::max(Base.Lo, Sc->BaseLo);
      Base.Hi = std::min(Base.Hi, Sc->BaseHi);
      Base.MayBeNaN = false;
      Pl.FromScene = true;
    } else {
      Sc = nullptr;
    }

    // The rungs the options allow, each planned and costed; the cheapest wins
    // (without a budget there is one: the named rung, or fmul).
    std::string NoRungWhy;
    SmallVector<RungId, NumRungs> Candidates =
        candidateRungs(Opts, Pl.IsDouble, compat::targetTriple(*P.Call->getModule()),
                       Ty->isVectorTy(), NoRungWhy);
    if (Candidates.empty())
      return Decision::leave("NoRungWithinBudget", NoRungWhy);
    // The cheapest scalar form for the target: outside loops, a constant
    // exponent below 256 may take the paper's integer datapath instead of the
    // default fmul (same segments, same bound; no conversions between the
    // integer and float registers), where the target's costs say it is
    // cheaper. In loops fmul stays: it is the one that vectorizes well.
    if (!Opts.Rung && !Opts.hasBudget() && !Pl.IsDouble && !InLoop && !Ty->isVectorTy() &&
        S && *S < PaperCore.ExponentLimit && Candidates.size() == 1 &&
        Candidates[0] == RungId::Fmul &&
        compat::targetTriple(*P.Call->getModule()).getArch() != Triple::UnknownArch)
      Candidates.push_back(RungId::Paper);
    // A polynomial rung also has its fused form where the target has fast FMA:
    // the cheaper of the two is emitted.
    bool FastFMA = hasFastFMA(TTI, Ty, *P.Call->getModule());
    std::optional<Decision> Best, FirstLeft;
    for (RungId R : Candidates)
      for (bool Fused : {false, true}) {
        if (Fused && (!rung(R).Poly || !FastFMA))
          continue;
        Plan Candidate = Pl;
        Candidate.Fused = Fused;
        Decision D =
            planWithRung(P, Candidate, Base, S, KeepBelowOneExact, Sc, R, Opts, costedPlan);
        if (D.MissedName) {
          if (!FirstLeft)
            FirstLeft = std::move(D);
        } else if (!Best || D.P.FastCost < Best->P.FastCost) {
          Best = std::move(D);
        }
      }
    return Best ? std::move(*Best) : std::move(*FirstLeft);
  };

  // Exponents that need no approximation at all.
  if (S) {
    Pl.Exponent = *S;
    if (*S == 0) {
      Pl.How = Strategy::FoldToOne;
      return Decision::take(Pl);
    }
    // x^1 and x^2 are exact (LLVM itself makes x * x of pow(x, 2)); longer
    // chains round, which double calls allow only with permission.
    bool ChainAllowed = !Pl.IsDouble || *S <= 2 || Opts.AllowDouble || FMF.approxFunc();
    if (ChainAllowed && chainExponent(*S, Opts)) {
      Plan Chain = Pl;
      Chain.How = Strategy::Chain;
      Chain.ChainN = unsigned(*S);
      // Where the Fastpow instruction may take the call, the chain competes
      // with it; elsewhere it is the cheapest exact form.
      if (Pl.IsDouble || Ty->isVectorTy() || !Opts.XFastpow ||
          !compat::targetTriple(*P.Call->getModule()).isRISCV())
        return Decision::take(Chain);
      return chainOrInstruction(std::move(Chain), planApproximation(), *P.Call->getFunction(),
                                Ctx);
    }
  }
  return planApproximation();
}

} // namespace fastpow
