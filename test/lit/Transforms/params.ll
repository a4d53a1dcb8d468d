; Malformed pass parameters are a clear error, not a crash.
; RUN: not %fastpow-opt -passes='fastpow<policy=bogus>' -disable-output %s 2>&1 | FileCheck %s --check-prefix=POLICY
; RUN: not %fastpow-opt -passes='fastpow<max-chain=x>' -disable-output %s 2>&1 | FileCheck %s --check-prefix=CHAIN
; RUN: not %fastpow-opt -passes='fastpow<frobnicate>' -disable-output %s 2>&1 | FileCheck %s --check-prefix=UNKNOWN
; RUN: not %fastpow-opt -passes='fastpow<max-chain=65>' -disable-output %s 2>&1 | FileCheck %s --check-prefix=RANGE
; RUN: not %fastpow-opt -passes='fastpow<variant=exact>' -disable-output %s 2>&1 | FileCheck %s --check-prefix=VARIANT
; RUN: not %fastpow-opt -fast-specular-policy=bogus -passes=fastpow -disable-output %s 2>&1 | FileCheck %s --check-prefix=OPTION
; RUN: not %fastpow-opt -passes='fastpow<max-abs-error=0>' -disable-output %s 2>&1 | FileCheck %s --check-prefix=BUDGET
; RUN: not %fastpow-opt -passes='fastpow<max-rel-error=lots>' -disable-output %s 2>&1 | FileCheck %s --check-prefix=BUDGET-WORD
; RUN: not %fastpow-opt -fast-specular-max-abs-error=2 -passes=fastpow -disable-output %s 2>&1 | FileCheck %s --check-prefix=BUDGET-OPTION
; RUN: not %fastpow-opt -fast-specular-variant=poly9 -passes=fastpow -disable-output %s 2>&1 | FileCheck %s --check-prefix=VARIANT-OPTION
; RUN: %fastpow-opt -passes='fastpow<policy=total;double;max-chain=3;no-missed-remarks;no-cost-model>' -disable-output %s
; RUN: %fastpow-opt -passes='fastpow<variant=poly5;max-abs-error=1e-4;max-rel-error=0.5>' -disable-output %s
; RUN: not %fastpow-opt -passes='fastpow<min-gain=0>' -disable-output %s 2>&1 | FileCheck %s --check-prefix=GAIN
; RUN: not %fastpow-opt -fast-specular-min-gain=fast -passes=fastpow -disable-output %s 2>&1 | FileCheck %s --check-prefix=GAIN-OPTION
; RUN: %fastpow-opt -passes='fastpow<min-gain=1.5;defer-loop-choice>' -disable-output %s

; POLICY:  fastpow: invalid fastpow pass parameter 'bogus': unknown policy (expected policy=guard|total|leave, variant=paper|fmul|poly3|poly4|poly5|poly6|hw|xfastpow, max-abs-error=E, max-rel-error=E, scene=FILE, double, no-double, max-chain=N, min-gain=G, opt-in-only, no-missed-remarks, no-cost-model, defer-loop-choice, isa=xfastpow|none)
; GAIN:    fastpow: invalid fastpow pass parameter '0': not a speed-up in [0.5, 100]
; GAIN-OPTION: for the --fast-specular-min-gain option: 'fast' is not a speed-up in [0.5, 100]
; CHAIN:   fastpow: invalid fastpow pass parameter 'x': not a number of multiplies in 0..64
; UNKNOWN: fastpow: invalid fastpow pass parameter 'frobnicate': unknown parameter
; The plugin's line comes first; LLVM's own "unknown pass name" follows it.
; RANGE:   fastpow: invalid fastpow pass parameter '65': not a number of multiplies in 0..64
; RANGE-NEXT: unknown pass name 'fastpow<max-chain=65>'
; VARIANT: fastpow: invalid fastpow pass parameter 'exact': unknown variant
; OPTION:  for the --fast-specular-policy option: Cannot find option named 'bogus'!
; BUDGET:  fastpow: invalid fastpow pass parameter '0': not an error bound in (0, 1]
; BUDGET-WORD: fastpow: invalid fastpow pass parameter 'lots': not an error bound in (0, 1]
; BUDGET-OPTION: for the --fast-specular-max-abs-error option: '2' is not an error bound in (0, 1]
; VARIANT-OPTION: for the --fast-specular-variant option: Cannot find option named 'poly9'!

define float @f(float %x) {
  %r = call float @llvm.pow.f32(float %x, float 1.050000e+01)
  ret float %r
}
