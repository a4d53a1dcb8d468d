// A loop that calls a `declare simd` function beside pow: the loop shape
// counts the call as one the vectorizer widens (its variants are mapped just
// before the vectorizer), so the pow is replaced, and the loop vectorizes
// with both: the sequence and the variant.
// RUN: %clang-fastpow -O3 -fopenmp-simd -march=x86-64-v3 -mllvm -fast-specular -S -emit-llvm -o - %s -Rpass=fastpow -Rpass-missed=fastpow 2>%t | FileCheck %s
// RUN: FileCheck --check-prefix=REMARK %s < %t
// REQUIRES: x86-registered-target

#pragma omp declare simd
float shade(float x, float s);

// CHECK-LABEL: @row(
// CHECK: call <8 x float> @_ZGVdN8vv_shade(
// CHECK-NOT: call {{.*}}@powf(
// CHECK: ret void
// REMARK-DAG: remark: called 'shade' in its vector form
// REMARK-DAG: remark: replaced 'powf' (lowering guarded-inline-fmul
// REMARK-NOT: left 'powf' alone
void row(float *restrict out, const float *restrict x, float s, int n) {
  for (int i = 0; i < n; ++i) {
    float c = x[i] < 0.f ? 0.f : x[i] > 1.f ? 1.f : x[i];
    out[i] = shade(c, s) + __builtin_powf(c, s);
  }
}
