//===- runtime/xfastpow_machine.cpp - The instruction, emulated in M-mode -===//
//
// Bare-metal RISC-V (rv32 and rv64, machine mode, no operating system): the
// counterpart of xfastpow_emulation.cpp's SIGILL handler, with the same C
// entry points. A fastpow instruction on a core without the unit (or under
// an emulator) raises an illegal-instruction exception; xfastpow_machine.S's
// entry, which the constructor below points mtvec at, saves the registers,
// and the body here decodes the instruction at mepc, computes it with
// XFastpow.h's semantics and writes rd. A bare-metal runtime is fastpow.cpp,
// this file and xfastpow_machine.S (test/riscv32 builds one with picolibc).
// C headers only, like the rest of the runtime.
//
//===----------------------------------------------------------------------===//

#include "fastpow/fastpow.h"
#include "fastpow/ScalarOps.h"
#include "fastpow/XFastpow.h"

#include <stdint.h>

using namespace fastpow;

namespace {
volatile unsigned long Emulated = 0; // One hart: the trap is not reentered.
} // namespace

extern "C" {

// What xfastpow code references (xfastpow_emulation.cpp): its value names
// the file that links in.
extern const char fastpow_xfastpow_emulation[];
const char fastpow_xfastpow_emulation[] = "runtime/xfastpow_machine.cpp";

void fastpow_xfastpow_machine_entry(void);
uintptr_t fastpow_xfastpow_machine_previous;

/// The trap body: 1 when the trap was a fastpow instruction, whose rd it
/// wrote into \p Regs (x0 .. x31 as the program had them).
int fastpow_xfastpow_machine_trap(uintptr_t *Regs, uintptr_t Mepc, uintptr_t Mcause) {
  constexpr uintptr_t IllegalInstruction = 2;
  if (Mcause != IllegalInstruction)
    return 0;
  // Two halfword loads: with the C extension a 32-bit instruction may sit on
  // a 2-byte boundary.
  const volatile uint16_t *Half = reinterpret_cast<const volatile uint16_t *>(Mepc);
  uint32_t Insn = uint32_t(Half[0]) | uint32_t(Half[1]) << 16;
  xfastpow::Fields F;
  if (!xfastpow::decode(Insn, F))
    return 0;
  ScalarOps O;
  uint32_t Result = xfastpow::execute(O, F.Funct3, uint32_t(Regs[F.Rs1]), uint32_t(Regs[F.Rs2]));
  if (F.Rd != 0) // rd is the 32-bit result sign-extended (RV64's *W rule).
    Regs[F.Rd] = uintptr_t(intptr_t(int32_t(Result)));
  Emulated = Emulated + 1;
  return 1;
}

int fastpow_install_emulation(void) {
  uintptr_t Current;
  asm volatile("csrr %0, mtvec" : "=r"(Current));
  uintptr_t Entry = reinterpret_cast<uintptr_t>(&fastpow_xfastpow_machine_entry);
  if (Current != Entry) {
    fastpow_xfastpow_machine_previous = Current;
    asm volatile("csrw mtvec, %0" : : "r"(Entry));
  }
  return 0;
}

unsigned long fastpow_emulated_count(void) { return Emulated; }

} // extern "C"

// Linked in by every program with xfastpow code, and run before the user's
// constructors (as on Linux).
__attribute__((constructor(101))) static void installAtStartup() { fastpow_install_emulation(); }
