//===- lib/BaseRange.h - What the IR proves about pow's base -----*- C++ -*-===//
//
// A small interval analysis over floating-point values: enough to see the
// clamps shading code writes (fminf/fmaxf, x > 0 ? x : 0, fabs, ...) and to
// combine them with what ValueTracking knows (nofpclass, assumes, ...).
//
//===----------------------------------------------------------------------===//

#ifndef FASTPOW_BASERANGE_H
#define FASTPOW_BASERANGE_H

#include "llvm/Analysis/SimplifyQuery.h"
#include "llvm/IR/Value.h"

#include <limits>

namespace fastpow {

/// The non-NaN values lie in [Lo, Hi]; MayBeNaN says whether NaN is possible.
/// -0.0 and +0.0 are not told apart (the datapath treats both as 0).
struct FPRange {
  double Lo = -std::numeric_limits<double>::infinity();
  double Hi = std::numeric_limits<double>::infinity();
  bool MayBeNaN = true;
  /// Set when the value is known not to be subnormal beyond what [Lo, Hi]
  /// says (nofpclass(sub), a denormal-flushing producer, ...).
  bool KnownNotSubnormal = false;

  static FPRange exactly(double V);
  /// No value at all (a poison lane): the identity of unionWith.
  static FPRange empty();
  bool knownNonNegative() const { return !MayBeNaN && Lo >= 0.0; }
  bool knownAtMostOne() const { return !MayBeNaN && Hi <= 1.0; }
  bool inUnitInterval() const { return knownNonNegative() && knownAtMostOne(); }
  bool mayBeZero() const { return Lo <= 0.0; }
  bool mayBeOne() const { return Hi >= 1.0; }
  /// Only positive subnormals matter: the base is also known >= 0.
  bool mayBeSubnormal() const {
    return !KnownNotSubnormal && Lo < 0x1p-126 && Hi > 0.0;
  }

  FPRange unionWith(const FPRange &O) const;
  FPRange intersectWith(const FPRange &O) const;
};

/// The range of \p V (a float/double scalar or vector: the union of lanes).
FPRange computeFPRange(const llvm::Value *V, const llvm::SimplifyQuery &SQ);

} // namespace fastpow

#endif // FASTPOW_BASERANGE_H
