// A call whose result feeds the next iteration's base (the report's latency
// chain) is in a loop LoopShape.h asks about reductions only in simplified
// form: in the early run, before LoopSimplify, the reduction analysis is
// not asked, which once crashed the compiler here.
// RUN: %clang-fastpow -O3 -mllvm -fast-specular -mllvm -fast-specular-cost-model=false -S -emit-llvm -o - %s | FileCheck %s

#include <math.h>
#define CLAMP01(d) fmaxf(fminf((d), 1.f), 0.f)

// CHECK-LABEL: define {{.*}} @chain(
// CHECK:       ret float
float chain(float c, float s, int n) {
  for (int i = 0; i < n; ++i)
    c = 0.25f + 0.5f * powf(CLAMP01(c), s);
  return c;
}
