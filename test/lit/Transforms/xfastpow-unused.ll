; Code whose instruction later passes delete does not need the runtime:
; fastpow-finalize drops the module's reference to the emulation when no
; instruction is left, and keeps it while one is.
; RUN: %fastpow-opt -passes='function(fastpow<isa=xfastpow>,instcombine),fastpow-finalize' -S %s | FileCheck %s
; RUN: %fastpow-opt -passes='function(fastpow<isa=xfastpow>),fastpow-finalize' -S %s | FileCheck %s --check-prefix=KEPT

target triple = "riscv64-unknown-linux-gnu"

; CHECK-NOT: fastpow_xfastpow_emulation
; CHECK-NOT: asm
; KEPT: @fastpow.xfastpow.runtime = private constant ptr @fastpow_xfastpow_emulation
; KEPT: call i32 asm
define float @folded(float %x) {
  %lo = call float @llvm.maxnum.f32(float %x, float 0.0)
  %c = call float @llvm.minnum.f32(float %lo, float 1.0)
  %r = call float @llvm.pow.f32(float %c, float 20.5)
  %z = fmul nnan ninf nsz float %r, 0.0
  ret float %z
}

declare float @llvm.pow.f32(float, float)
declare float @llvm.maxnum.f32(float, float)
declare float @llvm.minnum.f32(float, float)
