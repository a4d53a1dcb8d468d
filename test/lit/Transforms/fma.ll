; The polynomial rungs' fused form: one FMA a Horner term (fmaf, correctly
; rounded, so the runtime's fastpowf_rung_fused gives the same bits), taken
; where the target's FMA is no dearer than its multiply; elsewhere (baseline
; x86-64, where llvm.fma would be a library call) the plain form.
; RUN: %fastpow-opt -mtriple=x86_64-unknown-linux-gnu -mcpu=haswell -passes='fastpow<variant=poly5;no-cost-model>' -pass-remarks=fastpow -S %s 2>%t.remarks | FileCheck %s --check-prefix=FMA
; RUN: FileCheck %s --check-prefix=FMA-REMARK < %t.remarks
; RUN: %fastpow-opt -mtriple=x86_64-unknown-linux-gnu -passes='fastpow<variant=poly5;no-cost-model>' -S %s | FileCheck %s --check-prefix=PLAIN
; RUN: %fastpow-opt -passes='fastpow<variant=poly5;no-cost-model>' -S %s | FileCheck %s --check-prefix=PLAIN
; REQUIRES: x86_64

; FMA-REMARK: remark: <unknown>:0:0: replaced 'powf' (lowering inline-poly5-fma, exponent 24.6
; FMA-LABEL: @clamped(
; FMA-COUNT-7: call float @llvm.fma.f32(
; FMA-NOT:     call float @powf
; PLAIN-LABEL: @clamped(
; PLAIN-NOT:   @llvm.fma
; PLAIN:       fmul float
define float @clamped(float %x) {
  %lo = call float @llvm.minnum.f32(float %x, float 1.0)
  %c = call float @llvm.maxnum.f32(float %lo, float 0.0)
  %r = call float @powf(float %c, float 0x40389999A0000000)
  ret float %r
}

declare float @powf(float, float)
declare float @llvm.minnum.f32(float, float)
declare float @llvm.maxnum.f32(float, float)
