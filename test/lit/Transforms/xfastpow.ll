; The xfastpow rung: on RISC-V with isa=xfastpow a pow call becomes the
; Fastpow instruction (custom-0, funct3 0 for an 8.16 exponent, 1 for 16.16),
; as inline asm that touches no memory: EarlyCSE merges two of them, and
; the module references the runtime's emulation. A constant exponent is
; converted at compile time, a run-time one in software behind the guard.
; RUN: %fastpow-opt -passes='fastpow<isa=xfastpow>' -pass-remarks=fastpow -pass-remarks-missed=fastpow -S %s 2>%t.remarks | FileCheck %s
; RUN: FileCheck %s --check-prefix=REMARK < %t.remarks
; RUN: %fastpow-opt -passes='fastpow<isa=xfastpow>,early-cse' -S %s | FileCheck %s --check-prefix=CSE
; RUN: %fastpow-opt -passes='fastpow<isa=xfastpow;no-cost-model>' -pass-remarks=fastpow -disable-output %s 2>&1 | FileCheck %s --check-prefix=VEC
; RUN: %fastpow-opt -passes='fastpow<isa=xfastpow;no-cost-model>' -S %s | FileCheck %s --check-prefix=SOFTCONV
; Without the option riscv64 gets the software rungs, and no reference.
; RUN: %fastpow-opt -passes='fastpow' -S %s | FileCheck %s --check-prefix=SOFT
; RUN: %fastpow-opt -passes='fastpow<variant=xfastpow>' -pass-remarks-missed=fastpow -disable-output %s 2>&1 | FileCheck %s --check-prefix=NOISA
; The option on another target: one line, an error.
; RUN: sed 's/riscv64-unknown-linux-gnu/x86_64-unknown-linux-gnu/' %s > %t.x86.ll
; RUN: not %fastpow-opt -passes='fastpow<isa=xfastpow>' -disable-output %t.x86.ll 2>&1 | FileCheck %s --check-prefix=X86
; RUN: not %fastpow-opt -passes='fastpow<isa=xfast>' -disable-output %s 2>&1 | FileCheck %s --check-prefix=BADISA

target datalayout = "e-m:e-p:64:64-i64:64-i128:128-n32:64-S128"
target triple = "riscv64-unknown-linux-gnu"

; CHECK: @fastpow.xfastpow.runtime = private constant ptr @fastpow_xfastpow_emulation
; CHECK: @llvm.compiler.used = appending global {{.*}} @fastpow.xfastpow.runtime
; SOFT-NOT: fastpow_xfastpow_emulation

