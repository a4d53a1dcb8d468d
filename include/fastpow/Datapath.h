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
// bxor, ashr, umin, smax, sabs (|a| of a signed word), ult, slt, eq, select, andB, orB, xorB, notB (on Bools), mulWide,
// lshrWide, ultWide, trunc, intToFloatBits (the bits of a non-negative int
// converted to float, exact below 2^24), recipBits (the bits of 1.0f / x),
// and name (labels a value for IR readers; returns it). The fmul core also
// uses a float type Real: toReal (signed int to float, rounded to nearest),
// fmul, fabs, minReal(a, c) (a < c ? a : c, so c for a NaN a), truncToWord (float
// to signed int, toward zero; only ever given values in [0, 2^31)),
// roundToWord (the same, rounded half away from zero),
// maxReal(a, c) (a > c ? a : c), realToBits, fsubFrom(c, a), faddConst,
// fmulConst, fsub, realAbsBelow(a, c) (|a| < c), selectReal, realIsZero, bitsAreZero (the float the bits encode is +-0), bitsToReal,
// and litReal.
// Arithmetic wraps
// modulo 2^32 (2^64 for Wide), shift amounts are always below the width.
//
// See docs/DESIGN.md for the derivation of every constant from the paper.
//
//===----------------------------------------------------------------------===//

#ifndef FASTPOW_DATAPATH_H
#define FASTPOW_DATAPATH_H

#include <stdint.h> // (C headers only: FloatBits.h)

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

// An integer part n >= 126 of s * -log2(x) makes the biased exponent
// 126 - n non-positive: the result underflows to 0 (this subsumes the
// paper's 8-bit saturation). See Core for the multiplier's formats.
constexpr uint64_t UnderflowProduct = uint64_t(126) << 32;
constexpr uint32_t ExpBase = 126u << 23;

// 2^eta - 1 (Eq. 8 and 9 without the hidden bit) is eta minus/plus eta>>2
// plus a segment constant: 0, 0.9375 - 1, 0.75 - 1 in 0.23 fixed point.
constexpr uint32_t ExpK0 = 0;
constexpr uint32_t ExpK1 = 0u - 0x080000u;
constexpr uint32_t ExpK2 = 0u - 0x200000u;
// Where the first and third lines of 2^eta meet: q = -ExpK2 / 2.
constexpr uint32_t ExpFold = 0x100000u;

// The segment cores' exponent limit (the fmul and wide rungs', Rungs.h):
// from 65536 on, the log's last-ulp error next to 1 times s outgrows the
// bound. 65536.0f's bits.
constexpr uint32_t FmulExponentLimitBits = 0x47800000u;

// Largest |x^s - pow(x, s)| over x in [0, 1], s in [0, 256), measured on
// the grid in docs/ACCURACY.md (the paper reports 0.019217 on its own grid).
constexpr double MaxAbsError = 0.0197;

} // namespace k

/// What a call site already knows; a false field lets the emitted code omit
/// the check for that case. The reference always uses the defaults.
struct SiteFacts {
  bool BaseMayBeNegative = true; // Below -0 (the [0, 1] datapaths: a mask).
  bool BaseMayBeAboveOne = true; // |x| > 1, infinities included.
  bool BaseMayBeNaN = true;
  bool BaseMayBeSubnormal = true;
  bool BaseMayBeZero = true;
  bool BaseMayBeOne = true;
  bool ExponentMayBeZero = true;
  // x = +-0 is left to the underflow (s >= 1 and no renormalization: the
  // log of 0 is 127, times s past 126); BaseMayBeZero is then false. The
  // fmul core takes |product| for it, so a -0 whose magnitude mask a later
  // pass dropped (its log reads negative) underflows as +0 does.
  bool ZeroUnderflows = false;
  // For a constant exponent (fmul core): fmulUnderflowLog(s), the least log
  // whose product underflows, or 0. The log is clamped to it (one unsigned
  // min) instead of the product (|product| and a min): the same bits, and a
  // -0 that lost its mask (a huge unsigned log) underflows too.
  uint32_t UnderflowLog = 0;
};

/// v + {-q, 0, +q}[seg] + {K0, K1, K2}[seg], where q = frac >> 2 and seg is
/// chosen by the two MSBs of the 23-bit fraction `frac`. This one shape is
/// both the log2 approximation (Eq. 6) and the 2^eta approximation (Eq. 9).
/// Both are convex in frac (slopes -5/4, -1, -3/4 and 3/4, 1, 5/4), and with
/// the truncated q the three lines meet exactly at the segment boundaries,
/// so the segment's line is the largest of the three: two smax replace the
/// compares and selects (tested against the literal form for every frac).
template <class Ops>
typename Ops::Word threeSegments(Ops &O, typename Ops::Word V,
                                 typename Ops::Word Frac, uint32_t K0,
                                 uint32_t K1, uint32_t K2) {
  auto Quarter = O.lshr(Frac, 2);
  // (Operands that emit instructions are built one statement each, so the
  // emitted order does not depend on the host compiler's argument order.)
  auto Falling = O.sub(O.lit(K0), Quarter);
  auto FirstTwo = O.smax(Falling, O.lit(K1));
  auto Rising = O.add(Quarter, O.lit(K2));
  auto Offset = O.smax(FirstTwo, Rising);
  return O.add(V, Offset);
}

