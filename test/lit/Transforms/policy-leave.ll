; With policy=leave, a call whose base or exponent the IR does not settle is
; left alone (the default policy guards it instead: see guard.ll).
; RUN: %fastpow-opt -passes='fastpow<policy=leave>' -pass-remarks-missed=fastpow -S %s 2>%t.remarks | FileCheck %s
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
  %r = call float @llvm.pow.f32(float %c, float 1.050000e+01)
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
  %r = call float @llvm.pow.f32(float %c, float 1.050000e+01)
  ret float %r
}

; REMARK: left 'llvm.pow.f32' alone: the exponent is not a compile-time constant (policy=leave)
; CHECK-LABEL: @runtime_exponent(
; CHECK:       call float @llvm.pow.f32(float %c, float %s)
define float @runtime_exponent(float %x, float %s) {
  %lo = call float @llvm.minnum.f32(float %x, float 1.0)
  %c = call float @llvm.maxnum.f32(float %lo, float 0.0)
  %r = call float @llvm.pow.f32(float %c, float %s)
  ret float %r
}

