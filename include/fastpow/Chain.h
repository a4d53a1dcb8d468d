//===- fastpow/Chain.h - Integer powers by a multiply chain ------*- C++ -*-===//
//
// For small integer exponents a chain of multiplies is both cheaper and more
// exact than the Fastpow datapath (and defined for every base). Written once
// over the value type and its multiply, for the runtime (float, double) and
// the pass (llvm::Value *, emitting fmul).
//
//===----------------------------------------------------------------------===//

#ifndef FASTPOW_CHAIN_H
#define FASTPOW_CHAIN_H

namespace fastpow {

/// Multiplies in the chain for x^N: squarings plus one per extra set bit.
constexpr unsigned chainMultiplies(unsigned N) {
  unsigned Squarings = 0, Bits = 0;
  for (unsigned M = N; M; M >>= 1) {
    Bits += M & 1;
    Squarings += M > 1;
  }
  return N == 0 ? 0 : Squarings + Bits - 1;
}

/// The cost model: a chain of at most this many multiplies replaces the
/// ~45-instruction datapath (each multiply is one instruction and about as
/// exact as pow). Covers 3 to 6, 8 to 12, 16, 17, 18, 20, 24, 32, 33, 34,
/// 36, 40, 48, 64, ...
constexpr unsigned DefaultMaxChainMultiplies = 6;

/// x^N, N >= 1, by right-to-left square-and-multiply: the order of the
/// multiplies, and so every rounding, is fixed here.
template <typename T, typename MulFn> T powByChain(T X, unsigned N, MulFn Mul) {
  T Power = X; // x^(2^i)
  T Result{};
  bool HaveResult = false;
  for (;;) {
    if (N & 1) {
      Result = HaveResult ? Mul(Result, Power) : Power;
      HaveResult = true;
    }
    N >>= 1;
    if (!N)
      return Result;
    Power = Mul(Power, Power);
  }
}

} // namespace fastpow

#endif // FASTPOW_CHAIN_H
