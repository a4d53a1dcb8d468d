; Calls the pass must not touch, under any policy, stay bit for bit as they
; were, and each gets a missed remark that says why.
; RUN: %fastpow-opt -passes='fastpow<policy=guard;variant=paper>' -pass-remarks-missed=fastpow -S %s 2>%t.remarks | FileCheck %s
; RUN: FileCheck --check-prefix=REMARK %s < %t.remarks

; Negative, huge and NaN exponents need policy=total.
; REMARK: left 'llvm.pow.f32' alone: the exponent is outside (0, 65536) of rung '{{paper|fmul}}'; policy=total takes it
; REMARK: left 'llvm.pow.f32' alone: the exponent is outside (0, 65536) of rung '{{paper|fmul}}'; policy=total takes it
; REMARK: left 'llvm.pow.f32' alone: the exponent is outside (0, 65536) of rung '{{paper|fmul}}'; policy=total takes it
; CHECK-LABEL: @exponent_out_of_range(
; CHECK:       call float @llvm.pow.f32(float %c, float -1.500000e+00)
; CHECK:       call float @llvm.pow.f32(float %c, float 6.553600e+04)
; CHECK:       call float @llvm.pow.f32(float %c, float 0x7FF8000000000000)
define float @exponent_out_of_range(float %x) {
  %lo = call float @llvm.minnum.f32(float %x, float 1.0)
  %c = call float @llvm.maxnum.f32(float %lo, float 0.0)
  %a = call float @llvm.pow.f32(float %c, float -1.5)
  %b = call float @llvm.pow.f32(float %c, float 65536.0)
  %n = call float @llvm.pow.f32(float %c, float 0x7FF8000000000000)
  %s = fadd float %a, %b
  %t = fadd float %s, %n
  ret float %t
}

; REMARK: left 'llvm.pow.f32' alone: strictfp: the floating-point environment must be preserved
; CHECK-LABEL: @strict(
; CHECK:       call float @llvm.pow.f32
define float @strict(float %x) strictfp {
  %lo = call float @llvm.minnum.f32(float %x, float 1.0) strictfp
  %c = call float @llvm.maxnum.f32(float %lo, float 0.0) strictfp
  %r = call float @llvm.pow.f32(float %c, float 1.050000e+01) strictfp
  ret float %r
}

; REMARK: left 'llvm.pow.f32' alone: the function is optnone
; CHECK-LABEL: @no_opt(
; CHECK:       call float @llvm.pow.f32
define float @no_opt(float %x) optnone noinline {
  %lo = call float @llvm.minnum.f32(float %x, float 1.0)
  %c = call float @llvm.maxnum.f32(float %lo, float 0.0)
  %r = call float @llvm.pow.f32(float %c, float 1.050000e+01)
  ret float %r
}

; REMARK: left 'powf' alone: the call is nobuiltin
; CHECK-LABEL: @no_builtin_call(
; CHECK:       call float @powf(float %c, float 1.050000e+01) #[[NOBUILTIN:[0-9]+]]
define float @no_builtin_call(float %x) {
  %lo = call float @llvm.minnum.f32(float %x, float 1.0)
  %c = call float @llvm.maxnum.f32(float %lo, float 0.0)
  %r = call float @powf(float %c, float 1.050000e+01) nobuiltin
  ret float %r
}

; -fno-builtin: TargetLibraryInfo says powf is not the library's.
; REMARK: left 'powf' alone: it is not the library pow here (-fno-builtin, or a prototype that does not match)
; CHECK-LABEL: @no_builtins_function(
; CHECK:       call float @powf(float %c, float 1.050000e+01)
define float @no_builtins_function(float %x) "no-builtins" {
  %lo = call float @llvm.minnum.f32(float %x, float 1.0)
  %c = call float @llvm.maxnum.f32(float %lo, float 0.0)
  %r = call float @powf(float %c, float 1.050000e+01)
  ret float %r
}

; REMARK: left 'llvm.pow.f64' alone: double pow is computed in single precision only with -fast-specular-double (fastpow<double>) or afn on the call
; CHECK-LABEL: @double_pow(
; CHECK:       call double @llvm.pow.f64
define double @double_pow(double %x) {
  %lo = call double @llvm.minnum.f64(double %x, double 1.0)
  %c = call double @llvm.maxnum.f64(double %lo, double 0.0)
  %r = call double @llvm.pow.f64(double %c, double 1.05e+01)
  ret double %r
}

; REMARK: left 'llvm.pow.nxv4f32' alone: scalable vectors are not supported
; CHECK-LABEL: @scalable(
; CHECK:       call <vscale x 4 x float> @llvm.pow.nxv4f32
define <vscale x 4 x float> @scalable(<vscale x 4 x float> %x) {
  %lo = call <vscale x 4 x float> @llvm.minnum.nxv4f32(<vscale x 4 x float> %x, <vscale x 4 x float> splat (float 1.0))
  %c = call <vscale x 4 x float> @llvm.maxnum.nxv4f32(<vscale x 4 x float> %lo, <vscale x 4 x float> zeroinitializer)
  %r = call <vscale x 4 x float> @llvm.pow.nxv4f32(<vscale x 4 x float> %c, <vscale x 4 x float> splat (float 1.050000e+01))
  ret <vscale x 4 x float> %r
}


declare float @powf(float, float)

; CHECK: attributes #[[NOBUILTIN]] = { nobuiltin }

; RUN: %fastpow-opt -passes='fastpow<policy=total;no-cost-model>' -S %s | FileCheck %s --check-prefix=TOTAL
; Under policy=total only the exponents that policy covers change.
; TOTAL-LABEL: @exponent_out_of_range(
; TOTAL-NOT:   call float @llvm.pow.f32
; TOTAL:       ret float
; TOTAL-LABEL: @strict(
; TOTAL:       call float @llvm.pow.f32
; TOTAL-LABEL: @no_opt(
; TOTAL:       call float @llvm.pow.f32