/// threeSegments as the paper writes it: the segment picked by compares.
/// Kept as the specification the max-of-lines form is tested against.
template <class Ops>
typename Ops::Word threeSegmentsBySelect(Ops &O, typename Ops::Word V,
                                         typename Ops::Word Frac, uint32_t K0,
                                         uint32_t K1, uint32_t K2) {
  auto Quarter = O.lshr(Frac, 2);
  auto InLow = O.ult(Frac, O.lit(k::SegQuarter));
  auto InHigh = O.ult(O.lit(k::SegThreeQuarters - 1), Frac);
  auto NegQuarter = O.sub(O.lit(0), Quarter);
  auto HighSlope = O.select(InHigh, Quarter, O.lit(0));
  auto Slope = O.select(InLow, NegQuarter, HighSlope);
  auto Offset = O.select(InLow, O.lit(K0), O.select(InHigh, O.lit(K2), O.lit(K1)));
  return O.add(O.add(V, Slope), Offset);
}

/// The multiplier: the paper's 24x24 one (8.16 log times an 8.16 exponent,
/// s < 256), or a wide one (the full 8.23 log times a 16.16 exponent,
/// s < 65536) for exponents beyond 8 integer bits. Both yield n + y in 16.23.
struct Core {
  unsigned LogShift;     // 8.23 log -> multiplier input.
  unsigned ProductShift; // Product -> 16.23.
  uint32_t FixedMax;     // Largest exponent register value.
  double ExponentLimit;  // Exponents below this fit the register.
};
inline constexpr Core PaperCore{7, 9, 0x00FFFFFFu, 256.0};
inline constexpr Core WideCore{0, 16, 0xFFFFFFFFu, 65536.0};

/// The fmul core multiplies in float instead: the 8.23 log converted to
/// float times s itself, clamped to 126 * 2^23 and truncated back to 16.23.
/// No exponent register and no 64-bit multiply (which vector units lack),
/// it takes s below 65536 like the wide core (the log's last-ulp error next
/// to 1, times s, limits it; the total form goes beyond), and the log keeps all 23
/// fraction bits. Float rounding moves T by at most 2^-17 of itself.
constexpr float FmulProductLimit = float(126u << 23);

/// The bits of |x|. Where no base below -0 reaches the datapath the sign
/// needs no mask: the only sign-set bases in [0, 1] are -0 (and, under DAZ,
/// negative subnormals), which the x == 0 case takes (a float compare), or
/// whose log reads negative and whose product underflows all the same
/// (ZeroUnderflows), or which the facts rule out with 0 itself.
template <class Ops>
typename Ops::Word magnitude(Ops &O, typename Ops::Word X, const SiteFacts &F) {
  if (!F.BaseMayBeNegative)
    return X;
  return O.name(O.band(X, O.lit(k::MagMask)), "fastpow.mag");
}

/// How a datapath renormalizes a subnormal base.
enum class Renormalize {
  // As the paper's unit and the RTL: the integer m of x = m * 2^-149
  // converted to float, 149 added to its log; defined for every float.
  ByConversion,
  // The float cores' one multiply: |x| * 2^23 is exact for x in [0, 1],
  // normal unless x is 0, and its bits are x's with 23 more in the
  // exponent field, so its log gives x's bit for bit (23 folded into the
  // segment constants). Beyond 2^104 it overflows: [0, 1] only.
  ByMultiply,
};

/// -log2(x) in 8.23 for the magnitude bits of a float in [0, 1] (Eq. 6).
template <class Ops>
typename Ops::Word negLogOfFloat(Ops &O, typename Ops::Word Mag, const SiteFacts &F,
                                 Renormalize How = Renormalize::ByConversion) {
  if (F.BaseMayBeSubnormal && How == Renormalize::ByMultiply) {
    auto Normal = O.name(O.realToBits(O.fmulConst(O.bitsToReal(Mag), 0x1p23f)),
                         "fastpow.normal");
    auto Frac = O.name(O.band(Normal, O.lit(k::FracMask)), "fastpow.frac");
    const uint32_t Extra = 23u << 23;
    return O.name(threeSegments(O, O.sub(O.lit(0), Normal), Frac, k::LogK0 + Extra,
                                k::LogK1 + Extra, k::LogK2 + Extra),
                  "fastpow.neglog");
  }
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
  return O.name(threeSegments(O, O.sub(ExtraLog, Normal), Frac, k::LogK0,
                              k::LogK1, k::LogK2),
                "fastpow.neglog");
}

