// A shared sequence is compiled for its callers' target: a target("avx2")
// function's loop passes 8 lanes in one ymm register, and its helper must
// read them there. Callers of different targets get helpers of their own.
// RUN: %clang-fastpow -O2 -mllvm -fast-specular -mllvm -fast-specular-inline-sites=0 -S -emit-llvm -o - %s | FileCheck %s
// Inlined (a module of few sites), each loop holds its own target's lanes.
// RUN: %clang-fastpow -O2 -mllvm -fast-specular -S -emit-llvm -o - %s | FileCheck %s --check-prefix=INLINED
// REQUIRES: x86_64

#include <math.h>

// CHECK-LABEL: define {{.*}} @shade_avx2(
// CHECK:       call <8 x float> @fastpow.seq.powf.[[AVX2:[0-9A-F]+]].N8(
// The exponent's guard sends failing lanes to libm through one cold call a
// vector, out of line, so that the loop's registers are spilled around it
// alone, not around each library call.
// INLINED-LABEL: define {{.*}} @shade_avx2(
// INLINED-NOT:   call <{{.*}}@fastpow.seq.powf.{{[0-9A-F]+}}.N{{[0-9]+}}(
// INLINED:       fmul <8 x float>
// INLINED:       call <8 x float> @fastpow.seq.powf.[[AVX2L:[0-9A-F]+]].N8.lanes(
// INLINED-NOT:   call <{{.*}}@fastpow.seq.powf.{{[0-9A-F]+}}.N{{[0-9]+}}(
// INLINED:       ret void
__attribute__((target("avx2,fma"))) void shade_avx2(float *restrict o, const float *restrict x,
                                                   float s, int n) {
  for (int i = 0; i < n; ++i)
    o[i] = powf(fminf(fmaxf(x[i], 0.f), 1.f), s);
}

// CHECK-LABEL: define {{.*}} @shade_base(
// CHECK:       call <4 x float> @fastpow.seq.powf.[[BASE:[0-9A-F]+]].N4(
// INLINED-LABEL: define {{.*}} @shade_base(
// INLINED-NOT:   call <{{.*}}@fastpow.seq.powf.{{[0-9A-F]+}}.N{{[0-9]+}}(
// INLINED:       fmul <4 x float>
// INLINED-NOT:   call <{{.*}}@fastpow.seq.powf.{{[0-9A-F]+}}.N{{[0-9]+}}(
// INLINED:       ret void
// INLINED-NOT:   define {{.*}}@fastpow.seq.powf.{{[0-9A-F]+}}.N{{[0-9]+}}(
// INLINED:       define internal <8 x float> @fastpow.seq.powf.[[AVX2L]].N8.lanes({{.*}}) #[[LANES:[0-9]+]]
// INLINED:       call float @powf(
// INLINED:       attributes #[[LANES]] = { cold noinline
void shade_base(float *restrict o, const float *restrict x, float s, int n) {
  for (int i = 0; i < n; ++i)
    o[i] = powf(fminf(fmaxf(x[i], 0.f), 1.f), s);
}

// CHECK:       define internal <8 x float> @fastpow.seq.powf.[[AVX2]].N8({{.*}}) #[[AVX2ATTR:[0-9]+]]
// CHECK:       define internal <4 x float> @fastpow.seq.powf.[[BASE]].N4({{.*}}) #[[BASEATTR:[0-9]+]]
// CHECK:       attributes #[[AVX2ATTR]] = {{{.*}}"target-features"="{{[^"]*}}+avx2
// CHECK:       attributes #[[BASEATTR]] = {{{.*}}"target-cpu"="x86-64"
