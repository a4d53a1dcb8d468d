// Gamma and tone mapping are not specular: -fast-specular leaves an exponent
// below 1 alone unless the user gives an error budget, which then picks the
// cheapest rung that meets it for every call. (Loops: a scalar call to the
// polynomial rungs costs more than libm's on baseline x86-64, and the cost
// model leaves it; vectorized, each lane costs a fraction.)
// RUN: %clang-fastpow -O2 -mllvm -fast-specular -Rpass=fastpow -Rpass-missed=fastpow -S -o /dev/null %s 2>&1 | FileCheck %s --check-prefix=DEFAULT
// RUN: %clang-fastpow -O2 -mllvm -fast-specular -mllvm -fast-specular-max-abs-error=1e-4 -Rpass=fastpow -S -o /dev/null %s 2>&1 | FileCheck %s --check-prefix=BUDGET
// RUN: %clang-fastpow -O2 -mllvm -fast-specular -mllvm -fast-specular-max-abs-error=1e-4 -S -emit-llvm -o - %s | FileCheck %s --check-prefix=IR
// RUN: %clang-fastpow -O2 -mllvm -fast-specular -mllvm -fast-specular-max-rel-error=1e-3 -Rpass=fastpow -S -o /dev/null %s 2>&1 | FileCheck %s --check-prefix=REL
// RUN: not %clang-fastpow -O2 -mllvm -fast-specular -mllvm -fast-specular-max-abs-error=-1 -S -o /dev/null %s 2>&1 | FileCheck %s --check-prefix=BAD

#include <math.h>

static float clamp01(float d) { return fminf(fmaxf(d, 0.f), 1.f); }

// DEFAULT: gamma.c:[[@LINE+7]]:{{[0-9]+}}: remark: left 'powf' alone: the exponent 0.454545 is below 1 (gamma or tone mapping, not a specular exponent); give an error budget
// BUDGET: gamma.c:[[@LINE+6]]:{{[0-9]+}}: remark: replaced 'powf' (lowering inline-poly5, exponent 0.454545, max abs error 2.4e-05;
// REL: gamma.c:[[@LINE+5]]:{{[0-9]+}}: remark: replaced 'powf' (lowering inline-poly6, exponent 0.454545, max abs error 6e-06, max rel error 0.001;
// IR-LABEL: @encode_gamma(
// IR-NOT: call {{.*}}@powf
void encode_gamma(float *restrict o, const float *restrict in, int n) {
  for (int i = 0; i < n; ++i)
    o[i] = powf(clamp01(in[i]), 1.0f / 2.2f);
}

// DEFAULT: gamma.c:[[@LINE+5]]:{{[0-9]+}}: remark: replaced 'powf' (lowering inline-fmul, exponent 24.6
// BUDGET: gamma.c:[[@LINE+4]]:{{[0-9]+}}: remark: replaced 'powf' (lowering inline-poly5, exponent 24.6
// REL: gamma.c:[[@LINE+3]]:{{[0-9]+}}: remark: replaced 'powf' (lowering inline-poly6, exponent 24.6
void spec(float *restrict o, const float *restrict in, int n) {
  for (int i = 0; i < n; ++i)
    o[i] = powf(clamp01(in[i]), 24.6f);
}

// BAD: for the --fast-specular-max-abs-error option: '-1' is not an error bound in (0, 1]