/// 2^-T for T = n + y in 16.23 fixed point, n < 126: 2^eta rebuilt into
/// the exponent and mantissa fields (Eq. 7 to 10).
template <class Ops>
typename Ops::Word twoToMinus(Ops &O, typename Ops::Word Scaled) {
  // x^s = 2^-(n+1) * 2^eta with eta = 1 - y formed by inverting y (Eq. 7).
  // The paper's fields, biased exponent 126 - n over the mantissa eta +
  // offset(eta), sum to (ExpBase - (Scaled - y)) + ((FracMask - y) +
  // offset), which is (ExpBase + FracMask - Scaled) + offset: y cancels.
  // offset = max(-q, ExpK1, q + ExpK2) with q = eta >> 2 (Eq. 9): the
  // two outer lines meet at q = ExpFold, so their maximum is |q - ExpFold|
  // - ExpFold, and ExpK1 + ExpFold is the middle segment's floor. q -
  // ExpFold is formed from the top: y's 23 bits shifted up and inverted
  // (eta), the sign bit flipped (eta - 2^22), shifted down arithmetically.
  // (No subtraction that codegen would turn into a three-instruction
  // absolute difference.)
  auto High = O.name(O.shl(Scaled, 9), "fastpow.y");
  auto Centred = O.bxor(High, O.lit(0x7FFFFFFFu));
  auto Distance = O.sabs(O.ashr(Centred, 11));
  auto Offset = O.smax(Distance, O.lit(k::ExpK1 + k::ExpFold));
  auto Fields = O.sub(O.lit(k::ExpBase + k::FracMask - k::ExpFold), Scaled);
  return O.name(O.add(Fields, Offset), "fastpow.bits");
}

/// 2^-(s * L) with the fixed-point multiplier of \p C; 0 where the result
/// has no normal encoding.
template <class Ops>
typename Ops::Word powOfNegLog(Ops &O, typename Ops::Word LogIn,
                               typename Ops::Word S, const Core &C) {
  // s * -log2(x) = n + y in 16.23.
  auto Product = O.name(O.mulWide(LogIn, S), "fastpow.product");
  uint64_t UnderflowAt = uint64_t(126) << (23 + C.ProductShift);
  auto Underflow = O.ultWide(O.litWide(UnderflowAt - 1), Product);
  auto Scaled = O.trunc(O.lshrWide(Product, C.ProductShift));
  return O.select(Underflow, O.lit(0), twoToMinus(O, Scaled));
}

/// For a constant s > 0, the least 8.23 log L whose product fl(fl(L) * s)
/// reaches FmulProductLimit (the product grows with L), or 0 where no L
/// below 2^31 does.
inline uint32_t fmulUnderflowLog(float S) {
  auto Reaches = [S](uint32_t L) { return float(L) * S >= FmulProductLimit; };
  if (!(S > 0) || !Reaches(0x7FFFFFFFu))
    return 0;
  uint32_t Lo = 0, Hi = 0x7FFFFFFFu;
  while (Lo < Hi) {
    uint32_t Mid = Lo + (Hi - Lo) / 2;
    if (Reaches(Mid))
      Hi = Mid;
    else
      Lo = Mid + 1;
  }
  return Lo;
}

/// 2^-(s * L) with the fmul core: L in 8.23, s a float >= 0.
template <class Ops>
typename Ops::Word powOfNegLogFmul(Ops &O, typename Ops::Word NegLog,
                                   typename Ops::Real S, const SiteFacts &F) {
  if (F.UnderflowLog) {
    // The log clamped where the product reaches the limit: the product then
    // stays below 2^31 and at least the limit exactly where it underflows.
    auto Log = O.umin(NegLog, O.lit(F.UnderflowLog));
    auto Product = O.name(O.fmul(O.toReal(Log), S), "fastpow.product");
    auto Scaled = O.name(O.truncToWord(Product), "fastpow.t");
    // Non-negative: a signed order, one compare on every vector unit.
    auto Underflow = O.slt(O.lit((126u << 23) - 1), Scaled);
    return O.select(Underflow, O.lit(0), twoToMinus(O, Scaled));
  }
  auto LogValue = O.toReal(NegLog);
  auto Product = O.name(O.fmul(LogValue, S), "fastpow.product");
  if (F.ZeroUnderflows)
    Product = O.fabs(Product);
  auto Clamped = O.minReal(Product, FmulProductLimit);
  auto Scaled = O.name(O.truncToWord(Clamped), "fastpow.t");
  // n >= 126: clamped, the product is the limit exactly (one compare for
  // equality, where an unsigned order takes two on AVX2 and SSE).
  auto Underflow = O.eq(Scaled, O.lit(126u << 23));
  return O.select(Underflow, O.lit(0), twoToMinus(O, Scaled));
}

/// Saturation (Section IV): x = 1 gives 1, x = 0 gives 0, s = 0 gives 1, in
/// increasing precedence (so 0^0 = 1). The tests are callables, built only
/// where the facts leave the case open. x = +-0 is tested as a float compare,
/// not on the magnitude's bits: later passes may drop the sign mask where
/// they take the sign bit for clear, and -0 can still arrive (an nsz max, or
/// x86's maxss for a select), so the sequence may not depend on that mask.
template <class Ops, class IsOneFn, class IsZeroFn, class SIsZeroFn>
typename Ops::Word saturate(Ops &O, typename Ops::Word Result, IsOneFn IsOne,
                            IsZeroFn IsZero, SIsZeroFn SIsZero,
                            const SiteFacts &F) {
  if (F.BaseMayBeOne)
    Result = O.select(IsOne(), O.lit(k::OneBits), Result);
  if (F.BaseMayBeZero)
    Result = O.select(IsZero(), O.lit(0), Result);
  if (F.ExponentMayBeZero)
    Result = O.select(SIsZero(), O.lit(k::OneBits), Result);
  return Result;
}

