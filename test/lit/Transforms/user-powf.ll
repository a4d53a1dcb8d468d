; A powf defined in this module is the user's, not the library's.
; RUN: %fastpow-opt -passes=fastpow -pass-remarks-missed=fastpow -S %s 2>%t.remarks | FileCheck %s
; RUN: FileCheck --check-prefix=REMARK %s < %t.remarks

; REMARK: left 'powf' alone: it calls a pow defined in this module, not the library's
; CHECK-LABEL: @caller(
; CHECK:       call float @powf(float %c, float 1.050000e+01)
define float @caller(float %x) {
  %lo = call float @llvm.minnum.f32(float %x, float 1.0)
  %c = call float @llvm.maxnum.f32(float %lo, float 0.0)
  %r = call float @powf(float %c, float 1.050000e+01)
  ret float %r
}

define float @powf(float %a, float %b) {
  ret float 4.2e+01
}
