//===- runtime/vector_abi_avx512.cpp - x86 'e' vector variants (16 lanes) -----===//
//
// Compiled with -mavx512f alone (runtime/CMakeLists.txt): the x86 vector function
// ABI's ISA 'e', which GCC calls from loops it vectorizes for that ISA.
// The masked variants' mask is a 16-bit lane mask in an integer register.
//
//===----------------------------------------------------------------------===//

#include "vector_abi.h"

#define FASTPOW_ENTRY_POINT(NAME, BODY) \
  FASTPOW_VECTOR_VARIANT(e, 16, , unsigned, NAME, BODY)
#include "fastpow/VectorVariants.def"
