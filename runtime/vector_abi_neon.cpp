//===- runtime/vector_abi_neon.cpp - AArch64 Advanced SIMD variants --------===//
//
// The AArch64 vector function ABI's 'n' variants (4 float lanes), which GCC
// calls from loops it vectorizes: the vector procedure call standard
// (q8-q23 preserved), a masked variant's mask a vector of 32-bit lanes.
//
//===----------------------------------------------------------------------===//

#include "vector_abi.h"

#if defined(__aarch64__)
#define FASTPOW_ENTRY_POINT(NAME, BODY)                                                      \
  FASTPOW_VECTOR_VARIANT(n, 4, __attribute__((aarch64_vector_pcs)),                          \
                         fastpow::vabi::Bodies<4>::Word, NAME, BODY)
#include "fastpow/VectorVariants.def"
#endif
