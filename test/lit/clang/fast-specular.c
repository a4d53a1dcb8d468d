// The clang path: -fpass-plugin plus -mllvm -fast-specular. Without the flag
// the plugin changes nothing. These calls are in straight-line code, where on
// baseline x86-64 only the clamped one clears the cost model's margin
// (CallCost.h, cost.ll): min-gain=0.5 lets through what this test is about,
// and the DEFAULT run shows the default's decision on each.
// RUN: %clang-fastpow -O2 -mllvm -fast-specular -Rpass=fastpow -Rpass-missed=fastpow -S -o /dev/null %s 2>&1 | FileCheck %s --check-prefix=DEFAULT
// RUN: %clang-fastpow -O2 -mllvm -fast-specular -mllvm -fast-specular-min-gain=0.5 -S -emit-llvm -o - %s | FileCheck %s --check-prefix=FAST
// RUN: %clang-fastpow -O2 -S -emit-llvm -o - %s | FileCheck %s --check-prefix=OFF
// RUN: %clang-fastpow -O2 -mllvm -fast-specular -mllvm -fast-specular-min-gain=0.5 -Rpass=fastpow -Rpass-missed=fastpow -S -o /dev/null %s 2>&1 | FileCheck %s --check-prefix=REMARK
// RUN: %clang-fastpow -O0 -mllvm -fast-specular -mllvm -fast-specular-min-gain=0.5 -Rpass-missed=fastpow -S -emit-llvm -o - %s 2>&1 | FileCheck %s --check-prefix=O0

#include <math.h>

// Straight-line code with a constant exponent: the paper's integer datapath,
// x86-64's cheaper scalar form (6.35 = 0x06599a in 8.16).
// FAST-LABEL: @spec(
// FAST-NOT:   call {{.*}}@powf
// FAST:       mul {{.*}}, 416154
// FAST-NOT:   call {{.*}}@powf
// FAST:       ret float
// OFF-LABEL:  @spec(
// OFF:        call float @powf(
// REMARK:     fast-specular.c:[[@LINE+4]]:10: remark: replaced 'powf' (lowering inline-integer
// O0:         fast-specular.c:[[@LINE+3]]:10: remark: left 'powf' alone: the function is optnone
// DEFAULT:    fast-specular.c:[[@LINE+2]]:10: remark: replaced 'powf' (lowering inline-integer
float spec(float d) {
  return powf(fmaxf(fminf(d, 1.f), 0.f), 6.35f);
}

// Nothing known of d: the fast path where d is in [0, 1], powf elsewhere.
// FAST-LABEL: @raw(
// FAST:       icmp sgt i32 %{{.*}}, -1
// FAST:       fcmp ole float %{{.*}}, 1.000000e+00
// FAST:       and i32 %{{.*}}, 2097151
// FAST:       call float @powf(float noundef %{{.*}}, float noundef 0x4019666660000000){{.*}}!fastpow.cold
// REMARK:     fast-specular.c:[[@LINE+2]]:10: remark: replaced 'powf' (lowering guarded-inline-integer, exponent 6.35 = 0x06599a in 8.16, max abs error 0.0197; guarded by x >= 0, x <= 1; the original call otherwise
float raw(float d) {
  return powf(d, 6.35f);
}

// A clamp in an inline helper is seen after inlining, by the second run.
// FAST-LABEL: @through_helper(
// FAST-NOT:   call {{.*}}@powf
// s = 10 is an integer with a short chain: x^2, x^4, x^8, x^8 * x^2.
// FAST:       fmul float
// FAST-NOT:   call {{.*}}@powf
static inline float clamp01(float x) { return fminf(fmaxf(x, 0.f), 1.f); }
float through_helper(float d) { return powf(clamp01(d), 10.f); }
float through_helper_datapath(float d) { return powf(clamp01(d), 10.5f); }

// FAST-LABEL: @through_helper_datapath(
// FAST-NOT:   call {{.*}}@powf
// FAST:       and i32 %{{.*}}, 2097151
// FAST-NOT:   call {{.*}}@powf

// -fno-builtin-powf and a local definition are left alone (see leave-alone.ll).
// O0-LABEL: @spec(
// O0:       call float @powf(
