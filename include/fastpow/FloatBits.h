//===- fastpow/FloatBits.h - float <-> IEEE bits -----------------*- C++ -*-===//

#ifndef FASTPOW_FLOATBITS_H
#define FASTPOW_FLOATBITS_H

#include <cstdint>
#include <cstring>

namespace fastpow {

inline uint32_t bitsOf(float F) {
  uint32_t B;
  std::memcpy(&B, &F, sizeof B);
  return B;
}

inline float floatOf(uint32_t B) {
  float F;
  std::memcpy(&F, &B, sizeof F);
  return F;
}

} // namespace fastpow

#endif // FASTPOW_FLOATBITS_H