/// saturate's three cases, every one open, as one select after the
/// datapath: the same bits (x == 1 and x == +-0 exclude each other, and
/// s == 0 wins), with the tests and the value beside the datapath instead
/// of three selects after it. For the runtime's vector bodies, whose
/// selects are one instruction each; the datapath then takes
/// SaturatedAfter, under which saturate adds nothing.
template <class Ops>
typename Ops::Word saturateAtOnce(Ops &O, typename Ops::Word Result,
                                  typename Ops::Bool IsOne, typename Ops::Bool IsZero,
                                  typename Ops::Bool SIsZero) {
  auto ToOne = O.orB(SIsZero, IsOne);
  auto Special = O.orB(ToOne, IsZero);
  auto Value = O.select(ToOne, O.lit(k::OneBits), O.lit(0));
  return O.select(Special, Value, Result);
}
inline constexpr SiteFacts SaturatedAfter = [] {
  SiteFacts F;
  F.BaseMayBeOne = F.BaseMayBeZero = F.ExponentMayBeZero = false;
  return F;
}();

/// The Fastpow datapath: bits of x^s for x in [0, 1] (as float bits, -0
/// included) and s in the core's fixed point (8.16 for the paper's core).
/// Total on all inputs: every integer operation is defined, so any two
/// backends agree on every bit pattern.
template <class Ops>
typename Ops::Word fastpowBits(Ops &O, typename Ops::Word X,
                               typename Ops::Word S,
                               const SiteFacts &F = SiteFacts(),
                               const Core &C = PaperCore) {
  auto NegLog = negLogOfFloat(O, magnitude(O, X, F), F);
  auto Result = powOfNegLog(O, O.lshr(NegLog, C.LogShift), S, C);
  return saturate(
      O, Result, [&] { return O.eq(X, O.lit(k::OneBits)); },
      [&] { return O.bitsAreZero(X); }, [&] { return O.eq(S, O.lit(0)); }, F);
}

/// 2^-T for a signed T = s * -log2|x| (the total form, any finite nonzero
/// x and any s; \p SNeg: s < 0): the fmul core's product clamped on both
/// sides. Below -128 the result overflows to +inf. For s > 0 (so |x| < 1)
/// it is the fmul core's: T >= 126 underflows to +0. For s < 0 (|x| > 1)
/// results under 2^-64 are formed 2^64 larger and scaled back by one
/// multiply, so that subnormal results round as the hardware rounds them
/// (and flush where it flushes). (For s > 0 and T in [64, 126) the scaled
/// form gives the same bits: the fields' sum is linear in T.)
template <class Ops>
typename Ops::Word powOfNegLogSigned(Ops &O, typename Ops::Real NegLog,
                                     typename Ops::Real S, typename Ops::Bool SNeg) {
  const uint32_t Bias = 129u << 23; // T + Bias is never negative.
  auto Product = O.name(O.fmul(NegLog, S), "fastpow.product");
  auto Below = O.minReal(Product, float(190u << 23));
  auto Clamped = O.maxReal(Below, -float(129u << 23));
  auto T = O.name(O.truncToWord(Clamped), "fastpow.t");
  auto Biased = O.add(T, O.lit(Bias));
  auto Overflow = O.ult(Biased, O.lit(1u << 23));                              // T < -128
  auto Tiny = O.andB(SNeg, O.ult(O.lit(Bias + (64u << 23) - 1), Biased));       // T >= 64
  auto Underflow = O.andB(O.notB(SNeg), O.ult(O.lit(Bias + (126u << 23) - 1), Biased));
  auto Shifted = O.select(Tiny, O.sub(T, O.lit(64u << 23)), T);
  auto R = twoToMinus(O, Shifted);
  // Only the tiny lanes reach the multiply (the others give it +0): their
  // products are subnormal, which costs a microcode assist on many cores.
  auto TinyOnly = O.select(Tiny, R, O.lit(0));
  auto Scaled = O.fmul(O.bitsToReal(TinyOnly), O.litReal(0x1p-64f));
  R = O.select(Tiny, O.realToBits(Scaled), R);
  R = O.select(Underflow, O.lit(0), R);
  return O.select(Overflow, O.lit(0x7F800000u), R);
}

/// The fmul core's datapath: bits of x^s for x in [0, 1] (float bits, -0
/// included) and a float s >= 0 (the pass keeps s below 65536). The same log and 2^eta
/// segments as fastpowBits; only the multiply differs.
template <class Ops>
typename Ops::Word fastpowFmulBits(Ops &O, typename Ops::Word X,
                                   typename Ops::Real S,
                                   const SiteFacts &F = SiteFacts()) {
  auto NegLog = negLogOfFloat(O, magnitude(O, X, F), F, Renormalize::ByMultiply);
  auto Result = powOfNegLogFmul(O, NegLog, S, F);
  return saturate(
      O, Result, [&] { return O.eq(X, O.lit(k::OneBits)); },
      [&] { return O.bitsAreZero(X); }, [&] { return O.realIsZero(S); }, F);
}

