// A constant integer exponent where the Fastpow instruction is available:
// the multiply chain competes with the instruction (Planner.cpp,
// chainOrInstruction). Without F (rv32im) each step is a soft-float
// __mulsf3 call (39 to 84 cycles on the core models): pow(x, 32) becomes one
// instruction and calls no __mulsf3, and the remark gives both costs. With
// F the chain's steps are fmul.s latencies: on a SiFive P600 (3 cycles) the
// two multiplies of x^3 (6 cycles) do not beat the instruction's 6 by the
// 1.25x margin, so the exact chain stays, and the remark says why; x^32's
// five (15 cycles) do. Without -fast-specular-isa=xfastpow chains stay
// chains, as before.
// RUN: %clang-fastpow --target=riscv32-unknown-elf -march=rv32im -mabi=ilp32 -O2 -mllvm -fast-specular -mllvm -fast-specular-isa=xfastpow -Rpass=fastpow -S -o %t.soft.s %s 2> %t.soft.remarks
// RUN: FileCheck %s --check-prefix=SOFT < %t.soft.s
// RUN: FileCheck %s --check-prefix=SOFT-REMARK < %t.soft.remarks
// RUN: %clang-fastpow --target=riscv64-linux-gnu -mcpu=sifive-p670 -O2 -mllvm -fast-specular -mllvm -fast-specular-isa=xfastpow -Rpass=fastpow -S -o %t.hard.s %s 2> %t.hard.remarks
// RUN: FileCheck %s --check-prefix=HARD < %t.hard.s
// RUN: FileCheck %s --check-prefix=HARD-REMARK < %t.hard.remarks
// RUN: %clang-fastpow --target=riscv32-unknown-elf -march=rv32im -mabi=ilp32 -O2 -mllvm -fast-specular -S -o - %s | FileCheck %s --check-prefix=NOISA

float powf(float, float);

static float clamp01(float X) { return X < 0.f ? 0.f : X > 1.f ? 1.f : X; }

// SOFT-REMARK: xfastpow-chain.c:[[#@LINE+12]]:10: remark: replaced 'powf' (lowering guarded-inline-xfastpow, exponent 32 = 0x200000 in 8.16
// SOFT-REMARK-SAME: on RISC-V without F (any core)
// SOFT-REMARK-SAME: the instruction, not a multiply chain: a chain of 5 multiplies would take 195 cycles (5 x 39, a soft-float __mulsf3 on RISC-V without F (any core)) against the instruction's 6
// SOFT-LABEL: pow32:
// SOFT:       .insn r 11, 0, 0
// SOFT-NOT:   __mulsf3
// SOFT:       ret
// HARD-REMARK: xfastpow-chain.c:[[#@LINE+5]]:10: remark: replaced 'powf' (lowering guarded-inline-xfastpow, exponent 32 = 0x200000 in 8.16
// HARD-REMARK-SAME: the instruction, not a multiply chain: a chain of 5 multiplies would take 15 cycles (5 x 3, fmul.s's latency on SiFive P600 class) against the instruction's 6
// NOISA-LABEL: pow32:
// NOISA-COUNT-5: call __mulsf3
float pow32(float X) {
  return powf(clamp01(X), 32.f);
}

// HARD-REMARK: xfastpow-chain.c:[[#@LINE+7]]:10: remark: replaced 'powf' (lowering multiply-chain, exponent 3); the multiply chain stays: it is exact, and a chain of 2 multiplies would take 6 cycles (2 x 3, fmul.s's latency on SiFive P600 class) against the instruction's 6, which the instruction must beat by 1.25x
// HARD-LABEL: pow3:
// HARD:       fmul.s
// HARD-NEXT:  fmul.s
// HARD-NOT:   .insn
// HARD:       ret
float pow3(float X) {
  return powf(clamp01(X), 3.f);
}
