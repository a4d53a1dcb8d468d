; Calls the pass must not touch stay bit for bit as they were, and each gets
; a missed remark that says why.
; RUN: %fastpow-opt -passes=fastpow -pass-remarks-missed=fastpow -S %s 2>%t.remarks | FileCheck %s
; RUN: FileCheck --check-prefix=REMARK %s < %t.remarks

; REMARK: remark: <unknown>:0:0: left 'llvm.pow.f32' alone: the base is not proven to lie in [0, 1] (it may be NaN, below 0, above 1)
; CHECK-LABEL: @unclamped(
; CHECK-NEXT:  %r = call float @llvm.pow.f32(float %x, float 0x4019666660000000)
; CHECK-NEXT:  ret float %r
define float @unclamped(float %x) {
  %r = call float @llvm.pow.f32(float %x, float 0x4019666660000000)
  ret float %r
}

; REMARK: left 'llvm.pow.f32' alone: the base is not proven to lie in [0, 1] (it may be above 1)
; CHECK-LABEL: @clamped_below_only(
; CHECK:       call float @llvm.pow.f32
define float @clamped_below_only(float %x) {
  %c = call float @llvm.maxnum.f32(float %x, float 0.0)
  %r = call float @llvm.pow.f32(float %c, float 1.0e+01)
  ret float %r
}

; x < 0 ? 0 : (x > 1 ? 1 : x) lets NaN through: both ordered compares are
; false for NaN. (A minnum would have caught it: minnum(NaN, 1) is 1.)
; REMARK: left 'llvm.pow.f32' alone: the base is not proven to lie in [0, 1] (it may be NaN)
; CHECK-LABEL: @select_olt_lets_nan_through(
; CHECK:       call float @llvm.pow.f32
define float @select_olt_lets_nan_through(float %x) {
  %neg = fcmp olt float %x, 0.0
  %lo = select i1 %neg, float 0.0, float %x
  %big = fcmp ogt float %lo, 1.0
  %c = select i1 %big, float 1.0, float %lo
  %r = call float @llvm.pow.f32(float %c, float 1.0e+01)
  ret float %r
}

; REMARK: left 'llvm.pow.f32' alone: the exponent is not a compile-time constant
; CHECK-LABEL: @runtime_exponent(
; CHECK:       call float @llvm.pow.f32(float %c, float %s)
define float @runtime_exponent(float %x, float %s) {
  %lo = call float @llvm.minnum.f32(float %x, float 1.0)
  %c = call float @llvm.maxnum.f32(float %lo, float 0.0)
  %r = call float @llvm.pow.f32(float %c, float %s)
  ret float %r
}

; REMARK: left 'llvm.pow.f32' alone: the exponent is outside [0, 256), the 8.16 range
; REMARK: left 'llvm.pow.f32' alone: the exponent is outside [0, 256), the 8.16 range
; REMARK: left 'llvm.pow.f32' alone: the exponent is outside [0, 256), the 8.16 range
; CHECK-LABEL: @exponent_out_of_range(
; CHECK:       call float @llvm.pow.f32(float %c, float -1.000000e+00)
; CHECK:       call float @llvm.pow.f32(float %c, float 2.560000e+02)
; CHECK:       call float @llvm.pow.f32(float %c, float 0x7FF8000000000000)
define float @exponent_out_of_range(float %x) {
  %lo = call float @llvm.minnum.f32(float %x, float 1.0)
  %c = call float @llvm.maxnum.f32(float %lo, float 0.0)
  %a = call float @llvm.pow.f32(float %c, float -1.0)
  %b = call float @llvm.pow.f32(float %c, float 256.0)
  %n = call float @llvm.pow.f32(float %c, float 0x7FF8000000000000)
  %s = fadd float %a, %b
  %t = fadd float %s, %n
  ret float %t
}

; REMARK: left 'llvm.pow.f32' alone: strictfp: the floating-point environment must be preserved
; CHECK-LABEL: @strict(
; CHECK:       call float @llvm.pow.f32
define float @strict(float %x) strictfp {
  %lo = call float @llvm.minnum.f32(float %x, float 1.0) strictfp
  %c = call float @llvm.maxnum.f32(float %lo, float 0.0) strictfp
  %r = call float @llvm.pow.f32(float %c, float 1.0e+01) strictfp
  ret float %r
}

; REMARK: left 'llvm.pow.f32' alone: the function is optnone
; CHECK-LABEL: @no_opt(
; CHECK:       call float @llvm.pow.f32
define float @no_opt(float %x) optnone noinline {
  %lo = call float @llvm.minnum.f32(float %x, float 1.0)
  %c = call float @llvm.maxnum.f32(float %lo, float 0.0)
  %r = call float @llvm.pow.f32(float %c, float 1.0e+01)
  ret float %r
}

; REMARK: left 'powf' alone: the call is nobuiltin
; CHECK-LABEL: @no_builtin_call(
; CHECK:       call float @powf(float %c, float 1.000000e+01) #[[NOBUILTIN:[0-9]+]]
define float @no_builtin_call(float %x) {
  %lo = call float @llvm.minnum.f32(float %x, float 1.0)
  %c = call float @llvm.maxnum.f32(float %lo, float 0.0)
  %r = call float @powf(float %c, float 1.0e+01) nobuiltin
  ret float %r
}

; -fno-builtin: TargetLibraryInfo says powf is not the library's.
; REMARK: left 'powf' alone: it is not the library pow here (-fno-builtin, or a prototype that does not match)
; CHECK-LABEL: @no_builtins_function(
; CHECK:       call float @powf(float %c, float 1.000000e+01)
define float @no_builtins_function(float %x) "no-builtins" {
  %lo = call float @llvm.minnum.f32(float %x, float 1.0)
  %c = call float @llvm.maxnum.f32(float %lo, float 0.0)
  %r = call float @powf(float %c, float 1.0e+01)
  ret float %r
}

; REMARK: left 'llvm.pow.f64' alone: only single-precision pow is transformed
; CHECK-LABEL: @double_pow(
; CHECK:       call double @llvm.pow.f64
define double @double_pow(double %x) {
  %lo = call double @llvm.minnum.f64(double %x, double 1.0)
  %c = call double @llvm.maxnum.f64(double %lo, double 0.0)
  %r = call double @llvm.pow.f64(double %c, double 1.0e+01)
  ret double %r
}

; REMARK: left 'llvm.pow.nxv4f32' alone: scalable vectors are not supported
; CHECK-LABEL: @scalable(
; CHECK:       call <vscale x 4 x float> @llvm.pow.nxv4f32
define <vscale x 4 x float> @scalable(<vscale x 4 x float> %x) {
  %lo = call <vscale x 4 x float> @llvm.minnum.nxv4f32(<vscale x 4 x float> %x, <vscale x 4 x float> splat (float 1.0))
  %c = call <vscale x 4 x float> @llvm.maxnum.nxv4f32(<vscale x 4 x float> %lo, <vscale x 4 x float> zeroinitializer)
  %r = call <vscale x 4 x float> @llvm.pow.nxv4f32(<vscale x 4 x float> %c, <vscale x 4 x float> splat (float 1.0e+01))
  ret <vscale x 4 x float> %r
}


; REMARK: left 'llvm.pow.f32' alone: pow(x, 1) and pow(x, 2) are exact as x and x * x
; REMARK: left 'llvm.pow.f32' alone: pow(x, 1) and pow(x, 2) are exact as x and x * x
; CHECK-LABEL: @exact_forms(
; CHECK:       call float @llvm.pow.f32(float %c, float 1.000000e+00)
; CHECK:       call float @llvm.pow.f32(float %c, float 2.000000e+00)
define float @exact_forms(float %x) {
  %lo = call float @llvm.minnum.f32(float %x, float 1.0)
  %c = call float @llvm.maxnum.f32(float %lo, float 0.0)
  %a = call float @llvm.pow.f32(float %c, float 1.0)
  %b = call float @llvm.pow.f32(float %c, float 2.0)
  %s = fadd float %a, %b
  ret float %s
}

declare float @powf(float, float)

; CHECK: attributes #[[NOBUILTIN]] = { nobuiltin }
