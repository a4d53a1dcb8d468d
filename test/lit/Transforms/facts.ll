; (The paper's core, variant=paper: fmul.ll has the default core's forms.)
; Each way the IR can prove the base in [0, 1], no guard needed.
; RUN: %fastpow-opt -passes='fastpow<variant=paper>' -S %s | FileCheck %s

; 1 - minnum(x, 1) for x >= 0 (a Fresnel-style term).
; CHECK-LABEL: @one_minus(
; CHECK-NOT:   fastpow.in.domain
; CHECK:       mul nuw i64
; CHECK-NOT:   call {{.*}}pow
define float @one_minus(float nofpclass(nan ninf nnorm nsub) %x) {
  %m = call float @llvm.minnum.f32(float %x, float 1.0)
  %c = fsub float 1.0, %m
  %r = call float @llvm.pow.f32(float %c, float 1.050000e+01)
  ret float %r
}

; llvm.assume of both bounds.
; CHECK-LABEL: @assumed(
; CHECK-NOT:   fastpow.in.domain
; CHECK:       mul nuw i64
define float @assumed(float %x) {
  %ge = fcmp oge float %x, 0.0
  call void @llvm.assume(i1 %ge)
  %le = fcmp ole float %x, 1.0
  call void @llvm.assume(i1 %le)
  %r = call float @llvm.pow.f32(float %x, float 1.050000e+01)
  ret float %r
}

; An assume on another path proves nothing.
; CHECK-LABEL: @assumed_elsewhere(
; CHECK:       fastpow.in.domain
define float @assumed_elsewhere(float %x, i1 %p) {
entry:
  br i1 %p, label %known, label %join
known:
  %ge = fcmp oge float %x, 0.0
  call void @llvm.assume(i1 %ge)
  %le = fcmp ole float %x, 1.0
  call void @llvm.assume(i1 %le)
  br label %join
join:
  %r = call float @llvm.pow.f32(float %x, float 1.050000e+01)
  ret float %r
}

; A product of two clamped values.
; CHECK-LABEL: @product(
; CHECK-NOT:   fastpow.in.domain
; CHECK:       mul nuw i64
define float @product(float %a, float %b) {
  %a1 = call float @llvm.minnum.f32(float %a, float 1.0)
  %a2 = call float @llvm.maxnum.f32(float %a1, float 0.0)
  %b1 = call float @llvm.minnum.f32(float %b, float 1.0)
  %b2 = call float @llvm.maxnum.f32(float %b1, float 0.0)
  %c = fmul float %a2, %b2
  %r = call float @llvm.pow.f32(float %c, float 1.050000e+01)
  ret float %r
}

; SLP-packed clamps reached through extractelement.
; CHECK-LABEL: @packed(
; CHECK-NOT:   fastpow.in.domain
; CHECK:       mul nuw i64
define float @packed(<2 x float> %d) {
  %lo = call <2 x float> @llvm.maxnum.v2f32(<2 x float> %d, <2 x float> zeroinitializer)
  %c2 = call <2 x float> @llvm.minnum.v2f32(<2 x float> %lo, <2 x float> splat (float 1.0))
  %c = extractelement <2 x float> %c2, i64 1
  %r = call float @llvm.pow.f32(float %c, float 1.050000e+01)
  ret float %r
}

; Lower and upper bounds proven separately: a clamp from below, then a
; select from above.
; CHECK-LABEL: @separately(
; CHECK-NOT:   fastpow.in.domain
; CHECK:       mul nuw i64
define float @separately(float %x) {
  %lo = call float @llvm.maxnum.f32(float 0.0, float %x)
  %big = fcmp ugt float %lo, 1.0
  %c = select i1 %big, float 1.0, float %lo
  %r = call float @llvm.pow.f32(float %c, float 1.050000e+01)
  ret float %r
}
