// RVV's half of scalable.c (SVE's): RVV loops vectorize at a scalable width: the guard's cold call,
// the shared sequence and the loop choice each have a masked scalable
// variant beside the fixed ones (VectorVariants.h). Every loop shape of the
// bench and the exec test, as LLVM vectorizes the same loop with the
// sequence inline: vscale x 4 floats, one SVE register, RVV's LMUL 2.
// (Without the variants the guarded loops stay scalar: "the loop did not
// vectorize".) The VFABI names RVV's variants from LLVM 22 on.
//
// RUN: %clang-fastpow --target=riscv64-linux-gnu -march=rv64gcv -O3 -mllvm -fast-specular -S -o /dev/null %s -Rpass=loop-vectorize -Rpass-missed=fastpow 2>&1 | FileCheck %s --check-prefixes=CHECK,SCALABLE
// RUN: %clang-fastpow --target=riscv64-linux-gnu -mcpu=spacemit-x60 -O3 -mllvm -fast-specular -S -o /dev/null %s -Rpass=loop-vectorize -Rpass-missed=fastpow 2>&1 | FileCheck %s --check-prefixes=CHECK,SCALABLE
// RUN: %clang-fastpow --target=riscv64-linux-gnu -mcpu=sifive-x280 -O3 -mllvm -fast-specular -S -o /dev/null %s -Rpass=loop-vectorize -Rpass-missed=fastpow 2>&1 | FileCheck %s --check-prefixes=CHECK,SCALABLE
// REQUIRES: riscv-registered-target, llvm22
//
// The masked SVE variant is the one the vectorizer calls; finalize expands
// it, so no variant survives.

float powf(float, float);
static inline float clamp01(float x) { return __builtin_fmaxf(__builtin_fminf(x, 1.f), 0.f); }

// CHECK-NOT: remark: {{.*}} left 'powf'
// SCALABLE:  scalable-rvv.c:[[@LINE+2]]:{{.*}} vectorized loop (vectorization width: vscale x 4,

void clamped(float *restrict o, const float *restrict a, int n) { for (int i = 0; i < n; ++i) o[i] = powf(clamp01(a[i]), 6.35f); }
// SCALABLE:  scalable-rvv.c:[[@LINE+2]]:{{.*}} vectorized loop (vectorization width: vscale x 4,

void invariant(float *restrict o, const float *restrict a, int n, float s) { for (int i = 0; i < n; ++i) o[i] = powf(clamp01(a[i]), s); }
// SCALABLE:  scalable-rvv.c:[[@LINE+2]]:{{.*}} vectorized loop (vectorization width: vscale x 4,

void per_element(float *restrict o, const float *restrict a, const int *restrict m, const float *sh, int n) { for (int i = 0; i < n; ++i) o[i] = powf(clamp01(a[i]), sh[m[i]]); }
// SCALABLE:  scalable-rvv.c:[[@LINE+2]]:{{.*}} vectorized loop (vectorization width: vscale x 4,

void below_only(float *restrict o, const float *restrict a, int n) { for (int i = 0; i < n; ++i) o[i] = powf(__builtin_fmaxf(a[i], 0.f), 23.7f); }
// SCALABLE:  scalable-rvv.c:[[@LINE+2]]:{{.*}} vectorized loop (vectorization width: vscale x 4,

void int35(float *restrict o, const float *restrict a, int n) { for (int i = 0; i < n; ++i) o[i] = powf(clamp01(a[i]), 35.f); }
// SCALABLE:  scalable-rvv.c:[[@LINE+2]]:{{.*}} vectorized loop (vectorization width: vscale x 4,

void unclamped(float *restrict o, const float *restrict a, int n) { for (int i = 0; i < n; ++i) o[i] = powf(a[i], 20.3f); }
// CHECK-NOT: remark: {{.*}} left 'powf'

// IR-LABEL: define {{.*}} @invariant(
// IR:       fmul <vscale x 4 x float>
// IR:       call <vscale x 4 x float> @fastpow.seq.powf.{{[0-9A-F]+}}.Mx.lanes(<vscale x 4 x float>
// IR-NOT:   @fastpow.{{.*}}.Mx(
// IR-LABEL: define internal <vscale x 4 x float> @fastpow.seq.powf.{{[0-9A-F]+}}.Mx.lanes(
// IR:       extractelement <vscale x 4 x i1>
// IR:       call float @powf(
// IR:       call i32 @llvm.vscale.i32()
