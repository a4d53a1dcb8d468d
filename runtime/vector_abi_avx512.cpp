//===- runtime/vector_abi_avx512.cpp - x86 'e' vector variants (16 lanes) -----===//
//
// Compiled with -mavx512f alone (runtime/CMakeLists.txt): the x86 vector function
// ABI's ISA 'e', which GCC calls from loops it vectorizes for that ISA.
// The masked variants' mask is a 16-bit lane mask in an integer register.
//
//===----------------------------------------------------------------------===//

#include "vector_abi.h"

FASTPOW_VECTOR_VARIANTS(e, 16, , unsigned)
