// On AVX-512 a small loop whose call pays only vectorized asks the
// vectorizer to interleave four vectors, on AVX2 two (its cost model counts
// the variant as a call and would interleave none); not at SSE, not a large
// body, not against the user's hint, not under optsize. (Compile-only, any
// host.)
// RUN: %clang-fastpow --target=x86_64-linux-gnu -march=znver5 -O3 -mllvm -fast-specular '-Rpass=fastpow|loop-vectorize' -S -o /dev/null %s 2>&1 | FileCheck %s --check-prefix=AVX512
// RUN: %clang-fastpow --target=x86_64-linux-gnu -march=x86-64-v3 -O3 -mllvm -fast-specular '-Rpass=fastpow|loop-vectorize' -S -o /dev/null %s 2>&1 | FileCheck %s --check-prefix=AVX2
// RUN: %clang-fastpow --target=x86_64-linux-gnu -O3 -mllvm -fast-specular -mllvm -fast-specular-min-gain=1 '-Rpass=fastpow|loop-vectorize' -S -o /dev/null %s 2>&1 | FileCheck %s --check-prefix=NONE
// RUN: %clang-fastpow --target=x86_64-linux-gnu -march=znver5 -Os -mllvm -fast-specular '-Rpass=fastpow|loop-vectorize' -S -o /dev/null %s 2>&1 | FileCheck %s --check-prefix=NONE
// REQUIRES: x86-registered-target

#include <math.h>

static inline float clamp01(float x) { return fmaxf(fminf(x, 1.f), 0.f); }

// AVX512-DAG: interleave.c:[[@LINE+9]]:14: remark: replaced 'powf' {{.*}}; the loop asks the vectorizer to interleave 4 vectors
// AVX512-DAG: interleave.c:[[@LINE+7]]:3: remark: vectorized loop (vectorization width: 16, interleaved count: 4)
// AVX2-DAG: interleave.c:[[@LINE+7]]:14: remark: replaced 'powf' {{.*}}; the loop asks the vectorizer to interleave 2 vectors
// AVX2-DAG: interleave.c:[[@LINE+5]]:3: remark: vectorized loop (vectorization width: 8, interleaved count: 2)
// NONE-NOT: interleave {{[0-9]}} vectors
// NONE: remark: {{.*}}
// NONE-NOT: interleave {{[0-9]}} vectors
void small(float *restrict out, const float *restrict in, int n) {
  for (int i = 0; i < n; ++i)
    out[i] = powf(clamp01(in[i]), 6.35f);
}

// The user's count stands.
// AVX512-DAG: interleave.c:[[@LINE+3]]:3: remark: vectorized loop (vectorization width: 16, interleaved count: 1)
void hinted(float *restrict out, const float *restrict in, int n) {
#pragma clang loop interleave_count(1)
  for (int i = 0; i < n; ++i)
    out[i] = powf(clamp01(in[i]), 6.35f);
}

// A body of a dozen streams: the registers more vectors take cost more.
// AVX512-DAG:  interleave.c:[[@LINE+3]]:3: remark: vectorized loop (vectorization width: 16, interleaved count: 1)
void large(float *restrict out, const float *restrict a, const float *restrict b,
           const float *restrict c, const float *restrict d, const float *restrict e, int n) {
  for (int i = 0; i < n; ++i)
    out[i] = a[i] * b[i] + c[i] * d[i] + e[i] * a[i] +
             b[i] * c[i] * powf(clamp01(a[i] * e[i] + d[i] * b[i] + c[i] * e[i] + a[i] * d[i]), 6.35f) +
             d[i] * e[i] + a[i] * c[i] + b[i] * e[i];
}
