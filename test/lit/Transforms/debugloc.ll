; Every emitted instruction carries the call's debug location (checked by
; debugify over every form: datapath, guard, chain, total).
; RUN: %fastpow-opt -passes='debugify,function(fastpow),check-debugify' -disable-output %s 2>&1 | FileCheck %s
; RUN: %fastpow-opt -passes='debugify,function(fastpow<policy=total>),check-debugify' -disable-output %s 2>&1 | FileCheck %s
; CHECK-NOT: WARNING
; CHECK-NOT: ERROR
; CHECK: CheckModuleDebugify: PASS

define float @datapath(float %x) {
  %lo = call float @llvm.minnum.f32(float %x, float 1.0)
  %c = call float @llvm.maxnum.f32(float %lo, float 0.0)
  %r = call float @powf(float %c, float 1.050000e+01)
  ret float %r
}

define float @guarded(float %x, float %s) {
  %r = call float @powf(float %x, float %s)
  ret float %r
}

define float @chain(float %x) {
  %r = call float @powf(float %x, float 5.0)
  ret float %r
}

declare float @powf(float, float)
