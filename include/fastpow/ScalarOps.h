//===- fastpow/ScalarOps.h - Host-integer backend for Datapath.h -*- C++ -*-===//
//
// Evaluates the Fastpow datapath on host integers. This is the reference:
// every operation is the exact modular operation Datapath.h specifies.
//
//===----------------------------------------------------------------------===//

#ifndef FASTPOW_SCALAROPS_H
#define FASTPOW_SCALAROPS_H

#include "fastpow/FloatBits.h"

#include <math.h> // (C headers only: FloatBits.h)
#include <stdint.h>

namespace fastpow {

struct ScalarOps {
  using Word = uint32_t;
  using Wide = uint64_t;
  using Bool = bool;
  using Real = float;

  static Word lit(uint32_t V) { return V; }
  static Wide litWide(uint64_t V) { return V; }
  static Word add(Word A, Word B) { return A + B; }
  static Word sub(Word A, Word B) { return A - B; }
  static Word band(Word A, Word B) { return A & B; }
  static Word bor(Word A, Word B) { return A | B; }
  static Word bxor(Word A, Word B) { return A ^ B; }
  // C++17 leaves >> of a negative to the implementation; GCC and clang
  // define it as the arithmetic shift, one instruction (spelled out, it
  // was four on the scalar entry points' path).
  static_assert((-8 >> 1) == -4, "an arithmetic >> of negative integers");
  static Word ashr(Word A, unsigned N) { return Word(int32_t(A) >> N); }
  // Every operand is already computed: no short circuit, so no branch.
  static Bool andB(Bool A, Bool B) { return A & B; }
  static Bool orB(Bool A, Bool B) { return A | B; }
  static Bool xorB(Bool A, Bool B) { return A != B; }
  static Bool notB(Bool A) { return !A; }
  static Word lshr(Word A, unsigned N) { return A >> N; }
  static Word shl(Word A, unsigned N) { return A << N; }
  static Word lshrVar(Word A, Word N) { return A >> N; }
  static Word shlVar(Word A, Word N) { return A << N; }
  static Word umin(Word A, Word B) { return A < B ? A : B; }
  static Word smax(Word A, Word B) { return int32_t(A) < int32_t(B) ? B : A; }
  static Word sabs(Word A) { return int32_t(A) < 0 ? 0u - A : A; }
  static Bool ult(Word A, Word B) { return A < B; }
  static Bool slt(Word A, Word B) { return int32_t(A) < int32_t(B); }
  static Bool eq(Word A, Word B) { return A == B; }
  static Word select(Bool C, Word T, Word F) { return C ? T : F; }
  static Wide mulWide(Word A, Word B) { return Wide(A) * Wide(B); }
  static Wide lshrWide(Wide A, unsigned N) { return A >> N; }
  static Bool ultWide(Wide A, Wide B) { return A < B; }
  static Word trunc(Wide A) { return Word(A); }
  static Word name(Word A, const char *) { return A; }
  static Wide name(Wide A, const char *) { return A; }
  static Real name(Real A, const char *) { return A; }
  static Word intToFloatBits(Word A) { return bitsOf(float(int32_t(A))); }
  static Real litReal(float V) { return V; }
  static Real toReal(Word A) { return float(int32_t(A)); }
  static Real bitsToReal(Word A) { return floatOf(A); }
  static Real fmul(Real A, Real B) { return A * B; }
  static Real fabs(Real A) { return fabsf(A); }
  static Real minReal(Real A, float C) { return A < C ? A : C; }
  static Real maxReal(Real A, float C) { return A > C ? A : C; }
  static Real fsubFrom(float C, Real A) { return C - A; }
  static Real fsub(Real A, Real B) { return A - B; }
  static Real faddConst(Real A, float C) { return A + C; }
  static Real fmaConst(Real A, Real X, float C) { return fmaf(A, X, C); }
  static Real fmulConst(Real A, float C) { return A * C; }
  static Bool realAbsBelow(Real A, float C) { return A < C && A > -C; }
  static Real selectReal(Bool C, Real T, Real F) { return C ? T : F; }
  static Word realToBits(Real A) { return bitsOf(A); }
  static Word truncToWord(Real A) { return Word(int32_t(A)); }
  static Word roundToWord(Real A) { return Word(int32_t(roundf(A))); }
  static Bool realIsZero(Real A) { return A == 0.0f; }
  static Bool bitsAreZero(Word A) { return floatOf(A) == 0.0f; }
  static Word recipBits(Word A) { return bitsOf(1.0f / floatOf(A)); }
};

} // namespace fastpow

#endif // FASTPOW_SCALAROPS_H