/// A polynomial rung of the accuracy ladder (fastpow/Rungs.h): the same
/// three steps (log2 of the mantissa, a multiply by s, 2^frac built into the
/// float fields), each step a polynomial in float instead of three
/// segments. Coefficients from tools/report/fit_polynomials.py.
struct PolyRung {
  const float *Log; // log2(1 + t) = t * (Log[0] + t * (Log[1] + ...)).
  unsigned LogTerms;
  const float *Exp; // 2^-y = Exp[0] + y * (Exp[1] + ...), y in [0, 1).
  unsigned ExpTerms;
};

namespace poly {
// log2 on m in [sqrt(1/2), sqrt 2): the mantissa's reduction boundary.
constexpr uint32_t ReductionBits = 0x3F3504F3u;
inline constexpr float Log3[] = {1.4441770315170288f, -0.7511351108551025f,
                                 0.4496099054813385f};
inline constexpr float Log4[] = {1.4421656131744385f, -0.7257110476493835f,
                                 0.5142492651939392f, -0.31600260734558105f};
inline constexpr float Log5[] = {1.4426462650299072f, -0.7205549478530884f,
                                 0.4853065609931946f, -0.3908926844596863f,
                                 0.2547520399093628f};
inline constexpr float Log6[] = {1.4427021741867065f, -0.7211706638336182f,
                                 0.47976619005203247f, -0.36756858229637146f,
                                 0.31878790259361267f, -0.20084312558174133f};
inline constexpr float Exp2[] = {1.0f, -0.6698830127716064f, 0.16988301277160645f};
inline constexpr float Exp3[] = {1.0f, -0.6914218068122864f, 0.23055578768253326f,
                                 -0.039133984595537186f};
inline constexpr float Exp4[] = {1.0f, -0.6930558681488037f, 0.23940567672252655f,
                                 -0.053127679973840714f, 0.006777873262763023f};
} // namespace poly

inline constexpr PolyRung Poly3Rung{poly::Log3, 3, poly::Exp2, 3};
inline constexpr PolyRung Poly4Rung{poly::Log4, 4, poly::Exp3, 4};
inline constexpr PolyRung Poly5Rung{poly::Log5, 5, poly::Exp4, 5};
inline constexpr PolyRung Poly6Rung{poly::Log6, 6, poly::Exp4, 5};

/// C[0] + X * (C[1] + X * (...)) by Horner's rule, one multiply and one add
/// a term, each rounded; or \p Fused, one fused multiply-add a term, rounded
/// once (fmaf, correctly rounded everywhere, so both backends still agree).
/// (Pairing the terms in X^2 halves the dependent chain, but its rounding
/// breaks monotonicity by an ulp next to the log's reduction boundary; this
/// order keeps it.)
template <class Ops>
typename Ops::Real polynomial(Ops &O, typename Ops::Real X, const float *C,
                              unsigned Terms, bool Fused) {
  auto Acc = O.litReal(C[Terms - 1]);
  for (unsigned I = Terms - 1; I-- > 0;)
    Acc = Fused ? O.fmaConst(Acc, X, C[I]) : O.faddConst(O.fmul(Acc, X), C[I]);
  return Acc;
}

/// -log2(x) as a float for the magnitude bits of x in [0, 1]: the exponent
/// k and m in [sqrt(1/2), sqrt 2) with x = 2^k m, so that t = m - 1 is exact
/// and small next to 1, where the log must be accurate relative to itself
/// (x^s = 2^(s log2 x) multiplies its error by s).
template <class Ops>
typename Ops::Real negLogPoly(Ops &O, typename Ops::Word Mag,
                              const SiteFacts &F, const PolyRung &R, bool Fused) {
  auto Normal = Mag;
  auto ExtraLog = O.lit(0);
  if (F.BaseMayBeSubnormal) { // As in negLogOfFloat, by multiply.
    Normal = O.name(O.realToBits(O.fmulConst(O.bitsToReal(Mag), 0x1p23f)),
                    "fastpow.normal");
    ExtraLog = O.lit(23);
  }
  auto K = O.ashr(O.sub(Normal, O.lit(poly::ReductionBits)), 23);
  auto MBits = O.sub(Normal, O.shl(K, 23));
  auto T = O.name(O.faddConst(O.bitsToReal(MBits), -1.0f), "fastpow.t");
  auto P = polynomial(O, T, R.Log, R.LogTerms, Fused);
  auto Log2M = O.fmul(P, T);
  auto IntPart = O.toReal(O.sub(ExtraLog, K));
  return O.name(O.fsub(IntPart, Log2M), "fastpow.neglog");
}

/// 2^-P for P = s * -log2(x) >= 0: n = trunc(P), 2^-(P - n) by the
/// polynomial (in (1/2, 1], exactly 1 and 1/2 at the ends, so the result is
/// continuous where n steps), n subtracted from its exponent field; 0 once
/// n >= 126 (no normal encoding). P is clamped to [0, 126] first, NaN to 0:
/// the only NaN product is 0 * inf, at x = 1, whose power is 1.
template <class Ops>
typename Ops::Word powOfNegLogPoly(Ops &O, typename Ops::Real NegLog,
                                   typename Ops::Real S, const PolyRung &R, bool Fused) {
  auto Product = O.name(O.fmul(NegLog, S), "fastpow.product");
  auto Clamped = O.minReal(O.maxReal(Product, 0.0f), 126.0f);
  auto N = O.name(O.truncToWord(Clamped), "fastpow.n");
  auto Y = O.fsub(Clamped, O.toReal(N)); // Exact.
  auto Q = polynomial(O, Y, R.Exp, R.ExpTerms, Fused);
  auto Bits = O.sub(O.realToBits(Q), O.shl(N, 23));
  auto Underflow = O.eq(N, O.lit(126)); // Clamped: n >= 126 is n == 126.
  return O.select(Underflow, O.lit(0), Bits);
}

