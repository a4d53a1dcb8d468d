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

#if defined(__riscv) && defined(__linux__)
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

#if FASTPOW_EMULATE
// What xfastpow code references (see above); its value names the file.
// Where there is no emulation (bare metal, another OS) it is not defined, so
// such a link fails by name; a core with the unit defines it itself.
extern const char fastpow_xfastpow_emulation[];
const char fastpow_xfastpow_emulation[] = "runtime/xfastpow_emulation.cpp";
#endif

unsigned long fastpow_emulated_count(void) { return Emulated.load(std::memory_order_relaxed); }

} // extern "C"

#if FASTPOW_EMULATE
namespace {
struct sigaction Previous;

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

bool isOurs(const struct sigaction &A);

void onIllegalInstruction(int Sig, siginfo_t *Info, void *Context) {
  auto *UC = static_cast<ucontext_t *>(Context);
  unsigned long *Regs = UC->uc_mcontext.__gregs; // [0] is the pc, [i] is xi.
  unsigned long PC = Regs[REG_PC];
  // With the C extension the pc is only 2-byte aligned, and a 16-bit
  // instruction may end its page: read the second half only for a 32-bit one.
  uint16_t Low, High;
  std::memcpy(&Low, reinterpret_cast<const void *>(PC), sizeof Low);
  xfastpow::Fields F;
  if ((Low & 3) != 3) {
    forward(Sig, Info, Context);
    return;
  }
  std::memcpy(&High, reinterpret_cast<const void *>(PC + 2), sizeof High);
  if (!xfastpow::decode(uint32_t(Low) | uint32_t(High) << 16, F)) {
    forward(Sig, Info, Context);
    return;
  }
  uint32_t Rs1 = F.Rs1 ? uint32_t(Regs[F.Rs1]) : 0;
  uint32_t Rs2 = F.Rs2 ? uint32_t(Regs[F.Rs2]) : 0;
  uint32_t Rd = fastpow_xfastpow(F.Funct3, Rs1, Rs2);
  if (F.Rd) // Sign-extended, as the *W instructions write rd.
    Regs[F.Rd] = static_cast<unsigned long>(static_cast<long>(static_cast<int32_t>(Rd)));
  Regs[REG_PC] = PC + 4;
  Emulated.fetch_add(1, std::memory_order_relaxed);
}

bool isOurs(const struct sigaction &A) {
  return (A.sa_flags & SA_SIGINFO) && A.sa_sigaction == onIllegalInstruction;
}

/// custom-0 is shared vendor space: a core may execute these encodings as
/// another extension's instructions (T-Head's th.addsl is funct3 1), and
/// then never traps. One of each, against the reference, says so.
bool probeFunct3Paper() {
  uint32_t R, X = 0x3F000000u, S = 10u << 16; // 0.5^10 in 8.16
  asm volatile(".insn r 0x0B, 0, 0, %0, %1, %2" : "=r"(R) : "r"(X), "r"(S));
  return R == fastpow_xfastpow(xfastpow::Funct3Paper, X, S);
}
bool probeFunct3Wide() {
  uint32_t R, X = 0x3F7FF000u, S = 300u << 16; // 16.16
  asm volatile(".insn r 0x0B, 1, 0, %0, %1, %2" : "=r"(R) : "r"(X), "r"(S));
  return R == fastpow_xfastpow(xfastpow::Funct3Wide, X, S);
}
} // namespace

extern "C" int fastpow_install_emulation(void) {
  static std::atomic<bool> Busy{false};
  if (Busy.exchange(true)) // Another thread is installing it.
    return 0;
  struct sigaction Current;
  int Result = 0;
  if (sigaction(SIGILL, nullptr, &Current) == 0 && !isOurs(Current)) {
    struct sigaction Action;
    std::memset(&Action, 0, sizeof Action);
    Action.sa_sigaction = onIllegalInstruction;
    Action.sa_flags = SA_SIGINFO | SA_NODEFER;
    sigemptyset(&Action.sa_mask);
    if (sigaction(SIGILL, &Action, &Previous) != 0) {
      say("fastpow: cannot install the xfastpow emulation (sigaction SIGILL failed); "
          "fastpow instructions will stop the program unless the core has the unit\n");
      Result = -1;
    }
  }
  if (Result == 0 && !(probeFunct3Paper() && probeFunct3Wide())) {
    say("fastpow: this core executes the xfastpow encoding (custom-0, funct3 0 or 1) as "
        "another instruction: code built with -fast-specular-isa=xfastpow computes wrong "
        "results here\n");
    Result = -1;
  }
  Busy = false;
  return Result;
}

// Linked in by every program with xfastpow code (see the file comment), and
// run before the user's constructors (101: the first priority programs may
// use), which may already shade.
__attribute__((constructor(101))) static void installAtStartup() { fastpow_install_emulation(); }

#else

extern "C" int fastpow_install_emulation(void) { return -1; } // Not RISC-V Linux.

#endif
