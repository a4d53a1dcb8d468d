//===- runtime/xfastpow_emulation.cpp - Running xfastpow without the unit --===//
//
// Trap and emulate: on RISC-V Linux a core without the Fastpow unit raises
// SIGILL at a fastpow instruction; the handler decodes it at the faulting
// PC, computes it with the reference (fastpow/XFastpow.h), writes rd and
// moves past it. Code the pass built with -fast-specular-isa=xfastpow
// references fastpow_xfastpow_emulation, which links this file in, and its
// constructor installs the handler: such a program runs on any RISC-V
// Linux, and under qemu-riscv64.
//
//===----------------------------------------------------------------------===//

#include "fastpow/fastpow.h"
#include "fastpow/ScalarOps.h"
#include "fastpow/XFastpow.h"

#include <atomic>

#if defined(__riscv) && __riscv_xlen == 64 && defined(__linux__)
#define FASTPOW_EMULATE 1
#include <csignal>
#include <cstdio>
#include <cstring>
#include <ucontext.h>
#include <unistd.h>
#endif

using namespace fastpow;

namespace {
std::atomic<unsigned long> Emulated{0};
} // namespace

extern "C" {

// What xfastpow code references (see above); its value names the file.
extern const char fastpow_xfastpow_emulation[];
const char fastpow_xfastpow_emulation[] = "runtime/xfastpow_emulation.cpp";

uint32_t fastpow_xfastpow(uint32_t Funct3, uint32_t Rs1, uint32_t Rs2) {
  ScalarOps O;
  return xfastpow::execute(O, Funct3, Rs1, Rs2);
}

unsigned long fastpow_emulated_count(void) { return Emulated.load(std::memory_order_relaxed); }

} // extern "C"

#if FASTPOW_EMULATE
namespace {
struct sigaction Previous;
std::atomic<bool> Installed{false};

void say(const char *Line) { (void)!write(STDERR_FILENO, Line, strlen(Line)); }

/// Not a fastpow instruction: what would have happened without us.
void forward(int Sig, siginfo_t *Info, void *Context) {
  if (Previous.sa_flags & SA_SIGINFO) {
    Previous.sa_sigaction(Sig, Info, Context);
    return;
  }
  if (Previous.sa_handler != SIG_DFL && Previous.sa_handler != SIG_IGN) {
    Previous.sa_handler(Sig);
    return;
  }
  // Returning re-executes the instruction, which now kills the process.
  signal(SIGILL, SIG_DFL);
}

void onIllegalInstruction(int Sig, siginfo_t *Info, void *Context) {
  auto *UC = static_cast<ucontext_t *>(Context);
  unsigned long *Regs = UC->uc_mcontext.__gregs; // [0] is the pc, [i] is xi.
  unsigned long PC = Regs[REG_PC];
  uint16_t Half[2]; // With the C extension the pc is only 2-byte aligned.
  std::memcpy(Half, reinterpret_cast<const void *>(PC), sizeof Half);
  uint32_t Insn = uint32_t(Half[0]) | uint32_t(Half[1]) << 16;
  xfastpow::Fields F;
  if (!xfastpow::decode(Insn, F)) {
    forward(Sig, Info, Context);
    return;
  }
  uint32_t Rs1 = F.Rs1 ? uint32_t(Regs[F.Rs1]) : 0;
  uint32_t Rs2 = F.Rs2 ? uint32_t(Regs[F.Rs2]) : 0;
  uint32_t Rd = fastpow_xfastpow(F.Funct3, Rs1, Rs2);
  if (F.Rd)
    Regs[F.Rd] = static_cast<unsigned long>(static_cast<long>(static_cast<int32_t>(Rd)));
  Regs[REG_PC] = PC + 4;
  Emulated.fetch_add(1, std::memory_order_relaxed);
}
} // namespace

extern "C" int fastpow_install_emulation(void) {
  if (Installed.exchange(true))
    return 0;
  struct sigaction Action;
  std::memset(&Action, 0, sizeof Action);
  Action.sa_sigaction = onIllegalInstruction;
  Action.sa_flags = SA_SIGINFO | SA_NODEFER;
  sigemptyset(&Action.sa_mask);
  if (sigaction(SIGILL, &Action, &Previous) != 0) {
    Installed = false;
    say("fastpow: cannot install the xfastpow emulation (sigaction SIGILL failed); "
        "fastpow instructions will stop the program unless the core has the unit\n");
    return -1;
  }
  return 0;
}

// Linked in by every program with xfastpow code (see the file comment).
__attribute__((constructor)) static void installAtStartup() { fastpow_install_emulation(); }

#else

extern "C" int fastpow_install_emulation(void) { return -1; } // Not RISC-V Linux.

#endif
