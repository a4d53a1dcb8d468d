; policy=total: branch-free for every input, with only the special-case
; handling the base's range leaves open.
; RUN: %fastpow-opt -passes='fastpow<policy=total;no-cost-model>' -pass-remarks=fastpow -S %s 2>%t.remarks | FileCheck %s
; RUN: FileCheck --check-prefix=REMARK %s < %t.remarks

; Nothing known: the signed product (the log is negative above 1; no
; reciprocal), overflow to inf, the sign of negative bases (NaN for a
; non-integer s), NaN inputs. No branch, no call, no division. (|s| >= 1.25:
; a subnormal base's power rounds to 0 with or without the renormalization,
; which is left out.) s > 0: results below 2^-126 underflow to +0 as in the
; fmul core (T + 129 * 2^23 > 255 * 2^23 - 1), and below 65536 the log next
; to 1 is the segments' (no series), so [+0, 1] gets the fmul core's bits.
; REMARK: replaced 'powf' (lowering total-branch-free, exponent 6.35, max abs error 0.0197; left out: subnormal renormalization)
; CHECK-LABEL: @anything(
; CHECK-NOT:   br
; CHECK-NOT:   call float @powf
; CHECK-NOT:   fdiv
; CHECK-NOT:   0x4167154760000000
; CHECK:       %fastpow.product = fmul float %{{.*}}, 0x4019666660000000
; CHECK:       fcmp ogt float %{{.*}}, 0xC1D0200000000000
; CHECK:       [[UNDERFLOW:%.*]] = icmp ult i32 2139095039,
; CHECK-NOT:   0x3BF0000000000000
; CHECK:       select i1 [[UNDERFLOW]], i32 0,
; CHECK:       select i1 %{{.*}}, i32 2139095040
; CHECK:       select i1 %{{.*}}, i32 2143289344
; CHECK:       ret float
define float @anything(float %x) {
  %r = call float @powf(float %x, float 0x4019666660000000)
  ret float %r
}

; s < 0: bases above 1 give results down to 2^-149, formed 2^64 larger and
; scaled back (subnormal results round as the hardware does); no underflow
; to +0 by the fmul core's rule.
; CHECK-LABEL: @negative_exponent(
; CHECK-NOT:   br
; CHECK-NOT:   icmp ult i32 2139095039,
; CHECK:       fmul float %{{.*}}, 0x3BF0000000000000
; CHECK:       ret float
define float @negative_exponent(float %x) {
  %r = call float @powf(float %x, float 0xC019666660000000)
  ret float %r
}

; Beyond the fmul core's exponents the log next to 1 is a series (d + d^2/2
; + d^3/3) / ln 2, so that the bound on [0, 1] holds for every s.
; CHECK-LABEL: @huge_exponent(
; CHECK:       fmul float %{{.*}}, 0x4167154760000000
; CHECK:       fcmp olt float %{{.*}}, 7.812500e-03
; CHECK:       ret float
define float @huge_exponent(float %x) {
  %r = call float @powf(float %x, float 1.0e6)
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
; The series next to 1 only for |s| >= 65536.
; CHECK:       icmp ult i32 1199570943,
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
