; The cost model: the emitted code against the library call, in x86's
; TargetTransformInfo reciprocal-throughput units. A call in straight-line
; code is left where the replacement costs more (here the total form, with
; its two divisions); in a loop the cost is per vector lane, since the
; sequence is what lets the loop vectorize. no-cost-model transforms anyway.
; RUN: %fastpow-opt -passes='fastpow<policy=total>' -pass-remarks=fastpow -pass-remarks-missed=fastpow -S %s 2>%t.remarks | FileCheck %s
; RUN: FileCheck --check-prefix=REMARK %s < %t.remarks
; RUN: %fastpow-opt -passes='fastpow<policy=total;no-cost-model>' -S %s | FileCheck %s --check-prefix=FORCED
; REQUIRES: x86_64

target datalayout = "e-m:e-p270:32:32-p271:32:32-p272:64:64-i64:64-i128:128-f80:128-n8:16:32:64-S128"
target triple = "x86_64-unknown-linux-gnu"

; REMARK: remark: <unknown>:0:0: left 'powf' alone: the replacement would cost {{[0-9]+}} against the call's 56 (reciprocal throughput)
; CHECK-LABEL: @straight_line(
; CHECK:       call float @powf(float %x, float %s)
; FORCED-LABEL: @straight_line(
; FORCED-NOT:  call float @powf
define float @straight_line(float %x, float %s) {
  %r = call float @powf(float %x, float %s)
  ret float %r
}

; The clamped constant case costs less than the call even in scalar code.
; REMARK: remark: <unknown>:0:0: replaced 'powf' (lowering inline-fmul, exponent 6.35, {{.*}}). {{[0-9]+}} instructions; cost {{[1-4][0-9]}} against the call's 56
; CHECK-LABEL: @clamped(
; CHECK-NOT:   call float @powf
define float @clamped(float %x) {
  %lo = call float @llvm.minnum.f32(float %x, float 1.0)
  %c = call float @llvm.maxnum.f32(float %lo, float 0.0)
  %r = call float @powf(float %c, float 0x4019666660000000)
  ret float %r
}

; REMARK: remark: <unknown>:0:0: replaced 'powf' (lowering total-branch-free, exponent 6.35, max abs error 0.0197). {{[0-9]+}} instructions; cost {{[0-9]+}} against the call's 56
; CHECK-LABEL: @in_loop(
; CHECK-NOT:   call float @powf
define void @in_loop(ptr noalias %out, ptr noalias %in, i64 %n) {
entry:
  br label %body
body:
  %i = phi i64 [ 0, %entry ], [ %next, %body ]
  %p = getelementptr float, ptr %in, i64 %i
  %x = load float, ptr %p
  %r = call float @powf(float %x, float 0x4019666660000000)
  %q = getelementptr float, ptr %out, i64 %i
  store float %r, ptr %q
  %next = add i64 %i, 1
  %done = icmp eq i64 %next, %n
  br i1 %done, label %exit, label %body
exit:
  ret void
}

declare float @powf(float, float)