/// A polynomial rung's datapath: bits of x^s for x in [0, 1] (float bits,
/// -0 included) and a float s >= 0 (any size: the log's error is relative,
/// so the bound holds for every s). x = 1 gives exactly 1 and s = 0 exactly
/// 1 without a case of their own; only x = 0 needs one (and then s = 0).
template <class Ops>
typename Ops::Word fastpowPolyBits(Ops &O, typename Ops::Word X,
                                   typename Ops::Real S, const PolyRung &R,
                                   const SiteFacts &F = SiteFacts(), bool Fused = false) {
  auto Result = powOfNegLogPoly(O, negLogPoly(O, magnitude(O, X, F), F, R, Fused), S, R, Fused);
  SiteFacts Cases = F;
  Cases.BaseMayBeOne = false;
  Cases.ExponentMayBeZero = F.ExponentMayBeZero && F.BaseMayBeZero;
  return saturate(
      O, Result, [&] { return O.eq(X, O.lit(k::OneBits)); },
      [&] { return O.bitsAreZero(X); }, [&] { return O.realIsZero(S); }, Cases);
}

/// The datapath for a double x in [0, 1], given as its high and low words,
/// with an 8.16 exponent; returns float bits. The top 23 fraction bits take
/// a float fraction's place and the integer part of -log2 x reaches 1074;
/// L >> 7 is formed as (int << 16) + (frac >> 7, arithmetic), which equals
/// the float path's L >> 7 wherever x is a normal float.
template <class Ops>
typename Ops::Word fastpowDoubleBits(Ops &O, typename Ops::Word Hi,
                                     typename Ops::Word Lo, typename Ops::Word S16,
                                     const SiteFacts &F = SiteFacts()) {
  auto Exp = O.band(O.lshr(Hi, 20), O.lit(0x7FF));
  auto HiFrac = O.band(Hi, O.lit(0xFFFFF));
  auto FracHigh = O.shl(HiFrac, 3);
  auto Frac = O.bor(FracHigh, O.lshr(Lo, 29));
  auto IntPart = O.sub(O.lit(1023), Exp);
  if (F.BaseMayBeSubnormal) {
    // A subnormal m * 2^-1074 is renormalized through the float value of
    // its leading fraction word: m's high 20 bits when nonzero (x is then
    // within a factor 2 of hi * 2^-1042), else the low word. The log comes
    // out within 1 of exact, which moves x^s by a factor 2^s: nothing at
    // the tiny s where such x^s is not already 0.
    auto IsSubnormal = O.eq(Exp, O.lit(0));
    auto HiNonZero = O.notB(O.eq(HiFrac, O.lit(0)));
    auto Lead = O.intToFloatBits(
        O.select(HiNonZero, HiFrac, O.bor(O.lshr(Lo, 1), O.lit(1))));
    auto LeadBase = O.select(HiNonZero, O.lit(1042 + 127), O.lit(1073 + 127));
    IntPart = O.select(IsSubnormal, O.sub(LeadBase, O.lshr(Lead, 23)), IntPart);
    Frac = O.select(IsSubnormal, O.band(Lead, O.lit(k::FracMask)), Frac);
  }
  Frac = O.name(Frac, "fastpow.frac");
  auto FracPart = threeSegments(O, O.sub(O.lit(0), Frac), Frac, 0,
                                k::LogK1 - k::LogK0, k::LogK2 - k::LogK0);
  auto IntPart16 = O.shl(IntPart, 16);
  auto Log16 = O.name(O.add(IntPart16, O.ashr(FracPart, PaperCore.LogShift)),
                      "fastpow.neglog16");
  auto Result = powOfNegLog(O, Log16, S16, PaperCore);
  return saturate(
      O, Result,
      [&] { return O.eq(O.bor(O.bxor(Hi, O.lit(0x3FF00000)), Lo), O.lit(0)); },
      [&] { return O.eq(O.bor(O.band(Hi, O.lit(k::MagMask)), Lo), O.lit(0)); },
      [&] { return O.eq(S16, O.lit(0)); }, F);
}

