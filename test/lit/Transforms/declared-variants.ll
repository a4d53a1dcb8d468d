; fastpow-declared-variants maps calls to the vector variants that a
; function's `declare simd` names (clang's "_ZGV..." attributes) and that the
; runtime's entry points have, for the ISAs the caller's target runs, the
; best ISA for each shape; fastpow-finalize passes a masked variant's mask
; as the ABI does (x86 'b', 'c', 'd': lanes of the characteristic type's
; width; 'e': an integer of lane bits), says per call what was done, and
; puts back what the vectorizer did not use.
; RUN: %fastpow-opt -passes='function(fastpow-declared-variants,loop-vectorize),fastpow-finalize' -force-vector-interleave=1 -pass-remarks=fastpow -pass-remarks-missed=fastpow -S %s 2>%t.remarks | FileCheck %s
; RUN: FileCheck --check-prefix=REMARK %s < %t.remarks
; Without the pass the vectorizer calls no variant.
; RUN: %fastpow-opt -passes='function(loop-vectorize)' -force-vector-interleave=1 -S %s | FileCheck --check-prefix=PLAIN %s

target datalayout = "e-m:e-p270:32:32-p271:32:32-p272:64:64-i64:64-i128:128-f80:128-n8:16:32:64-S128"
target triple = "x86_64-unknown-linux-gnu"

; PLAIN-NOT: @_ZGV


; SSE2 only: the 'b' variant.
; CHECK-LABEL: define void @sse2(
; CHECK: call <4 x float> @_ZGVbN4vv_myf(<4 x float> %{{.*}}, <4 x float> %{{.*}})
; CHECK: call float @myf(float %{{.*}}, float %s){{$}}
define void @sse2(ptr noalias %o, ptr noalias %x, float %s, i64 %n) #0 {
entry:
  br label %loop
loop:
  %i = phi i64 [ 0, %entry ], [ %i.next, %latch ]
  %p = getelementptr inbounds float, ptr %x, i64 %i
  %v = load float, ptr %p, align 4
  %r = call float @myf(float %v, float %s)
  %q = getelementptr inbounds float, ptr %o, i64 %i
  store float %r, ptr %q, align 4
  br label %latch
latch:
  %i.next = add nuw nsw i64 %i, 1
  %done = icmp eq i64 %i.next, %n
  br i1 %done, label %exit, label %loop
exit:
  ret void
}

