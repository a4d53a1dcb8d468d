// SVE and RVV loops vectorize at a scalable width: the guard's cold call,
// the shared sequence and the loop choice each have a masked scalable
// variant beside the fixed ones (VectorVariants.h). Every loop shape of the
// bench and the exec test, as LLVM vectorizes the same loop with the
// sequence inline: vscale x 4 floats, one SVE register, RVV's LMUL 2.
// (Without the variants: "Recipe with invalid costs prevented vectorization
// at VF=(vscale x 1, vscale x 2, vscale x 4): call to fastpow.cold.powf",
// NEON's 4 lanes on SVE and a scalar loop on RVV.) The VFABI names RVV's
// variants from LLVM 22 on.
//
// RUN: %clang-fastpow --target=aarch64-linux-gnu -mcpu=neoverse-v1 -O3 -mllvm -fast-specular -S -o /dev/null %s -Rpass=loop-vectorize -Rpass-missed=fastpow 2>&1 | FileCheck %s --check-prefixes=CHECK,SCALABLE
// RUN: %clang-fastpow --target=aarch64-linux-gnu -mcpu=a64fx -O3 -mllvm -fast-specular -S -o /dev/null %s -Rpass=loop-vectorize -Rpass-missed=fastpow 2>&1 | FileCheck %s --check-prefixes=CHECK,SCALABLE
// RUN: %clang-fastpow --target=aarch64-linux-gnu -march=armv8-a -O3 -mllvm -fast-specular -S -o /dev/null %s -Rpass=loop-vectorize -Rpass-missed=fastpow 2>&1 | FileCheck %s --check-prefixes=CHECK,NEON
// RUN: %if llvm22 %{ %clang-fastpow --target=riscv64-linux-gnu -march=rv64gcv -O3 -mllvm -fast-specular -S -o /dev/null %s -Rpass=loop-vectorize -Rpass-missed=fastpow 2>&1 | FileCheck %s --check-prefixes=CHECK,SCALABLE %}
// RUN: %if llvm22 %{ %clang-fastpow --target=riscv64-linux-gnu -mcpu=spacemit-x60 -O3 -mllvm -fast-specular -S -o /dev/null %s -Rpass=loop-vectorize -Rpass-missed=fastpow 2>&1 | FileCheck %s --check-prefixes=CHECK,SCALABLE %}
// RUN: %if llvm22 %{ %clang-fastpow --target=riscv64-linux-gnu -mcpu=sifive-x280 -O3 -mllvm -fast-specular -S -o /dev/null %s -Rpass=loop-vectorize -Rpass-missed=fastpow 2>&1 | FileCheck %s --check-prefixes=CHECK,SCALABLE %}
// REQUIRES: aarch64-registered-target, riscv-registered-target
//
// The masked SVE or RVV variant is the one the vectorizer calls (RVV's with
// the vector length's active lanes); finalize expands it, so no variant
// survives.
// RUN: %clang-fastpow --target=aarch64-linux-gnu -mcpu=neoverse-v1 -O3 -mllvm -fast-specular -S -emit-llvm -o - %s | FileCheck %s --check-prefix=IR
// RUN: %if llvm22 %{ %clang-fastpow --target=riscv64-linux-gnu -march=rv64gcv -O3 -mllvm -fast-specular -S -emit-llvm -o - %s | FileCheck %s --check-prefix=IR %}

float powf(float, float);
static inline float clamp01(float x) { return __builtin_fmaxf(__builtin_fminf(x, 1.f), 0.f); }

// CHECK-NOT: remark: {{.*}} left 'powf'
// SCALABLE:  scalable.c:[[@LINE+2]]:{{.*}} vectorized loop (vectorization width: vscale x 4,
// NEON:      scalable.c:[[@LINE+1]]:{{.*}} vectorized loop (vectorization width: 4,
void clamped(float *restrict o, const float *restrict a, int n) { for (int i = 0; i < n; ++i) o[i] = powf(clamp01(a[i]), 6.35f); }
// SCALABLE:  scalable.c:[[@LINE+2]]:{{.*}} vectorized loop (vectorization width: vscale x 4,
// NEON:      scalable.c:[[@LINE+1]]:{{.*}} vectorized loop (vectorization width: 4,
void invariant(float *restrict o, const float *restrict a, int n, float s) { for (int i = 0; i < n; ++i) o[i] = powf(clamp01(a[i]), s); }
// SCALABLE:  scalable.c:[[@LINE+2]]:{{.*}} vectorized loop (vectorization width: vscale x 4,
// NEON:      scalable.c:[[@LINE+1]]:{{.*}} vectorized loop (vectorization width: 4,
void per_element(float *restrict o, const float *restrict a, const int *restrict m, const float *sh, int n) { for (int i = 0; i < n; ++i) o[i] = powf(clamp01(a[i]), sh[m[i]]); }
// SCALABLE:  scalable.c:[[@LINE+2]]:{{.*}} vectorized loop (vectorization width: vscale x 4,
// NEON:      scalable.c:[[@LINE+1]]:{{.*}} vectorized loop (vectorization width: 4,
void below_only(float *restrict o, const float *restrict a, int n) { for (int i = 0; i < n; ++i) o[i] = powf(__builtin_fmaxf(a[i], 0.f), 23.7f); }
// SCALABLE:  scalable.c:[[@LINE+2]]:{{.*}} vectorized loop (vectorization width: vscale x 4,
// NEON:      scalable.c:[[@LINE+1]]:{{.*}} vectorized loop (vectorization width: 4,
void int35(float *restrict o, const float *restrict a, int n) { for (int i = 0; i < n; ++i) o[i] = powf(clamp01(a[i]), 35.f); }
// SCALABLE:  scalable.c:[[@LINE+2]]:{{.*}} vectorized loop (vectorization width: vscale x 4,
// NEON:      scalable.c:[[@LINE+1]]:{{.*}} vectorized loop (vectorization width: 4,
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
