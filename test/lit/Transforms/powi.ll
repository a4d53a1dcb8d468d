; llvm.powi: constant exponents beyond a short chain take the datapath with
; n << 16; run-time ones are range-checked (unsigned n < 256).
; RUN: %fastpow-opt -passes=fastpow -S %s | FileCheck %s

; CHECK-LABEL: @const100(
; CHECK:       mul nuw i64 %{{.*}}, 6553600
; CHECK-NOT:   call
define float @const100(float %x) {
  %lo = call float @llvm.minnum.f32(float %x, float 1.0)
  %c = call float @llvm.maxnum.f32(float %lo, float 0.0)
  %r = call float @llvm.powi.f32.i32(float %c, i32 100)
  ret float %r
}

; CHECK-LABEL: @runtime(
; CHECK:       %fastpow.in.domain = icmp ult i32 %n, 256
; CHECK:       fastpow.fast:
; CHECK-NEXT:  %fastpow.s16 = shl i32 %n, 16
; CHECK:       fastpow.libcall:
; CHECK-NEXT:  call float @llvm.powi.f32.i32(float %c, i32 %n), !fastpow.cold
define float @runtime(float %x, i32 %n) {
  %lo = call float @llvm.minnum.f32(float %x, float 1.0)
  %c = call float @llvm.maxnum.f32(float %lo, float 0.0)
  %r = call float @llvm.powi.f32.i32(float %c, i32 %n)
  ret float %r
}
