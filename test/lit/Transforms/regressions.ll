; Cases a review found unsound, run through lli: each must give pow's value
; (within the bound) or exactly libm's.
; RUN: %fastpow-opt -passes=fastpow -S %s | %lli | FileCheck %s
; RUN: %fastpow-opt -passes='fastpow<policy=total>' -S %s | %lli | FileCheck %s --check-prefix=TOTAL
; RUN: %fastpow-opt -passes=fastpow -S %s | FileCheck %s --check-prefix=IR
; REQUIRES: x86_64

; A phi's back-edge value is the previous iteration's: assumes made after the
; loop say nothing of it, so the call stays guarded.
; IR-LABEL: @phi_assume(
; IR:       fastpow.in.domain
define float @phi_assume(ptr %q, i1 %c) {
entry:
  br label %header
header:
  %p = phi float [ 0.5, %entry ], [ %v, %header ]
  %v = load float, ptr %q
  br i1 %c, label %header, label %use
use:
  %a = fcmp oge float %v, 0.0
  call void @llvm.assume(i1 %a)
  %b = fcmp ole float %v, 1.0
  call void @llvm.assume(i1 %b)
  %r = call float @llvm.pow.f32(float %p, float 2.5)
  ret float %r
}

; A product of values >= 1e-30 may still underflow to 0 in float: pow(0, s)
; must stay 0.
define float @underflow(float %x, float %y) {
  %a0 = call float @llvm.maxnum.f32(float %x, float 0x39B4484C00000000)
  %a = call float @llvm.minnum.f32(float %a0, float 1.0)
  %b0 = call float @llvm.maxnum.f32(float %y, float 0x39B4484C00000000)
  %b = call float @llvm.minnum.f32(float %b0, float 1.0)
  %p = fmul float %a, %b
  %r = call float @llvm.pow.f32(float %p, float 0x3F50000000000000)
  ret float %r
}

; A product that overflows to inf in float, times 0, is NaN.
define float @overflow(float %x) {
  %a0 = call float @llvm.maxnum.f32(float %x, float 0.0)
  %a = call float @llvm.minnum.f32(float %a0, float 0x47EC363CC0000000)
  %t = fmul float %a, 0x4202A05F20000000
  %u = fmul float %t, 0.0
  %r = call float @llvm.pow.f32(float %u, float 0.5)
  ret float %r
}

; A double that is a float subnormal once truncated.
define float @truncated(double nofpclass(nan inf sub nzero nnorm) %d) {
  %c = call double @llvm.minnum.f64(double %d, double 1.0)
  %f = fptrunc double %c to float
  %r = call float @llvm.pow.f32(float %f, float 0x3F85700000000000)
  ret float %r
}

; Negative bases under the total form: |x| > 1 needs the reciprocal, -0 its
; sign.
define float @negative(float %y, float %s) {
  %a = call float @llvm.fabs.f32(float %y)
  %m = call float @llvm.minnum.f32(float %a, float 5.0)
  %x = fneg float %m
  %r = call float @llvm.pow.f32(float %x, float %s)
  ret float %r
}

; A double exponent below float's range is not 0.
define double @tiny_exponent(double %x, double %s) {
  %c = call double @llvm.maxnum.f64(double %x, double 0.0)
  %d = call double @llvm.minnum.f64(double %c, double 1.0)
  %r = call afn double @llvm.pow.f64(double %d, double %s)
  ret double %r
}

; CHECK: underflow 0
; CHECK-NEXT: overflow {{-?nan}}
; CHECK-NEXT: truncated 0.34
; CHECK-NEXT: negative {{4[0-9.]*}} -0.2{{[0-9]*}} -2{{[0-9.]*}} -inf
; CHECK-NEXT: tiny 0
; TOTAL: negative {{4[0-9.]*}} -0.2{{[0-9]*}} -2{{[0-9.]*}} -inf
@fmt = private constant [84 x i8] c"underflow %.3g\0Aoverflow %.3g\0Atruncated %.2f\0Anegative %.4g %.4g %.4g %.4g\0Atiny %.3g\0A\00"
define i32 @main() {
  %u = call float @underflow(float 0.0, float 0.0)
  %ud = fpext float %u to double
  %o = call float @overflow(float 0x47EC363CC0000000)
  %od = fpext float %o to double
  %t = call float @truncated(double 0x36A0000000000000)
  %td = fpext float %t to double
  %n1 = call float @negative(float 2.0, float 2.0)
  %n1d = fpext float %n1 to double
  %n2 = call float @negative(float 4.0, float -1.0)
  %n2d = fpext float %n2 to double
  %n3 = call float @negative(float 3.0, float 3.0)
  %n3d = fpext float %n3 to double
  %n4 = call float @negative(float 0.0, float -1.0)
  %n4d = fpext float %n4 to double
  %z = call double @tiny_exponent(double 0.0, double 1.0e-300)
  call i32 (ptr, ...) @printf(ptr @fmt, double %ud, double %od, double %td, double %n1d, double %n2d, double %n3d, double %n4d, double %z)
  ret i32 0
}

declare i32 @printf(ptr, ...)
