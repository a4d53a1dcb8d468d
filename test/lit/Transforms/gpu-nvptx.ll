; On NVPTX the default rung is the hardware's: ex2.approx(s * lg2.approx(x)).
; libdevice's __nv_powf (declared here; linked and held in a real build),
; OpenCL's pow and powr, and llvm.pow are recognized; the integer sequence
; stays selectable; a vector call falls back to fmul.
; RUN: %fastpow-opt -passes='fastpow<no-cost-model>' -pass-remarks=fastpow -pass-remarks-missed=fastpow -S %s 2>%t.remarks | FileCheck %s
; RUN: FileCheck %s --check-prefix=REMARK < %t.remarks
; RUN: %fastpow-opt -passes='fastpow<no-cost-model>' %s | llc -mtriple=nvptx64-nvidia-cuda -mcpu=sm_90 -o - | FileCheck %s --check-prefix=PTX
; RUN: %fastpow-opt -passes='fastpow<no-cost-model;variant=fmul>' -pass-remarks=fastpow -disable-output %s 2>&1 | FileCheck %s --check-prefix=FMUL

target triple = "nvptx64-nvidia-cuda"

; REMARK: replaced '__nv_powf' (lowering inline-hw, exponent 24.6, max abs error 5e-05; left out: range guard, subnormal renormalization, s == 0 case). 3 instructions
; FMUL: replaced '__nv_powf' (lowering inline-fmul, exponent 24.6
; CHECK-LABEL: define float @libdevice(
; CHECK: %[[L:.*]] = call float @llvm.nvvm.lg2.approx.f(float %c)
; CHECK: %[[P:.*]] = fmul float 0x4038999980000000, %[[L]]
; CHECK: call float @llvm.nvvm.ex2.approx.{{f|f32}}(float %[[P]])
; CHECK-NOT: call float @__nv_powf
; PTX-LABEL: .visible .func  (.param .b32 func_retval0) libdevice(
; PTX: lg2.approx.f32
; PTX: mul{{(.rn)?}}.f32
; PTX: ex2.approx.f32
; PTX-NOT: call
; PTX: ret;
define float @libdevice(float %x) {
  %lo = call float @llvm.maxnum.f32(float %x, float 0.0)
  %c = call float @llvm.minnum.f32(float %lo, float 1.0)
  %r = call float @__nv_powf(float %c, float 0x4038999980000000)
  ret float %r
}

; A run-time exponent: the guard 0 < s < 256 (s == 0, which would need a
; case since 0 * -inf is NaN, takes the call, which gives 1).
; REMARK: replaced '__nv_fast_powf' (lowering guarded-inline-hw, run-time exponent, multiplied in float, max abs error 5e-05; guarded by 0 < s < 256; the original call otherwise; left out: s == 0 case)
; CHECK-LABEL: define float @runtime(
; CHECK: fcmp ogt float
; CHECK: fcmp olt float %{{.*}}, 2.560000e+02
; CHECK: call float @llvm.nvvm.lg2.approx.f(
; CHECK-NOT: fcmp oeq float %s, 0.000000e+00
; CHECK: call float @__nv_fast_powf(
define float @runtime(float %x, float %s) {
  %lo = call float @llvm.maxnum.f32(float %x, float 0.0)
  %c = call float @llvm.minnum.f32(float %lo, float 1.0)
  %r = call float @__nv_fast_powf(float %c, float %s)
  ret float %r
}

; OpenCL's powr is defined for x >= 0 only: half the proof, so only x <= 1
; is checked.
; REMARK: replaced '_Z4powrff' (lowering guarded-inline-hw, exponent 60.5, max abs error 5e-05; guarded by x <= 1;
define float @opencl_powr(float %x) {
  %r = call float @_Z4powrff(float %x, float 60.5)
  ret float %r
}

; REMARK: replaced 'llvm.pow.f32' (lowering inline-hw, exponent 10.5,
define float @intrinsic(float %x) {
  %lo = call float @llvm.maxnum.f32(float %x, float 0.0)
  %c = call float @llvm.minnum.f32(float %lo, float 1.0)
  %r = call float @llvm.pow.f32(float %c, float 10.5)
  ret float %r
}

; The units are scalar: a vector call takes fmul.
; REMARK: replaced 'llvm.pow.v2f32' (lowering inline-fmul, exponent 10.5,
define <2 x float> @vector(<2 x float> %x) {
  %lo = call <2 x float> @llvm.maxnum.v2f32(<2 x float> %x, <2 x float> zeroinitializer)
  %c = call <2 x float> @llvm.minnum.v2f32(<2 x float> %lo, <2 x float> <float 1.0, float 1.0>)
  %r = call <2 x float> @llvm.pow.v2f32(<2 x float> %c, <2 x float> <float 10.5, float 10.5>)
  ret <2 x float> %r
}

declare float @__nv_powf(float, float)
declare float @__nv_fast_powf(float, float)
declare float @_Z4powrff(float, float)
declare float @llvm.pow.f32(float, float)
declare <2 x float> @llvm.pow.v2f32(<2 x float>, <2 x float>)
declare float @llvm.maxnum.f32(float, float)
declare float @llvm.minnum.f32(float, float)
declare <2 x float> @llvm.maxnum.v2f32(<2 x float>, <2 x float>)
declare <2 x float> @llvm.minnum.v2f32(<2 x float>, <2 x float>)
