//===- fastpow/XFastpow.h - The Fastpow unit as a RISC-V instruction -*- C++ -*-===//
//
// The custom-0 R-type instruction `fastpow rd, rs1, rs2` (docs/XFASTPOW.md):
// its encoding, which the pass emits through `.insn` and the runtime's
// trap-and-emulate handler decodes, and its semantics, the paper rung's
// datapath (Datapath.h) that the RTL in hw/ is tested against.
//
//===----------------------------------------------------------------------===//

#ifndef FASTPOW_XFASTPOW_H
#define FASTPOW_XFASTPOW_H

#include "fastpow/Datapath.h"

#include <stdint.h>

namespace fastpow {
namespace xfastpow {

constexpr uint32_t Opcode = 0x0B; // custom-0
constexpr uint32_t Funct7 = 0;
/// funct3: the exponent register's format. The paper's 8.16 reads rs2's
/// low 24 bits; 16.16 (the wide core, s up to 65536) all 32.
constexpr uint32_t Funct3Paper = 0;
constexpr uint32_t Funct3Wide = 1;
/// Cycles from issue to result, and results per cycle, of hw/'s unit, as
/// its testbench measures them: the cost model's figures.
constexpr unsigned LatencyCycles = 4;

/// The 32-bit instruction word.
constexpr uint32_t encode(uint32_t Funct3, uint32_t Rd, uint32_t Rs1, uint32_t Rs2) {
  return Funct7 << 25 | Rs2 << 20 | Rs1 << 15 | Funct3 << 12 | Rd << 7 | Opcode;
}

struct Fields {
  uint32_t Funct3, Rd, Rs1, Rs2;
};

/// Whether \p Insn is a fastpow instruction, and its fields.
constexpr bool decode(uint32_t Insn, Fields &F) {
  F = {(Insn >> 12) & 7, (Insn >> 7) & 31, (Insn >> 15) & 31, (Insn >> 20) & 31};
  return (Insn & 0x7F) == Opcode && (Insn >> 25) == Funct7 &&
         (F.Funct3 == Funct3Paper || F.Funct3 == Funct3Wide);
}

/// rd's low 32 bits for the operands' low 32 bits (rd is their sign
/// extension on RV64, as for the *W instructions).
template <class Ops>
typename Ops::Word execute(Ops &O, uint32_t Funct3, typename Ops::Word Rs1,
                           typename Ops::Word Rs2) {
  if (Funct3 == Funct3Wide)
    return fastpowBits(O, Rs1, Rs2, SiteFacts(), WideCore);
  return fastpowBits(O, Rs1, O.band(Rs2, O.lit(PaperCore.FixedMax)), SiteFacts(),
                     PaperCore);
}

} // namespace xfastpow
} // namespace fastpow

#endif // FASTPOW_XFASTPOW_H
