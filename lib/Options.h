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

struct FastpowOptions {
  MissingFactPolicy Policy = MissingFactPolicy::Guard;
  /// Compute double pow in single precision even without afn on the call.
  bool AllowDouble = false;
  /// Longest multiply chain that replaces an integer exponent.
  unsigned MaxChainMultiplies = DefaultMaxChainMultiplies;
  /// Only functions annotated "fastpow" (clang's pipeline without
  /// -fast-specular); otherwise every function not annotated "no-fastpow".
  bool OptInOnly = false;
  /// Emit missed remarks (off for the early run in clang's pipeline, where
  /// the late run reports what is still left).
  bool ReportMissed = true;
};

/// Parses the parameters of -passes='fastpow<...>':
///   policy=guard|total|leave; double / no-double; max-chain=N; opt-in-only;
///   no-missed-remarks. Unknown or malformed parameters are an error.
llvm::Expected<FastpowOptions> parseFastpowOptions(llvm::StringRef Params);

llvm::StringRef policyName(MissingFactPolicy P);

} // namespace fastpow

#endif // FASTPOW_OPTIONS_H
