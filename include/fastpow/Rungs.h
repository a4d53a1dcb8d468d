//===- fastpow/Rungs.h - The accuracy ladder, one table ----------*- C++ -*-===//
//
// Every float variant of Fastpow the pass can emit, with its domain and its
// measured bounds. The planner picks from this table (by name or by error
// budget), the lowering emits the rung's datapath, the remarks quote its
// bounds, the runtime evaluates the same datapath as the reference, and the
// report tool (tools/report) measures every row beside the peers.
//
//===----------------------------------------------------------------------===//

#ifndef FASTPOW_RUNGS_H
#define FASTPOW_RUNGS_H

#include "fastpow/Datapath.h"

#include <math.h> // (C headers only: FloatBits.h)
#include <stdint.h>
#include <string.h>

namespace fastpow {

enum class RungId : uint8_t { Paper, Fmul, Poly3, Poly4, Poly5, Poly6, Hardware, Instruction };

/// What a rung needs of the target beyond an integer and float unit.
enum class RungNeeds : uint8_t {
  Nothing,
  GPU,      // NVPTX or AMDGPU's approximate log2 and exp2 units.
  XFastpow, // The Fastpow unit as a RISC-V custom instruction (docs/XFASTPOW.md).
};

struct Rung {
  RungId Id;
  const char *Name;
  const char *Summary;    // What it computes, for --help and the report.
  double ExponentLimit;   // s in [0, ExponentLimit) (a constant s > 0).
  double RuntimeLimit;    // The guard on a run-time s: 0 <= s < RuntimeLimit.
  double MaxAbsError;     // |fast - x^s| for x in [0, 1], s in its domain.
  double MaxRelError;     // For results of at least 2^-125; inf: unbounded.
  const PolyRung *Poly;   // Polynomial rungs; null for the segment rungs.
  RungNeeds Needs = RungNeeds::Nothing;
  /// A scalar-only rung for one kind of target (its units take one value).
  bool targetOnly() const { return Needs != RungNeeds::Nothing; }
};

constexpr double Unbounded = HUGE_VAL;

/// Bounds: the worst case the report's search found (tools/report,
/// docs/ACCURACY.md), rounded up. The segment rungs' absolute error peaks
/// at small s (0.0196565 at s = 4.2052, x = 0.76067); their relative error
/// is unbounded as x^s underflows through the exponent field. The
/// polynomial rungs' log is accurate relative to itself, so their absolute
/// bound is the same for every s: the log's relative error e gives at most
/// e / e_Euler in x^s, plus the 2^-y polynomial's relative error.
inline constexpr Rung Rungs[] = {
    {RungId::Paper, "paper",
     "the paper's datapath bit for bit: 3-segment log in 8.16, 8.16 exponent "
     "(16.16 from s = 256), 3-segment 2^y",
     65536.0, 256.0, 0.0197, Unbounded, nullptr},
    {RungId::Fmul, "fmul",
     "the paper's segments with the full 8.23 log, multiplied by s in float",
     65536.0, 65536.0, 0.0197, Unbounded, nullptr},
    {RungId::Poly3, "poly3",
     "degree-3 log2 and degree-2 2^-y polynomials in float", Unbounded,
     Unbounded, 3.2e-3, Unbounded, &Poly3Rung},
    {RungId::Poly4, "poly4",
     "degree-4 log2 and degree-3 2^-y polynomials in float", Unbounded,
     Unbounded, 2.5e-4, Unbounded, &Poly4Rung},
    {RungId::Poly5, "poly5",
     "degree-5 log2 and degree-4 2^-y polynomials in float", Unbounded,
     Unbounded, 2.4e-5, Unbounded, &Poly5Rung},
    {RungId::Poly6, "poly6",
     "degree-6 log2 and degree-4 2^-y polynomials in float: bounded relative "
     "error for every normal result",
     Unbounded, Unbounded, 6.0e-6, 1.0e-3, &Poly6Rung},
    // GPU only: the hardware's approximate log2 and 2^x units around the
    // multiply (the paper's unit, in silicon). Its bound is derived from
    // the PTX ISA's documented maxima (lg2.approx.f32: 2^-22.6 absolute,
    // ex2.approx.f32: 2^-22.5 relative), which s < 256 multiplies by at
    // most 256 ln 2: not measured here (no GPU). The runtime models it as
    // exp2f(s * log2f(x)).
    {RungId::Hardware, "hw", // GPU only
     "the GPU's approximate log2 and exp2 units (NVPTX lg2.approx/ex2.approx, "
     "AMDGPU v_log_f32/v_exp_f32) around s * log2 x",
     256.0, 256.0, 5.0e-5, Unbounded, nullptr, RungNeeds::GPU},
    // ISA only: the paper's unit itself (hw/rtl/fastpow_unit.v), one
    // instruction on a RISC-V core that has it (-fast-specular-isa=xfastpow).
    // Its bits are the paper rung's, which the RTL is tested against.
    {RungId::Instruction, "xfastpow", // ISA only
     "the Fastpow unit as one RISC-V custom-0 instruction: the paper rung's "
     "bits (8.16 exponent, 16.16 from s = 256)",
     65536.0, 256.0, 0.0197, Unbounded, nullptr, RungNeeds::XFastpow},
};

constexpr unsigned NumRungs = sizeof(Rungs) / sizeof(Rungs[0]);

constexpr bool rowsInOrder() {
  for (unsigned I = 0; I < NumRungs; ++I)
    if (unsigned(Rungs[I].Id) != I)
      return false;
  return true;
}
static_assert(rowsInOrder(), "Rungs[] is indexed by RungId");

inline const Rung &rung(RungId Id) { return Rungs[unsigned(Id)]; }

inline const Rung *findRung(const char *Name) {
  for (const Rung &R : Rungs)
    if (strcmp(R.Name, Name) == 0)
      return &R;
  return nullptr;
}

} // namespace fastpow

#endif // FASTPOW_RUNGS_H
