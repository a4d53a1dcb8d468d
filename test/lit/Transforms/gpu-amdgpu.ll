; On AMDGPU the hardware rung is v_exp_f32(s * v_log_f32(x)); v_log_f32
; flushes subnormals, so those are scaled by 2^32 first unless the facts
; settle them (a constant s >= 1). No more instructions than LLVM's own
; lowering of a clamped pow (v_log, v_mul, v_exp).
; RUN: %fastpow-opt -passes='fastpow<no-cost-model>' -pass-remarks=fastpow -S %s 2>%t.remarks | FileCheck %s
; RUN: FileCheck %s --check-prefix=REMARK < %t.remarks
; RUN: %fastpow-opt -passes='fastpow<no-cost-model>' %s | llc -mtriple=amdgcn-amd-amdhsa -mcpu=gfx90a -o - | FileCheck %s --check-prefix=ISA

target triple = "amdgcn-amd-amdhsa"

; REMARK: replaced 'llvm.pow.f32' (lowering inline-hw, exponent 24.6, {{.*}}). 3 instructions
; CHECK-LABEL: define float @constant(
; CHECK: %[[L:.*]] = call float @llvm.amdgcn.log.f32(float %c)
; CHECK: %[[P:.*]] = fmul float 0x4038999980000000, %[[L]]
; CHECK: call float @llvm.amdgcn.exp2.f32(float %[[P]])
; ISA-LABEL: constant:
; ISA: v_log_f32
; ISA-NEXT: v_mul_f32
; ISA-NEXT: v_exp_f32
; ISA-NOT: v_log_f32
; ISA: s_setpc_b64
define float @constant(float %x) {
  %lo = call float @llvm.maxnum.f32(float %x, float 0.0)
  %c = call float @llvm.minnum.f32(float %lo, float 1.0)
  %r = call float @llvm.pow.f32(float %c, float 0x4038999980000000)
  ret float %r
}

; A run-time exponent may be below 1, where a subnormal base matters: it is
; scaled into v_log_f32's range.
; REMARK: replaced 'llvm.pow.f32' (lowering guarded-inline-hw, run-time exponent,
; CHECK-LABEL: define float @small_exponent(
; CHECK: %[[T:.*]] = fcmp olt float %c, 0x3810000000000000
; CHECK: fmul float %c, 0x41F0000000000000
; CHECK: call float @llvm.amdgcn.log.f32(
; CHECK: fsub float
define float @small_exponent(float %x, float %s) {
  %lo = call float @llvm.maxnum.f32(float %x, float 0.0)
  %c = call float @llvm.minnum.f32(float %lo, float 1.0)
  %r = call float @llvm.pow.f32(float %c, float %s)
  ret float %r
}

declare float @llvm.pow.f32(float, float)
declare float @llvm.maxnum.f32(float, float)
declare float @llvm.minnum.f32(float, float)
