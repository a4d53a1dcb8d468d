//===- runtime/fastpow.cpp - Fastpow runtime reference ---------------------===//
//
// The C entry points: Datapath.h evaluated on host integers.
//
//===----------------------------------------------------------------------===//

#include "fastpow/fastpow.h"
#include "fastpow/Datapath.h"
#include "fastpow/ScalarOps.h"

#include "fastpow/FloatBits.h"

using namespace fastpow;

extern "C" {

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

float fastpowf(float Base, float S) {
  return fastpow_fixed(Base, fastpow_exponent_to_fixed(S));
}

double fastpow_max_abs_error(void) { return k::MaxAbsError; }

} // extern "C"
