; The accuracy ladder: a rung by name or the cheapest that meets an error
; budget, and the specular scope (exponents below 1 left alone) without one.
; RUN: %fastpow-opt -passes='fastpow<no-cost-model>' -pass-remarks=fastpow -pass-remarks-missed=fastpow -disable-output %s 2>&1 | FileCheck %s --check-prefix=DEFAULT
; RUN: %fastpow-opt -passes='fastpow<no-cost-model;max-abs-error=1e-3>' -pass-remarks=fastpow -pass-remarks-missed=fastpow -disable-output %s 2>&1 | FileCheck %s --check-prefix=ABS3
; RUN: %fastpow-opt -passes='fastpow<no-cost-model;max-abs-error=1e-4>' -pass-remarks=fastpow -pass-remarks-missed=fastpow -disable-output %s 2>&1 | FileCheck %s --check-prefix=ABS4
; RUN: %fastpow-opt -passes='fastpow<no-cost-model;max-rel-error=1e-3>' -pass-remarks=fastpow -pass-remarks-missed=fastpow -disable-output %s 2>&1 | FileCheck %s --check-prefix=REL
; RUN: %fastpow-opt -passes='fastpow<no-cost-model;max-abs-error=1e-7>' -pass-remarks=fastpow -pass-remarks-missed=fastpow -disable-output %s 2>&1 | FileCheck %s --check-prefix=NONE
; RUN: %fastpow-opt -passes='fastpow<no-cost-model;variant=poly6>' -pass-remarks=fastpow -pass-remarks-missed=fastpow -disable-output %s 2>&1 | FileCheck %s --check-prefix=NAMED
; RUN: %fastpow-opt -passes='fastpow<no-cost-model;policy=total;max-abs-error=1e-3>' -pass-remarks=fastpow -pass-remarks-missed=fastpow -disable-output %s 2>&1 | FileCheck %s --check-prefix=ABS3
; RUN: %fastpow-opt -passes='fastpow<no-cost-model;variant=poly5>' -S %s | FileCheck %s --check-prefix=IR

; Gamma: left alone by default, the cheapest rung within a budget when one is given.
; DEFAULT: left 'llvm.pow.f32' alone: the exponent 0.454545 is below 1 (gamma or tone mapping, not a specular exponent); give an error budget (-fast-specular-max-abs-error=E, fastpow<max-abs-error=E>) to transform it
; ABS3: replaced 'llvm.pow.f32' (lowering inline-poly4, exponent 0.454545, max abs error 0.00025;
; ABS4: replaced 'llvm.pow.f32' (lowering inline-poly5, exponent 0.454545, max abs error 2.4e-05;
; REL: replaced 'llvm.pow.f32' (lowering inline-poly6, exponent 0.454545, max abs error 6e-06, max rel error 0.001;
; NONE: left 'llvm.pow.f32' alone: no rung meets the budget (max abs error 1e-07); the most accurate, 'poly6', guarantees max abs error 6e-06, max rel error 0.001
; A named rung keeps the specular scope.
; NAMED: left 'llvm.pow.f32' alone: the exponent 0.454545 is below 1
define float @gamma(float %x) {
  %lo = call float @llvm.maxnum.f32(float %x, float 0.0)
  %c = call float @llvm.minnum.f32(float %lo, float 1.0)
  %r = call float @llvm.pow.f32(float %c, float 0x3FDD1745C0000000)
  ret float %r
}

; DEFAULT: replaced 'llvm.pow.f32' (lowering inline-fmul, exponent 24.6, max abs error 0.0197;
; ABS3: replaced 'llvm.pow.f32' (lowering inline-poly4, exponent 24.6,
; ABS4: replaced 'llvm.pow.f32' (lowering inline-poly5, exponent 24.6,
; REL: replaced 'llvm.pow.f32' (lowering inline-poly6, exponent 24.6,
; NAMED: replaced 'llvm.pow.f32' (lowering inline-poly6, exponent 24.6, max abs error 6e-06, max rel error 0.001;
define float @specular(float %x) {
  %lo = call float @llvm.maxnum.f32(float %x, float 0.0)
  %c = call float @llvm.minnum.f32(float %lo, float 1.0)
  %r = call float @llvm.pow.f32(float %c, float 0x4038999980000000)
  ret float %r
}

; The polynomials take any s > 0: the guard checks only the sign (s == 0
; takes the call, which gives the case's 1).
; DEFAULT: replaced 'powf' (lowering guarded-inline-fmul, run-time exponent, multiplied in float, max abs error 0.0197; guarded by 0 < s < 65536;
; ABS3: replaced 'powf' (lowering guarded-inline-poly4, run-time exponent, multiplied in float, max abs error 0.00025; guarded by s > 0;
; NAMED: replaced 'powf' (lowering guarded-inline-poly6, {{.*}}; guarded by s > 0;
; IR-LABEL: define float @material(
; IR: %fastpow.in.domain = fcmp ogt float %{{.*}}, 0.000000e+00
; IR-NOT: fcmp olt float %{{.*}}, 6.553600e+04
; IR: br i1 %fastpow.in.domain
define float @material(float %x, float %s) {
  %lo = call float @llvm.maxnum.f32(float %x, float 0.0)
  %c = call float @llvm.minnum.f32(float %lo, float 1.0)
  %r = call float @powf(float %c, float %s)
  ret float %r
}

; An exponent beyond the segment rungs' 65536 fits a polynomial rung.
; DEFAULT: left 'llvm.pow.f32' alone: the exponent is outside (0, 65536) of rung 'fmul'
; ABS4: replaced 'llvm.pow.f32' (lowering inline-poly5, exponent 1e+06,
; IR-LABEL: define float @huge(
; IR: %fastpow.t = fadd float %{{.*}}, -1.000000e+00
; IR: %fastpow.product = fmul float %fastpow.neglog, 1.000000e+06
; IR: %fastpow.n = fptosi float %{{.*}} to i32
; IR-NOT: call
; IR: ret float
define float @huge(float %x) {
  %lo = call float @llvm.maxnum.f32(float %x, float 0.0)
  %c = call float @llvm.minnum.f32(float %lo, float 1.0)
  %r = call float @llvm.pow.f32(float %c, float 1.0e6)
  ret float %r
}

; Double calls have the paper's datapath only.
; ABS3: left 'llvm.pow.f64' alone: double calls have only the paper's datapath: its rung 'paper' does not meet the budget (max abs error 0.001); it guarantees max abs error 0.0197
define double @dbl(double %x) {
  %lo = call double @llvm.maxnum.f64(double %x, double 0.0)
  %c = call double @llvm.minnum.f64(double %lo, double 1.0)
  %r = call afn double @llvm.pow.f64(double %c, double 24.6)
  ret double %r
}

declare float @llvm.pow.f32(float, float)
declare double @llvm.pow.f64(double, double)
declare float @powf(float, float)
declare float @llvm.maxnum.f32(float, float)
declare float @llvm.minnum.f32(float, float)
declare double @llvm.maxnum.f64(double, double)
declare double @llvm.minnum.f64(double, double)

; The hardware rung exists on NVPTX and AMDGPU only.
; RUN: %fastpow-opt -passes='fastpow<variant=hw>' -pass-remarks-missed=fastpow -disable-output %s 2>&1 | FileCheck %s --check-prefix=HW
; HW: left 'llvm.pow.f32' alone: rung 'hw' needs a scalar call on an NVPTX or AMDGPU target
