//===- lib/Plan.cpp - What fastpow will do with one call -------------------===//

#include "Plan.h"
#include "CallCost.h"

#include "llvm/ADT/SmallString.h"
#include "llvm/ADT/SmallVector.h"
#include "llvm/Support/Format.h"
#include "llvm/Support/raw_ostream.h"

#include <cmath>
#include <initializer_list>

using namespace llvm;

namespace fastpow {

static char bit(bool B) { return B ? '1' : '0'; }

std::string scalarCostText(const Plan &Pl) {
  return "the scalar sequence would cost " + std::to_string(std::lround(Pl.FastCost)) +
         " against the call's " + std::to_string(std::lround(Pl.CallCost)) + " on " +
         Pl.CostFamily + " (reciprocal throughput)" + marginText(Pl.MinGain, Pl.CostCalibrated);
}

static void encodeFacts(raw_ostream &OS, const SiteFacts &F) {
  OS << bit(F.BaseMayBeNegative) << bit(F.BaseMayBeAboveOne) << bit(F.BaseMayBeNaN)
     << bit(F.BaseMayBeSubnormal) << bit(F.BaseMayBeZero) << bit(F.BaseMayBeOne)
     << bit(F.ExponentMayBeZero) << bit(F.ZeroUnderflows);
}

std::string encodePlan(const Plan &Pl) {
  SmallString<96> Text;
  raw_svector_ostream OS(Text);
  OS << "how=" << int(Pl.How) << ";double=" << bit(Pl.IsDouble)
     << ";const=" << bit(Pl.ExponentIsConstant) << ";s=" << format("%a", Pl.Exponent)
     << ";fixed=" << Pl.Fixed << ";chain=" << Pl.ChainN << ";rung=" << int(Pl.Rung)
     << ";wide=" << bit(Pl.Wide) << ";fused=" << bit(Pl.Fused) << ";guard=" << bit(Pl.GuardLow) << bit(Pl.GuardHigh)
     << bit(Pl.GuardNaN) << bit(Pl.GuardExponent) << bit(Pl.GuardExponentAtLeastOne)
     << bit(Pl.GuardExponentAboveZero)
     << ";facts=";
  encodeFacts(OS, Pl.Facts);
  OS << ";domain=" << bit(Pl.DomainFastPath) << ";dfacts=";
  encodeFacts(OS, Pl.DomainFacts);
  return std::string(Text);
}

std::optional<Plan> decodePlan(StringRef Text) {
  Plan Pl;
  auto Bits = [](StringRef V, std::initializer_list<bool *> List) {
    SmallVector<bool *, 8> Out(List);
    if (V.size() != Out.size() || V.find_first_not_of("01") != StringRef::npos)
      return false;
    for (size_t I = 0; I < Out.size(); ++I)
      *Out[I] = V[I] == '1';
    return true;
  };
  auto Facts = [&](StringRef V, SiteFacts &F) {
    return Bits(V, {&F.BaseMayBeNegative, &F.BaseMayBeAboveOne, &F.BaseMayBeNaN,
                    &F.BaseMayBeSubnormal, &F.BaseMayBeZero, &F.BaseMayBeOne,
                    &F.ExponentMayBeZero, &F.ZeroUnderflows});
  };
  unsigned Fields = 0;
  while (!Text.empty()) {
    auto [Field, Rest] = Text.split(';');
    Text = Rest;
    auto [K, V] = Field.split('=');
    unsigned N;
    bool Ok = true;
    if (K == "how")
      Ok = !V.getAsInteger(10, N) && N <= unsigned(Strategy::Total) && (Pl.How = Strategy(N), true);
    else if (K == "double")
      Ok = Bits(V, {&Pl.IsDouble});
    else if (K == "const")
      Ok = Bits(V, {&Pl.ExponentIsConstant});
    else if (K == "s")
      Ok = !V.getAsDouble(Pl.Exponent);
    else if (K == "fixed")
      Ok = !V.getAsInteger(10, Pl.Fixed);
    else if (K == "chain")
      Ok = !V.getAsInteger(10, Pl.ChainN);
    else if (K == "rung")
      // Vector variants: never a target rung, whose units are scalar.
      Ok = !V.getAsInteger(10, N) && N < NumRungs && !Rungs[N].targetOnly() &&
           (Pl.Rung = RungId(N), true);
    else if (K == "wide")
      Ok = Bits(V, {&Pl.Wide});
    else if (K == "fused")
      Ok = Bits(V, {&Pl.Fused});
    else if (K == "guard")
      Ok = Bits(V, {&Pl.GuardLow, &Pl.GuardHigh, &Pl.GuardNaN, &Pl.GuardExponent,
                    &Pl.GuardExponentAtLeastOne, &Pl.GuardExponentAboveZero});
    else if (K == "facts")
      Ok = Facts(V, Pl.Facts);
    else if (K == "domain")
      Ok = Bits(V, {&Pl.DomainFastPath});
    else if (K == "dfacts")
      Ok = Facts(V, Pl.DomainFacts);
    else
      Ok = false;
    if (!Ok)
      return std::nullopt;
    ++Fields;
  }
  if (Fields != 13)
    return std::nullopt;
  return Pl;
}

} // namespace fastpow
