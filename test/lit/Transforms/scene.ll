; A scene file is the user's promise about the scene's specular calls (those
; with a run-time exponent or one of the scene's): its base range and
; exponent range are facts, so the checks they settle are left out.
; RUN: %fastpow-opt -passes='fastpow<no-cost-model;scene=%S/Inputs/materials.scene>' -pass-remarks=fastpow -pass-remarks-missed=fastpow -S %s 2>%t.remarks | FileCheck %s
; RUN: FileCheck %s --check-prefix=REMARK < %t.remarks
; RUN: not %fastpow-opt -passes='fastpow<scene=%S/Inputs/bad.scene>' -disable-output %s 2>&1 | FileCheck %s --check-prefix=BAD
; RUN: not %fastpow-opt -passes='fastpow<scene=%S/Inputs/missing.scene>' -disable-output %s 2>&1 | FileCheck %s --check-prefix=MISSING

; Run-time shininess, base not clamped: the scene says x in [0.5, 1] (so not 0) and
; s in [12, 1500], so no guard, no renormalization, no s == 0 case.
; REMARK: replaced 'powf' (lowering inline-fmul, run-time exponent, multiplied in float, max abs error 0.0197; left out: range guard, subnormal renormalization, x == 0 case, s == 0 case; the scene file's base and exponent ranges taken as facts)
; CHECK-LABEL: define float @material(
; CHECK-NOT: fastpow.libcall
; CHECK-NOT: call float @powf
; CHECK: ret float
define float @material(float %x, float %s) {
  %r = call float @powf(float %x, float %s)
  ret float %r
}

; A constant the scene lists: the same.
; REMARK: replaced 'llvm.pow.f32' (lowering inline-fmul, exponent 48.5, {{.*}}; the scene file's base and exponent ranges taken as facts)
define float @painted(float %x) {
  %r = call float @llvm.pow.f32(float %x, float 48.5)
  ret float %r
}

; A constant the scene does not list is no scene call: the IR's facts only.
; REMARK: replaced 'llvm.pow.f32' (lowering guarded-inline-fmul, exponent 30.5, max abs error 0.0197; guarded by x >= 0, x <= 1; the original call otherwise; left out: subnormal renormalization, x == 0 case, s == 0 case).
define float @other(float %x) {
  %r = call float @llvm.pow.f32(float %x, float 30.5)
  ret float %r
}

; BAD: fastpow: invalid fastpow pass parameter '{{.*}}bad.scene': scene file '{{.*}}bad.scene', line 2: unknown entry 'lamp' (expected base, material, image, camera, ambient, light or sphere)
; MISSING: fastpow: invalid fastpow pass parameter '{{.*}}missing.scene': cannot read scene file

declare float @llvm.pow.f32(float, float)
declare float @powf(float, float)
