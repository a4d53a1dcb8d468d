; policy=total: branch-free for every input, with only the special-case
; handling the base's range leaves open.
; RUN: %fastpow-opt -passes='fastpow<policy=total;no-cost-model>' -pass-remarks=fastpow -S %s 2>%t.remarks | FileCheck %s
; RUN: FileCheck --check-prefix=REMARK %s < %t.remarks

; Nothing known: the signed product (the log is negative above 1; no
; reciprocal), overflow to inf, subnormal results scaled by 2^-64, the sign
; of negative bases (NaN for a non-integer s), NaN inputs. No branch, no
; call, no division. (|s| >= 1.25: a subnormal base's power rounds to 0
; with or without the renormalization, which is left out.)
; REMARK: replaced 'powf' (lowering total-branch-free, exponent 6.35, max abs error 0.0197; left out: subnormal renormalization)
; CHECK-LABEL: @anything(
; CHECK-NOT:   br
; CHECK-NOT:   call float @powf
; CHECK-NOT:   fdiv
; CHECK:       %fastpow.product = fmul float %{{.*}}, 0x4019666660000000
; CHECK:       fcmp ogt float %{{.*}}, 0xC1D0200000000000
; CHECK:       fmul float %{{.*}}, 0x3BF0000000000000
; CHECK:       select i1 %{{.*}}, i32 2139095040
; CHECK:       select i1 %{{.*}}, i32 2143289344
; CHECK:       ret float
define float @anything(float %x) {
  %r = call float @powf(float %x, float 0x4019666660000000)
  ret float %r
}

; Clamped from below, away from 0 (so neither negative, -0 nor NaN): no
; sign or NaN handling.
; REMARK: replaced 'powf' (lowering total-branch-free, exponent 6.35, max abs error 0.0197; left out: negative-base handling, NaN-base check, subnormal renormalization)
; CHECK-LABEL: @positive(
; CHECK-NOT:   2143289344
; CHECK-NOT:   -2147483648
; CHECK:       ret float
define float @positive(float %x) {
  %c = call float @llvm.maxnum.f32(float %x, float 0.25)
  %r = call float @powf(float %c, float 0x4019666660000000)
  ret float %r
}

; Proven in [0, 1]: the plain datapath, total or not.
; CHECK-LABEL: @proven(
; CHECK-NOT:   fdiv
; CHECK:       %fastpow.product = fmul float %{{.*}}, 0x4019666660000000
define float @proven(float %x) {
  %lo = call float @llvm.minnum.f32(float %x, float 1.0)
  %c = call float @llvm.maxnum.f32(float %lo, float 0.0)
  %r = call float @powf(float %c, float 0x4019666660000000)
  ret float %r
}

; A run-time exponent: classified (integer, odd, infinite, NaN) in the code.
; CHECK-LABEL: @runtime(
; CHECK-NOT:   br
; CHECK:       %fastpow.s = bitcast float %s to i32
; s multiplies the signed log as it is: no exponent register, no 64-bit
; multiply, no reciprocal.
; CHECK-NOT:   mul {{.*}}i64
; CHECK:       %fastpow.product = fmul float %{{.*}}, %s
; CHECK-NOT:   fdiv
; CHECK:       ret float
define float @runtime(float %x, float %s) {
  %r = call float @powf(float %x, float %s)
  ret float %r
}

declare float @powf(float, float)

; |x| <= 1 known (a signed clamp): no reciprocal.
; CHECK-LABEL: @signed_unit(
; CHECK-NOT:   fdiv
; CHECK:       ret float
define float @signed_unit(float %x) {
  %lo = call float @llvm.maxnum.f32(float %x, float -1.0)
  %c = call float @llvm.minnum.f32(float %lo, float 1.0)
  %r = call float @powf(float %c, float 0x4019666660000000)
  ret float %r
}
