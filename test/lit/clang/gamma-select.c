// The scope rule holds for every constant a select or phi can give the
// exponent: clang's -O2 and -O3 pipelines sink two calls on one base into one
// call on a select of their exponents before the late run sees it. (These
// are straight-line calls: min-gain=0.5 takes the cost model's margin out of
// what this test is about.)
// RUN: %clang-fastpow -O2 -mllvm -fast-specular -mllvm -fast-specular-min-gain=0.5 -Rpass=fastpow -Rpass-missed=fastpow -S -o /dev/null %s 2>&1 | FileCheck %s --check-prefix=REMARK
// RUN: %clang-fastpow -O3 -mllvm -fast-specular -mllvm -fast-specular-min-gain=0.5 -Rpass=fastpow -Rpass-missed=fastpow -S -o /dev/null %s 2>&1 | FileCheck %s --check-prefix=REMARK
// RUN: %clang-fastpow -O2 -mllvm -fast-specular -mllvm -fast-specular-min-gain=0.5 -S -emit-llvm -o - %s | FileCheck %s --check-prefix=IR
// RUN: %clang-fastpow -O3 -mllvm -fast-specular -mllvm -fast-specular-min-gain=0.5 -S -emit-llvm -o - %s | FileCheck %s --check-prefix=IR
// With a budget every arm is in scope.
// RUN: %clang-fastpow -O2 -mllvm -fast-specular -mllvm -fast-specular-cost-model=false -mllvm -fast-specular-max-abs-error=1e-4 -S -emit-llvm -o - %s | FileCheck %s --check-prefix=BUDGET

#include <math.h>

static float clamp01(float d) { return fminf(fmaxf(d, 0.f), 1.f); }

// Both arms below 1: the call stays libm's.
// REMARK: gamma-select.c:[[@LINE+7]]:{{[0-9]+}}: remark: left 'powf' alone: every exponent a select or phi gives this call is below 1
// IR-LABEL: @encode(
// IR: call float @powf(
// IR-NOT: fastpow
// IR: ret
// BUDGET-LABEL: @encode(
// BUDGET-NOT: call float @powf(
float encode(float x, int c) {
  float y = clamp01(x);
  float out;
  if (c)
    out = powf(y, 0.5f);
  else
    out = powf(y, 1 / 2.2f);
  return out;
}

// A user's own select of two gamma constants.
// REMARK: gamma-select.c:[[@LINE+5]]:{{[0-9]+}}: remark: left 'powf' alone: every exponent a select or phi gives this call is below 1
// IR-LABEL: @curve(
// BUDGET-LABEL: @curve(
// IR: call float @powf(
float curve(float x, int linear) {
  return powf(clamp01(x), linear ? 0.8f : 0.4545f);
}

// One arm below 1, one run-time: the guard keeps exponents below 1 exact.
// REMARK: gamma-select.c:[[@LINE+5]]:{{[0-9]+}}: remark: replaced 'powf' (lowering guarded-inline-fmul, run-time exponent, multiplied in float, max abs error 0.0197; guarded by 1 <= s < 65536; the original call otherwise; left out: subnormal renormalization, x == 0 case, x == 1 case, s == 0 case)
// IR-LABEL: @mixed(
// IR: fcmp oge float %{{.*}}, 1.000000e+00
// IR: call float @powf(
float mixed(float x, float s, int gamma) {
  return powf(clamp01(x) * 0.5f + 0.25f, gamma ? 0.4545f : s);
}
