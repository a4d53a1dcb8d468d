; Per-function control from source: __attribute__((annotate("fastpow"))) opts
; a function in (clang's pipeline without -fast-specular runs the pass as
; opt-in-only), annotate("no-fastpow") opts it out everywhere.
; RUN: %fastpow-opt -passes='fastpow<opt-in-only>' -S %s | FileCheck %s --check-prefix=OPTIN
; RUN: %fastpow-opt -passes=fastpow -S %s | FileCheck %s --check-prefix=ALL

@.on = private unnamed_addr constant [8 x i8] c"fastpow\00", section "llvm.metadata"
@.off = private unnamed_addr constant [11 x i8] c"no-fastpow\00", section "llvm.metadata"
@.file = private unnamed_addr constant [8 x i8] c"shade.c\00", section "llvm.metadata"
@llvm.global.annotations = appending global [2 x { ptr, ptr, ptr, i32, ptr }] [
  { ptr, ptr, ptr, i32, ptr } { ptr @on, ptr @.on, ptr @.file, i32 1, ptr null },
  { ptr, ptr, ptr, i32, ptr } { ptr @off, ptr @.off, ptr @.file, i32 2, ptr null }
], section "llvm.metadata"

; OPTIN-LABEL: @on(
; OPTIN-NOT:   call float @powf
; ALL-LABEL:   @on(
; ALL-NOT:     call float @powf
define float @on(float %x) {
  %lo = call float @llvm.minnum.f32(float %x, float 1.0)
  %c = call float @llvm.maxnum.f32(float %lo, float 0.0)
  %r = call float @powf(float %c, float 1.050000e+01)
  ret float %r
}

; OPTIN-LABEL: @off(
; OPTIN:       call float @powf
; ALL-LABEL:   @off(
; ALL:         call float @powf
define float @off(float %x) {
  %lo = call float @llvm.minnum.f32(float %x, float 1.0)
  %c = call float @llvm.maxnum.f32(float %lo, float 0.0)
  %r = call float @powf(float %c, float 1.050000e+01)
  ret float %r
}

; OPTIN-LABEL: @unannotated(
; OPTIN:       call float @powf
; ALL-LABEL:   @unannotated(
; ALL-NOT:     call float @powf
define float @unannotated(float %x) {
  %lo = call float @llvm.minnum.f32(float %x, float 1.0)
  %c = call float @llvm.maxnum.f32(float %lo, float 0.0)
  %r = call float @powf(float %c, float 1.050000e+01)
  ret float %r
}

declare float @powf(float, float)
