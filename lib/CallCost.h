//===- lib/CallCost.h - What the library pow costs, per CPU family -*- C++ -*-===//
//
// The cost model compares the emitted code's TargetTransformInfo cost (which
// follows the target CPU's features) with the call it replaces. The call's
// side must follow the CPU too: glibc's powf is as fast as the scalar
// sequence on AMD Zen 5 and clearly slower on Intel, so one figure taken from
// one CPU predicts a gain on the other that is not there.
//
//===----------------------------------------------------------------------===//

#ifndef FASTPOW_CALLCOST_H
#define FASTPOW_CALLCOST_H

#include "llvm/ADT/StringRef.h"

#include <string>

namespace llvm {
class Function;
class Type;
} // namespace llvm

namespace fastpow {

/// A CPU family's figures for one library powf call, in the units the
/// sequence is costed in: TargetTransformInfo's reciprocal throughput for
/// the throughput (calibrated by timing the scalar sequence against glibc's
/// powf on that family), and cycles for the latency (llvm-mca's dependent
/// chain through glibc's __powf_fma, call and return included).
struct CallCostRow {
  const char *Family;
  double Throughput, Latency;
  /// Whether the throughput was calibrated by timing on that family. Where
  /// not (AArch64, RISC-V: llvm-mca only), a scalar call is taken only if
  /// its predicted gain also clears the model's worst known error.
  bool Calibrated;
  /// llvm-mca -mcpu=<Mcpu> on glibc 2.36's __powf_fma fall-through path:
  /// block reciprocal throughput and dependent-chain cycles. Quoted in
  /// remarks and docs beside the calibrated figure.
  const char *Mcpu;
  double McaThroughput, McaLatency;
  /// The cycles of one float multiply on the family: llvm-mca's fmul.s
  /// latency, or without F the soft-float __mulsf3 call
  /// (tools/xfastpow/table1.py). What a multiply chain's step costs where
  /// the Fastpow instruction (latency xfastpow::LatencyCycles) could take
  /// its place.
  double MultiplyCycles = 4;
  /// The family's row for code without hardware float (RISC-V without F):
  /// picolibc's soft-float powf, thousands of cycles.
  bool SoftFloat = false;
};

/// The row for \p F's target CPU ("target-cpu", then "tune-cpu"): Zen for
/// AMD CPUs, Intel for Intel's, and for a generic x86-64 build (which runs
/// on both) the lower figures of the two, so a call is only replaced where
/// it pays on every CPU. AArch64 and riscv64 have a row per core family
/// from llvm-mca on glibc's own powf, and a generic build the lowest of
/// its ISA's; other targets keep the first calibration's generic row.
/// RISC-V code without hardware float (rv32 or rv64, "-f" and no Zfinx
/// in "target-features") takes the soft-float rows.
const CallCostRow &callCostRow(const llvm::Function &F);

/// The library call's throughput cost per element of \p Elt (double pow
/// costs 1.25x float's) and its latency.
double libmPowCost(const CallCostRow &Row, const llvm::Type *Elt);
double libmPowLatency(const CallCostRow &Row, const llvm::Type *Elt);

/// The default margin: a call is replaced only where the model predicts the
/// emitted code at least this much faster, which clears the model's own
/// error (its calibrations move by about 10% between runs and machines).
constexpr double DefaultMinGain = 1.25;

/// The worst error of the model measured so far: on Zen 5 llvm-mca
/// predicted the scalar sequence 1.52x faster than glibc's powf, and timing
/// measured 0.83x (issue 13). A scalar call on an uncalibrated family must
/// be predicted this much more than the margin; a vector loop's gain (2x to
/// 7x per lane there) is not held back.
constexpr double UncalibratedModelError = 1.52 / 0.83;

/// The gain a scalar replacement must be predicted on a family, calibrated
/// or not, with the margin \p MinGain.
inline double scalarMinGain(bool Calibrated, double MinGain) {
  return Calibrated ? MinGain : MinGain * UncalibratedModelError;
}

/// "; it must be predicted at least ...x faster (...)", the end of a remark
/// that leaves a scalar call (\p Calibrated false: the model's error too).
/// \p Uncalibrated says what the timing did not calibrate.
std::string marginText(double MinGain, bool Calibrated,
                       llvm::StringRef Uncalibrated = ", on a family not calibrated by timing");

} // namespace fastpow

#endif // FASTPOW_CALLCOST_H
