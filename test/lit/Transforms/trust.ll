; Regressions from an independent differential fuzz (issue 7): each case
; failed before its fix.
; RUN: %fastpow-opt -passes='fastpow<double;no-cost-model;max-abs-error=0.02>' -pass-remarks-missed=fastpow -S %s 2>%t.remarks | FileCheck %s
; RUN: FileCheck --check-prefix=REMARK %s < %t.remarks
; RUN: %fastpow-opt -passes='fastpow<no-cost-model;max-abs-error=0.02>' -pass-remarks-missed=fastpow -S %s 2>%t.nodouble | FileCheck %s --check-prefix=NODOUBLE
; RUN: FileCheck --check-prefix=NODOUBLE-REMARK %s < %t.nodouble
; -0 stays safe whatever InstCombine makes of the sign mask afterwards.
; RUN: %fastpow-opt -passes='fastpow<no-cost-model;max-abs-error=0.02>,instcombine' -S %s | FileCheck %s --check-prefix=LATER

; bfloat has float's exponent range: its fpext can be subnormal, so the
; renormalization stays (bf16 0x0001 is 2^-133): the float cores'
; multiply by 2^23.
; CHECK-LABEL: @from_bfloat(
; CHECK:       %fastpow.x = bitcast float %w to i32
; CHECK-NEXT:  fmul float %w, 0x4160000000000000
define float @from_bfloat(bfloat %x) {
  %lo = call bfloat @llvm.maxnum.bf16(bfloat %x, bfloat 0xR0000)
  %c = call bfloat @llvm.minnum.bf16(bfloat %lo, bfloat 0xR3F80)
  %w = fpext bfloat %c to float
  %r = call float @llvm.pow.f32(float %w, float 0x3F70624DE0000000)
  ret float %r
}

; half's smallest normal (2^-14) is normal in float: no renormalization.
; CHECK-LABEL: @from_half(
; CHECK-NOT:   0x4160000000000000
; CHECK:       ret float
define float @from_half(half %x) {
  %lo = call half @llvm.maxnum.f16(half %x, half 0xH0000)
  %c = call half @llvm.minnum.f16(half %lo, half 0xH3C00)
  %w = fpext half %c to float
  %r = call float @llvm.pow.f32(float %w, float 0x3F70624DE0000000)
  ret float %r
}

; x == +-0 is a float compare, not a test of the masked bits, so a -0 that
; reaches the sequence after its mask is gone still gives +0.
; CHECK-LABEL: @zero_test(
; CHECK:       %[[Z:.*]] = fcmp oeq float %c, 0.000000e+00
; CHECK-NEXT:  select i1 %[[Z]], i32 0,
; LATER-LABEL: @zero_test(
; LATER:       fcmp oeq float %c, 0.000000e+00
define float @zero_test(float %x) {
  %lo = call nsz float @llvm.maximum.f32(float %x, float 0.0)
  %c = call nsz float @llvm.minimum.f32(float %lo, float 1.0)
  %r = call nnan float @llvm.pow.f32(float %c, float 0x3790000000000000)
  ret float %r
}

; A guard branches on frozen operands: a poison base made the call poison,
; not the program undefined.
; CHECK-LABEL: @guard_freezes(
; CHECK:       %[[FX:.*]] = freeze float %c
; CHECK:       fcmp ole float %[[FX]], 1.000000e+00
; CHECK:       %[[FS:.*]] = freeze float %s
; CHECK:       fcmp ogt float %[[FS]], 0.000000e+00
define float @guard_freezes(float %x, float %s) {
  %c = call float @llvm.maxnum.f32(float %x, float 0.0)
  %r = call float @powf(float %c, float %s)
  ret float %r
}

; powi with a vector exponent passes the verifier; it is left alone.
; REMARK: left 'llvm.powi.f32.v4i32' alone: powi with a vector exponent is not supported
; CHECK-LABEL: @powi_vector_exponent(
; CHECK:       call float @llvm.powi.f32.v4i32(float %c, <4 x i32> %n)
define float @powi_vector_exponent(float %x, <4 x i32> %n) {
  %lo = call float @llvm.maxnum.f32(float %x, float 0.0)
  %c = call float @llvm.minnum.f32(float %lo, float 1.0)
  %r = call float @llvm.powi.f32.v4i32(float %c, <4 x i32> %n)
  ret float %r
}

; A double chain rounds: like every double rewrite it needs permission
; (double, or afn on the call); x^2 = x * x is exact and always taken.
; NODOUBLE-REMARK: left 'pow' alone: a double pow with the integer exponent 3 would become 2 multiplies in double, which round unlike pow; that needs -fast-specular-double (fastpow<double>) or afn on the call
; NODOUBLE-LABEL: @double_cube(
; NODOUBLE:       call double @pow(double %x, double 3.000000e+00)
; NODOUBLE:       fmul double %x, %x
; NODOUBLE:       fmul afn double
; CHECK-LABEL: @double_cube(
; CHECK-NOT:   call double @pow
define double @double_cube(double %x) {
  %a = call double @pow(double %x, double 3.0)
  %b = call double @pow(double %x, double 2.0)
  %c = call afn double @llvm.pow.f64(double %x, double 3.0)
  %s = fadd double %a, %b
  %t = fadd double %s, %c
  ret double %t
}

; An assumed lower bound adds nothing above 1: the guard stays (LLVM 19's
; computeKnownFPClass took this base for never positive).
; CHECK-LABEL: @assumed_nonnegative(
; CHECK:       fcmp ole float %{{.*}}, 1.000000e+00
define float @assumed_nonnegative(float %x) {
  %m = call float @llvm.minnum.f32(float %x, float 0x37A16C2000000000)
  %a = call float @llvm.fabs.f32(float %m)
  %nonneg = fcmp oge float %a, 0.0
  call void @llvm.assume(i1 %nonneg)
  %r = call float @llvm.pow.f32(float %a, float 3.5)
  ret float %r
}

declare float @powf(float, float)
declare double @pow(double, double)
