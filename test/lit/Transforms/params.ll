; Malformed pass parameters are a clear error, not a crash.
; RUN: not %fastpow-opt -passes='fastpow<policy=bogus>' -disable-output %s 2>&1 | FileCheck %s --check-prefix=POLICY
; RUN: not %fastpow-opt -passes='fastpow<max-chain=x>' -disable-output %s 2>&1 | FileCheck %s --check-prefix=CHAIN
; RUN: not %fastpow-opt -passes='fastpow<frobnicate>' -disable-output %s 2>&1 | FileCheck %s --check-prefix=UNKNOWN
; RUN: not %fastpow-opt -passes='fastpow<max-chain=65>' -disable-output %s 2>&1 | FileCheck %s --check-prefix=RANGE
; RUN: not %fastpow-opt -passes='fastpow<variant=exact>' -disable-output %s 2>&1 | FileCheck %s --check-prefix=VARIANT
; RUN: not %fastpow-opt -fast-specular-policy=bogus -passes=fastpow -disable-output %s 2>&1 | FileCheck %s --check-prefix=OPTION
; RUN: %fastpow-opt -passes='fastpow<policy=total;double;max-chain=3;no-missed-remarks;no-cost-model>' -disable-output %s

; POLICY:  fastpow: invalid fastpow pass parameter 'bogus': unknown policy (expected policy=guard|total|leave, variant=fmul|paper, double, no-double, max-chain=N, opt-in-only, no-missed-remarks, no-cost-model)
; CHAIN:   fastpow: invalid fastpow pass parameter 'x': not a number of multiplies in 0..64
; UNKNOWN: fastpow: invalid fastpow pass parameter 'frobnicate': unknown parameter
; The plugin's line comes first; LLVM's own "unknown pass name" follows it.
; RANGE:   fastpow: invalid fastpow pass parameter '65': not a number of multiplies in 0..64
; RANGE-NEXT: unknown pass name 'fastpow<max-chain=65>'
; VARIANT: fastpow: invalid fastpow pass parameter 'exact': unknown variant
; OPTION:  for the --fast-specular-policy option: Cannot find option named 'bogus'!

define float @f(float %x) {
  %r = call float @llvm.pow.f32(float %x, float 1.050000e+01)
  ret float %r
}
