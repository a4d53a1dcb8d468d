//===- runtime/vector_abi.h - The vector-function ABI variants' bodies -----===//
//
// Each float entry point of fastpow.h that a loop would call, on Lanes lanes:
// Datapath.h over VectorOps, so each lane gets the scalar entry point's bits.
// Included by one file per instruction set (vector_abi_<isa>.cpp), each
// compiled for that ISA alone, which defines the mangled names a vectorizer
// calls (_ZGV<isa><mask><lanes>vv_<name>, the x86 and AArch64 vector
// function ABIs) with FASTPOW_VECTOR_VARIANT below, for the list in fastpow/VectorVariants.def.
//
//===----------------------------------------------------------------------===//

#ifndef FASTPOW_RUNTIME_VECTOR_ABI_H
#define FASTPOW_RUNTIME_VECTOR_ABI_H

#include "fastpow/Datapath.h"
#include "fastpow/VectorOps.h"

namespace fastpow {
namespace vabi {

// Each body is inlined into its entry points (a call in between would
// cost the one-element entry points a fifth of their time).
#define FASTPOW_BODY __attribute__((always_inline)) static

template <unsigned Lanes> struct Bodies {
  using Ops = VectorOps<Lanes>;
  using Real = typename Ops::Real;
  using Word = typename Ops::Word;

  // The fmul and paper cores saturate at once (Datapath.h's saturateAtOnce):
  // the same bits, three cycles shorter.
  FASTPOW_BODY Real fmul(Real X, Real S) {
    Ops O;
    Word XB = O.realToBits(X);
    Word Core = fastpowFmulBits(O, XB, S, SaturatedAfter);
    return O.bitsToReal(saturateAtOnce(O, Core, O.eq(XB, O.lit(k::OneBits)), O.bitsAreZero(XB),
                                       O.realIsZero(S)));
  }
  FASTPOW_BODY Real paper(Real X, Real S) { // fastpowf: s to 8.16, the paper's datapath
    Ops O;
    Word XB = O.realToBits(X), S16 = exponentToFixed(O, O.realToBits(S));
    Word Core = fastpowBits(O, XB, S16, SaturatedAfter);
    return O.bitsToReal(saturateAtOnce(O, Core, O.eq(XB, O.lit(k::OneBits)), O.bitsAreZero(XB),
                                       O.eq(S16, O.lit(0))));
  }
  // On its fast path's domain the total form is the fmul core's: a vector
  // of such lanes (clamped bases, a positive exponent) takes that body, a
  // sixth of the branch-free form's cost (fastpow_frontends_bench).
  FASTPOW_BODY Real total(Real X, Real S) {
    Ops O;
    Word XB = O.realToBits(X), SB = O.realToBits(S);
    if (__builtin_expect(O.allTrue(totalIsFmul(O, XB, SB)), 1))
      return fmul(X, S);
    return O.bitsToReal(fastpowTotalBits(O, XB, SB));
  }
  template <const PolyRung &Rung> FASTPOW_BODY Real poly(Real X, Real S) {
    Ops O;
    return O.bitsToReal(fastpowPolyBits(O, O.realToBits(X), S, Rung));
  }
};

} // namespace vabi
} // namespace fastpow

/// The unmasked and masked variants of one entry point for one ISA letter
/// and lane count, \p ATTR on each (AArch64: the vector PCS) and \p MASK the
/// masked variants' last parameter (ignored: every lane is computed, and the
/// functions have no side effects).
#define FASTPOW_VECTOR_VARIANT(ISA, LANES, ATTR, MASK, NAME, BODY)                          \
  extern "C" ATTR fastpow::vabi::Bodies<LANES>::Real _ZGV##ISA##N##LANES##vv_##NAME(         \
      fastpow::vabi::Bodies<LANES>::Real X, fastpow::vabi::Bodies<LANES>::Real S) {          \
    return fastpow::vabi::Bodies<LANES>::BODY(X, S);                                         \
  }                                                                                          \
  extern "C" ATTR fastpow::vabi::Bodies<LANES>::Real _ZGV##ISA##M##LANES##vv_##NAME(         \
      fastpow::vabi::Bodies<LANES>::Real X, fastpow::vabi::Bodies<LANES>::Real S, MASK) {    \
    return fastpow::vabi::Bodies<LANES>::BODY(X, S);                                         \
  }
#if defined(__x86_64__)
#include <immintrin.h>

namespace fastpow {
namespace vabi {
/// One element in lane 0 of the 4-lane body. The other lanes compute 0 to
/// the power 1, a pair inside every body's fast path (the total form tests
/// all lanes for its domain), so that a body's test of every lane is lane 0's.
template <Bodies<4>::Real (*Body)(Bodies<4>::Real, Bodies<4>::Real)>
__attribute__((always_inline)) inline float inLaneZero(float X, float S) {
  using Real = Bodies<4>::Real;
  __m128 Exponent = _mm_move_ss(_mm_set1_ps(1.0f), _mm_set_ss(S));
  return Body(Real(_mm_set_ss(X)), Real(Exponent))[0];
}
} // namespace vabi
} // namespace fastpow
#endif

/// The scalar entry point \p NAME computed in lane 0 of the 4-lane body,
/// for the ISA \p ISA that dispatch_x86.cpp picks: in vector registers it
/// is shorter than the scalar code, whose integer steps fill the integer
/// register file (runtime/CMakeLists.txt).
#define FASTPOW_LANE_ENTRY_POINT(ISA, NAME, BODY)                                           \
  extern "C" float fastpow_lane_##ISA##_##NAME(float X, float S) {                          \
    return fastpow::vabi::inLaneZero<&fastpow::vabi::Bodies<4>::BODY>(X, S);                 \
  }

// A file defines every entry point of fastpow/VectorVariants.def for its ISA
// by defining FASTPOW_ENTRY_POINT(NAME, BODY) as FASTPOW_VECTOR_VARIANT for
// its letter and lanes, then including the list.

#endif // FASTPOW_RUNTIME_VECTOR_ABI_H
