//===- fastpow/VectorOps.h - Fixed-width SIMD backend for Datapath.h -*- C++ -*-===//
//
// Evaluates the Fastpow datapath on Lanes lanes at once with GCC's vector
// extensions (GCC and clang): the runtime's vector-function ABI variants
// (runtime/vector_abi.cpp) are Datapath.h over this backend, so each lane
// gets exactly the bits ScalarOps gives (every operation is the same exact
// modular or IEEE operation, lane by lane). Bool is a lane mask (0 or -1).
// Which instructions the code becomes is the compiler's, for the target of
// the function it is used in.
//
//===----------------------------------------------------------------------===//

#ifndef FASTPOW_VECTOROPS_H
#define FASTPOW_VECTOROPS_H

#include <math.h> // (C headers only: FloatBits.h)
#include <stdint.h>
#include <string.h>

namespace fastpow {
namespace vec {
// The vector types of one width and their lane conversions. Spelled out
// per width: GCC 12 mishandles vector_size that depends on a template
// parameter (and __builtin_convertvector on such types); VectorOpsOf takes
// them as a class.
#define FASTPOW_VECTOR_TYPES(L)                                                              \
  struct Lanes##L {                                                                          \
    static constexpr unsigned Count = L;                                                     \
    typedef uint32_t Word __attribute__((vector_size(4 * L)));                               \
    typedef int32_t SWord __attribute__((vector_size(4 * L)));                               \
    typedef uint64_t Wide __attribute__((vector_size(8 * L)));                               \
    typedef int64_t SWide __attribute__((vector_size(8 * L)));                               \
    typedef float Real __attribute__((vector_size(4 * L)));                                  \
    static Wide widen(Word A) { return __builtin_convertvector(A, Wide); }                   \
    static Word narrow(Wide A) { return __builtin_convertvector(A, Word); }                  \
    static SWord narrowMask(SWide A) { return __builtin_convertvector(A, SWord); }           \
    static Real toFloat(SWord A) { return __builtin_convertvector(A, Real); }                \
    static SWord toInt(Real A) { return __builtin_convertvector(A, SWord); }                 \
  };
FASTPOW_VECTOR_TYPES(4)
FASTPOW_VECTOR_TYPES(8)
FASTPOW_VECTOR_TYPES(16)
#undef FASTPOW_VECTOR_TYPES
template <unsigned L> struct LanesOf;
template <> struct LanesOf<4> { using Type = Lanes4; };
template <> struct LanesOf<8> { using Type = Lanes8; };
template <> struct LanesOf<16> { using Type = Lanes16; };
} // namespace vec

/// Datapath.h's operations on the vector types of \p Types (vec::LanesN).
template <class Types> struct VectorOpsOf {
  static constexpr unsigned Lanes = Types::Count;
  using Word = typename Types::Word;
  using SWord = typename Types::SWord;
  using Wide = typename Types::Wide;
  using Bool = typename Types::SWord; // A lane mask: 0 or -1.
  using Real = typename Types::Real;

  static Word lit(uint32_t V) { return Word{} + V; }
  static Wide litWide(uint64_t V) { return Wide{} + V; }
  static Word add(Word A, Word B) { return A + B; }
  static Word sub(Word A, Word B) { return A - B; }
  static Word band(Word A, Word B) { return A & B; }
  static Word bor(Word A, Word B) { return A | B; }
  static Word bxor(Word A, Word B) { return A ^ B; }
  static Word ashr(Word A, unsigned N) { return Word(SWord(A) >> int(N)); }
  static Bool andB(Bool A, Bool B) { return A & B; }
  static Bool orB(Bool A, Bool B) { return A | B; }
  static Bool xorB(Bool A, Bool B) { return A ^ B; }
  static Bool notB(Bool A) { return ~A; }
  static Word lshr(Word A, unsigned N) { return A >> N; }
  static Word shl(Word A, unsigned N) { return A << N; }
  // ScalarOps shifts by N < 32 only (Datapath.h's counts); so do these.
  static Word lshrVar(Word A, Word N) { return A >> N; }
  static Word shlVar(Word A, Word N) { return A << N; }
  static Word umin(Word A, Word B) { return A < B ? A : B; }
  static Word smax(Word A, Word B) { return SWord(A) < SWord(B) ? B : A; }
  static Word sabs(Word A) { return SWord(A) < 0 ? Word{} - A : A; }
  static Bool ult(Word A, Word B) { return Bool(A < B); }
  static Bool slt(Word A, Word B) { return Bool(SWord(A) < SWord(B)); }
  static Bool eq(Word A, Word B) { return Bool(A == B); }
  static Word select(Bool C, Word T, Word F) { return C ? T : F; }
  static Wide mulWide(Word A, Word B) { return Types::widen(A) * Types::widen(B); }
  static Wide lshrWide(Wide A, unsigned N) { return A >> N; }
  static Bool ultWide(Wide A, Wide B) { return Types::narrowMask(A < B); }
  static Word trunc(Wide A) { return Types::narrow(A); }
  template <class T> static T name(T A, const char *) { return A; }
  static Word intToFloatBits(Word A) { return realToBits(toReal(A)); }
  static Real litReal(float V) { return Real{} + V; }
  static Real toReal(Word A) { return Types::toFloat(SWord(A)); }
  static Real bitsToReal(Word A) { return Real(A); }
  static Real fmul(Real A, Real B) { return A * B; }
  static Real fabs(Real A) { return bitsToReal(realToBits(A) & 0x7FFFFFFFu); }
  static Real minReal(Real A, float C) { return A < C ? A : litReal(C); }
  static Real maxReal(Real A, float C) { return A > C ? A : litReal(C); }
  static Real fsubFrom(float C, Real A) { return C - A; }
  static Real fsub(Real A, Real B) { return A - B; }
  static Real faddConst(Real A, float C) { return A + C; }
  static Real fmaConst(Real A, Real X, float C) { // (fused rungs only: lane by lane)
    Real R;
    for (unsigned I = 0; I < Lanes; ++I)
      R[I] = fmaf(A[I], X[I], C);
    return R;
  }
  static Real fmulConst(Real A, float C) { return A * C; }
  static Bool realAbsBelow(Real A, float C) { return Bool((A < C) & (A > -C)); }
  static Real selectReal(Bool C, Real T, Real F) { return C ? T : F; }
  static Word realToBits(Real A) { return Word(A); }
  // In range (Datapath.h clamps first): the conversion truncates, as C's.
  static Word truncToWord(Real A) { return Word(Types::toInt(A)); }
  static Word roundToWord(Real A) { // (exponent conversions only: lane by lane)
    Word R;
    for (unsigned I = 0; I < Lanes; ++I)
      R[I] = uint32_t(int32_t(roundf(A[I])));
    return R;
  }
  static Bool realIsZero(Real A) { return Bool(A == 0.0f); }
  static Bool bitsAreZero(Word A) { return Bool(bitsToReal(A) == 0.0f); }
  // Whether every lane of a mask is set (for a branch around a vector body).
  static bool allTrue(Bool M) {
    bool All = true;
    for (unsigned I = 0; I < Lanes; ++I)
      All &= M[I] != 0;
    return All;
  }
  static Word recipBits(Word A) { return realToBits(1.0f / bitsToReal(A)); }
};

/// Lanes: 4, 8 or 16.
template <unsigned Lanes> using VectorOps = VectorOpsOf<typename vec::LanesOf<Lanes>::Type>;

} // namespace fastpow

#endif // FASTPOW_VECTOROPS_H
