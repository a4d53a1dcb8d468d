; (The paper's core, variant=paper: fmul.ll has the default core's forms.)
; Checks the call site already settles are left out of the sequence.
; RUN: %fastpow-opt -passes='fastpow<variant=paper;max-abs-error=0.02>' -S %s | FileCheck %s

; The base is in [0.25, 0.5]: no subnormal renormalization, and neither the
; x == 0 nor the x == 1 check.
; CHECK-LABEL: @interior_base(
; CHECK-NOT:   sitofp
; CHECK-NOT:   icmp eq i32
; CHECK-NOT:   fcmp oeq
; CHECK:       mul nuw i64
; CHECK-NOT:   icmp eq i32
; CHECK:       ret float
define float @interior_base(float %x) {
  %lo = call float @llvm.maxnum.f32(float %x, float 0.25)
  %c = call float @llvm.minnum.f32(float %lo, float 0.5)
  %r = call float @llvm.pow.f32(float %c, float 1.050000e+01)
  ret float %r
}

; [0, 1] with s < 1 needs all three.
; The base's sign needs no mask: -0 takes the x == 0 case. (The paper's
; core renormalizes by conversion, as its RTL; fmul.ll has the float
; cores' multiply by 2^23.)
; CHECK-LABEL: @full_range(
; CHECK-NOT:   and i32 %{{.*}}, 2147483647
; CHECK:       %[[SUB:.*]] = icmp ult i32 %fastpow.x, 8388608
; CHECK:       %[[AS_FLOAT:.*]] = sitofp i32 %fastpow.x to float
; CHECK:       %[[NORM_BITS:.*]] = bitcast float %[[AS_FLOAT]] to i32
; CHECK:       select i1 %[[SUB]], i32 %[[NORM_BITS]], i32 %fastpow.x
; CHECK:       select i1 %[[SUB]], i32 1249902592, i32 0
; CHECK:       icmp eq i32 %{{.*}}, 1065353216
; CHECK:       fcmp oeq float %c, 0.000000e+00
define float @full_range(float %x) {
  %lo = call float @llvm.maxnum.f32(float %x, float 0.0)
  %c = call float @llvm.minnum.f32(float %lo, float 1.0)
  %r = call float @llvm.pow.f32(float %c, float 5.000000e-01)
  ret float %r
}

; With s >= 1 (1 in 8.16 and up), s * -log2 of a subnormal base's raw bits
; is already >= 126: the sequence underflows to +0 without the
; renormalization (VariantsTest proves it bit for bit), and so does +-0
; without its case or the sign mask: a -0 reads as a negative log, which
; the logical shift into the multiplier makes huge.
; CHECK-LABEL: @exponent_at_least_one(
; CHECK-NOT:   icmp ult i32 %{{.*}}, 8388608
; CHECK-NOT:   and i32 %{{.*}}, 2147483647
; CHECK:       icmp eq i32 %{{.*}}, 1065353216
; CHECK-NOT:   fcmp oeq float %c, 0.000000e+00
; CHECK:       ret float
define float @exponent_at_least_one(float %x) {
  %lo = call float @llvm.maxnum.f32(float %x, float 0.0)
  %c = call float @llvm.minnum.f32(float %lo, float 1.0)
  %r = call float @llvm.pow.f32(float %c, float 1.500000e+00)
  ret float %r
}

; s = 0 folds the whole sequence to 1.0, pow(0, 0) included.
; CHECK-LABEL: @exponent_zero(
; CHECK-NOT:   @llvm.pow
; CHECK:       ret float 1.000000e+00
define float @exponent_zero(float %x) {
  %lo = call float @llvm.maxnum.f32(float %x, float 0.0)
  %c = call float @llvm.minnum.f32(float %lo, float 1.0)
  %r = call float @llvm.pow.f32(float %c, float 0.0)
  ret float %r
}

; nofpclass(sub) drops the renormalization even where the range allows
; subnormals.
; CHECK-LABEL: @no_subnormals(
; CHECK-NOT:   sitofp
; CHECK:       ret float
define float @no_subnormals(float nofpclass(sub) %x) {
  %lo = call float @llvm.maxnum.f32(float %x, float 0.0)
  %c = call float @llvm.minnum.f32(float %lo, float 1.0)
  %r = call float @llvm.pow.f32(float %c, float 5.000000e-01)
  ret float %r
}
