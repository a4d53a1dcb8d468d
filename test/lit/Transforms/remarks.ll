; The transformed-call remark names the lowering, the exponent (with its
; 8.16 register value on the paper's core) and the error bound; it is also
; available as YAML for tools.
; RUN: %fastpow-opt -passes=fastpow -pass-remarks=fastpow -disable-output %s 2>&1 | FileCheck %s
; RUN: %fastpow-opt -passes=fastpow -pass-remarks-output=%t.yaml -disable-output %s
; RUN: FileCheck --check-prefix=YAML %s < %t.yaml
; RUN: %fastpow-opt -passes='fastpow<variant=paper>' -pass-remarks=fastpow -disable-output %s 2>&1 | FileCheck %s --check-prefix=PAPER

; CHECK: remark: shade.c:3:10: replaced 'powf' (lowering inline-fmul, exponent 6.35, max abs error 0.0197; left out: range guard, subnormal renormalization, x == 0 case, s == 0 case)
; PAPER: remark: shade.c:3:10: replaced 'powf' (lowering inline-integer, exponent 6.35 = 0x06599a in 8.16, max abs error 0.0197; left out: range guard, exponent conversion, subnormal renormalization, x == 0 case, s == 0 case)

; YAML:      --- !Passed
; YAML-NEXT: Pass:            fastpow
; YAML-NEXT: Name:            Transformed
; YAML:      Function:        shade
; YAML:      - Lowering:        inline-fmul
; YAML:      - ExponentKind:    exponent 6.35
; YAML:      - MaxAbsError:     '0.0197'

define float @shade(float %x) !dbg !5 {
  %lo = call float @llvm.minnum.f32(float %x, float 1.0)
  %c = call float @llvm.maxnum.f32(float %lo, float 0.0)
  %r = call float @powf(float %c, float 0x4019666660000000), !dbg !8
  ret float %r
}

declare float @powf(float, float)

!llvm.dbg.cu = !{!0}
!llvm.module.flags = !{!3}
!0 = distinct !DICompileUnit(language: DW_LANG_C99, file: !1, emissionKind: FullDebug)
!1 = !DIFile(filename: "shade.c", directory: "/")
!3 = !{i32 2, !"Debug Info Version", i32 3}
!5 = distinct !DISubprogram(name: "shade", scope: !1, file: !1, line: 1, type: !6, unit: !0)
!6 = !DISubroutineType(types: !7)
!7 = !{}
!8 = !DILocation(line: 3, column: 10, scope: !5)
