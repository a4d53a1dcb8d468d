//===- runtime/fastpow.cpp - Fastpow runtime reference ---------------------===//
//
// The C entry points: Datapath.h evaluated on host integers.
//
//===----------------------------------------------------------------------===//

#include "fastpow/fastpow.h"
#include "fastpow/Chain.h"
#include "fastpow/Datapath.h"
#include "fastpow/Rungs.h"
#include "fastpow/ScalarOps.h"
#include "fastpow/XFastpow.h"

#include "fastpow/FloatBits.h"

// C headers only: FloatBits.h.
#include <math.h>
#include <string.h>

using namespace fastpow;

// Where the float entry points dispatch on the CPU (runtime/dispatch_x86.cpp),
// these are their scalar forms, for CPUs without SSE4.1.
#ifdef FASTPOW_LANE_DISPATCH
#define FASTPOW_SCALAR(NAME) fastpow_scalar_##NAME
#else
#define FASTPOW_SCALAR(NAME) NAME
#endif

namespace {
uint32_t polyBits(const PolyRung &Rung, float X, float S) {
  ScalarOps O;
  return fastpowPolyBits(O, bitsOf(X), S, Rung);
}
} // namespace

extern "C" {

uint32_t fastpow_xfastpow(uint32_t Funct3, uint32_t Rs1, uint32_t Rs2) {
  ScalarOps O;
  return xfastpow::execute(O, Funct3, Rs1, Rs2);
}

uint32_t fastpow_exponent_to_fixed(float S) {
  ScalarOps O;
  return exponentToFixed(O, bitsOf(S));
}

int fastpow_exponent_in_range(float S) { return S >= 0.0f && S < 256.0f; }

uint32_t fastpow_bits(uint32_t BaseBits, uint32_t SFixed) {
  ScalarOps O;
  return fastpowBits(O, BaseBits, SFixed);
}

float fastpow_fixed(float Base, uint32_t SFixed) {
  return floatOf(fastpow_bits(bitsOf(Base), SFixed));
}

float FASTPOW_SCALAR(fastpowf)(float Base, float S) {
  return fastpow_fixed(Base, fastpow_exponent_to_fixed(S));
}

uint32_t fastpow_exponent_to_fixed_wide(float S) {
  ScalarOps O;
  return exponentToFixed(O, bitsOf(S), WideCore.FixedMax);
}

uint32_t fastpow_wide_bits(uint32_t BaseBits, uint32_t SFixedWide) {
  ScalarOps O;
  return fastpowBits(O, BaseBits, SFixedWide, SiteFacts(), WideCore);
}

float fastpowf_wide(float Base, float S) {
  return floatOf(fastpow_wide_bits(bitsOf(Base), fastpow_exponent_to_fixed_wide(S)));
}

uint32_t fastpow_fmul_bits(uint32_t BaseBits, float S) {
  ScalarOps O;
  return fastpowFmulBits(O, BaseBits, S);
}

float FASTPOW_SCALAR(fastpowf_fmul)(float Base, float S) {
  return floatOf(fastpow_fmul_bits(bitsOf(Base), S));
}

int fastpow_rung_count(void) { return int(NumRungs); }

static bool validRung(int R) { return R >= 0 && unsigned(R) < NumRungs; }

const char *fastpow_rung_name(int R) { return validRung(R) ? Rungs[R].Name : nullptr; }

int fastpow_rung_find(const char *Name) {
  const Rung *R = Name ? findRung(Name) : nullptr;
  return R ? int(R->Id) : -1;
}

double fastpow_rung_max_abs_error(int R) { return validRung(R) ? Rungs[R].MaxAbsError : -1; }

double fastpow_rung_max_rel_error(int R) { return validRung(R) ? Rungs[R].MaxRelError : -1; }

double fastpow_rung_exponent_limit(int R) {
  return validRung(R) ? Rungs[R].ExponentLimit : 0;
}

uint32_t fastpow_rung_bits(int R, uint32_t BaseBits, float S) {
  if (!validRung(R))
    return bitsOf(NAN);
  const Rung &Row = Rungs[R];
  ScalarOps O;
  if (Row.Poly)
    return fastpowPolyBits(O, BaseBits, S, *Row.Poly);
  if (Row.Id == RungId::Fmul)
    return fastpowFmulBits(O, BaseBits, S);
  if (Row.Needs == RungNeeds::GPU) // A model of the GPU's units, not their bits.
    return S == 0.0f ? bitsOf(1.0f) : bitsOf(exp2f(S * log2f(floatOf(BaseBits))));
  // The paper rung and the instruction: 8.16, 16.16 from 256.
  if (S < PaperCore.ExponentLimit)
    return fastpow_bits(BaseBits, fastpow_exponent_to_fixed(S));
  return fastpow_wide_bits(BaseBits, fastpow_exponent_to_fixed_wide(S));
}

float fastpowf_rung(int R, float Base, float S) {
  return floatOf(fastpow_rung_bits(R, bitsOf(Base), S));
}

uint32_t fastpow_rung_bits_fused(int R, uint32_t BaseBits, float S) {
  if (!validRung(R) || !Rungs[R].Poly)
    return fastpow_rung_bits(R, BaseBits, S);
  ScalarOps O;
  return fastpowPolyBits(O, BaseBits, S, *Rungs[R].Poly, SiteFacts(), /*Fused=*/true);
}

float fastpowf_rung_fused(int R, float Base, float S) {
  return floatOf(fastpow_rung_bits_fused(R, bitsOf(Base), S));
}

double fastpow_f64_fixed(double Base, uint32_t SFixed) {
  uint64_t Bits;
  memcpy(&Bits, &Base, sizeof Bits);
  ScalarOps O;
  return double(floatOf(fastpowDoubleBits(O, uint32_t(Bits >> 32),
                                          uint32_t(Bits), SFixed)));
}

double fastpow_f64(double Base, double S) {
  uint64_t Bits;
  memcpy(&Bits, &S, sizeof Bits);
  ScalarOps O;
  uint32_t Fixed = doubleExponentToFixed(O, bitsOf(float(S)), uint32_t(Bits >> 32),
                                         uint32_t(Bits));
  return fastpow_f64_fixed(Base, Fixed);
}

float FASTPOW_SCALAR(fastpowf_poly3)(float X, float S) { return floatOf(polyBits(Poly3Rung, X, S)); }
float FASTPOW_SCALAR(fastpowf_poly4)(float X, float S) { return floatOf(polyBits(Poly4Rung, X, S)); }
float FASTPOW_SCALAR(fastpowf_poly5)(float X, float S) { return floatOf(polyBits(Poly5Rung, X, S)); }
float FASTPOW_SCALAR(fastpowf_poly6)(float X, float S) { return floatOf(polyBits(Poly6Rung, X, S)); }

float FASTPOW_SCALAR(fastpowf_total)(float X, float S) {
  ScalarOps O;
  uint32_t XB = bitsOf(X), SB = bitsOf(S);
  // The fmul core's bits on its domain, in a fifth of the time: a branch
  // that clamped bases and a positive exponent predict.
  if (__builtin_expect(totalIsFmul(O, XB, SB), 1))
    return floatOf(fastpowFmulBits(O, XB, S));
  return floatOf(fastpowTotalBits(O, XB, SB));
}

float fastpow_chain_f32(float X, unsigned N) {
  return N ? powByChain(X, N, [](float A, float B) { return A * B; }) : 1.0f;
}

double fastpow_chain_f64(double X, unsigned N) {
  return N ? powByChain(X, N, [](double A, double B) { return A * B; }) : 1.0;
}

double fastpow_max_abs_error(void) { return k::MaxAbsError; }

} // extern "C"
