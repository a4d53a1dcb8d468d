; (The paper's core, variant=paper: fmul.ll has the default core's forms.)
; Every clamp idiom that proves the base in [0, 1] is replaced by the
; integer sequence, whatever the operand order.
; RUN: %fastpow-opt -passes='fastpow<variant=paper>' -S %s | FileCheck %s

; 6.35f = 0x4019666660000000; in 8.16 it is 416154.

; CHECK-LABEL: @min_then_max(
; CHECK:       %fastpow.x = bitcast float %c to i32
; With s >= 1 a zero or subnormal base underflows by itself: no
; renormalization, no x == 0 case and no sign mask (a -0 reads as a
; negative log, which the logical shift below makes huge: it underflows
; too). specialization.ll has them, for s < 1.
; CHECK-NEXT:  %fastpow.frac = and i32 %fastpow.x, 8388607
; Eq. 6 as the largest of its lines 7F.0 - q, 7E.F, 7E.C + q (8.23).
; CHECK-NEXT:  %[[NEG:.*]] = sub i32 0, %fastpow.x
; CHECK-NEXT:  %[[Q:.*]] = lshr i32 %fastpow.frac, 2
; CHECK-NEXT:  %[[FALL:.*]] = sub i32 1065353216, %[[Q]]
; CHECK-NEXT:  %[[TWO:.*]] = call i32 @llvm.smax.i32(i32 %[[FALL]], i32 1064828928)
; CHECK-NEXT:  %[[RISE:.*]] = add i32 %[[Q]], 1063256064
; CHECK-NEXT:  %[[OFF:.*]] = call i32 @llvm.smax.i32(i32 %[[TWO]], i32 %[[RISE]])
; CHECK-NEXT:  %fastpow.neglog = add i32 %[[NEG]], %[[OFF]]
; The 24x24 multiply by 6.35 in 8.16, and the underflow test n >= 126.
; CHECK-NEXT:  %[[LOG16:.*]] = lshr i32 %fastpow.neglog, 7
; CHECK-NEXT:  %[[WIDE:.*]] = zext i32 %[[LOG16]] to i64
; CHECK-NEXT:  %fastpow.product = mul nuw i64 %[[WIDE]], 416154
; CHECK-NEXT:  %[[UNDER:.*]] = icmp ult i64 541165879295, %fastpow.product
; CHECK-NEXT:  %[[T64:.*]] = lshr i64 %fastpow.product, 9
; CHECK-NEXT:  %[[T:.*]] = trunc i64 %[[T64]] to i32
; Eq. 9 on eta = ~y: the largest of -q, -0.0625, q - 0.25 is
; |q - 0.125| - 0.125 floored at -0.0625, q - 0.125 taken from the word's
; top (y shifted up, inverted, sign flipped, shifted down); y cancels
; between the exponent field and the mantissa.
; CHECK-NEXT:  %fastpow.y = shl i32 %[[T]], 9
; CHECK-NEXT:  %[[CENTRED:.*]] = xor i32 %fastpow.y, 2147483647
; CHECK-NEXT:  %[[QD:.*]] = ashr i32 %[[CENTRED]], 11
; CHECK-NEXT:  %[[DIST:.*]] = call i32 @llvm.abs.i32(i32 %[[QD]], i1 true)
; CHECK-NEXT:  %[[OFFSET:.*]] = call i32 @llvm.smax.i32(i32 %[[DIST]], i32 524288)
; CHECK-NEXT:  %[[FIELDS:.*]] = sub i32 1064304639, %[[T]]
; CHECK-NEXT:  %fastpow.bits = add i32 %[[FIELDS]], %[[OFFSET]]
; CHECK-NEXT:  select i1 %[[UNDER]], i32 0, i32 %fastpow.bits
; Saturation: x == 1 gives 1 (s is a nonzero constant).
; CHECK-NEXT:  icmp eq i32 %fastpow.x, 1065353216
; CHECK-NEXT:  select i1 %{{.*}}, i32 1065353216, i32
; CHECK-NEXT:  %r = bitcast i32 %{{.*}} to float
; CHECK-NEXT:  ret float %r
define float @min_then_max(float %x) {
  %lo = call float @llvm.minnum.f32(float %x, float 1.0)
  %c = call float @llvm.maxnum.f32(float %lo, float 0.0)
  %r = call float @llvm.pow.f32(float %c, float 0x4019666660000000)
  ret float %r
}

; CHECK-LABEL: @max_then_min_swapped(
; CHECK-NOT:   call float @llvm.pow
; CHECK:       mul nuw i64 %{{.*}}, 416154
; CHECK-NOT:   call float @llvm.pow
define float @max_then_min_swapped(float %x) {
  %hi = call float @llvm.maxnum.f32(float 0.0, float %x)
  %c = call float @llvm.minnum.f32(float 1.0, float %hi)
  %r = call float @llvm.pow.f32(float %c, float 0x4019666660000000)
  ret float %r
}

; fmaximum/fminimum propagate NaN, but a non-NaN input is enough.
; CHECK-LABEL: @maximum_minimum_nnan_source(
; CHECK-NOT:   call float @llvm.pow
; CHECK:       mul nuw i64
define float @maximum_minimum_nnan_source(float nofpclass(nan) %x) {
  %hi = call float @llvm.maximum.f32(float %x, float 0.0)
  %c = call float @llvm.minimum.f32(float %hi, float 1.0)
  %r = call float @llvm.pow.f32(float %c, float 1.050000e+01)
  ret float %r
}

; x > 0 ? x : 0 (NaN goes to 0), then x > 1 ? 1 : x.
; CHECK-LABEL: @select_ogt(
; CHECK-NOT:   call float @llvm.pow
; CHECK:       mul nuw i64 %{{.*}}, 688128
define float @select_ogt(float %x) {
  %pos = fcmp ogt float %x, 0.0
  %lo = select i1 %pos, float %x, float 0.0
  %big = fcmp ogt float %lo, 1.0
  %c = select i1 %big, float 1.0, float %lo
  %r = call float @llvm.pow.f32(float %c, float 1.050000e+01)
  ret float %r
}

; Constant first: 0 < x ? x : 0, and 1 < x ? 1 : x.
; CHECK-LABEL: @select_swapped_compare(
; CHECK-NOT:   call float @llvm.pow
; CHECK:       mul nuw i64
define float @select_swapped_compare(float %x) {
  %pos = fcmp olt float 0.0, %x
  %lo = select i1 %pos, float %x, float 0.0
  %big = fcmp olt float 1.0, %lo
  %c = select i1 %big, float 1.0, float %lo
  %r = call float @llvm.pow.f32(float %c, float 1.050000e+01)
  ret float %r
}

; x < 0 (unordered) ? 0 : x: NaN goes to 0 too.
; CHECK-LABEL: @select_ult_inverted(
; CHECK-NOT:   call float @llvm.pow
; CHECK:       mul nuw i64
define float @select_ult_inverted(float %x) {
  %neg = fcmp ult float %x, 0.0
  %lo = select i1 %neg, float 0.0, float %x
  %c = call float @llvm.minnum.f32(float %lo, float 1.0)
  %r = call float @llvm.pow.f32(float %c, float 1.050000e+01)
  ret float %r
}

; ValueTracking's facts: nofpclass rules out NaN and negatives.
; CHECK-LABEL: @nofpclass_and_min(
; CHECK-NOT:   call float @llvm.pow
; CHECK:       mul nuw i64
define float @nofpclass_and_min(float nofpclass(nan ninf nnorm nsub) %x) {
  %c = call float @llvm.minnum.f32(float %x, float 1.0)
  %r = call float @llvm.pow.f32(float %c, float 1.050000e+01)
  ret float %r
}

; fabs of a non-NaN value, clamped from above.
; CHECK-LABEL: @fabs_min(
; CHECK-NOT:   call float @llvm.pow
; CHECK:       mul nuw i64
define float @fabs_min(float nofpclass(nan) %x) {
  %a = call float @llvm.fabs.f32(float %x)
  %c = call float @llvm.minnum.f32(float %a, float 1.0)
  %r = call float @llvm.pow.f32(float %c, float 1.050000e+01)
  ret float %r
}

; A phi of two clamped values.
; CHECK-LABEL: @phi_of_clamps(
; CHECK-NOT:   call float @llvm.pow
; CHECK:       mul nuw i64
define float @phi_of_clamps(i1 %p, float %x, float %y) {
entry:
  br i1 %p, label %a, label %b
a:
  %ca = call float @llvm.minnum.f32(float %x, float 1.0)
  %ca2 = call float @llvm.maxnum.f32(float %ca, float 0.0)
  br label %join
b:
  %cb = call float @llvm.maxnum.f32(float %y, float 0.25)
  %cb2 = call float @llvm.minnum.f32(float %cb, float 0.5)
  br label %join
join:
  %c = phi float [ %ca2, %a ], [ %cb2, %b ]
  %r = call float @llvm.pow.f32(float %c, float 1.050000e+01)
  ret float %r
}

; Fixed-width vectors take the same sequence, lane-wise.
; CHECK-LABEL: @vector(
; CHECK:       bitcast <4 x float> %c to <4 x i32>
; CHECK:       mul nuw <4 x i64> %{{.*}}, {{splat \(i64 416154\)|<i64 416154, i64 416154, i64 416154, i64 416154>}}
; CHECK-NOT:   call <4 x float> @llvm.pow
; CHECK:       bitcast <4 x i32> %{{.*}} to <4 x float>
define <4 x float> @vector(<4 x float> %x) {
  %lo = call <4 x float> @llvm.minnum.v4f32(<4 x float> %x, <4 x float> splat (float 1.0))
  %c = call <4 x float> @llvm.maxnum.v4f32(<4 x float> %lo, <4 x float> zeroinitializer)
  %r = call <4 x float> @llvm.pow.v4f32(<4 x float> %c, <4 x float> splat (float 0x4019666660000000))
  ret <4 x float> %r
}

; The libcall, recognised through TargetLibraryInfo.
; CHECK-LABEL: @libcall_powf(
; CHECK-NOT:   call float @powf
; CHECK:       mul nuw i64
; CHECK-NOT:   call float @powf
define float @libcall_powf(float %x) {
  %lo = call float @llvm.minnum.f32(float %x, float 1.0)
  %c = call float @llvm.maxnum.f32(float %lo, float 0.0)
  %r = call float @powf(float %c, float 0x4019666660000000)
  ret float %r
}

declare float @powf(float, float)