; AVX2: 'd' before 'c' at 8 lanes.
; CHECK-LABEL: define void @avx2(
; CHECK: call <8 x float> @_ZGVdN8vv_myf(
define void @avx2(ptr noalias %o, ptr noalias %x, float %s, i64 %n) #1 {
entry:
  br label %loop
loop:
  %i = phi i64 [ 0, %entry ], [ %i.next, %latch ]
  %p = getelementptr inbounds float, ptr %x, i64 %i
  %v = load float, ptr %p, align 4
  %r = call float @myf(float %v, float %s)
  %q = getelementptr inbounds float, ptr %o, i64 %i
  store float %r, ptr %q, align 4
  br label %latch
latch:
  %i.next = add nuw nsw i64 %i, 1
  %done = icmp eq i64 %i.next, %n
  br i1 %done, label %exit, label %loop
exit:
  ret void
}

; AVX-512, 512-bit registers: 'e'.
; CHECK-LABEL: define void @avx512(
; CHECK: call <16 x float> @_ZGVeN16vv_myf(
define void @avx512(ptr noalias %o, ptr noalias %x, float %s, i64 %n) #2 {
entry:
  br label %loop
loop:
  %i = phi i64 [ 0, %entry ], [ %i.next, %latch ]
  %p = getelementptr inbounds float, ptr %x, i64 %i
  %v = load float, ptr %p, align 4
  %r = call float @myf(float %v, float %s)
  %q = getelementptr inbounds float, ptr %o, i64 %i
  store float %r, ptr %q, align 4
  br label %latch
latch:
  %i.next = add nuw nsw i64 %i, 1
  %done = icmp eq i64 %i.next, %n
  br i1 %done, label %exit, label %loop
exit:
  ret void
}

; AVX-512 with 256-bit vectors preferred: the backend would pass a 512-bit
; vector in two ymm registers, so no 'e' variant of 16 lanes.
; CHECK-LABEL: define void @avx512_prefer256(
; CHECK-NOT: @_ZGVe
; CHECK: call <8 x float> @_ZGVdN8vv_myf(
define void @avx512_prefer256(ptr noalias %o, ptr noalias %x, float %s, i64 %n) #3 {
entry:
  br label %loop
loop:
  %i = phi i64 [ 0, %entry ], [ %i.next, %latch ]
  %p = getelementptr inbounds float, ptr %x, i64 %i
  %v = load float, ptr %p, align 4
  %r = call float @myf(float %v, float %s)
  %q = getelementptr inbounds float, ptr %o, i64 %i
  store float %r, ptr %q, align 4
  br label %latch
latch:
  %i.next = add nuw nsw i64 %i, 1
  %done = icmp eq i64 %i.next, %n
  br i1 %done, label %exit, label %loop
exit:
  ret void
}

; A conditional call takes the masked variant: AVX2's mask is 32-bit lanes.
; CHECK-LABEL: define void @masked_avx2(
; CHECK: [[M:%.*]] = sext <8 x i1> %{{.*}} to <8 x i32>
; CHECK: call <8 x float> @_ZGVdM8vv_myf(<8 x float> %{{.*}}, <8 x float> %{{.*}}, <8 x i32> [[M]])
define void @masked_avx2(ptr noalias %o, ptr noalias %x, float %s, i64 %n) #1 {
entry:
  br label %loop
loop:
  %i = phi i64 [ 0, %entry ], [ %i.next, %latch ]
  %p = getelementptr inbounds float, ptr %x, i64 %i
  %v = load float, ptr %p, align 4
  %c = fcmp ogt float %v, 5.000000e-01
  br i1 %c, label %then, label %latch
then:
  %r = call float @myf(float %v, float %s)
  %q = getelementptr inbounds float, ptr %o, i64 %i
  store float %r, ptr %q, align 4
  br label %latch
latch:
  %i.next = add nuw nsw i64 %i, 1
  %done = icmp eq i64 %i.next, %n
  br i1 %done, label %exit, label %loop
exit:
  ret void
}

; AVX-512's is one bit a lane in an integer register.
; CHECK-LABEL: define void @masked_avx512(
; CHECK: [[B:%.*]] = bitcast <16 x i1> %{{.*}} to i16
; CHECK: [[M:%.*]] = zext i16 [[B]] to i32
; CHECK: call <16 x float> @_ZGVeM16vv_myf(<16 x float> %{{.*}}, <16 x float> %{{.*}}, i32 [[M]])
define void @masked_avx512(ptr noalias %o, ptr noalias %x, float %s, i64 %n) #2 {
entry:
  br label %loop
loop:
  %i = phi i64 [ 0, %entry ], [ %i.next, %latch ]
  %p = getelementptr inbounds float, ptr %x, i64 %i
  %v = load float, ptr %p, align 4
  %c = fcmp ogt float %v, 5.000000e-01
  br i1 %c, label %then, label %latch
then:
  %r = call float @myf(float %v, float %s)
  %q = getelementptr inbounds float, ptr %o, i64 %i
  store float %r, ptr %q, align 4
  br label %latch
latch:
  %i.next = add nuw nsw i64 %i, 1
  %done = icmp eq i64 %i.next, %n
  br i1 %done, label %exit, label %loop
exit:
  ret void
}

; A uniform parameter stays scalar.
; CHECK-LABEL: define void @uniform(
; CHECK: call <8 x float> @_ZGVdN8vu_myu(<8 x float> %{{.*}}, float %{{.*}})
define void @uniform(ptr noalias %o, ptr noalias %x, float %s, i64 %n) #1 {
entry:
  br label %loop
loop:
  %i = phi i64 [ 0, %entry ], [ %i.next, %latch ]
  %p = getelementptr inbounds float, ptr %x, i64 %i
  %v = load float, ptr %p, align 4
  %r = call float @myu(float %v, float %s)
  %q = getelementptr inbounds float, ptr %o, i64 %i
  store float %r, ptr %q, align 4
  br label %latch
latch:
  %i.next = add nuw nsw i64 %i, 1
  %done = icmp eq i64 %i.next, %n
  br i1 %done, label %exit, label %loop
exit:
  ret void
}

; The runtime's entry points have variants without any declaration.
; CHECK-LABEL: define void @runtime(
; CHECK: call <8 x float> @_ZGVdN8vv_fastpowf_fmul(
define void @runtime(ptr noalias %o, ptr noalias %x, float %s, i64 %n) #1 {
entry:
  br label %loop
loop:
  %i = phi i64 [ 0, %entry ], [ %i.next, %latch ]
  %p = getelementptr inbounds float, ptr %x, i64 %i
  %v = load float, ptr %p, align 4
  %r = call float @fastpowf_fmul(float %v, float %s)
  %q = getelementptr inbounds float, ptr %o, i64 %i
  store float %r, ptr %q, align 4
  br label %latch
latch:
  %i.next = add nuw nsw i64 %i, 1
  %done = icmp eq i64 %i.next, %n
  br i1 %done, label %exit, label %loop
exit:
  ret void
}

; Only AVX-512 variants, on AVX2: the call is left as it was.
; CHECK-LABEL: define void @no_fit(
; CHECK-NOT: @_ZGV
; CHECK: call float @only512(float %v, float %s){{$}}
define void @no_fit(ptr noalias %o, ptr noalias %x, float %s, i64 %n) #1 {
entry:
  br label %loop
loop:
  %i = phi i64 [ 0, %entry ], [ %i.next, %latch ]
  %p = getelementptr inbounds float, ptr %x, i64 %i
  %v = load float, ptr %p, align 4
  %r = call float @only512(float %v, float %s)
  %q = getelementptr inbounds float, ptr %o, i64 %i
  store float %r, ptr %q, align 4
  br label %latch
latch:
  %i.next = add nuw nsw i64 %i, 1
  %done = icmp eq i64 %i.next, %n
  br i1 %done, label %exit, label %loop
exit:
  ret void
}

; optnone is left alone.
; CHECK-LABEL: define void @skipped(
; CHECK: call float @myf(float %v, float %s){{$}}
define void @skipped(ptr noalias %o, ptr noalias %x, float %s, i64 %n) #4 {
entry:
  br label %loop
loop:
  %i = phi i64 [ 0, %entry ], [ %i.next, %latch ]
  %p = getelementptr inbounds float, ptr %x, i64 %i
  %v = load float, ptr %p, align 4
  %r = call float @myf(float %v, float %s)
  %q = getelementptr inbounds float, ptr %o, i64 %i
  store float %r, ptr %q, align 4
  br label %latch
latch:
  %i.next = add nuw nsw i64 %i, 1
  %done = icmp eq i64 %i.next, %n
  br i1 %done, label %exit, label %loop
exit:
  ret void
}

; A strictfp call is left alone.
; CHECK-LABEL: define void @strict(
; CHECK-NOT: @_ZGV
; CHECK: call float @myf(float %v, float %s) #
define void @strict(ptr noalias %o, ptr noalias %x, float %s, i64 %n) #5 {
entry:
  br label %loop
loop:
  %i = phi i64 [ 0, %entry ], [ %i.next, %latch ]
  %p = getelementptr inbounds float, ptr %x, i64 %i
  %v = load float, ptr %p, align 4
  %r = call float @myf(float %v, float %s) #6
  %q = getelementptr inbounds float, ptr %o, i64 %i
  store float %r, ptr %q, align 4
  br label %latch
latch:
  %i.next = add nuw nsw i64 %i, 1
  %done = icmp eq i64 %i.next, %n
  br i1 %done, label %exit, label %loop
exit:
  ret void
}

declare float @myf(float, float) #10
declare float @myu(float, float) #11
declare float @only512(float, float) #12
declare float @fastpowf_fmul(float, float) #13

; What was not used is removed, and no mapping is left on a call.
; CHECK-NOT: vector-function-abi-variant
; CHECK-NOT: fastpow-
; CHECK-NOT: @fastpow.abi
; CHECK-NOT: declare {{.*}} @_ZGVcN8vv_myf

; REMARK-DAG: remark: <unknown>:0:0: called 'myf' in its vector form _ZGVbN4vv_myf
; REMARK-DAG: remark: <unknown>:0:0: called 'myf' in its vector form _ZGVdN8vv_myf
; REMARK-DAG: remark: <unknown>:0:0: called 'myf' in its vector forms _ZGVeN16vv_myf and _ZGV{{b|d}}N{{4|8}}vv_myf
; REMARK-DAG: remark: <unknown>:0:0: called 'myf' in its vector form _ZGVdM8vv_myf
; REMARK-DAG: remark: <unknown>:0:0: called 'myf' in its vector forms _ZGVeM16vv_myf and _ZGV{{b|d}}M{{4|8}}vv_myf
; REMARK-DAG: remark: <unknown>:0:0: called 'myu' in its vector form _ZGVdN8vu_myu
; REMARK-DAG: remark: <unknown>:0:0: called 'fastpowf_fmul' in its vector form _ZGVdN8vv_fastpowf_fmul
; REMARK-DAG: remark: <unknown>:0:0: 'only512' stays a scalar call: none of its vector variants (declared for AVX-512) runs on this target
; REMARK-NOT: skipped
; REMARK-NOT: strict

attributes #0 = { "target-cpu"="x86-64" "target-features"="+sse2" }
attributes #1 = { "target-cpu"="x86-64-v3" "target-features"="+avx,+avx2,+fma,+sse2" }
attributes #2 = { "target-cpu"="x86-64-v4" "target-features"="+avx,+avx2,+avx512f,+fma,+sse2" "prefer-vector-width"="512" }
attributes #3 = { "target-cpu"="x86-64-v4" "target-features"="+avx,+avx2,+avx512f,+fma,+sse2" "prefer-vector-width"="256" }
attributes #4 = { noinline optnone "target-features"="+avx,+avx2" }
attributes #5 = { strictfp "target-features"="+avx,+avx2" }
attributes #6 = { strictfp }
attributes #10 = { nounwind memory(none) "_ZGVbM4vv_myf" "_ZGVbN4vv_myf" "_ZGVcM8vv_myf" "_ZGVcN8vv_myf" "_ZGVdM8vv_myf" "_ZGVdN8vv_myf" "_ZGVeM16vv_myf" "_ZGVeN16vv_myf" }
attributes #11 = { nounwind memory(none) "_ZGVbN4vu_myu" "_ZGVdN8vu_myu" "_ZGVeN16vu_myu" }
attributes #12 = { nounwind memory(none) "_ZGVeN16vv_only512" }
attributes #13 = { nounwind memory(none) }
