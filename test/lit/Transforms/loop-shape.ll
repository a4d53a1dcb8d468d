; Loops the vectorizer surely leaves are seen before anything is emitted
; (LoopShape.h): an outer loop, a call with no vector form, a float sum in
; C's order on x86. There the call is left at once, with that reason; a
; loop the vectorizer may widen still gets the per-lane costing.
; RUN: %fastpow-opt -passes=fastpow -pass-remarks-missed=fastpow -pass-remarks=fastpow -disable-output %s 2>&1 | FileCheck %s
; A loop not in simplified form (no preheader, as before LoopSimplify in the
; early run) is not asked about reductions, and never crashes the pass.
; RUN: %fastpow-opt -passes='fastpow<no-cost-model>' -S %s | FileCheck %s --check-prefix=IR

target datalayout = "e-m:e-p270:32:32-p271:32:32-p272:64:64-i64:64-i128:128-f80:128-n8:16:32:64-S128"
target triple = "x86_64-unknown-linux-gnu"

declare float @powf(float, float)
declare float @llvm.maxnum.f32(float, float)
declare float @llvm.minnum.f32(float, float)
declare i1 @occluded(i64)

; CHECK: remark: <unknown>:0:0: left 'powf' alone: the loop calls 'occluded', which the vectorizer cannot widen, and the scalar sequence would cost
define void @shadowed(ptr noalias %out, ptr noalias %in, i64 %n) {
entry:
  br label %loop
loop:
  %i = phi i64 [ 0, %entry ], [ %i.next, %latch ]
  %hit = call i1 @occluded(i64 %i)
  br i1 %hit, label %latch, label %lit
lit:
  %p = getelementptr inbounds float, ptr %in, i64 %i
  %x = load float, ptr %p
  %lo = call float @llvm.maxnum.f32(float %x, float 0.0)
  %c = call float @llvm.minnum.f32(float %lo, float 1.0)
  %r = call float @powf(float %c, float 0x4019666660000000)
  %q = getelementptr inbounds float, ptr %out, i64 %i
  store float %r, ptr %q
  br label %latch
latch:
  %i.next = add nuw i64 %i, 1
  %done = icmp eq i64 %i.next, %n
  br i1 %done, label %exit, label %loop
exit:
  ret void
}

; CHECK: remark: <unknown>:0:0: left 'powf' alone: the loop sums floats in C's order (no reassociation), which the vectorizer keeps scalar on this target
define float @sum(ptr noalias %in, i64 %n) {
entry:
  br label %loop
loop:
  %i = phi i64 [ 0, %entry ], [ %i.next, %loop ]
  %acc = phi float [ 0.0, %entry ], [ %acc.next, %loop ]
  %p = getelementptr inbounds float, ptr %in, i64 %i
  %x = load float, ptr %p
  %lo = call float @llvm.maxnum.f32(float %x, float 0.0)
  %c = call float @llvm.minnum.f32(float %lo, float 1.0)
  %r = call float @powf(float %c, float 0x4019666660000000)
  %acc.next = fadd float %acc, %r
  %i.next = add nuw i64 %i, 1
  %done = icmp eq i64 %i.next, %n
  br i1 %done, label %exit, label %loop
exit:
  ret float %acc.next
}

; The same sum with reassociation may vectorize: costed per lane.
; CHECK: remark: <unknown>:0:0: replaced 'powf' (lowering inline-fmul
define float @sum_reassoc(ptr noalias %in, i64 %n) {
entry:
  br label %loop
loop:
  %i = phi i64 [ 0, %entry ], [ %i.next, %loop ]
  %acc = phi float [ 0.0, %entry ], [ %acc.next, %loop ]
  %p = getelementptr inbounds float, ptr %in, i64 %i
  %x = load float, ptr %p
  %lo = call float @llvm.maxnum.f32(float %x, float 0.0)
  %c = call float @llvm.minnum.f32(float %lo, float 1.0)
  %r = call float @powf(float %c, float 0x4019666660000000)
  %acc.next = fadd reassoc float %acc, %r
  %i.next = add nuw i64 %i, 1
  %done = icmp eq i64 %i.next, %n
  br i1 %done, label %exit, label %loop
exit:
  ret float %acc.next
}

; Two latches (the header's phis take two back edges).
; IR-LABEL: define float @two_latches(
; IR-NOT:   call float @powf
; IR:       ret float
define float @two_latches(float %s, ptr %flags) {
entry:
  br label %loop
loop:
  %c = phi float [ 0.5, %entry ], [ %next, %again ], [ %next, %skip ]
  %i = phi i64 [ 0, %entry ], [ %i.next, %again ], [ %i.next, %skip ]
  %lo = call float @llvm.maxnum.f32(float %c, float 0.0)
  %cl = call float @llvm.minnum.f32(float %lo, float 1.0)
  %p = call float @powf(float %cl, float 0x4019666660000000)
  %next = fadd float %p, 2.500000e-01
  %i.next = add i64 %i, 1
  %fp = getelementptr inbounds i8, ptr %flags, i64 %i
  %f = load i8, ptr %fp
  %odd = icmp ne i8 %f, 0
  br i1 %odd, label %skip, label %again
skip:
  br label %loop
again:
  %done = icmp eq i64 %i.next, 100
  br i1 %done, label %exit, label %loop
exit:
  ret float %next
}

; IR-LABEL: define float @no_preheader(
; IR-NOT:   call float @powf
; IR:       ret float
define float @no_preheader(float %s, i1 %c0) {
entry:
  br i1 %c0, label %loop, label %other
other:
  br label %loop
loop:
  %c = phi float [ 0.5, %entry ], [ 0.5, %other ], [ %next, %loop ]
  %i = phi i32 [ 0, %entry ], [ 0, %other ], [ %i.next, %loop ]
  %lo = call float @llvm.maxnum.f32(float %c, float 0.0)
  %cl = call float @llvm.minnum.f32(float %lo, float 1.0)
  %p = call float @powf(float %cl, float 0x4019666660000000)
  %next = fadd float %p, 2.500000e-01
  %i.next = add i32 %i, 1
  %done = icmp eq i32 %i.next, 100
  br i1 %done, label %exit, label %loop
exit:
  ret float %next
}