/// A float exponent's bits -> fixed point with 16 fraction bits, rounded to
/// nearest (ties up), saturated to \p FixedMax, and never 0 for s != 0, so
/// that the s = 0 saturation is taken exactly when s == 0. The sign is
/// ignored; |s| beyond the register (NaN included) saturates: callers that
/// must not approximate there check the range themselves.
template <class Ops>
typename Ops::Word exponentToFixed(Ops &O, typename Ops::Word SBits,
                                   uint32_t FixedMax = PaperCore.FixedMax) {
  auto Mag = O.band(SBits, O.lit(k::MagMask));
  auto Exp = O.lshr(Mag, 23);
  auto Mant = O.bor(O.band(Mag, O.lit(k::FracMask)), O.lit(1u << 23));
  // s * 2^16 = Mant * 2^(Exp - 134). Below 2^8 (Exp <= 134) it rounds
  // right; the shift is clamped to 31 so tiny and subnormal s stay defined
  // (they round to 0). Above, it shifts left by at most 8 (s < 2^16).
  auto Shift = O.umin(O.sub(O.lit(134), Exp), O.lit(31));
  auto Half = O.lshr(O.shlVar(O.lit(1), Shift), 1);
  auto Rounded = O.lshrVar(O.add(Mant, Half), Shift);
  // In 8.16, every s >= 256 saturates: no left shift to build.
  auto LeftOrMax = O.lit(FixedMax);
  if (FixedMax > PaperCore.FixedMax) {
    auto Left = O.shlVar(Mant, O.umin(O.sub(Exp, O.lit(134)), O.lit(8)));
    auto AboveRange = O.ult(O.lit(142), Exp);
    LeftOrMax = O.select(AboveRange, O.lit(FixedMax), Left);
  }
  auto ShiftsLeft = O.ult(O.lit(134), Exp);
  auto Scaled = O.select(ShiftsLeft, LeftOrMax, Rounded);
  auto Fixed = O.umin(Scaled, O.lit(FixedMax));
  auto NonZero = O.select(O.eq(Mag, O.lit(0)), O.lit(0), O.lit(1));
  // umax(Fixed, NonZero) written with umin's dual.
  return O.select(O.ult(Fixed, NonZero), NonZero, Fixed);
}

/// exponentToFixed for an s that a guard (or a scene) keeps in [0, 256),
/// for cores whose float unit converts with rounding: s * 2^16 is exact
/// there, and rounding half away from zero is exponentToFixed's ties-up
/// for s >= 0, so the two agree on every such float (tested for each).
/// On RISC-V this is fmul and one fcvt.w.s with rmm instead of about 20
/// integer instructions.
template <class Ops>
typename Ops::Word exponentToFixedInRange(Ops &O, typename Ops::Real S) {
  auto Rounded = O.roundToWord(O.fmulConst(S, 65536.0f));
  // A nonzero s below 2^-17 rounds to 0; it is 1, as there. (An or, not
  // a max: cores without a min/max instruction would branch.)
  auto TooSmall = O.andB(O.eq(Rounded, O.lit(0)), O.notB(O.realIsZero(S)));
  return O.bor(Rounded, O.select(TooSmall, O.lit(1), O.lit(0)));
}

/// A double exponent's register value: its float rounding's (given as
/// \p FloatBits), but at least 1 when the double itself is nonzero, so that
/// a tiny s below float's range does not read as s = 0.
template <class Ops>
typename Ops::Word doubleExponentToFixed(Ops &O, typename Ops::Word FloatBits,
                                         typename Ops::Word Hi,
                                         typename Ops::Word Lo) {
  auto Fixed = exponentToFixed(O, FloatBits, PaperCore.FixedMax);
  auto HiMag = O.band(Hi, O.lit(k::MagMask));
  auto IsZero = O.eq(O.bor(HiMag, Lo), O.lit(0));
  auto AtLeast = O.select(IsZero, O.lit(0), O.lit(1));
  return O.select(O.ult(Fixed, AtLeast), AtLeast, Fixed);
}

/// Where fastpowTotalBits is fastpowFmulBits bit for bit: x in [+0, 1] and
/// s in (0, 65536). The plugin's vector fast path (Plan.h) and the runtime's
/// entry points take the fmul datapath there; VariantsTest checks the
/// identity across the domain.
template <class Ops>
typename Ops::Bool totalIsFmul(Ops &O, typename Ops::Word X, typename Ops::Word SBits) {
  auto BaseIn = O.ult(X, O.lit(k::OneBits + 1));
  auto ExponentIn = O.ult(O.sub(SBits, O.lit(1)), O.lit(k::FmulExponentLimitBits - 1));
  return O.andB(BaseIn, ExponentIn);
}

