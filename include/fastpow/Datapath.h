//===- fastpow/Datapath.h - The single description of Fastpow ---*- C++ -*-===//
//
// The Fastpow algorithm of Kwon, Park and Kyung, written once as a sequence
// of 32/64-bit integer operations over an abstract "Ops" backend. The runtime
// instantiates it with plain integers (fastpow/ScalarOps.h) and the pass with
// an IRBuilder (lib/IRBuilderOps.h), so the reference and the emitted IR are
// the same function by construction; tests then prove it bit for bit.
//
// An Ops backend provides the types Word (32-bit lane), Wide (64-bit lane),
// Bool, and: lit, litWide, add, sub, band, bor, lshr, shl, lshrVar, shlVar,
// umin, ult, eq, select, mulWide, lshrWide, ultWide, trunc, and
// intToFloatBits (the bits of a non-negative int converted to float, exact
// below 2^24), and name (labels a value for IR readers; returns it).
// Arithmetic wraps
// modulo 2^32 (2^64 for Wide), shift amounts are always below the width.
//
// See docs/DESIGN.md for the derivation of every constant from the paper.
//
//===----------------------------------------------------------------------===//

#ifndef FASTPOW_DATAPATH_H
#define FASTPOW_DATAPATH_H

#include <cstdint>

namespace fastpow {

namespace k {
// IEEE single fields.
constexpr uint32_t FracMask = 0x007FFFFFu;
constexpr uint32_t MagMask = 0x7FFFFFFFu;
constexpr uint32_t OneBits = 0x3F800000u; // 1.0f
constexpr uint32_t Bias = 127;
constexpr uint32_t MinNormalBits = 0x00800000u; // 2^-126
// -log2(2^-149): a subnormal's integer mantissa m gives -log2 x =
// 149 - log2 m, in 8.23 (at most 149, so 8.16 still holds it in 24 bits).
constexpr uint32_t SubnormalLog = 149u << 23;

// The two MSBs of a 23-bit fraction pick one of three segments (Fig. 5):
// [0, 0.25), [0.25, 0.75), [0.75, 1).
constexpr uint32_t SegQuarter = 1u << 21;
constexpr uint32_t SegThreeQuarters = 3u << 21;

// -log2(x) in 8.23 fixed point is (exponent.fraction) subtracted from a
// segment constant, minus/plus x>>2 (Eq. 5 and 6). The paper's +0.000002H
// and +0.000004H terms are the two's-complement carries of its inverted
// operands, so exact subtraction computes the same value.
constexpr uint32_t LogK0 = Bias << 23;                 // 7F.000000H
constexpr uint32_t LogK1 = (Bias << 23) - (1u << 19);  // 7E.F00000H
constexpr uint32_t LogK2 = (Bias << 23) - (1u << 21);  // 7E.C00000H

// 8.23 -> 8.16 before the 24x24 multiply, and the 16.32 product -> 16.23.
constexpr unsigned LogToFixedShift = 7;
constexpr unsigned ProductShift = 9;
// An integer part n >= 126 makes the biased exponent 126 - n non-positive:
// the result underflows to 0 (this subsumes the paper's 8-bit saturation).
constexpr uint64_t UnderflowProduct = uint64_t(126) << 32;
constexpr uint32_t ExpBase = 126u << 23;

// 2^eta - 1 (Eq. 8 and 9 without the hidden bit) is eta minus/plus eta>>2
// plus a segment constant: 0, 0.9375 - 1, 0.75 - 1 in 0.23 fixed point.
constexpr uint32_t ExpK0 = 0;
constexpr uint32_t ExpK1 = 0u - 0x080000u;
constexpr uint32_t ExpK2 = 0u - 0x200000u;

// Largest |x^s - pow(x, s)| over x in [0, 1], s in [0, 256), measured on
// the grid in docs/ACCURACY.md (the paper reports 0.019217 on its own grid).
constexpr double MaxAbsError = 0.0197;

// The exponent register: 8.16 fixed point, 24 bits.
constexpr unsigned FixedFracBits = 16;
constexpr uint32_t FixedMax = 0x00FFFFFFu;
} // namespace k

/// What a call site already knows; a false field lets the emitted code omit
/// the check for that case. The reference always uses the defaults.
struct SiteFacts {
  bool BaseMayBeSubnormal = true;
  bool BaseMayBeZero = true;
  bool BaseMayBeOne = true;
  bool ExponentMayBeZero = true;
};

/// v + {-q, 0, +q}[seg] + {K0, K1, K2}[seg], where q = frac >> 2 and seg is
/// chosen by the two MSBs of the 23-bit fraction `frac`. This one shape is
/// both the log2 approximation (Eq. 6) and the 2^eta approximation (Eq. 9).
template <class Ops>
typename Ops::Word threeSegments(Ops &O, typename Ops::Word V,
                                 typename Ops::Word Frac, uint32_t K0,
                                 uint32_t K1, uint32_t K2) {
  auto Quarter = O.lshr(Frac, 2);
  auto InLow = O.ult(Frac, O.lit(k::SegQuarter));
  auto InHigh = O.ult(O.lit(k::SegThreeQuarters - 1), Frac);
  auto Slope = O.select(InLow, O.sub(O.lit(0), Quarter),
                        O.select(InHigh, Quarter, O.lit(0)));
  auto Offset = O.select(InLow, O.lit(K0), O.select(InHigh, O.lit(K2), O.lit(K1)));
  return O.add(O.add(V, Slope), Offset);
}

/// The Fastpow datapath: bits of x^s for x in [0, 1] (as float bits, -0
/// included) and s in 8.16 fixed point. Total on all inputs: every integer
/// operation is defined, so any two backends agree on every bit pattern.
template <class Ops>
typename Ops::Word fastpowBits(Ops &O, typename Ops::Word X,
                               typename Ops::Word S16,
                               const SiteFacts &F = SiteFacts()) {
  auto Mag = O.name(O.band(X, O.lit(k::MagMask)), "fastpow.mag");

  // The paper's unit takes normal numbers. A subnormal x = m * 2^-149 is
  // renormalized as the float m (exact), whose -log2 is 149 less.
  auto Normal = Mag;
  auto ExtraLog = O.lit(0);
  if (F.BaseMayBeSubnormal) {
    auto IsSubnormal = O.ult(Mag, O.lit(k::MinNormalBits));
    Normal = O.name(O.select(IsSubnormal, O.intToFloatBits(Mag), Mag),
                    "fastpow.normal");
    ExtraLog = O.select(IsSubnormal, O.lit(k::SubnormalLog), O.lit(0));
  }
  auto Frac = O.name(O.band(Normal, O.lit(k::FracMask)), "fastpow.frac");

  // -log2(x) in 8.23 (Eq. 6), truncated to 8.16 for the multiplier.
  auto NegLog = O.name(threeSegments(O, O.sub(ExtraLog, Normal), Frac,
                                     k::LogK0, k::LogK1, k::LogK2),
                       "fastpow.neglog");
  auto NegLog16 = O.lshr(NegLog, k::LogToFixedShift);

  // s * -log2(x) = n + y in 16.23 (the 24x24 multiplier, shifted by 9).
  auto Product = O.name(O.mulWide(NegLog16, S16), "fastpow.product");
  auto Underflow = O.ultWide(O.litWide(k::UnderflowProduct - 1), Product);
  auto Scaled = O.trunc(O.lshrWide(Product, k::ProductShift));

  // x^s = 2^-(n+1) * 2^eta with eta = 1 - y formed by inverting y (Eq. 7).
  auto Y = O.band(Scaled, O.lit(k::FracMask));
  auto Eta = O.name(O.sub(O.lit(k::FracMask), Y), "fastpow.eta");
  auto Mantissa = O.name(threeSegments(O, Eta, Eta, k::ExpK0, k::ExpK1, k::ExpK2),
                         "fastpow.mantissa");
  // Biased exponent 126 - n in bits 30..23; n << 23 is Scaled - Y.
  auto Result = O.add(O.sub(O.lit(k::ExpBase), O.sub(Scaled, Y)), Mantissa);
  Result = O.select(Underflow, O.lit(0), Result);

  // Saturation (Section IV): x = 1 gives 1, x = 0 gives 0, s = 0 gives 1.
  if (F.BaseMayBeOne)
    Result = O.select(O.eq(X, O.lit(k::OneBits)), O.lit(k::OneBits), Result);
  if (F.BaseMayBeZero)
    Result = O.select(O.eq(Mag, O.lit(0)), O.lit(0), Result);
  if (F.ExponentMayBeZero)
    Result = O.select(O.eq(S16, O.lit(0)), O.lit(k::OneBits), Result);
  return Result;
}

/// A float exponent's bits -> 8.16 fixed point, rounded to nearest (ties
/// up), saturated to the 24-bit register, and never 0 for a positive s, so
/// that the s = 0 saturation is taken exactly when s == 0. The sign is
/// ignored and s >= 256 (NaN included) saturates: callers that must not
/// approximate there check the range themselves.
template <class Ops>
typename Ops::Word exponentToFixed(Ops &O, typename Ops::Word SBits) {
  auto Mag = O.band(SBits, O.lit(k::MagMask));
  auto Exp = O.lshr(Mag, 23);
  auto Mant = O.bor(O.band(Mag, O.lit(k::FracMask)), O.lit(1u << 23));
  // s * 2^16 = Mant * 2^(Exp - 134). Exp <= 134 in range; clamp the shift
  // to 31 so that tiny and subnormal s stay defined (they round to 0).
  auto Shift = O.umin(O.sub(O.lit(134), Exp), O.lit(31));
  auto Half = O.lshr(O.shlVar(O.lit(1), Shift), 1);
  auto Rounded = O.lshrVar(O.add(Mant, Half), Shift);
  auto Fixed = O.select(O.ult(O.lit(134), Exp), O.lit(k::FixedMax),
                        O.umin(Rounded, O.lit(k::FixedMax)));
  auto NonZero = O.select(O.eq(Mag, O.lit(0)), O.lit(0), O.lit(1));
  // umax(Fixed, NonZero) written with umin's dual.
  return O.select(O.ult(Fixed, NonZero), NonZero, Fixed);
}

} // namespace fastpow

#endif // FASTPOW_DATAPATH_H
