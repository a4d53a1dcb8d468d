; (The paper's core, variant=paper: fmul.ll has the default core's forms.)
; Exponents from 256 to 65536 (mirror-like materials) take the wide core: the
; full 8.23 log times s in 16.16, shifted by 16.
; RUN: %fastpow-opt -passes='fastpow<variant=paper>' -pass-remarks=fastpow -S %s 2>%t.remarks | FileCheck %s
; RUN: FileCheck --check-prefix=REMARK %s < %t.remarks

; REMARK: replaced 'powf' (lowering inline-integer-wide, exponent 1000.5 = 0x03e88000 in 16.16, max abs error 0.0197
; CHECK-LABEL: @mirror(
; CHECK-NOT:   lshr i32 %fastpow.neglog, 7
; CHECK:       %[[L:.*]] = zext i32 %fastpow.neglog to i64
; CHECK-NEXT:  %fastpow.product = mul nuw i64 %[[L]], 65568768
; CHECK-NEXT:  icmp ult i64 69269232549887, %fastpow.product
; CHECK-NEXT:  lshr i64 %fastpow.product, 16
; CHECK-NOT:   call float @powf
; CHECK:       ret float
define float @mirror(float %x) {
  %lo = call float @llvm.minnum.f32(float %x, float 1.0)
  %c = call float @llvm.maxnum.f32(float %lo, float 0.0)
  %r = call float @powf(float %c, float 1000.5)
  ret float %r
}

declare float @powf(float, float)
