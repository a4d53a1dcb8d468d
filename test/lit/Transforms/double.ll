; double pow is computed in single precision only when the user allows it:
; -fast-specular-double (fastpow<double>), or afn on the call.
; RUN: %fastpow-opt -passes=fastpow -S %s | FileCheck %s --check-prefix=DEFAULT
; RUN: %fastpow-opt -passes='fastpow<double;no-cost-model>' -S %s | FileCheck %s

; DEFAULT-LABEL: @clamped(
; DEFAULT:       call double @pow(
; The high word gives the exponent and 20 fraction bits, the low word 3.
; CHECK-LABEL: @clamped(
; CHECK:       %fastpow.x = bitcast double %c to i64
; CHECK-NEXT:  %[[HI64:.*]] = lshr i64 %fastpow.x, 32
; CHECK-NEXT:  %fastpow.x.hi = trunc i64 %[[HI64]] to i32
; CHECK-NEXT:  %fastpow.x.lo = trunc i64 %fastpow.x to i32
; CHECK:       lshr i32 %fastpow.x.lo, 29
; CHECK:       %fastpow.neglog16 = add i32
; CHECK:       mul nuw i64 %{{.*}}, 3099853
; CHECK:       %r = fpext float %{{.*}} to double
; CHECK-NOT:   call double @pow
define double @clamped(double %x) {
  %lo = call double @llvm.minnum.f64(double %x, double 1.0)
  %c = call double @llvm.maxnum.f64(double %lo, double 0.0)
  %r = call double @pow(double %c, double 47.3)
  ret double %r
}

; afn allows it without the option.
; DEFAULT-LABEL: @afn(
; DEFAULT-NOT:   call double @llvm.pow
; DEFAULT:       fpext float
define double @afn(double %x) {
  %lo = call double @llvm.minnum.f64(double %x, double 1.0)
  %c = call double @llvm.maxnum.f64(double %lo, double 0.0)
  %r = call afn double @llvm.pow.f64(double %c, double 47.3)
  ret double %r
}

; A run-time double exponent goes through float, like the runtime.
; CHECK-LABEL: @runtime(
; CHECK:       fcmp olt double %{{.*}}, 2.560000e+02
; CHECK:       fastpow.fast:
; CHECK:       fptrunc double %s to float
; CHECK:       fastpow.libcall:
; CHECK-NEXT:  call double @pow(double %c, double %s), !fastpow.cold
define double @runtime(double %x, double %s) {
  %lo = call double @llvm.minnum.f64(double %x, double 1.0)
  %c = call double @llvm.maxnum.f64(double %lo, double 0.0)
  %r = call double @pow(double %c, double %s)
  ret double %r
}

declare double @pow(double, double)
