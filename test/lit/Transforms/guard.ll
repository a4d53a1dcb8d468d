; The default policy: where the IR does not prove the base in [0, 1] or a
; run-time exponent in [0, 256), the fast path runs behind a check and the
; original call stays on a cold path, so results outside the domain are
; exactly libm's. Only the checks the facts leave open are emitted.
; RUN: %fastpow-opt -passes=fastpow -pass-remarks=fastpow -S %s 2>%t.remarks | FileCheck %s
; RUN: FileCheck --check-prefix=REMARK %s < %t.remarks
; A second run leaves the cold call alone: one guard, one call.
; RUN: %fastpow-opt -passes='fastpow,fastpow' -S %s | FileCheck %s --check-prefix=TWICE
; The paper's 8.16 core checks a run-time exponent against 256 too.
; RUN: %fastpow-opt -passes='fastpow<variant=paper;no-cost-model>' -pass-remarks=fastpow -S %s 2>%t.paper | FileCheck %s --check-prefix=PAPER
; RUN: FileCheck --check-prefix=PAPER-REMARK %s < %t.paper

; Clamped from below only (std::max(0.f, d)): only x <= 1 is checked.
; With s >= 1, zero and subnormal bases underflow without their own cases.
; REMARK: remark: <unknown>:0:0: replaced 'powf' (lowering guarded-inline-fmul, exponent 47.3, max abs error 0.0197; guarded by x <= 1; the original call otherwise; left out: subnormal renormalization, x == 0 case, s == 0 case)
; PAPER-REMARK: remark: <unknown>:0:0: replaced 'powf' (lowering guarded-inline-integer, exponent 47.3 = 0x2f4ccd in 8.16, max abs error 0.0197; guarded by x <= 1; the original call otherwise; left out: exponent conversion, subnormal renormalization, x == 0 case, s == 0 case)
; CHECK-LABEL: @below_only(
; CHECK-NOT:   icmp sgt
; CHECK:       %[[FC:.*]] = freeze float %c
; CHECK-NEXT:  %fastpow.in.domain = fcmp ole float %[[FC]], 1.000000e+00
; CHECK-NEXT:  br i1 %fastpow.in.domain, label %fastpow.fast, label %fastpow.libcall, !prof ![[LIKELY:[0-9]+]]
; CHECK:       fastpow.fast:
; CHECK:       %fastpow.product = fmul float %{{.*}}, 0x4047A66660000000
; PAPER-LABEL: @below_only(
; PAPER:       mul nuw i64 %{{.*}}, 3099853
; CHECK:       fastpow.libcall:
; CHECK-NEXT:  %[[COLD:.*]] = call float @powf(float %c, float 0x4047A66660000000), !fastpow.cold
; CHECK:       fastpow.join:
; CHECK-NEXT:  %r = phi float [ %fastpow, %fastpow.fast ], [ %[[COLD]], %fastpow.libcall ]
; TWICE-LABEL: @below_only(
; TWICE-COUNT-1: fastpow.in.domain =
; TWICE-COUNT-1: call float @powf
; TWICE:       ret float %r
define float @below_only(float %x) {
  %pos = fcmp ogt float %x, 0.0
  %c = select i1 %pos, float %x, float 0.0
  %r = call float @powf(float %c, float 0x4047A66660000000)
  ret float %r
}

; Nothing known: both bounds. The lower one tests the sign bit, so -0 takes
; the call too; the upper one is ordered, so NaN does.
; CHECK-LABEL: @unclamped(
; CHECK:       %[[FX:.*]] = freeze float %x
; CHECK-NEXT:  %[[BITS:.*]] = bitcast float %[[FX]] to i32
; CHECK-NEXT:  %[[LO:.*]] = icmp sgt i32 %[[BITS]], -1
; CHECK-NEXT:  %[[HI:.*]] = fcmp ole float %[[FX]], 1.000000e+00
; CHECK-NEXT:  %fastpow.in.domain = and i1 %[[LO]], %[[HI]]
define float @unclamped(float %x) {
  %r = call float @llvm.pow.f32(float %x, float 0x4019666660000000)
  ret float %r
}

; Bounds proven but NaN not (both compares let NaN through): a NaN check.
; CHECK-LABEL: @nan_only(
; CHECK:       %[[FN:.*]] = freeze float %c
; CHECK-NEXT:  %fastpow.in.domain = fcmp ord float %[[FN]], %[[FN]]
define float @nan_only(float %x) {
  %neg = fcmp olt float %x, 0.0
  %lo = select i1 %neg, float 0.0, float %x
  %big = fcmp ogt float %lo, 1.0
  %c = select i1 %big, float 1.0, float %lo
  %r = call float @llvm.pow.f32(float %c, float 0x4019666660000000)
  ret float %r
}

; ... unless the call's nnan says NaN cannot reach it.
; CHECK-LABEL: @nan_only_nnan(
; CHECK-NOT:   fastpow.in.domain
; CHECK-NOT:   call {{.*}}@{{[a-z.]*}}pow
; CHECK:       ret float
define float @nan_only_nnan(float %x) {
  %neg = fcmp olt float %x, 0.0
  %lo = select i1 %neg, float 0.0, float %x
  %big = fcmp ogt float %lo, 1.0
  %c = select i1 %big, float 1.0, float %lo
  %r = call nnan float @llvm.pow.f32(float %c, float 0x4019666660000000)
  ret float %r
}

; A run-time exponent (a material's shininess): the fmul core takes it as it
; is, behind 0 < s < 65536; the base is proven, so it is not checked.
; REMARK: replaced 'powf' (lowering guarded-inline-fmul, run-time exponent, multiplied in float, max abs error 0.0197; guarded by 0 < s < 65536; the original call otherwise; left out: s == 0 case)
; CHECK-LABEL: @runtime_exponent(
; CHECK-NOT:   fcmp {{.*}} %c
; CHECK:       %[[FS:.*]] = freeze float %s
; CHECK-NEXT:  %[[SLO:.*]] = fcmp ogt float %[[FS]], 0.000000e+00
; CHECK-NEXT:  %[[SHI:.*]] = fcmp olt float %[[FS]], 6.553600e+04
; CHECK-NEXT:  %fastpow.in.domain = and i1 %[[SLO]], %[[SHI]]
; CHECK-NEXT:  br i1 %fastpow.in.domain
; CHECK:       fastpow.fast:
; CHECK:       %fastpow.product = fmul float %{{.*}}, %s
; The exponent may be 0 at run time: the guard sends it to the call, whose
; pow(x, 0) = 1 is the case's, so the fast path has none.
; CHECK-NOT:   fcmp oeq float %s, 0.000000e+00
; CHECK:       fastpow.libcall:
; CHECK-NEXT:  call float @powf(float %c, float %s), !fastpow.cold
; The paper's core: range-checked, converted to 8.16 in the fast path.
; PAPER-REMARK: replaced 'powf' (lowering guarded-inline-integer, run-time exponent converted to 8.16, max abs error 0.0197; guarded by 0 < s < 256; the original call otherwise; left out: s == 0 case)
; PAPER-LABEL: @runtime_exponent(
; PAPER-NOT:   fcmp {{.*}} %c
; PAPER:       %[[PS:.*]] = freeze float %s
; PAPER-NEXT:  %[[SLO:.*]] = fcmp ogt float %[[PS]], 0.000000e+00
; PAPER-NEXT:  %[[SHI:.*]] = fcmp olt float %[[PS]], 2.560000e+02
; PAPER-NEXT:  %fastpow.in.domain = and i1 %[[SLO]], %[[SHI]]
; PAPER:       fastpow.fast:
; PAPER:       bitcast float %s to i32
; PAPER:       %fastpow.s16 = select
; PAPER:       mul nuw i64 %{{.*}}, %{{.*}}
; PAPER-NOT:   icmp eq i32 %fastpow.s16, 0
; PAPER:       fastpow.libcall:
; PAPER-NEXT:  call float @powf(float %c, float %s), !fastpow.cold
%struct.material = type { float, float }
define float @runtime_exponent(float %x, ptr %m) {
  %lo = call float @llvm.minnum.f32(float %x, float 1.0)
  %c = call float @llvm.maxnum.f32(float %lo, float 0.0)
  %sp = getelementptr inbounds %struct.material, ptr %m, i64 0, i32 1
  %s = load float, ptr %sp
  %r = call float @powf(float %c, float %s)
  ret float %r
}

; Vector calls check every lane.
; CHECK-LABEL: @vector(
; CHECK:       %[[LO:.*]] = icmp sgt <4 x i32>
; CHECK:       %[[HI:.*]] = fcmp ole <4 x float>
; CHECK-NEXT:  %[[BOTH:.*]] = and <4 x i1> %[[LO]], %[[HI]]
; CHECK-NEXT:  %fastpow.in.domain = call i1 @llvm.vector.reduce.and.v4i1(<4 x i1> %[[BOTH]])
; CHECK:       call <4 x float> @llvm.pow.v4f32(<4 x float> %x, {{.*}}), !fastpow.cold
define <4 x float> @vector(<4 x float> %x) {
  %r = call <4 x float> @llvm.pow.v4f32(<4 x float> %x, <4 x float> splat (float 1.050000e+01))
  ret <4 x float> %r
}

; In a loop the cold call is marked for fastpow-widen-cold, which keeps it
; vectorizable (widen-cold.ll), and the remark says so.
; REMARK: replaced 'powf' (lowering guarded-inline-fmul, exponent 6.35, max abs error 0.0197; guarded by x <= 1; the original call otherwise; left out: subnormal renormalization, x == 0 case, s == 0 case). In a loop the cold call stays vectorizable: a vectorized loop checks each vector once and calls 'powf' only for the lanes outside the domain
; CHECK-LABEL: @loop(
; CHECK:       call float @powf(float %c, float 0x4019666660000000), !fastpow.cold ![[EMPTY:[0-9]+]], !fastpow.widen ![[EMPTY]]
define void @loop(ptr %out, ptr %in, i64 %n) {
entry:
  br label %body
body:
  %i = phi i64 [ 0, %entry ], [ %next, %body ]
  %p = getelementptr float, ptr %in, i64 %i
  %x = load float, ptr %p
  %c = call float @llvm.maxnum.f32(float %x, float 0.0)
  %r = call float @powf(float %c, float 0x4019666660000000)
  %q = getelementptr float, ptr %out, i64 %i
  store float %r, ptr %q
  %next = add i64 %i, 1
  %done = icmp eq i64 %next, %n
  br i1 %done, label %exit, label %body
exit:
  ret void
}

; CHECK: ![[LIKELY]] = !{!"branch_weights", i32 1048576, i32 1}
declare float @powf(float, float)
