; A guard's cold call in a loop stays vectorizable: fastpow-widen-cold moves
; it into a wrapper with masked vector variants, the loop vectorizer widens
; the guard into the vector fast path plus one masked variant call (mask:
; the lanes outside the domain), and fastpow-finalize expands that call into
; "if any lane failed, call powf for each failed lane" and inlines the
; wrapper back. Nothing of either survives.
; RUN: %fastpow-opt -passes='function(fastpow),fastpow-widen-cold' -S %s | FileCheck %s --check-prefix=WIDE
; RUN: %fastpow-opt -passes='function(fastpow),fastpow-widen-cold,function(loop-vectorize),fastpow-finalize' -force-vector-width=4 -S %s | FileCheck %s
; Without the vectorizer, the wrapper is inlined back: the plain guard.
; RUN: %fastpow-opt -passes='function(fastpow),fastpow-widen-cold,fastpow-finalize' -S %s | FileCheck %s --check-prefix=SCALAR

target datalayout = "e-m:e-p270:32:32-p271:32:32-p272:64:64-i64:64-i128:128-f80:128-n8:16:32:64-S128"
target triple = "x86_64-unknown-linux-gnu"

; WIDE-LABEL: @below_only(
; WIDE:       fastpow.libcall:
; WIDE-NEXT:  %{{.*}} = call float @fastpow.cold.powf(float %c, float 0x4037B33340000000) #[[ATTR:[0-9]+]]
; CHECK-LABEL: @below_only(
; CHECK:       vector.body:
; CHECK:       %[[OUT:.*]] = {{fcmp ugt <4 x float>|xor <4 x i1>}}
; One check per vector; the lanes outside [0, 1] call powf one by one, out
; of line (a cold function the vector calls once: the loop spills around
; that call only, not around each powf).
; CHECK:       %[[ANY:.*]] = call i1 @llvm.vector.reduce.or.v4i1(<4 x i1> %[[OUT]])
; CHECK-NEXT:  br i1 %[[ANY]], label %{{.*}}, label %{{.*}}, !prof
; CHECK:       %[[BITS:.*]] = bitcast <4 x i1> %[[OUT]] to i4
; CHECK-NEXT:  %[[MASK:.*]] = zext i4 %[[BITS]] to i8
; CHECK-NEXT:  call <4 x float> @fastpow.cold.powf.M4.lanes(<4 x float> %{{.*}}, <4 x float> {{splat \(float 0x4037B33340000000\)|<float 0x4037B33340000000, .*>}}, i8 %[[MASK]], <4 x float> poison)
; The fast path, four lanes at once; the failed lanes take powf's values.
; CHECK:       fmul <4 x float> %{{.*}}, {{.*}}0x4037B33340000000
; CHECK:       select <4 x i1> %[[OUT]]
; CHECK-NOT:   @fastpow.cold.powf(
; SCALAR-LABEL: @below_only(
; SCALAR:       fastpow.libcall:
; SCALAR-NEXT:  %{{.*}} = call float @powf(float %c, float 0x4037B33340000000), !fastpow.cold
; SCALAR-NOT:   fastpow.cold.powf
define void @below_only(ptr noalias %out, ptr noalias %in, i64 %n) {
entry:
  br label %body
body:
  %i = phi i64 [ 0, %entry ], [ %next, %body ]
  %p = getelementptr float, ptr %in, i64 %i
  %x = load float, ptr %p
  %c = call float @llvm.maxnum.f32(float %x, float 0.0)
  %r = call float @powf(float %c, float 0x4037B33340000000)
  %q = getelementptr float, ptr %out, i64 %i
  store float %r, ptr %q
  %next = add i64 %i, 1
  %done = icmp eq i64 %next, %n
  br i1 %done, label %exit, label %body
exit:
  ret void
}

; Two guards in one loop: both cold calls are widened (the second one's
; block was split by the first guard, so the loop test must come before).
; WIDE-LABEL: @two_guards(
; WIDE:       call float @fastpow.cold.powf.{{[0-9]+}}(float %c, float 0x4019666660000000)
; WIDE:       call float @fastpow.cold.powf.{{[0-9]+}}(float %d, float 7.500000e+00)
; CHECK-LABEL: @two_guards(
; CHECK:       vector.body:
; CHECK-COUNT-2: call i1 @llvm.vector.reduce.or.v4i1
define void @two_guards(ptr noalias %out, ptr noalias %in, i64 %n) {
entry:
  br label %body
body:
  %i = phi i64 [ 0, %entry ], [ %next, %body ]
  %p = getelementptr float, ptr %in, i64 %i
  %x = load float, ptr %p
  %c = call float @llvm.maxnum.f32(float %x, float 0.0)
  %r1 = call float @powf(float %c, float 0x4019666660000000)
  %d = call float @llvm.maxnum.f32(float %r1, float 0.5)
  %r2 = call float @powf(float %d, float 7.5)
  %q = getelementptr float, ptr %out, i64 %i
  store float %r2, ptr %q
  %next = add i64 %i, 1
  %done = icmp eq i64 %next, %n
  br i1 %done, label %exit, label %body
exit:
  ret void
}

; The wrapper is the original call; its variants are only declared.
; WIDE:       define internal float @fastpow.cold.powf(float %0, float %1) #[[WRAPPER:[0-9]+]] {
; WIDE-NEXT:  %3 = call float @powf(float %0, float %1), !fastpow.cold
; WIDE-NEXT:  ret float %3
; WIDE:       declare <4 x float> @fastpow.cold.powf.M4(<4 x float>, <4 x float>, <4 x i1>)
; WIDE:       attributes #[[WRAPPER]] = { noinline nounwind memory(none) "fastpow-cold-wrapper" }
; WIDE:       attributes #[[ATTR]] = { "vector-function-abi-variant"="_ZGV_LLVM_M2vv_fastpow.cold.powf(fastpow.cold.powf.M2),_ZGV_LLVM_M4vv_fastpow.cold.powf(fastpow.cold.powf.M4),

declare float @powf(float, float) nounwind
declare float @llvm.maxnum.f32(float, float)

; The failing lanes, one loop over the mask's set bits (its branches follow
; the number of failing lanes), each lane's arguments frozen.
; CHECK-LABEL: define internal <4 x float> @fastpow.cold.powf.M4.lanes(
; CHECK:       call i8 @llvm.cttz.i8(
; CHECK:       freeze float
; CHECK:       call float @powf(float %{{.*}}, float %{{.*}}), !fastpow.cold