; REMARK: replaced 'llvm.pow.f32' (lowering inline-xfastpow, exponent 20.5 = 0x148000 in 8.16, max abs error 0.0197; left out: range guard, exponent conversion). 3 instructions
; CHECK-LABEL: define float @clamped(
; CHECK:  %[[X:.*]] = bitcast float %c to i32
; CHECK:  %[[R:.*]] = call i32 asm ".insn r 11, 0, 0, $0, $1, $2", "=r,r,r"(i32 %[[X]], i32 1343488) #[[PURE:[0-9]+]]
; CHECK:  bitcast i32 %[[R]] to float
; CHECK-NOT: call float @llvm.pow
; SOFT-LABEL: define float @clamped(
; SOFT-NOT: asm
; SOFT: ret float
; NOISA: rung 'xfastpow' needs a scalar call on a RISC-V target with -fast-specular-isa=xfastpow
define float @clamped(float %x) {
  %lo = call float @llvm.maxnum.f32(float %x, float 0.0)
  %c = call float @llvm.minnum.f32(float %lo, float 1.0)
  %r = call float @llvm.pow.f32(float %c, float 20.5)
  ret float %r
}

; s = 300.25 >= 256: the 16.16 form, funct3 1.
; REMARK: replaced 'llvm.pow.f32' (lowering inline-xfastpow-wide, exponent 300.25 = 0x012c4000 in 16.16
; CHECK-LABEL: define float @wide(
; CHECK:  call i32 asm ".insn r 11, 1, 0, $0, $1, $2", "=r,r,r"(i32 %{{.*}}, i32 19677184)
define float @wide(float %x) {
  %lo = call float @llvm.maxnum.f32(float %x, float 0.0)
  %c = call float @llvm.minnum.f32(float %lo, float 1.0)
  %r = call float @llvm.pow.f32(float %c, float 300.25)
  ret float %r
}

; A run-time exponent, a base bounded below only: guarded, converted by the
; float unit (one rounding conversion, fcvt.w.s with rmm on RISC-V).
; REMARK: replaced 'powf' (lowering guarded-inline-xfastpow, run-time exponent converted to 8.16, max abs error 0.0197; guarded by x <= 1, 0 < s < 256; the original call otherwise)
; CHECK-LABEL: define float @material(
; CHECK:  fastpow.fast:
; CHECK:  %[[M:.*]] = fmul float %s, 6.553600e+04
; CHECK:  %[[R:.*]] = call float @llvm.round.f32(float %[[M]])
; CHECK:  %[[I:.*]] = fptosi float %[[R]] to i32
; CHECK:  %[[S:.*]] = or i32 %[[I]], %{{.*}}
; CHECK:  call i32 asm ".insn r 11, 0, 0, $0, $1, $2", "=r,r,r"(i32 %{{.*}}, i32 %[[S]])
; CHECK:  fastpow.libcall:
; CHECK:  call float @powf(float %b, float %s)
define float @material(float %x, float %s) #0 {
  %b = call float @llvm.maxnum.f32(float %x, float 0.0)
  %r = call float @powf(float %b, float %s)
  ret float %r
}

; Without a float unit (soft float), the integer conversion. It costs 28
; against the call's 63: 2.25x, short of the 2.29x a scalar call needs on a
; family not calibrated by timing (CallCost.h), so the cost model leaves it.
; CHECK-LABEL: define float @material_soft(
; CHECK-NOT:  call i32 asm
; CHECK:  call float @powf(float %b, float %s)
; REMARK: left 'powf' alone: the replacement would cost 28 against the call's 63 on riscv64 (any core) (reciprocal throughput); it must be predicted at least 2.29x faster (min-gain 1.25 times 1.83, the model's worst error, on a family not calibrated by timing)
; SOFTCONV-LABEL: define float @material_soft(
; SOFTCONV-NOT:  @llvm.round
; SOFTCONV:  %[[S:.*]] = select i1 %{{.*}}, i32 %{{.*}}, i32 %{{.*}}
; SOFTCONV:  call i32 asm ".insn r 11, 0, 0, $0, $1, $2", "=r,r,r"(i32 %{{.*}}, i32 %[[S]])
define float @material_soft(float %x, float %s) {
  %b = call float @llvm.maxnum.f32(float %x, float 0.0)
  %r = call float @powf(float %b, float %s)
  ret float %r
}

; Two calls on the same operands are one instruction.
; CSE-LABEL: define float @twice(
; CSE-COUNT-1: call i32 asm
; CSE-NOT: call i32 asm
; CSE: ret float
define float @twice(float %x) {
  %lo = call float @llvm.maxnum.f32(float %x, float 0.0)
  %c = call float @llvm.minnum.f32(float %lo, float 1.0)
  %a = call float @llvm.pow.f32(float %c, float 12.5)
  %b = call float @llvm.pow.f32(float %c, float 12.5)
  %r = fadd float %a, %b
  ret float %r
}

; A vector call has no instruction: the software rung (where the cost
; model takes it).
; VEC: replaced 'llvm.pow.v4f32' (lowering inline-fmul
; CHECK-LABEL: define <4 x float> @vector(
; CHECK-NOT: asm
; CHECK: ret <4 x float>
define <4 x float> @vector(<4 x float> %x) {
  %lo = call <4 x float> @llvm.maxnum.v4f32(<4 x float> %x, <4 x float> zeroinitializer)
  %c = call <4 x float> @llvm.minnum.v4f32(<4 x float> %lo, <4 x float> <float 1.0, float 1.0, float 1.0, float 1.0>)
  %r = call <4 x float> @llvm.pow.v4f32(<4 x float> %c, <4 x float> <float 20.5, float 20.5, float 20.5, float 20.5>)
  ret <4 x float> %r
}

; CHECK: attributes #[[PURE]] = { nounwind willreturn memory(none) }
; X86: error: fastpow: -fast-specular-isa=xfastpow (fastpow<isa=xfastpow>) is a RISC-V extension, but this module's target is 'x86_64-unknown-linux-gnu'; build for riscv64 or riscv32, or drop the option
; X86-NOT: error
; BADISA: invalid fastpow pass parameter 'xfast': unknown instruction set extension (xfastpow or none)

attributes #0 = { "target-features"="+64bit,+d,+f,+m" }

declare float @llvm.pow.f32(float, float)
declare <4 x float> @llvm.pow.v4f32(<4 x float>, <4 x float>)
declare float @powf(float, float)
declare float @llvm.maxnum.f32(float, float)
declare float @llvm.minnum.f32(float, float)
declare <4 x float> @llvm.maxnum.v4f32(<4 x float>, <4 x float>)
declare <4 x float> @llvm.minnum.v4f32(<4 x float>, <4 x float>)
