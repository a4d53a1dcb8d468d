//===- runtime/lane_sse41.cpp - The scalar entry points in SSE4.1 lanes ---===//
//
// Compiled with -msse4.1 alone (runtime/CMakeLists.txt): each float entry
// point of fastpow/VectorVariants.def in lane 0 of the 4-lane body, which
// dispatch_x86.cpp gives CPUs with SSE4.1 and without AVX-512VL.
//
//===----------------------------------------------------------------------===//

#include "vector_abi.h"

#include <immintrin.h>

#define FASTPOW_ENTRY_POINT(NAME, BODY) FASTPOW_LANE_ENTRY_POINT(sse41, NAME, BODY)
#include "fastpow/VectorVariants.def"
