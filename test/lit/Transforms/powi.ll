; (The paper's core, variant=paper: fmul.ll has the default core's forms.)
; llvm.powi: constant exponents beyond a short chain take the datapath with
; n << 16; run-time ones are range-checked (unsigned n < 256).
; RUN: %fastpow-opt -passes='fastpow<variant=paper;min-gain=0.5>' -S %s | FileCheck %s

; CHECK-LABEL: @const255(
; CHECK:       mul nuw i64 %{{.*}}, 16711680
; CHECK-NOT:   call {{.*}}pow
define float @const255(float %x) {
  %lo = call float @llvm.minnum.f32(float %x, float 1.0)
  %c = call float @llvm.maxnum.f32(float %lo, float 0.0)
  %r = call float @llvm.powi.f32.i32(float %c, i32 255)
  ret float %r
}

; CHECK-LABEL: @runtime(
; CHECK:       %[[FN:.*]] = freeze i32 %n
; CHECK-NEXT:  %fastpow.in.domain = icmp ult i32 %[[FN]], 256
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

; A vector base with powi's scalar exponent: the exponent is splatted.
; CHECK-LABEL: @vector_runtime(
; CHECK:       %[[FN:.*]] = freeze i32 %n
; CHECK-NEXT:  %fastpow.in.domain = icmp ult i32 %[[FN]], 256
; CHECK:       fastpow.fast:
; CHECK:       %fastpow.s16 = shl <4 x i32> %{{.*}}, {{splat \(i32 16\)|<i32 16, i32 16, i32 16, i32 16>}}
define <4 x float> @vector_runtime(<4 x float> %x, i32 %n) {
  %lo = call <4 x float> @llvm.minnum.v4f32(<4 x float> %x, <4 x float> splat (float 1.0))
  %c = call <4 x float> @llvm.maxnum.v4f32(<4 x float> %lo, <4 x float> zeroinitializer)
  %r = call <4 x float> @llvm.powi.v4f32.i32(<4 x float> %c, i32 %n)
  ret <4 x float> %r
}

; Unclamped vector base, run-time exponent: the lane checks are reduced one
; by one (valid IR).
; CHECK-LABEL: @vector_unclamped(
; CHECK:       call i1 @llvm.vector.reduce.and.v4i1
; CHECK:       %fastpow.in.domain = and i1
define <4 x float> @vector_unclamped(<4 x float> %x, i32 %n) {
  %r = call <4 x float> @llvm.powi.v4f32.i32(<4 x float> %x, i32 %n)
  ret <4 x float> %r
}

; An i8 exponent is widened before the range check (256 does not fit i8).
; CHECK-LABEL: @narrow(
; CHECK:       %[[FN8:.*]] = freeze i8 %n
; CHECK-NEXT:  %[[W:.*]] = sext i8 %[[FN8]] to i32
; CHECK-NEXT:  %fastpow.in.domain = icmp ult i32 %[[W]], 256
define float @narrow(float %x, i8 %n) {
  %lo = call float @llvm.minnum.f32(float %x, float 1.0)
  %c = call float @llvm.maxnum.f32(float %lo, float 0.0)
  %r = call float @llvm.powi.f32.i8(float %c, i8 %n)
  ret float %r
}

; 2^64 + 3 is not 3: out of every range, left alone.
; CHECK-LABEL: @wide_constant(
; CHECK-NOT:   fmul
; CHECK:       call float @llvm.powi.f32.i128(float %c, i128 18446744073709551619)
define float @wide_constant(float %x) {
  %lo = call float @llvm.minnum.f32(float %x, float 1.0)
  %c = call float @llvm.maxnum.f32(float %lo, float 0.0)
  %r = call float @llvm.powi.f32.i128(float %c, i128 18446744073709551619)
  ret float %r
}
