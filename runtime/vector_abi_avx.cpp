//===- runtime/vector_abi_avx.cpp - x86 'c' vector variants (8 lanes) -----===//
//
// Compiled with -mavx alone (runtime/CMakeLists.txt): the x86 vector function
// ABI's ISA 'c', which GCC calls from loops it vectorizes for that ISA.
// The masked variants' mask is a vector like the arguments (a lane is active when nonzero).
//
//===----------------------------------------------------------------------===//

#include "vector_abi.h"

#define FASTPOW_ENTRY_POINT(NAME, BODY) \
  FASTPOW_VECTOR_VARIANT(c, 8, , fastpow::vabi::Bodies<8>::Real, NAME, BODY)
#include "fastpow/VectorVariants.def"
