//===- runtime/vector_abi_sse2.cpp - x86 'b' vector variants (4 lanes) -----===//
//
// Compiled with -msse2 alone (runtime/CMakeLists.txt): the x86 vector function
// ABI's ISA 'b', which GCC calls from loops it vectorizes for that ISA.
// The masked variants' mask is a vector like the arguments (a lane is active when nonzero).
//
//===----------------------------------------------------------------------===//

#include "vector_abi.h"

#define FASTPOW_ENTRY_POINT(NAME, BODY) \
  FASTPOW_VECTOR_VARIANT(b, 4, , fastpow::vabi::Bodies<4>::Real, NAME, BODY)
#include "fastpow/VectorVariants.def"
