; The cost model: the emitted code's TargetTransformInfo cost against the
; library call's for the function's CPU family (CallCost.h), with a margin:
; a call is replaced only where the sequence is predicted at least
; min-gain (1.25) times cheaper. A baseline x86-64 build runs on AMD and
; Intel, so it takes the lower call cost of the two. In a loop the cost is
; per vector lane, since the sequence is what lets the loop vectorize; with
; defer-loop-choice (clang's pipeline) that holds only if the loop does.
; RUN: %fastpow-opt -passes='fastpow<policy=total>' -pass-remarks=fastpow -pass-remarks-missed=fastpow -S %s 2>%t.remarks | FileCheck %s
; RUN: FileCheck --check-prefix=REMARK %s < %t.remarks
; RUN: %fastpow-opt -passes='fastpow<policy=total;no-cost-model>' -S %s | FileCheck %s --check-prefix=FORCED
; RUN: %fastpow-opt -passes='fastpow<policy=total;min-gain=0.5>' -S %s | FileCheck %s --check-prefix=GAIN
; RUN: %fastpow-opt -passes='fastpow<policy=total;defer-loop-choice>' -S %s | FileCheck %s --check-prefix=DEFER
; REQUIRES: x86_64

target datalayout = "e-m:e-p270:32:32-p271:32:32-p272:64:64-i64:64-i128:128-f80:128-n8:16:32:64-S128"
target triple = "x86_64-unknown-linux-gnu"

; REMARK: remark: <unknown>:0:0: left 'powf' alone: the replacement would cost {{[0-9]+}} against the call's 35 on x86-64 (AMD and Intel) (reciprocal throughput); it must be predicted at least 1.25x faster (min-gain)
; CHECK-LABEL: @straight_line(
; CHECK:       call float @powf(float %x, float %s)
; FORCED-LABEL: @straight_line(
; FORCED-NOT:  call float @powf
define float @straight_line(float %x, float %s) {
  %r = call float @powf(float %x, float %s)
  ret float %r
}

; The clamped constant case: the paper's integer datapath (the cheaper
; scalar form) clears the margin on baseline x86-64 (timed on Zen 5, a
; call in straight-line code: 1.37x to 1.62x faster than glibc's powf).
; REMARK: remark: <unknown>:0:0: replaced 'powf' (lowering inline-integer, exponent 6.35 = 0x06599a in 8.16, {{.*}}). {{[0-9]+}} instructions; cost {{[0-9]+}} against the call's 35 on x86-64 (AMD and Intel), latency {{[0-9]+}} against 64
; CHECK-LABEL: @clamped(
; CHECK-NOT:   call float @powf
; GAIN-LABEL:  @clamped(
; GAIN-NOT:    call float @powf
define float @clamped(float %x) {
  %lo = call float @llvm.minnum.f32(float %x, float 1.0)
  %c = call float @llvm.maxnum.f32(float %lo, float 0.0)
  %r = call float @powf(float %c, float 0x4019666660000000)
  ret float %r
}

; On Intel the call costs more: the same sequence clears the margin.
; (The paper's integer datapath is the cheaper scalar form there.)
; REMARK: remark: <unknown>:0:0: replaced 'powf' (lowering inline-integer, exponent 6.35 = 0x06599a in 8.16, {{.*}}). {{[0-9]+}} instructions; cost {{[0-9]+}} against the call's 40 on Intel, latency {{[0-9]+}} against 74
; CHECK-LABEL: @clamped_intel(
; CHECK-NOT:   call float @powf
; GAIN-LABEL:  @clamped_intel(
define float @clamped_intel(float %x) #0 {
  %lo = call float @llvm.minnum.f32(float %x, float 1.0)
  %c = call float @llvm.maxnum.f32(float %lo, float 0.0)
  %r = call float @powf(float %c, float 0x4019666660000000)
  ret float %r
}

; On AMD Zen glibc's powf is about as fast as the guarded scalar sequence
; (the clamped one clears the margin there too, barely).
; REMARK: remark: <unknown>:0:0: left 'powf' alone: the replacement would cost {{[0-9]+}} against the call's 30 on AMD Zen (reciprocal throughput); it must be predicted at least 1.25x faster (min-gain)
; CHECK-LABEL: @clamped_zen(
; CHECK:       call float @powf
define float @clamped_zen(float %x) #1 {
  %c = call float @llvm.maxnum.f32(float %x, float 0.0)
  %r = call float @powf(float %c, float 0x4019666660000000)
  ret float %r
}

; -Os and -Oz: outside loops a call is smaller.
; REMARK: remark: <unknown>:0:0: left 'powf' alone: the function is optimized for size (optsize), and outside a loop the replacement is {{[0-9]+}} instructions against one call
; REMARK: remark: <unknown>:0:0: left 'powf' alone: the function is optimized for size (minsize), and the replacement is {{[0-9]+}} instructions against one call
; GAIN-LABEL:  @clamped_os(
; GAIN:        call float @powf
; GAIN-LABEL:  @clamped_oz(
; GAIN:        call float @powf
define float @clamped_os(float %x) #2 {
  %lo = call float @llvm.minnum.f32(float %x, float 1.0)
  %c = call float @llvm.maxnum.f32(float %lo, float 0.0)
  %r = call float @powf(float %c, float 0x4019666660000000)
  ret float %r
}
define float @clamped_oz(float %x) #3 {
  %lo = call float @llvm.minnum.f32(float %x, float 1.0)
  %c = call float @llvm.maxnum.f32(float %lo, float 0.0)
  %r = call float @powf(float %c, float 0x4019666660000000)
  ret float %r
}

; In a loop, per vector lane: the sequence costed on the lanes the target's
; vector registers hold. With defer-loop-choice (clang's pipeline) the loop
; calls the module's shared sequence, through a choice that fastpow-finalize
; resolves after the vectorizer.
; REMARK: remark: <unknown>:0:0: replaced 'powf' (lowering inline-fmul, exponent 6.35, {{.*}}). {{[0-9]+}} instructions; cost {{[0-9]+}} against the call's 35 on x86-64 (AMD and Intel)
; CHECK-LABEL: @in_loop(
; CHECK-NOT:   call float @powf
; DEFER-LABEL: @in_loop(
; DEFER:       %[[SEQ:.*]] = call float @fastpow.seq.powf.[[KEY:[0-9A-F]+]](float %c, float 0x4019666660000000) #[[SEQVARIANTS:[0-9]+]]
; DEFER:       %r = call float @fastpow.choice.powf(float %[[SEQ]], float %c, float 0x4019666660000000) #[[VARIANTS:[0-9]+]]
define void @in_loop(ptr noalias %out, ptr noalias %in, i64 %n) {
entry:
  br label %body
body:
  %i = phi i64 [ 0, %entry ], [ %next, %body ]
  %p = getelementptr float, ptr %in, i64 %i
  %x = load float, ptr %p
  %lo = call float @llvm.minnum.f32(float %x, float 1.0)
  %c = call float @llvm.maxnum.f32(float %lo, float 0.0)
  %r = call float @powf(float %c, float 0x4019666660000000)
  %q = getelementptr float, ptr %out, i64 %i
  store float %r, ptr %q
  %next = add i64 %i, 1
  %done = icmp eq i64 %next, %n
  br i1 %done, label %exit, label %body
exit:
  ret void
}

; The total form's four SSE lanes: TTI predicts about 1.3x, timing about
; 1.06x (0.83x on mixed inputs), so four lanes carry the model's error: left.
; REMARK: remark: <unknown>:0:0: left 'powf' alone: the replacement would cost {{[0-9]+}} ({{[0-9]+}} per lane of 4) against the call's 35 on x86-64 (AMD and Intel) (reciprocal throughput); it must be predicted at least 2.29x faster (min-gain 1.25 times 1.83, the model's worst error: the total form's four x86 vector lanes are not calibrated by timing)
; CHECK-LABEL: @total_in_loop(
; CHECK:       call float @powf
define void @total_in_loop(ptr noalias %out, ptr noalias %in, i64 %n) {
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

; DEFER:       define internal float @fastpow.seq.powf.[[KEY]](float %0, float %1) #[[HELPER:[0-9]+]] {
; DEFER:       fmul float %{{.*}}, 0x4019666660000000
; DEFER:       declare <8 x float> @fastpow.seq.powf.[[KEY]].N8(<8 x float>, <8 x float>)
; DEFER:       define internal float @fastpow.choice.powf(float %0, float %1, float %2) #[[WRAPPER:[0-9]+]] {
; DEFER-NEXT:    %4 = call float @powf(float %1, float %2), !fastpow.cold
; DEFER:       declare <8 x float> @fastpow.choice.powf.N8(<8 x float>, <8 x float>, <8 x float>)
; DEFER:       attributes #[[WRAPPER]] = { noinline nounwind willreturn memory(none) "fastpow-choice"="the loop did not vectorize, and the scalar sequence would cost {{[0-9]+}} against the call's 35 on x86-64 (AMD and Intel) (reciprocal throughput); it must be predicted at least 1.25x faster (min-gain)" }
; DEFER:       attributes #[[SEQVARIANTS]] = { "vector-function-abi-variant"="_ZGV_LLVM_N2vv_fastpow.seq.powf.[[KEY]](fastpow.seq.powf.[[KEY]].N2),{{.*}}" }
; DEFER:       attributes #[[VARIANTS]] = { "vector-function-abi-variant"="_ZGV_LLVM_N2vvv_fastpow.choice.powf(fastpow.choice.powf.N2),{{.*}},_ZGV_LLVM_N32vvv_fastpow.choice.powf(fastpow.choice.powf.N32)" }

declare float @powf(float, float)
declare float @llvm.minnum.f32(float, float)
declare float @llvm.maxnum.f32(float, float)

attributes #0 = { "target-cpu"="sapphirerapids" }
attributes #1 = { "target-cpu"="znver5" }
attributes #2 = { optsize }
attributes #3 = { minsize optsize }
