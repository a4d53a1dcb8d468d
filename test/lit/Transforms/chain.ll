; Small integer exponents: a multiply chain is cheaper and more exact than
; the datapath, and valid for every base, so no guard (cost model:
; at most max-chain multiplies, 12 by default).
; RUN: %fastpow-opt -passes=fastpow -pass-remarks=fastpow -S %s 2>%t.remarks | FileCheck %s
; RUN: FileCheck --check-prefix=REMARK %s < %t.remarks
; RUN: %fastpow-opt -passes='fastpow<max-chain=0>' -S %s | FileCheck %s --check-prefix=NOCHAIN

; REMARK: replaced 'llvm.pow.f32' (lowering multiply-chain, exponent 3)
; CHECK-LABEL: @cube(
; CHECK-NEXT:  %[[SQ:.*]] = fmul float %x, %x
; CHECK-NEXT:  %r = fmul float %x, %[[SQ]]
; CHECK-NEXT:  ret float %r
; NOCHAIN-LABEL: @cube(
; NOCHAIN:       fastpow.in.domain
define float @cube(float %x) {
  %r = call float @llvm.pow.f32(float %x, float 3.0)
  ret float %r
}

; 40 = 101000b: five squarings and one multiply; the call's flags stay.
; CHECK-LABEL: @pow40_fast(
; CHECK-COUNT-6: fmul fast float
; CHECK-NOT:   fmul
; CHECK:       ret float
define float @pow40_fast(float %x) {
  %r = call fast float @llvm.pow.f32(float %x, float 40.0)
  ret float %r
}

; 35 needs 7 (five squarings, two multiplies): the chain clang itself
; builds under -ffast-math, never a guarded datapath.
; CHECK-LABEL: @powi35_fast(
; CHECK-NOT:   fastpow.in.domain
; CHECK-COUNT-7: fmul fast float
; CHECK-NOT:   fmul
define float @powi35_fast(float %x) {
  %c = call float @llvm.maxnum.f32(float %x, float 0.0)
  %r = call fast float @llvm.powi.f32.i32(float %c, i32 35)
  ret float %r
}

; 255 needs 14 multiplies: the datapath instead (here with a clamp).
; CHECK-LABEL: @pow255(
; CHECK-NOT:   fmul
; CHECK:       %fastpow.product = fmul float %{{.*}}, 2.550000e+02
define float @pow255(float %x) {
  %lo = call float @llvm.minnum.f32(float %x, float 1.0)
  %c = call float @llvm.maxnum.f32(float %lo, float 0.0)
  %r = call float @llvm.pow.f32(float %c, float 255.0)
  ret float %r
}

; x^1 is x and x^2 is x * x, exactly.
; CHECK-LABEL: @small(
; CHECK-NEXT:  %b = fmul double %x, %x
; CHECK-NEXT:  %s = fadd double %x, %b
define double @small(double %x) {
  %a = call double @llvm.pow.f64(double %x, double 1.0)
  %b = call double @pow(double %x, double 2.0)
  %s = fadd double %a, %b
  ret double %s
}

; powi, as -ffast-math writes integer exponents.
; CHECK-LABEL: @powi5(
; CHECK-COUNT-3: fmul <2 x float>
; CHECK-NOT:   call {{.*}}pow
define <2 x float> @powi5(<2 x float> %x) {
  %r = call <2 x float> @llvm.powi.v2f32.i32(<2 x float> %x, i32 5)
  ret <2 x float> %r
}

; s = 0 folds to 1 for every base.
; CHECK-LABEL: @zero(
; CHECK-NEXT:  ret float 1.000000e+00
define float @zero(float %x) {
  %r = call float @powf(float %x, float 0.0)
  ret float %r
}

declare double @pow(double, double)
declare float @powf(float, float)
