; The default fmul core: the 8.23 log in float times s, clamped to 126 * 2^23
; and truncated to 16.23. There is no exponent register: a run-time
; exponent needs no conversion, and constants above 256 need no wide core.
; Like the wide core it takes s below 65536: beyond, the log's last-ulp
; error next to 1, times s, outgrows the bound.
; RUN: %fastpow-opt -passes=fastpow -pass-remarks=fastpow -pass-remarks-missed=fastpow -S %s 2>%t.remarks | FileCheck %s
; RUN: FileCheck --check-prefix=REMARK %s < %t.remarks

; With s >= 1, +-0 is left to the underflow. A constant s clamps the log
; where its product reaches 126 * 2^23 (741730 for s = 1425), not the
; product: one unsigned min, which also keeps a -0 whose sign mask a later
; pass dropped (a huge unsigned log) underflowing; the product then stays
; below 2^31, and the underflow is a signed compare.
; REMARK: replaced 'llvm.pow.f32' (lowering inline-fmul, exponent 1425, max abs error 0.0197; left out: range guard, subnormal renormalization, x == 0 case, s == 0 case)
; CHECK-LABEL: @mirror(
; CHECK-NOT:   mul {{.*}}i64
; CHECK:       %[[CLAMPED:.*]] = call i32 @llvm.umin.i32(i32 %fastpow.neglog, i32 741730)
; CHECK-NEXT:  %[[LOG:.*]] = sitofp i32 %[[CLAMPED]] to float
; CHECK-NEXT:  %fastpow.product = fmul float %[[LOG]], 1.425000e+03
; CHECK-NEXT:  %fastpow.t = fptosi float %fastpow.product to i32
; CHECK-NEXT:  %[[UNDER:.*]] = icmp slt i32 1056964607, %fastpow.t
; CHECK:       select i1 %[[UNDER]], i32 0,
define float @mirror(float %x) {
  %lo = call float @llvm.maxnum.f32(float %x, float 0.0)
  %c = call float @llvm.minnum.f32(float %lo, float 1.0)
  %r = call float @llvm.pow.f32(float %c, float 1425.0)
  ret float %r
}

; A run-time exponent is used as it is, behind 0 < s < 65536 (ordered, so
; not NaN); s == 0 takes the call (libm's 1 is the case's).
; REMARK: replaced 'powf' (lowering guarded-inline-fmul, run-time exponent, multiplied in float, max abs error 0.0197; guarded by 0 < s < 65536; the original call otherwise; left out: s == 0 case)
; CHECK-LABEL: @runtime(
; CHECK:       %[[FS:.*]] = freeze float %s
; CHECK-NEXT:  %[[LO:.*]] = fcmp ogt float %[[FS]], 0.000000e+00
; CHECK-NEXT:  %[[HI:.*]] = fcmp olt float %[[FS]], 6.553600e+04
; CHECK-NEXT:  %fastpow.in.domain = and i1 %[[LO]], %[[HI]]
; CHECK:       fastpow.fast:
; CHECK-NOT:   lshr i32 %{{.*}}, 23
; CHECK:       fmul float %{{.*}}, %s
; CHECK-NOT:   fcmp oeq float %s, 0.000000e+00
; CHECK:       ret float
define float @runtime(float %x, float %s) {
  %lo = call float @llvm.maxnum.f32(float %x, float 0.0)
  %c = call float @llvm.minnum.f32(float %lo, float 1.0)
  %r = call float @powf(float %c, float %s)
  ret float %r
}

; powi: n in [0, 65536) (one unsigned compare), converted with sitofp and
; splatted for a vector base.
; CHECK-LABEL: @powi_vector(
; CHECK:       %[[FN:.*]] = freeze i32 %n
; CHECK-NEXT:  %fastpow.in.domain = icmp ult i32 %[[FN]], 65536
; CHECK:       %fastpow.s = sitofp i32 %n to float
; CHECK:       insertelement <4 x float> poison, float %fastpow.s, i64 0
; CHECK:       fmul <4 x float>
define <4 x float> @powi_vector(<4 x float> %x, i32 %n) {
  %lo = call <4 x float> @llvm.maxnum.v4f32(<4 x float> %x, <4 x float> zeroinitializer)
  %c = call <4 x float> @llvm.minnum.v4f32(<4 x float> %lo, <4 x float> splat (float 1.0))
  %r = call <4 x float> @llvm.powi.v4f32.i32(<4 x float> %c, i32 %n)
  ret <4 x float> %r
}

; 65536 and beyond (infinity included) are left to libm, or the total form.
; REMARK: left 'llvm.pow.f32' alone: the exponent is outside (0, 65536) of rung '{{paper|fmul}}'; policy=total takes it
; CHECK-LABEL: @infinite(
; CHECK:       call float @llvm.pow.f32(float %c, float 0x7FF0000000000000)
define float @infinite(float %x) {
  %lo = call float @llvm.maxnum.f32(float %x, float 0.0)
  %c = call float @llvm.minnum.f32(float %lo, float 1.0)
  %r = call float @llvm.pow.f32(float %c, float 0x7FF0000000000000)
  ret float %r
}

; REMARK: left 'llvm.pow.f32' alone: the exponent is outside (0, 65536) of rung '{{paper|fmul}}'; policy=total takes it
; CHECK-LABEL: @negative(
; CHECK:       call float @llvm.pow.f32(float %c, float -2.500000e+00)
define float @negative(float %x) {
  %lo = call float @llvm.maxnum.f32(float %x, float 0.0)
  %c = call float @llvm.minnum.f32(float %lo, float 1.0)
  %r = call float @llvm.pow.f32(float %c, float -2.5)
  ret float %r
}

declare float @powf(float, float)
