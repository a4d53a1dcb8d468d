//===- lib/CallCost.cpp - What the library pow costs, per CPU family -------===//

#include "CallCost.h"
#include "Compat.h"

#include "llvm/ADT/StringSwitch.h"
#include "llvm/IR/Function.h"
#include "llvm/IR/Module.h"
#include "llvm/IR/Type.h"
#include "llvm/TargetParser/Triple.h"

#include <algorithm>

using namespace llvm;

namespace fastpow {
namespace {

// The throughputs are the call's cost implied by timing (the sequence's TTI
// cost times its measured speed-up over glibc's powf, the median over the
// bench's five scalar loop rows, -fno-vectorize): AMD EPYC Zen 5 with
// -march=native, 29 to 43 (this project's bench, 2026-12); Intel Xeon
// (Skylake-AVX512 class) with -march=native, 43 to 71 (issue 6's run). A
// baseline x86-64 build (whose TTI costs are higher) runs on both: on Zen 5
// it implied 33 to 59, median 38, below Intel's. The latencies are llvm-mca's
// dependent chain through __powf_fma plus the call and return (2 cycles).
const CallCostRow Zen{"AMD Zen", 32, 64, "znver5", 12.5, 62};
const CallCostRow Intel{"Intel", 46, 74, "sapphirerapids", 11.8, 72};
const CallCostRow AnyX86{"x86-64 (AMD and Intel)", 38, 64, "znver5", 12.5, 62};
// No measurement on other targets: the figures of the first calibration.
const CallCostRow Generic{"generic", 56, 55, "", 0, 0};

enum class Vendor { AMD, Intel, Unknown };

Vendor vendorOf(StringRef CPU) {
  if (CPU.starts_with("znver") || CPU.starts_with("bdver") || CPU.starts_with("btver") ||
      CPU.starts_with("amdfam") || CPU.starts_with("athlon") || CPU.starts_with("opteron") ||
      CPU.starts_with("k8") || CPU == "barcelona")
    return Vendor::AMD;
  return StringSwitch<Vendor>(CPU)
      .StartsWith("skylake", Vendor::Intel)
      .StartsWith("icelake", Vendor::Intel)
      .StartsWith("sapphirerapids", Vendor::Intel)
      .StartsWith("graniterapids", Vendor::Intel)
      .StartsWith("emeraldrapids", Vendor::Intel)
      .StartsWith("cascadelake", Vendor::Intel)
      .StartsWith("cooperlake", Vendor::Intel)
      .StartsWith("cannonlake", Vendor::Intel)
      .StartsWith("tigerlake", Vendor::Intel)
      .StartsWith("rocketlake", Vendor::Intel)
      .StartsWith("alderlake", Vendor::Intel)
      .StartsWith("raptorlake", Vendor::Intel)
      .StartsWith("meteorlake", Vendor::Intel)
      .StartsWith("arrowlake", Vendor::Intel)
      .StartsWith("lunarlake", Vendor::Intel)
      .StartsWith("pantherlake", Vendor::Intel)
      .StartsWith("clearwaterforest", Vendor::Intel)
      .StartsWith("sierraforest", Vendor::Intel)
      .StartsWith("gracemont", Vendor::Intel)
      .StartsWith("haswell", Vendor::Intel)
      .StartsWith("broadwell", Vendor::Intel)
      .StartsWith("core-avx", Vendor::Intel)
      .Default(Vendor::Unknown);
}

} // namespace

const CallCostRow &callCostRow(const Function &F) {
  Triple T = compat::targetTriple(*F.getParent());
  if (!T.isX86() || !T.isArch64Bit())
    return Generic;
  for (const char *Attr : {"target-cpu", "tune-cpu"}) {
    switch (vendorOf(F.getFnAttribute(Attr).getValueAsString())) {
    case Vendor::AMD:
      return Zen;
    case Vendor::Intel:
      return Intel;
    case Vendor::Unknown:
      break;
    }
  }
  return AnyX86;
}

double libmPowCost(const CallCostRow &Row, const Type *Elt) {
  return Row.Throughput * (Elt->isDoubleTy() ? 1.25 : 1.0);
}

double libmPowLatency(const CallCostRow &Row, const Type *Elt) {
  return Row.Latency * (Elt->isDoubleTy() ? 1.25 : 1.0);
}

} // namespace fastpow
