; Conversion helpers that code generation calls where the CPU has no
; instruction for them, and that lli's process may lack: float to bfloat
; needs __truncsfbf2 on every x86-64 CPU without AVX512-BF16 (libgcc has it
; only from GCC 13). lli JITs for the host's features whatever -mcpu says,
; so a test that JITs such a conversion would pass or fail by the CPU it
; runs on; every lli run of the tests loads this module (-extra-module).
;
; The results are IEEE's: round to nearest even, NaNs quieted, sign kept.
; Returned as half: the ABI returns a 16-bit float in the low bits of the
; first SSE register (x86-64) or of s0/h0 (AArch64), bfloat or half alike.

define half @__truncsfbf2(float %x) {
  %bits = bitcast float %x to i32
  %mag = and i32 %bits, 2147483647
  %nan = icmp ugt i32 %mag, 2139095040
  %high = lshr i32 %bits, 16
  %odd = and i32 %high, 1
  %bias = add i32 %odd, 32767
  %rounded = add i32 %bits, %bias
  %nearest = lshr i32 %rounded, 16
  %quiet = or i32 %high, 64
  %sel = select i1 %nan, i32 %quiet, i32 %nearest
  %narrow = trunc i32 %sel to i16
  %r = bitcast i16 %narrow to half
  ret half %r
}
