// With the plugin loaded, clang's loop vectorizer calls the vector variants
// of a function declared `#pragma omp declare simd` (clang names them in
// "_ZGV..." attributes that no LLVM pass reads) and of the runtime's entry
// points (fastpow/VectorVariants.def), with no -fast-specular: the variants
// compute the scalar function's bits. Per ISA the best the target runs;
// conditional calls the masked variant, its mask as the ABI passes it;
// uniform and linear parameters as declared. Without the plugin every call
// stays scalar. (LLVM 22 adds an SSE2 epilogue to the AVX2 loops; 19 does not.)
//
// RUN: %clang-fastpow -O3 -fopenmp-simd -march=x86-64-v3 -I%fastpow-include -S -emit-llvm -o - %s -Rpass=fastpow -Rpass-missed=fastpow 2>%t.v3 | FileCheck %s --check-prefixes=CHECK,V3
// RUN: FileCheck --check-prefix=REMARK %s < %t.v3
// RUN: %clang-fastpow -O3 -fopenmp-simd -march=znver4 -I%fastpow-include -S -emit-llvm -o - %s | FileCheck %s --check-prefixes=CHECK,V4
// RUN: %clang-fastpow -O3 -fopenmp-simd --target=aarch64-linux-gnu -I%fastpow-include -S -emit-llvm -o - %s | FileCheck %s --check-prefixes=CHECK,NEON
// RUN: %clang-fastpow -O3 -fopenmp-simd --target=aarch64-linux-gnu -mcpu=neoverse-v1 -I%fastpow-include -S -emit-llvm -o - %s | FileCheck %s --check-prefixes=CHECK,SVE
// RUN: clang -O3 -fopenmp-simd -march=znver4 -I%fastpow-include -S -emit-llvm -o - %s | FileCheck %s --check-prefix=PLAIN
// REQUIRES: x86-registered-target, aarch64-registered-target

#include "fastpow/fastpow.h"

#pragma omp declare simd
float shade(float x, float s);
#pragma omp declare simd uniform(s)
float shade_uniform(float x, float s);
#pragma omp declare simd uniform(s) linear(i)
float shade_linear(float x, float s, int i);

// PLAIN-NOT: @_ZGV

// CHECK-LABEL: @row(
// V3: call <8 x float> @_ZGVdN8vv_shade(<8 x float>
// V4: call <16 x float> @_ZGVeN16vv_shade(<16 x float>
// NEON: call <4 x float> @_ZGVnN4vv_shade(<4 x float>
// SVE: call <vscale x 4 x float> @_ZGVsMxvv_shade(<vscale x 4 x float>
void row(float *restrict out, const float *restrict x, float s, int n) {
  for (int i = 0; i < n; ++i)
    out[i] = shade(x[i], s);
}

// CHECK-LABEL: @row_if(
// V3: [[M:%.*]] = sext <8 x i1> %{{.*}} to <8 x i32>
// V3: call <8 x float> @_ZGVdM8vv_shade(<8 x float> %{{.*}}, <8 x float> %{{.*}}, <8 x i32> [[M]])
// V4: [[B:%.*]] = bitcast <16 x i1> %{{.*}} to i16
// V4: [[M:%.*]] = zext i16 [[B]] to i32
// V4: call <16 x float> @_ZGVeM16vv_shade(<16 x float> %{{.*}}, <16 x float> %{{.*}}, i32 [[M]])
// SVE: call <vscale x 4 x float> @_ZGVsMxvv_shade(<vscale x 4 x float> %{{.*}}, <vscale x 4 x float> %{{.*}}, <vscale x 4 x i1>
void row_if(float *restrict out, const float *restrict x, float s, int n) {
  for (int i = 0; i < n; ++i)
    if (x[i] > 0.5f)
      out[i] = shade(x[i], s);
}

// CHECK-LABEL: @row_uniform(
// V3: call <8 x float> @_ZGVdN8vu_shade_uniform(<8 x float> %{{.*}}, float %{{[0-9a-z.]+}})
// V4: call <16 x float> @_ZGVeN16vu_shade_uniform(<16 x float> %{{.*}}, float %{{[0-9a-z.]+}})
// NEON: call <4 x float> @_ZGVnN4vu_shade_uniform(<4 x float> %{{.*}}, float %{{[0-9a-z.]+}})
void row_uniform(float *restrict out, const float *restrict x, float s, int n) {
  for (int i = 0; i < n; ++i)
    out[i] = shade_uniform(x[i], s);
}

// CHECK-LABEL: @row_linear(
// V3: call <8 x float> @_ZGVdN8vul_shade_linear(<8 x float> %{{.*}}, float %{{[0-9a-z.]+}}, i32
// V4: call <16 x float> @_ZGVeN16vul_shade_linear(<16 x float> %{{.*}}, float %{{[0-9a-z.]+}}, i32
void row_linear(float *restrict out, const float *restrict x, float s, int n) {
  for (int i = 0; i < n; ++i)
    out[i] = shade_linear(x[i], s, i);
}

// The runtime's entry points: no declaration needed.
// CHECK-LABEL: @row_runtime(
// V3: call <8 x float> @_ZGVdN8vv_fastpowf_fmul(<8 x float>
// V4: call <16 x float> @_ZGVeN16vv_fastpowf_fmul(<16 x float>
// NEON: call <4 x float> @_ZGVnN4vv_fastpowf_fmul(<4 x float>
// SVE: call <4 x float> @_ZGVn{{[NM]}}4vv_fastpowf_fmul(<4 x float>
void row_runtime(float *restrict out, const float *restrict x, float s, int n) {
  for (int i = 0; i < n; ++i)
    out[i] = fastpowf_fmul(x[i] < 0.f ? 0.f : x[i] > 1.f ? 1.f : x[i], s);
}

// CHECK-NOT: vector-function-abi-variant
// CHECK-NOT: fastpow.abi

// REMARK: declare-simd.c:36:14: remark: called 'shade' in its vector form{{s?}} _ZGVdN8vv_shade{{( and _ZGVbN4vv_shade)?}} [-Rpass=fastpow]
// REMARK: declare-simd.c:49:16: remark: called 'shade' in its vector form _ZGVdM8vv_shade [-Rpass=fastpow]
// REMARK: declare-simd.c:58:14: remark: called 'shade_uniform' in its vector form{{s?}} _ZGVdN8vu_shade_uniform
// REMARK: declare-simd.c:66:14: remark: called 'shade_linear' in its vector form{{s?}} _ZGVdN8vul_shade_linear
// REMARK: declare-simd.c:77:14: remark: called 'fastpowf_fmul' in its vector form _ZGVdN8vv_fastpowf_fmul [-Rpass=fastpow]
// REMARK-NOT: remark
