// The emitted sequence is branch-free and leaves the loop to the vectorizer:
// the loop calls the module's shared sequence (SharedSequences.h) a vector
// at a time, whose variant the vectorizer picked is written at the end. In
// a module of few sites, as here, the variant is then inlined into the loop
// and what is invariant in it hoisted; in one of many, or optimized for
// size (loop-choice.c's -Os run), it stays a call.
// RUN: %clang-fastpow -O3 -mllvm -fast-specular -Rpass=loop-vectorize -S -emit-llvm -fno-discard-value-names -o - %s 2>%t.remarks | FileCheck %s --check-prefixes=CHECK,INLINED
// RUN: FileCheck --check-prefix=VEC %s < %t.remarks
// RUN: %clang-fastpow -O3 -mllvm -fast-specular -mllvm -fast-specular-inline-sites=0 -S -emit-llvm -o - %s | FileCheck %s --check-prefixes=CHECK,SHARED
// RUN: %clang-fastpow -O3 -mllvm -fast-specular -mllvm -fast-specular-inline-sites=1 -S -emit-llvm -o - %s | FileCheck %s --check-prefixes=CHECK,SHARED
// REQUIRES: x86_64

#include <math.h>

static inline float clamp01(float x) { return fminf(fmaxf(x, 0.f), 1.f); }

// VEC: remark: vectorized loop
// CHECK-LABEL: @shade_row(
// CHECK-NOT:   call {{.*}}@powf
// SHARED:      call <4 x float> @fastpow.seq.powf.[[SEQ:[0-9A-F]+]].N4(<4 x float> %{{.*}}, <4 x float> {{splat \(float 0x4019666660000000\)|<float 0x4019666660000000, float 0x4019666660000000, float 0x4019666660000000, float 0x4019666660000000>}})
// SHARED-NOT:  call {{.*}}@powf
// SHARED:      ret void
// SHARED:      define internal <4 x float> @fastpow.seq.powf.[[SEQ]].N4(
// No 64-bit multiply: the product is formed in float, four lanes at once.
// CHECK-NOT:   mul {{.*}}i64
// CHECK:       fmul <4 x float> %{{.*}}, {{splat \(float 0x4019666660000000\)|<float 0x4019666660000000, float 0x4019666660000000, float 0x4019666660000000, float 0x4019666660000000>}}
// CHECK-NOT:   call {{.*}}@powf
// SHARED:      ret <4 x float>
// INLINED-NOT: call <4 x float> @fastpow.seq.powf.{{[0-9A-F]+}}.N{{[0-9]+}}(
// INLINED:     ret void
void shade_row(float *restrict out, const float *restrict in, int n) {
  for (int i = 0; i < n; ++i)
    out[i] = powf(clamp01(in[i]), 6.35f);
}

// RUN: %clang-fastpow -O3 -mllvm -fast-specular -mllvm -fast-specular-policy=total -mllvm -fast-specular-min-gain=0.5 -Rpass=loop-vectorize -S -o /dev/null %s 2>&1 | FileCheck %s --check-prefix=TOTAL
// Unclamped: the total form is branch-free, and the loop vectorizes. (On
// baseline x86-64 its four lanes carry the model's error and do not clear
// the default margin, which leaves the call: min-gain=0.5.)
// TOTAL: vectorize.c:[[@LINE+2]]:3: remark: vectorized loop
void shade_unclamped(float *restrict out, const float *restrict in, int n) {
  for (int i = 0; i < n; ++i)
    out[i] = powf(in[i], 6.35f);
}

// A loop-invariant exponent: inlined, the guard's exponent checks go out of
// the loop, as they do from the inline form.
// INLINED-LABEL: @shade_invariant(
// INLINED:       vector.ph:
// INLINED:       fcmp {{.*}}<4 x float> %{{[^,]+}}, {{.*}}6.553600e+04
// INLINED:       vector.body:
// INLINED-NOT:   6.553600e+04
// INLINED-NOT:   call <4 x float> @fastpow.seq.powf.{{[0-9A-F]+}}.N{{[0-9]+}}(
// INLINED:       fmul <4 x float>
// INLINED-NOT:   6.553600e+04
// INLINED:       middle.block:
void shade_invariant(float *restrict out, const float *restrict in, int n, float s) {
  for (int i = 0; i < n; ++i)
    out[i] = powf(clamp01(in[i]), s);
}
