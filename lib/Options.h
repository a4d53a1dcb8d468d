//===- lib/Options.h - What the user asked fastpow to do ---------*- C++ -*-===//

#ifndef FASTPOW_OPTIONS_H
#define FASTPOW_OPTIONS_H

#include "fastpow/Chain.h"

#include "llvm/ADT/StringRef.h"
#include "llvm/Support/Error.h"

namespace fastpow {

/// What to do with a call whose base (or runtime exponent) the IR does not
/// prove to be in the fast path's domain.
enum class MissingFactPolicy {
  Guard, // Fast path where the inputs are in range, the original call else.
  Total, // Branch-free: IEEE special cases exactly, approximation elsewhere.
  Leave, // Leave the call alone, with a missed remark.
};

/// The fixed-point multiply of the paper, or the float one (Datapath.h).
enum class CoreChoice {
  Fmul,  // 8.23 log times s in float; s < 65536.
  Paper, // Bit-exact paper datapath (8.16), the wide core above 256.
};

struct FastpowOptions {
  MissingFactPolicy Policy = MissingFactPolicy::Guard;
  /// The multiplier of float calls (double calls always use the paper's).
  CoreChoice Core = CoreChoice::Fmul;
  /// Compute double pow in single precision even without afn on the call.
  bool AllowDouble = false;
  /// Longest multiply chain that replaces an integer exponent.
  unsigned MaxChainMultiplies = DefaultMaxChainMultiplies;
  /// Only functions annotated "fastpow" (clang's pipeline without
  /// -fast-specular); otherwise every function not annotated "no-fastpow".
  bool OptInOnly = false;
  /// Leave a call where the replacement would cost more than the call.
  bool UseCostModel = true;
  /// Emit missed remarks (off for the early run in clang's pipeline, where
  /// the late run reports what is still left).
  bool ReportMissed = true;
};

/// Parses the parameters of -passes='fastpow<...>':
///   policy=guard|total|leave; variant=fmul|paper; double / no-double;
///   max-chain=N; opt-in-only; no-missed-remarks; no-cost-model. Unknown or
///   malformed parameters are an error.
llvm::Expected<FastpowOptions> parseFastpowOptions(llvm::StringRef Params);

llvm::StringRef policyName(MissingFactPolicy P);

} // namespace fastpow

#endif // FASTPOW_OPTIONS_H
