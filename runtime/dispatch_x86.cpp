//===- runtime/dispatch_x86.cpp - The float entry points, by CPU ----------===//
//
// Each float entry point of fastpow/VectorVariants.def is an ifunc: on a CPU
// with AVX-512VL its lane form in lane_avx512.cpp, with SSE4.1 the one in
// lane_sse41.cpp, else the scalar one in fastpow.cpp (built with
// FASTPOW_LANE_DISPATCH, which names it fastpow_scalar_<name>). Every form
// computes the same bits (the vector variants' lanes are the scalar
// function's: VectorAbiTest, test/gcc). The dynamic loader resolves each
// once, before the program runs; a call then costs what a call through the
// PLT does.
//
//===----------------------------------------------------------------------===//

extern "C" {

using EntryPoint = float (*)(float, float);

#define FASTPOW_ENTRY_POINT(NAME, BODY)                                                     \
  float fastpow_scalar_##NAME(float, float);                                                \
  float fastpow_lane_sse41_##NAME(float, float);                                            \
  float fastpow_lane_avx512_##NAME(float, float);                                           \
  __attribute__((visibility("hidden"))) EntryPoint fastpow_resolve_##NAME() {                                            \
    __builtin_cpu_init();                                                                   \
    if (__builtin_cpu_supports("avx512vl"))                                                 \
      return fastpow_lane_avx512_##NAME;                                                    \
    if (__builtin_cpu_supports("sse4.1"))                                                   \
      return fastpow_lane_sse41_##NAME;                                                     \
    return fastpow_scalar_##NAME;                                                           \
  }                                                                                         \
  float NAME(float, float) __attribute__((ifunc("fastpow_resolve_" #NAME)));
#include "fastpow/VectorVariants.def"

} // extern "C"
