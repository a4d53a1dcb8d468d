//===- lib/CallCost.cpp - What the library pow costs, per CPU family -------===//

#include "CallCost.h"
#include "Compat.h"

#include "llvm/ADT/ArrayRef.h"
#include "llvm/ADT/SmallVector.h"
#include "llvm/ADT/StringSwitch.h"
#include "llvm/IR/Function.h"
#include "llvm/IR/Module.h"
#include "llvm/IR/Type.h"
#include "llvm/Support/Format.h"
#include "llvm/Support/FormatVariadic.h"
#include "llvm/Support/raw_ostream.h"
#include "llvm/TargetParser/Triple.h"

#include <algorithm>

using namespace llvm;

namespace fastpow {
namespace {

// The throughputs are the call's cost implied by timing (the sequence's TTI
// cost times its measured speed-up over glibc's powf, the median over the
// bench's five scalar loop rows, -fno-vectorize): AMD EPYC Zen 5 with
// -march=native, 23 to 55, median 30 (this project's bench, issue 25's
// sequence, 2026-12); a baseline x86-64 build (whose TTI costs are higher)
// on the same Zen 5, 28 to 67, median 35. Intel Xeon (Skylake-AVX512 class)
// with -march=native implied 43 to 71, median 46, for the sequence before
// issue 25 (issue 6's run); with no Intel CPU at hand, its row is scaled by
// the new sequence's TTI costs (0.87 of the old: as if it ran no faster
// there), 40. The latencies are llvm-mca's dependent chain through
// __powf_fma plus the call and return (2 cycles).
const CallCostRow Zen{"AMD Zen", 30, 64, true, "znver5", 12.5, 62};
const CallCostRow Intel{"Intel", 40, 74, true, "sapphirerapids", 11.8, 72};
const CallCostRow AnyX86{"x86-64 (AMD and Intel)", 35, 64, true, "znver5", 12.5, 62};
// x86-64-v3 and v4 builds get -march=native's TTI costs (AVX2, BMI, FMA),
// not baseline ones: the lower of the two families' -march=native rows.
const CallCostRow AnyX86V3{"x86-64-v3 (AMD and Intel)", 30, 64, true, "znver5", 12.5, 62};

// AArch64 and riscv64, from llvm-mca only (tools/bench/mca_libm.py, LLVM 22,
// glibc 2.36's powf from the cross sysroots): the throughput is the call's
// cost that the scalar sequence's TTI cost implies (its cost times llvm-mca's
// ratio of powf to sequence); the latency llvm-mca's dependent chain through
// powf, call and return included. (Regenerated with issue 25's shorter
// sequence: the implied costs moved by at most 4.)
const CallCostRow NeoverseN1{"Arm Neoverse N1", 56, 54, false, "neoverse-n1", 25.3, 54};
const CallCostRow NeoverseN2{"Arm Neoverse N2", 50, 53, false, "neoverse-n2", 13.6, 53};
const CallCostRow NeoverseV1{"Arm Neoverse V1", 30, 50, false, "neoverse-v1", 8.0, 50};
const CallCostRow NeoverseV2{"Arm Neoverse V2", 50, 49, false, "neoverse-v2", 11.7, 49};
const CallCostRow Apple{"Apple", 31, 98, false, "apple-m1", 11.8, 98};
const CallCostRow CortexA76{"Arm Cortex-A76 class", 43, 94, false, "cortex-a76", 23.3, 94};
const CallCostRow CortexA55{"Arm Cortex-A55 class", 49, 84, false, "cortex-a55", 33.5, 84};
const CallCostRow CortexA510{"Arm Cortex-A510 class", 49, 78, false, "cortex-a510", 22.3, 78};
const CallCostRow A64FX{"Fujitsu A64FX", 60, 118, false, "a64fx", 14.5, 118};
// A generic AArch64 build runs on all of them: the lowest figures.
const CallCostRow AnyAArch64{"AArch64 (any core)", 30, 49, false, "neoverse-v1", 8.0, 50};
// The multiply is llvm-mca's fmul.s latency on the core's model.
const CallCostRow SiFiveU74{"SiFive U74", 64, 152, false, "sifive-u74", 48.0, 152, 5};
const CallCostRow SiFiveP670{"SiFive P600 class", 66, 63, false, "sifive-p670", 24.0, 63, 3};
const CallCostRow SiFiveX280{"SiFive X280", 63, 152, false, "sifive-x280", 48.0, 152, 5};
const CallCostRow SpacemitX60{"SpacemiT X60", 65, 149, false, "spacemit-x60", 48.0, 149, 4};
const CallCostRow AnyRISCV64{"riscv64 (any core)", 63, 63, false, "sifive-x280", 48.0, 152, 3};
// RISC-V without F or D (rv32im, rv64im): picolibc's powf in soft float,
// llvm-mca's cycles through the 8,185 instructions one call executes
// (tools/xfastpow/table1.py: qemu's trace of the rv32im build, soft-float
// helpers included, on the core's model), and one __mulsf3 call (110
// instructions). Both figures serve as throughput and latency: thousands of
// cycles against a sequence of a few soft-float operations.
const CallCostRow SoftU74{"SiFive U74 without F", 6195, 6195, false, "sifive-u74", 6195, 6195, 78, true};
const CallCostRow SoftP670{"SiFive P600 class without F", 2255, 2255, false, "sifive-p670", 2255, 2255, 39, true};
const CallCostRow SoftX60{"SpacemiT X60 without F", 6493, 6493, false, "spacemit-x60", 6493, 6493, 84, true};
const CallCostRow AnySoftRISCV{"RISC-V without F (any core)", 2255, 2255, false, "sifive-p670", 2255, 2255, 39, true};
// No measurement on other targets: the figures of the first calibration.
const CallCostRow Generic{"generic", 56, 55, true, "", 0, 0};

/// Each core name (a trailing '*': any name it begins) and its family's row.
struct CoreFamily {
  const char *Name;
  const CallCostRow *Row;
};

const CoreFamily AArch64Cores[] = {
    {"neoverse-n1", &NeoverseN1},  {"neoverse-n2", &NeoverseN2},
    {"neoverse-n3", &NeoverseN2},  {"neoverse-512tvb", &NeoverseN2},
    {"neoverse-v1", &NeoverseV1},  {"neoverse-v2", &NeoverseV2},
    {"neoverse-v3", &NeoverseV2},  {"neoverse-v3ae", &NeoverseV2},
    {"grace", &NeoverseV2},        {"apple-*", &Apple},
    {"cortex-a76", &CortexA76},    {"cortex-a76ae", &CortexA76},
    {"cortex-a77", &CortexA76},    {"cortex-a78", &CortexA76},
    {"cortex-a78c", &CortexA76},   {"cortex-x1", &CortexA76},
    {"cortex-x1c", &CortexA76},    {"ampere1*", &CortexA76},
    {"cortex-a55", &CortexA55},    {"cortex-a53", &CortexA55},
    {"cortex-a35", &CortexA55},    {"cortex-a510", &CortexA510},
    {"cortex-a520", &CortexA510},  {"cortex-a520ae", &CortexA510},
    {"a64fx", &A64FX},
};

const CoreFamily RISCV64Cores[] = {
    {"sifive-u74", &SiFiveU74},   {"sifive-u54", &SiFiveU74}, {"sifive-s76", &SiFiveU74},
    {"sifive-s54", &SiFiveU74},   {"sifive-p*", &SiFiveP670}, {"sifive-x280", &SiFiveX280},
    {"spacemit-x60", &SpacemitX60},
};

// Without F, rv64 and rv32 (the SiFive 7 series' rv32 cores share the
// U74's pipeline model).
const CoreFamily SoftRISCVCores[] = {
    {"sifive-u74", &SoftU74}, {"sifive-u54", &SoftU74}, {"sifive-s76", &SoftU74},
    {"sifive-s54", &SoftU74}, {"sifive-e7*", &SoftU74}, {"sifive-x280", &SoftU74},
    {"sifive-p*", &SoftP670}, {"spacemit-x60", &SoftX60},
};

const CallCostRow *familyRow(ArrayRef<CoreFamily> Cores, StringRef CPU) {
  for (const CoreFamily &C : Cores) {
    StringRef Name(C.Name);
    if (Name.consume_back("*") ? CPU.starts_with(Name) : CPU == Name)
      return C.Row;
  }
  return nullptr;
}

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

/// RISC-V code without hardware float: "target-features" turns F off and
/// Zfinx (float in the integer registers) is not on. (No attribute: the
/// subtarget's default, taken as hardware float.)
bool softFloatRISCV(const Function &F) {
  StringRef Features = F.getFnAttribute("target-features").getValueAsString();
  bool NoF = false, HardFloat = false;
  SmallVector<StringRef, 32> Parts;
  Features.split(Parts, ',');
  for (StringRef P : Parts) {
    NoF |= P == "-f";
    HardFloat |= P == "+f" || P == "+zfinx";
  }
  return NoF && !HardFloat;
}

} // namespace

const CallCostRow &callCostRow(const Function &F) {
  Triple T = compat::targetTriple(*F.getParent());
  if (T.isRISCV() && softFloatRISCV(F)) {
    for (const char *Attr : {"target-cpu", "tune-cpu"})
      if (const CallCostRow *Row = familyRow(SoftRISCVCores, F.getFnAttribute(Attr).getValueAsString()))
        return *Row;
    return AnySoftRISCV;
  }
  if (T.isAArch64() || T.isRISCV64()) {
    for (const char *Attr : {"target-cpu", "tune-cpu"}) {
      StringRef CPU = F.getFnAttribute(Attr).getValueAsString();
      if (const CallCostRow *Row = T.isAArch64() ? familyRow(AArch64Cores, CPU)
                                                 : familyRow(RISCV64Cores, CPU))
        return *Row;
    }
    return T.isAArch64() ? AnyAArch64 : AnyRISCV64;
  }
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
  StringRef CPU = F.getFnAttribute("target-cpu").getValueAsString();
  return CPU == "x86-64-v3" || CPU == "x86-64-v4" ? AnyX86V3 : AnyX86;
}

std::string marginText(double MinGain, bool Calibrated, StringRef Uncalibrated) {
  std::string Gain;
  raw_string_ostream(Gain) << format("%g", MinGain);
  if (Calibrated)
    return "; it must be predicted at least " + Gain + "x faster (min-gain)";
  return formatv("; it must be predicted at least {0:F2}x faster (min-gain {1} times {2:F2}, "
                 "the model's worst error{3})",
                 scalarMinGain(false, MinGain), Gain, UncalibratedModelError, Uncalibrated)
      .str();
}

double libmPowCost(const CallCostRow &Row, const Type *Elt) {
  return Row.Throughput * (Elt->isDoubleTy() ? 1.25 : 1.0);
}

double libmPowLatency(const CallCostRow &Row, const Type *Elt) {
  return Row.Latency * (Elt->isDoubleTy() ? 1.25 : 1.0);
}

} // namespace fastpow
