; `declare simd` on a definition promises its variants to every module that
; sees the declaration; clang makes none. fastpow-finalize defines each one
; of the module's architecture that nothing defines: weak, compiled for the
; variant's ISA, a loop over the active lanes calling the scalar function
; (the mask as the ABI passes it; uniform and linear parameters as named).
; RUN: %fastpow-opt -passes=fastpow-finalize -S %s | FileCheck %s

target datalayout = "e-m:e-p270:32:32-p271:32:32-p272:64:64-i64:64-i128:128-f80:128-n8:16:32:64-S128"
target triple = "x86_64-unknown-linux-gnu"

define float @shade(float %x, float %s) #0 {
  %r = fmul float %x, %s
  ret float %r
}

define float @shade_linear(float %x, i32 %i) #1 {
  %f = sitofp i32 %i to float
  %r = fadd float %x, %f
  ret float %r
}

; Internal: no other module can call its variants.
define internal float @local(float %x) #2 {
  ret float %x
}

; Defined already: left as it is.
define <4 x float> @_ZGVbN4v_hand(<4 x float> %x) {
  ret <4 x float> %x
}
define float @hand(float %x) #3 {
  ret float %x
}

; CHECK: define weak <4 x float> @_ZGVbN4vv_shade(<4 x float> %0, <4 x float> %1) #[[SSE:[0-9]+]]
; CHECK: extractelement <4 x float> %0, i32 %fastpow.lane
; CHECK: call float @shade(
; CHECK: define weak <8 x float> @_ZGVdM8vv_shade(<8 x float> %0, <8 x float> %1, <8 x i32> %2) #[[AVX2:[0-9]+]]
; CHECK: icmp ne <8 x i32> %2, zeroinitializer
; CHECK: call float @shade(
; CHECK: define weak <16 x float> @_ZGVeM16vv_shade(<16 x float> %0, <16 x float> %1, i32 %2) #[[AVX512:[0-9]+]]
; CHECK: [[T:%.*]] = trunc i32 %2 to i16
; CHECK: bitcast i16 [[T]] to <16 x i1>
; CHECK-LABEL: define weak <8 x float> @_ZGVdN8vl_shade_linear(<8 x float> %0, i32 %1)
; CHECK: [[STEP:%.*]] = mul i32 %fastpow.lane, 1
; CHECK: add i32 %1, [[STEP]]
; CHECK-NOT: define {{.*}}@_ZGVbN4v_local
; CHECK-NOT: define weak {{.*}}@_ZGVbN4v_hand
; CHECK-NOT: _ZGVnN4v_shade
; CHECK-DAG: attributes #[[SSE]] = { {{.*}}"min-legal-vector-width"="128" {{.*}}"target-features"="+sse2"
; CHECK-DAG: attributes #[[AVX2]] = { {{.*}}"min-legal-vector-width"="256" {{.*}}"target-features"="+avx2"
; CHECK-DAG: attributes #[[AVX512]] = { {{.*}}"min-legal-vector-width"="512" {{.*}}"target-features"="+avx512f,+evex512"

attributes #0 = { nounwind "_ZGVbN4vv_shade" "_ZGVdM8vv_shade" "_ZGVeM16vv_shade" "_ZGVnN4vv_shade" }
attributes #1 = { nounwind "_ZGVdN8vl_shade_linear" }
attributes #2 = { nounwind "_ZGVbN4v_local" }
attributes #3 = { nounwind "_ZGVbN4v_hand" }
