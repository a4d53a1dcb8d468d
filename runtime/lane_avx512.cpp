//===- runtime/lane_avx512.cpp - The scalar entry points in AVX-512VL lanes -===//
//
// Compiled with -mavx512vl alone (runtime/CMakeLists.txt): each float entry
// point of fastpow/VectorVariants.def in lane 0 of the 4-lane body (masks
// for the selects, broadcast constants), which dispatch_x86.cpp gives CPUs
// with AVX-512VL.
//
//===----------------------------------------------------------------------===//

#include "vector_abi.h"

#include <immintrin.h>

#define FASTPOW_ENTRY_POINT(NAME, BODY) FASTPOW_LANE_ENTRY_POINT(avx512, NAME, BODY)
#include "fastpow/VectorVariants.def"
