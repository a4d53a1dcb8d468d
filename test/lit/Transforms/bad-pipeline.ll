; A malformed pass name is a clear error from the pipeline parser, not a
; crash; the plugin in a default pipeline acts only under -fast-specular.
; RUN: not %fastpow-opt -passes='fastpow<bogus>' -disable-output %s 2>&1 | FileCheck %s --check-prefix=BAD
; RUN: %fastpow-opt -passes='default<O2>' -S %s | FileCheck %s --check-prefix=OFF
; RUN: %fastpow-opt -fast-specular -passes='default<O2>' -S %s | FileCheck %s --check-prefix=ON

; BAD: unknown {{.*}}pass name 'fastpow<bogus>'

; OFF-LABEL: @f(
; OFF:       call float @llvm.pow.f32
; ON-LABEL:  @f(
; ON-NOT:    @llvm.pow
; ON:        %fastpow.product = fmul float {{.*}}1.050000e+01
; ON:        %fastpow.y =
; ON-NOT:    @llvm.pow
define float @f(float %x) {
  %lo = call float @llvm.minnum.f32(float %x, float 1.0)
  %c = call float @llvm.maxnum.f32(float %lo, float 0.0)
  %r = call float @llvm.pow.f32(float %c, float 1.050000e+01)
  ret float %r
}
