//===- fastpow/FloatBits.h - float <-> IEEE bits -----------------*- C++ -*-===//

#ifndef FASTPOW_FLOATBITS_H
#define FASTPOW_FLOATBITS_H

// C headers only: the runtime also builds for bare-metal targets whose
// C library (picolibc) comes without a C++ standard library.
#include <stdint.h>
#include <string.h>

namespace fastpow {

inline uint32_t bitsOf(float F) {
  uint32_t B;
  memcpy(&B, &F, sizeof B);
  return B;
}

inline float floatOf(uint32_t B) {
  float F;
  memcpy(&F, &B, sizeof F);
  return F;
}

} // namespace fastpow

#endif // FASTPOW_FLOATBITS_H
