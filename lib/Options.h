//===- lib/Options.h - What the user asked fastpow to do ---------*- C++ -*-===//

#ifndef FASTPOW_OPTIONS_H
#define FASTPOW_OPTIONS_H

#include "fastpow/Chain.h"
#include "fastpow/Rungs.h"
#include "fastpow/Scene.h"

#include "llvm/ADT/StringRef.h"
#include "llvm/Support/Error.h"

#include <optional>
#include <string>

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
  /// The rung of the accuracy ladder (fastpow/Rungs.h) for float calls, when
  /// the user named one (double calls always use the paper's datapath).
  std::optional<RungId> Rung;
  /// Error budgets: 0 when none is given. With one, the planner takes the
  /// cheapest rung whose bound meets it, and every call is in scope;
  /// without, constant exponents below 1 (gamma, tone mapping) are left.
  double MaxAbsError = 0;
  double MaxRelError = 0;
  /// Compute double pow in single precision even without afn on the call.
  bool AllowDouble = false;
  /// Longest multiply chain that replaces an integer exponent.
  unsigned MaxChainMultiplies = DefaultMaxChainMultiplies;
  /// Only functions annotated "fastpow" (clang's pipeline without
  /// -fast-specular); otherwise every function not annotated "no-fastpow".
  bool OptInOnly = false;
  /// Leave a call where the replacement would cost more than the call.
  bool UseCostModel = true;
  /// The margin: replace a call only where the emitted code is predicted at
  /// least this much faster (CallCost.h). Unset: DefaultMinGain, and no
  /// cost model at all in functions the user annotated FASTPOW_ENABLE.
  std::optional<double> MinGain;
  /// Take a scalar call in a loop that pays only vectorized on the
  /// condition that the loop vectorizes, decided by fastpow-finalize after
  /// the vectorizer (clang's pipeline; opt emits the sequence).
  bool DeferLoopChoice = false;
  /// Leave such calls to a later run instead (clang's early run: its
  /// wrappers would meet the interprocedural passes before the vectorizer).
  bool LeaveLoopChoices = false;
  /// A scene file (fastpow/Scene.h): a promise about the calls whose
  /// exponent is run-time or one of the scene's, which then take the
  /// scene's base range and exponent range as facts.
  std::optional<Scene> SceneFacts;
  std::string ScenePath;
  /// The target's cores have the Fastpow unit (docs/XFASTPOW.md): on RISC-V
  /// the xfastpow rung, one instruction, becomes the default.
  bool XFastpow = false;
  /// Report an option the module's target cannot honour (off for clang's
  /// early run, so that it is said once).
  bool CheckTarget = true;

  bool hasBudget() const { return MaxAbsError > 0 || MaxRelError > 0; }
  /// Emit missed remarks (off for the early run in clang's pipeline, where
  /// the late run reports what is still left).
  bool ReportMissed = true;
};

/// Parses the parameters of -passes='fastpow<...>':
///   policy=guard|total|leave; variant=RUNG; max-abs-error=E;
///   max-rel-error=E; scene=FILE; double / no-double;
///   max-chain=N; min-gain=G; opt-in-only; no-missed-remarks; no-cost-model;
///   defer-loop-choice; isa=xfastpow|none. Unknown or
///   malformed parameters are an error.
llvm::Expected<FastpowOptions> parseFastpowOptions(llvm::StringRef Params);

llvm::StringRef policyName(MissingFactPolicy P);

/// "paper|fmul|...": the rungs' names, for diagnostics and --help.
std::string rungNames();

/// Reads a scene file; an error names the file and the line.
llvm::Expected<Scene> readScene(llvm::StringRef Path);

/// An error budget in (0, 1]; false (and \p Budget unchanged) otherwise.
bool parseBudget(llvm::StringRef Text, double &Budget);

/// A margin in [0.5, 100]; false (and \p Gain unchanged) otherwise.
bool parseMinGain(llvm::StringRef Text, double &Gain);

} // namespace fastpow

#endif // FASTPOW_OPTIONS_H
