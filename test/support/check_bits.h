/* What the C checks of compiled code share (test/gcc, test/fortran): a
 * float's bits and back, and one seeded xorshift generator, so that each
 * check draws the same inputs on every machine. */
#ifndef FASTPOW_TEST_CHECK_BITS_H
#define FASTPOW_TEST_CHECK_BITS_H

#include <stdint.h>
#include <string.h>

static inline uint32_t bits(float F) {
  uint32_t B;
  memcpy(&B, &F, 4);
  return B;
}

static inline float fromBits(uint32_t B) {
  float F;
  memcpy(&F, &B, 4);
  return F;
}

static uint64_t Rng = 0x9E3779B97F4A7C15ull;
static inline uint32_t rnd(void) {
  Rng ^= Rng >> 12;
  Rng ^= Rng << 25;
  Rng ^= Rng >> 27;
  return (uint32_t)((Rng * 0x2545F4914F6CDD1Dull) >> 32);
}

#endif
