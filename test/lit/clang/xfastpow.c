// The Fastpow instruction through clang's full pipeline for riscv64: a
// clamped specular loop is one `.insn` (custom-0, 0x0B) per element, with
// the exponent's 8.16 value built once outside the loop, and no powf call.
// Without -fast-specular-isa=xfastpow the software sequence would do, but
// rv64gc's loop stays scalar, and a scalar call on a core family not
// calibrated by timing is taken only if predicted 2.29x faster (CallCost.h):
// llvm-mca predicts 1.9x to 2.0x on riscv64, so the call stays. On another
// target the option is an error, one line.
// RUN: %clang-fastpow --target=riscv64-linux-gnu -O2 -mllvm -fast-specular -mllvm -fast-specular-isa=xfastpow -Rpass=fastpow -S -o %t.s %s 2> %t.remarks
// RUN: FileCheck %s < %t.s
// RUN: FileCheck %s --check-prefix=REMARK < %t.remarks
// RUN: %clang-fastpow --target=riscv64-linux-gnu -O2 -mllvm -fast-specular -mllvm -fast-specular-isa=xfastpow -c -o %t.o %s
// RUN: llvm-objdump -d %t.o | FileCheck %s --check-prefix=ENCODING
// RUN: %clang-fastpow --target=riscv64-linux-gnu -O2 -mllvm -fast-specular -S -o - %s | FileCheck %s --check-prefix=SOFT
// RUN: not %clang-fastpow --target=x86_64-linux-gnu -O2 -mllvm -fast-specular -mllvm -fast-specular-isa=xfastpow -S -o /dev/null %s 2>&1 | FileCheck %s --check-prefix=X86

float powf(float, float);

// REMARK: xfastpow.c:[[#@LINE+16]]:14: remark: replaced 'powf' (lowering inline-xfastpow, exponent 20.5 = 0x148000 in 8.16
// CHECK-LABEL: shade:
// CHECK:       lui [[S:a[0-9]]], 328
// CHECK:       .LBB0_2:
// CHECK:       fmv.x.w [[X:a[0-9]]], {{fa[0-9]}}
// CHECK-NEXT:  #APP
// CHECK-NEXT:  .insn r 11, 0, 0, [[R:a[0-9]]], [[X]], [[S]]
// CHECK-NOT:   call powf
// CHECK:       ret
// ENCODING:    {{[0-9a-f]{6}[08]b}} {{ *}}<unknown>
// SOFT-LABEL:  shade:
// SOFT-NOT:    .insn
// SOFT:        call powf
// SOFT:        ret
void shade(float *restrict out, const float *restrict ndoth, int n) {
  for (int i = 0; i < n; ++i)
    out[i] = powf(__builtin_fminf(__builtin_fmaxf(ndoth[i], 0.f), 1.f), 20.5f);
}

// X86: error: fastpow: -fast-specular-isa=xfastpow (fastpow<isa=xfastpow>) is a RISC-V extension, but this module's target is 'x86_64-unknown-linux-gnu'
// X86-NEXT: 1 error generated.
