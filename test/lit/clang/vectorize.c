// The emitted sequence is branch-free and leaves the loop to the vectorizer:
// the loop calls the module's shared sequence (SharedSequences.h) a vector
// at a time, whose variant the vectorizer picked is written at the end.
// RUN: %clang-fastpow -O3 -mllvm -fast-specular -Rpass=loop-vectorize -S -emit-llvm -o - %s 2>%t.remarks | FileCheck %s
// RUN: FileCheck --check-prefix=VEC %s < %t.remarks
// REQUIRES: x86_64

#include <math.h>

static inline float clamp01(float x) { return fminf(fmaxf(x, 0.f), 1.f); }

// VEC: remark: vectorized loop
// CHECK-LABEL: @shade_row(
// CHECK-NOT:   call {{.*}}@powf
// CHECK:       call <4 x float> @fastpow.seq.powf.[[SEQ:[0-9A-F]+]].N4(<4 x float> %{{.*}}, <4 x float> {{splat \(float 0x4019666660000000\)|<float 0x4019666660000000, float 0x4019666660000000, float 0x4019666660000000, float 0x4019666660000000>}})
// CHECK-NOT:   call {{.*}}@powf
// CHECK:       ret void
// CHECK:       define internal <4 x float> @fastpow.seq.powf.[[SEQ]].N4(
// No 64-bit multiply: the product is formed in float, four lanes at once.
// CHECK-NOT:   mul {{.*}}i64
// CHECK:       fmul <4 x float> %{{.*}}, {{splat \(float 0x4019666660000000\)|<float 0x4019666660000000, float 0x4019666660000000, float 0x4019666660000000, float 0x4019666660000000>}}
// CHECK-NOT:   call {{.*}}@powf
// CHECK:       ret <4 x float>
void shade_row(float *restrict out, const float *restrict in, int n) {
  for (int i = 0; i < n; ++i)
    out[i] = powf(clamp01(in[i]), 6.35f);
}

// RUN: %clang-fastpow -O3 -mllvm -fast-specular -mllvm -fast-specular-policy=total -mllvm -fast-specular-min-gain=1 -Rpass=loop-vectorize -S -o /dev/null %s 2>&1 | FileCheck %s --check-prefix=TOTAL
// Unclamped: the total form is branch-free, and the loop vectorizes. (On
// baseline x86-64 its four lanes do not clear the default margin, which
// leaves the call: min-gain=1.)
// TOTAL: vectorize.c:[[@LINE+2]]:3: remark: vectorized loop
void shade_unclamped(float *restrict out, const float *restrict in, int n) {
  for (int i = 0; i < n; ++i)
    out[i] = powf(in[i], 6.35f);
}
