// A scalar call in a loop is taken on the condition that the loop
// vectorizes: the vectorizer decides, and fastpow-finalize keeps the
// sequence where it did and puts the call back where it did not
// (-fno-vectorize, -Os, a float reduction in C's order).
// The vector runs keep the shared sequence's variants as calls (a module of
// many sites; vectorize.c has them inlined).
// RUN: %clang-fastpow -O2 -mllvm -fast-specular -mllvm -fast-specular-inline-sites=0 -Rpass=fastpow -Rpass-missed=fastpow -S -emit-llvm -o %t.vec.ll %s 2>%t.vec.remarks
// RUN: FileCheck %s --check-prefix=VEC < %t.vec.ll
// RUN: FileCheck %s --check-prefix=VEC-REMARK < %t.vec.remarks
// RUN: FileCheck %s --check-prefix=VEC-SCALAR < %t.vec.remarks
// RUN: %clang-fastpow -O2 -fno-vectorize -fno-slp-vectorize -mllvm -fast-specular -Rpass=fastpow -Rpass-missed=fastpow -S -emit-llvm -o %t.novec.ll %s 2>%t.novec.remarks
// RUN: FileCheck %s --check-prefix=NOVEC < %t.novec.ll
// RUN: FileCheck %s --check-prefix=NOVEC-REMARK < %t.novec.remarks
// One final remark per call, kept or put back, never both:
// RUN: FileCheck %s --check-prefix=ONE < %t.vec.remarks
// RUN: FileCheck %s --check-prefix=ONE < %t.novec.remarks
// ONE-COUNT-4: remark:
// ONE-NOT:     remark:
// RUN: %clang-fastpow -Os -mllvm -fast-specular -S -emit-llvm -o - %s | FileCheck %s --check-prefix=OS
// Nothing of the choice reaches code generation.
// RUN: %clang-fastpow -O2 -mllvm -fast-specular -S -o - %s | FileCheck %s --check-prefix=ASM
// RUN: %clang-fastpow -O2 -fno-vectorize -mllvm -fast-specular -S -o - %s | FileCheck %s --check-prefix=ASM

#include <math.h>

static inline float clamp01(float x) { return fmaxf(fminf(x, 1.f), 0.f); }

// VEC-LABEL: define {{.*}} @clamped(
// VEC:       call <4 x float> @fastpow.seq.powf.{{[0-9A-F]+}}.N4(
// VEC-NOT:   fastpow.choice
// VEC-REMARK: loop-choice.c:[[@LINE+11]]:14: remark: replaced 'powf' (lowering inline-fmul, exponent 6.35{{.*}}; the loop vectorized, and per vector lane the sequence costs a fraction of that: kept in its vector body and its remainder
// NOVEC-LABEL: define {{.*}} @clamped(
// NOVEC:     call float @powf(
// At -Os the vectorizer leaves a loop that would need a scalar remainder.
// OS-LABEL:  define {{.*}} @clamped(
// OS:        call float @powf(
// NOVEC-NOT: fastpow
// NOVEC-REMARK: loop-choice.c:[[@LINE+4]]:14: remark: left 'powf' alone: the loop did not vectorize, and the scalar sequence would cost {{[0-9]+}} against the call's 35 on x86-64 (AMD and Intel) (reciprocal throughput); it must be predicted at least 1.25x faster (min-gain)
// ASM-NOT:   fastpow.choice
void clamped(float *restrict out, const float *restrict in, int n) {
  for (int i = 0; i < n; ++i)
    out[i] = powf(clamp01(in[i]), 6.35f);
}

// The guarded form: the guard and its cold path go with the sequence.
// NOVEC-LABEL: define {{.*}} @below_only(
// NOVEC-NOT: fastpow
// NOVEC:     call float @powf(
// NOVEC-NOT: fastpow
void below_only(float *restrict out, const float *restrict in, int n) {
  for (int i = 0; i < n; ++i)
    out[i] = powf(fmaxf(in[i], 0.f), 23.7f);
}

// A float sum in C's order stays scalar on x86 (no ordered reductions):
// seen before anything is emitted (LoopShape.h), so no choice is made.
// VEC-LABEL: define {{.*}} @reduction(
// VEC:       call float @powf(
// VEC-SCALAR: loop-choice.c:[[@LINE+4]]:12: remark: left 'powf' alone: the loop sums floats in C's order (no reassociation), which the vectorizer keeps scalar on this target, and the scalar sequence would cost {{[0-9]+}} against the call's 35
float reduction(const float *restrict in, int n) {
  float acc = 0.f;
  for (int i = 0; i < n; ++i)
    acc += powf(clamp01(in[i]), 6.35f);
  return acc;
}

// A trip count the vector loop covers leaves no scalar call of the shared
// sequence: its variant is still written, and nothing of the bookkeeping is
// left (the helper is kept in llvm.compiler.used until then).
// At -Os one that needs none is vectorized, and keeps the sequence, shared
// (not inlined: optimized for size).
// OS-LABEL:  define {{.*}} @no_remainder(
// OS:        call <4 x float> @fastpow.seq.powf.{{[0-9A-F]+}}.N4(
// NOVEC-LABEL: define {{.*}} @no_remainder(
// NOVEC:     call float @powf(
// VEC-LABEL: define {{.*}} @no_remainder(
// VEC:       call <4 x float> @fastpow.seq.powf.{{[0-9A-F]+}}.N4(
// VEC-NOT:   llvm.compiler.used
// VEC:       define internal <4 x float> @fastpow.seq.powf.{{[0-9A-F]+}}.N4(
// VEC-NOT:   llvm.compiler.used
void no_remainder(float *restrict out, const float *restrict in) {
  for (int i = 0; i < 1024; ++i)
    out[i] = powf(clamp01(in[i]), 47.3f);
}
