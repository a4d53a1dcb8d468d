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
/// datapath, whose cheapest form is about 25 instructions (x86 TTI cost 38
/// scalar). A multiply is one instruction at half a cycle of throughput on
/// current x86 cores (two FMA ports), so 12 of them cost about a third of
/// the datapath's throughput, and x^n stays within n ulps of pow (tested);
/// the dependent chain's latency is hidden in loops. Covers every n < 128 but 127 (and
/// 35, clang's own -ffast-math chain), 128 to 160, ... (chainMultiplies).
constexpr unsigned DefaultMaxChainMultiplies = 12;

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
