// The clang path: -fpass-plugin plus -mllvm -fast-specular. Without the flag
// the plugin changes nothing.
// RUN: %clang-fastpow -O2 -mllvm -fast-specular -S -emit-llvm -o - %s | FileCheck %s --check-prefix=FAST
// RUN: %clang-fastpow -O2 -S -emit-llvm -o - %s | FileCheck %s --check-prefix=OFF
// RUN: %clang-fastpow -O2 -mllvm -fast-specular -Rpass=fastpow -Rpass-missed=fastpow -S -o /dev/null %s 2>&1 | FileCheck %s --check-prefix=REMARK
// RUN: %clang-fastpow -O0 -mllvm -fast-specular -Rpass-missed=fastpow -S -emit-llvm -o - %s 2>&1 | FileCheck %s --check-prefix=O0

#include <math.h>

// FAST-LABEL: @spec(
// FAST-NOT:   call {{.*}}@powf
// FAST:       mul {{.*}}i64 %{{.*}}, 416154
// FAST-NOT:   call {{.*}}@powf
// FAST:       ret float
// OFF-LABEL:  @spec(
// OFF:        call float @powf(
// REMARK:     fast-specular.c:[[@LINE+3]]:10: remark: replaced 'powf' with the Fastpow integer sequence
// O0:         fast-specular.c:[[@LINE+2]]:10: remark: left 'powf' alone: the function is optnone
float spec(float d) {
  return powf(fmaxf(fminf(d, 1.f), 0.f), 6.35f);
}

// FAST-LABEL: @raw(
// FAST:       call float @powf(float noundef %{{.*}}, float noundef 0x4019666660000000)
// REMARK:     fast-specular.c:[[@LINE+2]]:10: remark: left 'powf' alone: the base is not proven to lie in [0, 1] (it may be NaN, below 0, above 1)
float raw(float d) {
  return powf(d, 6.35f);
}

// A clamp in an inline helper is seen after inlining, by the second run.
// FAST-LABEL: @through_helper(
// FAST-NOT:   call {{.*}}@powf
// s = 10 is 0xA0000 in 8.16; InstCombine folds (L * 0xA0000) >> 9 to L * 1280.
// FAST:       mul i32 %{{.*}}, 1280
// FAST-NOT:   call {{.*}}@powf
static inline float clamp01(float x) { return fminf(fmaxf(x, 0.f), 1.f); }
float through_helper(float d) { return powf(clamp01(d), 10.f); }

// -fno-builtin-powf and a local definition are left alone (see leave-alone.ll).
// O0-LABEL: @spec(
// O0:       call float @powf(