/// pow for every float x and s (the "total" policy): the IEEE special cases
/// exactly as C's pow defines them (F.9.4.4), the approximation elsewhere,
/// through the fmul core's segments on the signed log of |x| and s.
/// Branch-free. \p F drops the handling of what the call site excludes.
template <class Ops>
typename Ops::Word fastpowTotalBits(Ops &O, typename Ops::Word X,
                                    typename Ops::Word SBits,
                                    const SiteFacts &F = SiteFacts()) {
  const uint32_t SignBit = 0x80000000u, InfBits = 0x7F800000u,
                 QNaNBits = 0x7FC00000u;
  auto Mag = O.band(X, O.lit(k::MagMask));
  auto SMag = O.band(SBits, O.lit(k::MagMask));
  auto SNeg = O.ult(O.lit(k::MagMask), SBits);
  auto SInf = O.eq(SMag, O.lit(InfBits));

  // x^s = 2^-(s * -log2|x|), the log negative above 1: no reciprocal.
  // Within 2^-7 of 1 the segments' log is off by its last ulp, which an
  // |s| of 65536 or more would multiply past the bound: there it is (d +
  // d^2/2 + d^3/3) / ln 2 with d = 1 - |x| (exact), good to float rounding
  // for every s. Below 65536 the segments stay, as in the fmul core, so
  // that on [+0, 1] with s in (0, 65536) the form is fastpowFmulBits bit
  // for bit (a vector of such lanes takes that path alone).
  auto SegmentLog = O.toReal(negLogOfFloat(O, Mag, F));
  auto D = O.fsubFrom(1.0f, O.bitsToReal(Mag));
  auto Series = O.fmul(D, O.faddConst(O.fmul(D, O.faddConst(O.fmulConst(D, 1.0f / 3), 0.5f)), 1.0f));
  auto SeriesLog = O.fmulConst(Series, float(0x1p23 / 0.69314718055994531));
  auto SBeyondFmul = O.ult(O.lit(k::FmulExponentLimitBits - 1), SMag); // |s| >= 65536
  auto NearOne = O.andB(O.realAbsBelow(D, 0x1p-7f), SBeyondFmul);
  auto NegLog = O.selectReal(NearOne, SeriesLog, SegmentLog);
  auto R = powOfNegLogSigned(O, NegLog, O.bitsToReal(SBits), SNeg);
  // |x| = 0 and |x| = inf: 0 or inf by the sign of s (s = 0 comes last).
  auto Invert = SNeg; // Which side of 1 x^(+-inf) goes to (below).
  if (F.BaseMayBeZero) {
    auto XZero = O.eq(Mag, O.lit(0));
    R = O.select(XZero, O.select(SNeg, O.lit(InfBits), O.lit(0)), R);
  }
  if (F.BaseMayBeAboveOne) {
    auto XBig = O.ult(O.lit(k::OneBits), Mag); // |x| > 1, inf, NaN.
    Invert = O.xorB(XBig, SNeg);
    auto XInf = O.eq(Mag, O.lit(InfBits));
    R = O.select(XInf, O.select(SNeg, O.lit(0), O.lit(InfBits)), R);
  }
  auto MagIsOne = O.eq(Mag, O.lit(k::OneBits));
  if (F.BaseMayBeOne) // |x| = 1: exactly 1 (its sign, for odd s, below).
    R = O.select(MagIsOne, O.lit(k::OneBits), R);

  auto XIsOne = O.eq(X, O.lit(k::OneBits));
  if (F.BaseMayBeNegative) {
    // Integer and odd exponents: the bits below the units digit are zero;
    // the units digit is odd. 2^24 and above are even integers.
    auto SExp = O.lshr(SMag, 23);
    auto SMant = O.bor(O.band(SMag, O.lit(k::FracMask)), O.lit(1u << 23));
    auto Huge = O.ult(O.lit(150), SExp);
    auto UnitsShift = O.select(Huge, O.lit(0), O.umin(O.sub(O.lit(150), SExp), O.lit(24)));
    auto Below = O.band(SMant, O.sub(O.shlVar(O.lit(1), UnitsShift), O.lit(1)));
    auto IsInt = O.eq(Below, O.lit(0));
    auto Units = O.band(O.lshrVar(SMant, UnitsShift), O.lit(1));
    auto UnitsOdd = O.eq(Units, O.lit(1));
    auto IsOdd = O.andB(O.andB(UnitsOdd, O.notB(Huge)), IsInt);
    auto XNeg = O.ult(O.lit(k::MagMask), X);
    auto Negate = O.andB(XNeg, IsOdd);
    auto Negated = O.bor(R, O.lit(SignBit));
    R = O.select(Negate, Negated, R);
    // A finite negative base to a non-integer power has no real value.
    auto NonZero = O.ult(O.lit(0), Mag);
    auto Finite = O.ult(Mag, O.lit(InfBits));
    auto NegFinite = O.andB(XNeg, O.andB(NonZero, Finite));
    auto NoRealValue = O.andB(NegFinite, O.notB(IsInt));
    R = O.select(NoRealValue, O.lit(QNaNBits), R);
  }
  // s = +-inf: 0 or inf by which side of 1 |x| is on (|x| = 1 gives 1).
  auto InfLimit = O.andB(SInf, O.notB(MagIsOne));
  auto Limit = O.select(Invert, O.lit(InfBits), O.lit(0));
  R = O.select(InfLimit, Limit, R);
  auto SNaN = O.ult(O.lit(InfBits), SMag);
  auto AnyNaN = SNaN;
  if (F.BaseMayBeNaN)
    AnyNaN = O.orB(O.ult(O.lit(InfBits), Mag), SNaN);
  R = O.select(AnyNaN, O.lit(QNaNBits), R);
  // pow(-1, +-inf) = 1, pow(+1, s) = 1 and pow(x, +-0) = 1, even for NaN.
  if (F.BaseMayBeNegative)
    R = O.select(O.andB(MagIsOne, SInf), O.lit(k::OneBits), R);
  R = O.select(XIsOne, O.lit(k::OneBits), R);
  return O.select(O.eq(SMag, O.lit(0)), O.lit(k::OneBits), R);
}

} // namespace fastpow

#endif // FASTPOW_DATAPATH_H
