/* runtime/xfastpow_machine.S - machine-mode trap entry that emulates the
 * Fastpow instruction on bare-metal RISC-V (rv32 and rv64), for cores
 * without the unit and for emulators: the bare-metal counterpart of
 * xfastpow_emulation.cpp's SIGILL handler. fastpow_xfastpow_machine_install
 * (xfastpow_machine.cpp) points mtvec here.
 *
 * Saves every integer register (and the caller-saved floating-point ones
 * with the F extension: the C++ body may use them) into a frame indexed by
 * register number, calls fastpow_xfastpow_machine_trap(frame, mepc, mcause),
 * which writes rd into the frame, and returns past the instruction. A trap
 * that is not a fastpow instruction puts the previous mtvec back and
 * returns to the trapping instruction, which then traps into the previous
 * handler (picolibc's reports the exception and exits). */
#if __riscv_xlen == 64
#define SREG sd
#define LREG ld
#define XB 8
#else
#define SREG sw
#define LREG lw
#define XB 4
#endif
#if defined(__riscv_flen) && __riscv_flen == 64
#define SFREG fsd
#define LFREG fld
#define FB 8
#elif defined(__riscv_flen)
#define SFREG fsw
#define LFREG flw
#define FB 4
#endif

#define FRAME (32 * XB + 24 * 8)
#define FOFF(i) (32 * XB + (i) * 8)

  .section .text.fastpow_xfastpow_machine_entry, "ax", @progbits
  .globl fastpow_xfastpow_machine_entry
  .p2align 2
fastpow_xfastpow_machine_entry:
  addi sp, sp, -FRAME
  SREG x1, 1*XB(sp)
  SREG x3, 3*XB(sp)
  SREG x4, 4*XB(sp)
  SREG x5, 5*XB(sp)
  SREG x6, 6*XB(sp)
  SREG x7, 7*XB(sp)
  SREG x8, 8*XB(sp)
  SREG x9, 9*XB(sp)
  SREG x10, 10*XB(sp)
  SREG x11, 11*XB(sp)
  SREG x12, 12*XB(sp)
  SREG x13, 13*XB(sp)
  SREG x14, 14*XB(sp)
  SREG x15, 15*XB(sp)
  SREG x16, 16*XB(sp)
  SREG x17, 17*XB(sp)
  SREG x18, 18*XB(sp)
  SREG x19, 19*XB(sp)
  SREG x20, 20*XB(sp)
  SREG x21, 21*XB(sp)
  SREG x22, 22*XB(sp)
  SREG x23, 23*XB(sp)
  SREG x24, 24*XB(sp)
  SREG x25, 25*XB(sp)
  SREG x26, 26*XB(sp)
  SREG x27, 27*XB(sp)
  SREG x28, 28*XB(sp)
  SREG x29, 29*XB(sp)
  SREG x30, 30*XB(sp)
  SREG x31, 31*XB(sp)
  SREG x0, 0*XB(sp)               /* x0 reads as 0 */
  addi t0, sp, FRAME
  SREG t0, 2*XB(sp)               /* sp as the program had it */
#ifdef __riscv_flen
  SFREG f0, FOFF(0)(sp)
  SFREG f1, FOFF(1)(sp)
  SFREG f2, FOFF(2)(sp)
  SFREG f3, FOFF(3)(sp)
  SFREG f4, FOFF(4)(sp)
  SFREG f5, FOFF(5)(sp)
  SFREG f6, FOFF(6)(sp)
  SFREG f7, FOFF(7)(sp)
  SFREG f10, FOFF(8)(sp)
  SFREG f11, FOFF(9)(sp)
  SFREG f12, FOFF(10)(sp)
  SFREG f13, FOFF(11)(sp)
  SFREG f14, FOFF(12)(sp)
  SFREG f15, FOFF(13)(sp)
  SFREG f16, FOFF(14)(sp)
  SFREG f17, FOFF(15)(sp)
  SFREG f28, FOFF(16)(sp)
  SFREG f29, FOFF(17)(sp)
  SFREG f30, FOFF(18)(sp)
  SFREG f31, FOFF(19)(sp)
  frcsr t0
  SREG t0, FOFF(20)(sp)
#endif
  mv a0, sp
  csrr a1, mepc
  csrr a2, mcause
  call fastpow_xfastpow_machine_trap
  bnez a0, 1f
  /* Not ours: the previous handler takes it when the instruction traps again. */
  la t0, fastpow_xfastpow_machine_previous
  LREG t0, 0(t0)
  csrw mtvec, t0
  j 2f
1:
  csrr t0, mepc
  addi t0, t0, 4
  csrw mepc, t0
2:
#ifdef __riscv_flen
  LREG t0, FOFF(20)(sp)
  fscsr t0
  LFREG f0, FOFF(0)(sp)
  LFREG f1, FOFF(1)(sp)
  LFREG f2, FOFF(2)(sp)
  LFREG f3, FOFF(3)(sp)
  LFREG f4, FOFF(4)(sp)
  LFREG f5, FOFF(5)(sp)
  LFREG f6, FOFF(6)(sp)
  LFREG f7, FOFF(7)(sp)
  LFREG f10, FOFF(8)(sp)
  LFREG f11, FOFF(9)(sp)
  LFREG f12, FOFF(10)(sp)
  LFREG f13, FOFF(11)(sp)
  LFREG f14, FOFF(12)(sp)
  LFREG f15, FOFF(13)(sp)
  LFREG f16, FOFF(14)(sp)
  LFREG f17, FOFF(15)(sp)
  LFREG f28, FOFF(16)(sp)
  LFREG f29, FOFF(17)(sp)
  LFREG f30, FOFF(18)(sp)
  LFREG f31, FOFF(19)(sp)
#endif
  LREG x1, 1*XB(sp)
  LREG x3, 3*XB(sp)
  LREG x4, 4*XB(sp)
  LREG x5, 5*XB(sp)
  LREG x6, 6*XB(sp)
  LREG x7, 7*XB(sp)
  LREG x8, 8*XB(sp)
  LREG x9, 9*XB(sp)
  LREG x10, 10*XB(sp)
  LREG x11, 11*XB(sp)
  LREG x12, 12*XB(sp)
  LREG x13, 13*XB(sp)
  LREG x14, 14*XB(sp)
  LREG x15, 15*XB(sp)
  LREG x16, 16*XB(sp)
  LREG x17, 17*XB(sp)
  LREG x18, 18*XB(sp)
  LREG x19, 19*XB(sp)
  LREG x20, 20*XB(sp)
  LREG x21, 21*XB(sp)
  LREG x22, 22*XB(sp)
  LREG x23, 23*XB(sp)
  LREG x24, 24*XB(sp)
  LREG x25, 25*XB(sp)
  LREG x26, 26*XB(sp)
  LREG x27, 27*XB(sp)
  LREG x28, 28*XB(sp)
  LREG x29, 29*XB(sp)
  LREG x30, 30*XB(sp)
  LREG x31, 31*XB(sp)
  addi sp, sp, FRAME
  mret
