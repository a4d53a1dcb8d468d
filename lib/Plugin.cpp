//===- lib/Plugin.cpp - Registering fastpow with the pass builder
//----------===//
//
// opt:   -load-pass-plugin=libFastpow.so -passes='fastpow<...>'
// clang: -fpass-plugin=libFastpow.so -mllvm -fast-specular
//
// In clang's pipeline the pass runs twice:
//  - at the early-simplification point: after SROA and EarlyCSE have joined
//    a clamp to the pow it feeds, before the first InstCombine rewrites
//    pow(x, c) (into sqrt, powi, multiplies) or reshapes the clamps;
//  - at the start of the optimizer (module) pipeline: after inlining has
//    exposed clamps written in helper functions (and std::pow's wrapper),
//    before the loop vectorizer, which then sees only straight-line code.
//    Only this run guards (or applies the total form) and reports missed
//    calls; fastpow-widen-cold then keeps a guard's cold call in a loop
//    vectorizable (ColdCalls.h), and fastpow-finalize, at the optimizer's
//    end, expands what the vectorizer made of it.
// Without -fast-specular both runs only touch functions annotated "fastpow".
//
//===----------------------------------------------------------------------===//

#include "CallCost.h"
#include "ColdCalls.h"
#include "DeclaredVariants.h"
#include "Compat.h"
#include "FastpowPass.h"
#include "Finalize.h"
#include "GPULibrary.h"
#include "Options.h"

#include "llvm-c/Core.h"
#include "llvm/Support/CommandLine.h"
#include "llvm/Support/raw_ostream.h"

#include <cstdio>
#include <cstdlib>
#include <optional>

using namespace llvm;
using namespace fastpow;

namespace {

/// The command-line options (clang: -mllvm). They are created only once the
/// host is known to be the LLVM the plugin was built for: cl::opt's
/// constructors reach into LLVM's internals, and in another release they
/// crash while the library is still being loaded.
/// An error budget on the command line: a number in (0, 1], or an error.
struct BudgetParser : cl::parser<double> {
  using cl::parser<double>::parser;
  bool parse(cl::Option &O, StringRef Name, StringRef Arg, double &Value) {
    if (!parseBudget(Arg, Value))
      return O.error("'" + Arg + "' is not an error bound in (0, 1]");
    return false;
  }
};

/// A margin on the command line: a speed-up in [0.5, 100], or an error.
struct MinGainParser : cl::parser<double> {
  using cl::parser<double>::parser;
  bool parse(cl::Option &O, StringRef Name, StringRef Arg, double &Value) {
    if (!parseMinGain(Arg, Value))
      return O.error("'" + Arg + "' is not a speed-up in [0.5, 100]");
    return false;
  }
};

struct CommandLine {
  cl::opt<bool> FastSpecular{
      "fast-specular", cl::init(false),
      cl::desc("Replace pow(x, s) for x in [0, 1] by the Fastpow approximation "
               "(max abs error 0.0197) in the optimization pipeline")};

  cl::opt<MissingFactPolicy> Policy{
      "fast-specular-policy", cl::init(MissingFactPolicy::Guard),
      cl::desc("What -fast-specular does where the IR does not prove the base "
               "in [0, 1] or a run-time exponent in [0, 256)"),
      cl::values(clEnumValN(MissingFactPolicy::Guard, "guard",
                            "fast path in range, the original call elsewhere "
                            "(default)"),
                 clEnumValN(MissingFactPolicy::Total, "total",
                            "branch-free for every input: IEEE special cases "
                            "exact, the approximation elsewhere"),
                 clEnumValN(MissingFactPolicy::Leave, "leave",
                            "leave such calls alone"))};

  cl::opt<RungId> Variant{
      "fast-specular-variant", cl::init(RungId::Fmul),
      cl::desc("The rung of the accuracy ladder for float pow calls (default: "
               "fmul, hw on NVPTX and AMDGPU, xfastpow on RISC-V with "
               "-fast-specular-isa=xfastpow; with an error budget the cheapest "
               "rung that meets it)"),
      cl::values(clEnumValN(RungId::Paper, "paper", rung(RungId::Paper).Summary),
                 clEnumValN(RungId::Fmul, "fmul", rung(RungId::Fmul).Summary),
                 clEnumValN(RungId::Poly3, "poly3", rung(RungId::Poly3).Summary),
                 clEnumValN(RungId::Poly4, "poly4", rung(RungId::Poly4).Summary),
                 clEnumValN(RungId::Poly5, "poly5", rung(RungId::Poly5).Summary),
                 clEnumValN(RungId::Poly6, "poly6", rung(RungId::Poly6).Summary),
                 clEnumValN(RungId::Hardware, "hw", rung(RungId::Hardware).Summary),
                 clEnumValN(RungId::Instruction, "xfastpow",
                            rung(RungId::Instruction).Summary))};

  cl::opt<double, false, BudgetParser> MaxAbsError{
      "fast-specular-max-abs-error", cl::init(0.0), cl::value_desc("E"),
      cl::desc("Error budget: the cheapest rung whose maximum absolute error "
               "is at most E, for every pow call (also those with an exponent "
               "below 1)")};

  cl::opt<double, false, BudgetParser> MaxRelError{
      "fast-specular-max-rel-error", cl::init(0.0), cl::value_desc("E"),
      cl::desc("Error budget: the cheapest rung whose relative error is at "
               "most E for every normal result")};

  cl::opt<std::string> SceneFile{
      "fast-specular-scene", cl::value_desc("FILE"),
      cl::desc("A scene file (docs/SCENES.md): its base range and exponents are "
               "taken as facts for the pow calls with a run-time exponent or "
               "one of the scene's, which leaves out the checks they settle")};

  cl::opt<bool> CostModel{
      "fast-specular-cost-model", cl::init(true),
      cl::desc("Leave a call where the replacement would cost more than the "
               "call on this target (default on)")};

  cl::opt<double, false, MinGainParser> MinGain{
      "fast-specular-min-gain", cl::init(DefaultMinGain), cl::value_desc("G"),
      cl::desc("Replace a call only where the cost model predicts the emitted code "
               "at least G times faster than the call on the target CPU (default "
               "1.25; in functions annotated FASTPOW_ENABLE the user decides: no "
               "cost model unless this is given)")};

  enum class Extension { None, XFastpow };
  cl::opt<Extension> ISA{
      "fast-specular-isa", cl::init(Extension::None),
      cl::desc("Instruction set extensions the target's cores have: xfastpow, "
               "the Fastpow unit as a RISC-V custom-0 instruction (docs/XFASTPOW.md), "
               "which then replaces pow calls on riscv32 and riscv64 targets"),
      cl::values(clEnumValN(Extension::XFastpow, "xfastpow", "the Fastpow instruction"),
                 clEnumValN(Extension::None, "none", "no extension (default)"))};

  cl::opt<bool> AllowDouble{
      "fast-specular-double", cl::init(false),
      cl::desc("Also compute double pow in single precision (without this, "
               "only double calls with the afn flag are)")};

  cl::opt<unsigned> InlineSites{
      "fast-specular-inline-sites", cl::init(DefaultMaxInlinedSites), cl::Hidden,
      cl::desc("Inline the shared sequences' vector variants into their loops "
               "where a module has at most N calls of them (0: always shared)")};

  cl::opt<bool> DeclaredVariants{
      "fast-specular-declared-variants", cl::init(true),
      cl::desc("Let the vectorizers call the vector variants of functions "
               "declared '#pragma omp declare simd' and of the runtime's entry "
               "points, and define those of the module's own declare-simd "
               "functions, which clang does not (default on; it changes no "
               "result)")};

  cl::opt<unsigned> MaxChain{
      "fast-specular-max-chain", cl::init(DefaultMaxChainMultiplies),
      cl::desc("Longest multiply chain used for an integer exponent")};
};

std::optional<CommandLine> &commandLine() {
  static std::optional<CommandLine> Options;
  return Options;
}

/// The LLVM release this process runs (LLVMGetVersion is C, stable across
/// releases), against the one the plugin was built for.
bool hostMatches() {
  unsigned Major, Minor, Patch;
  LLVMGetVersion(&Major, &Minor, &Patch);
  if (Major == LLVM_VERSION_MAJOR)
    return true;
  fprintf(stderr,
          "fastpow: this plugin was built for LLVM %d but is loaded into LLVM "
          "%u.%u.%u; "
          "build it with -DLLVM_DIR=/usr/lib/llvm-%u/lib/cmake/llvm\n",
          LLVM_VERSION_MAJOR, Major, Minor, Patch, Major);
  return false;
}

/// FASTPOW_OPTIONS holds the same words as -mllvm, for hosts that parse
/// their LLVM options before they load plugins (rustc's -C llvm-args, clang
/// before 22), where the plugin's options do not exist yet. Read as the
/// plugin loads, so that a host's own later parse (clang 22's -mllvm) has
/// the last word. A bad word stops the host as a bad -mllvm word does, with
/// the same line.
void readEnvironmentOptions() {
  const char *Words = std::getenv("FASTPOW_OPTIONS");
  if (!Words || !*Words)
    return;
  std::string Error;
  raw_string_ostream OS(Error);
  if (compat::parseOptionsFrom("FASTPOW_OPTIONS", "fastpow (FASTPOW_OPTIONS)", OS))
    return;
  errs() << OS.str();
  std::exit(1);
}

const bool HostMatches = [] {
  bool Matches = hostMatches();
  if (Matches) {
    commandLine().emplace();
    readEnvironmentOptions();
  }
  return Matches;
}();

} // namespace

/// The early run only takes what the IR already proves: a clamp in a helper
/// not yet inlined would otherwise get a guard it does not need. The late
/// run applies the policy and reports.
static FastpowOptions pipelineOptions(bool Late, bool LTOPreLink = false) {
  const CommandLine &CL = *commandLine();
  FastpowOptions Opts;
  Opts.Policy = Late ? CL.Policy.getValue() : MissingFactPolicy::Leave;
  if (CL.Variant.getNumOccurrences())
    Opts.Rung = CL.Variant.getValue();
  Opts.MaxAbsError = CL.MaxAbsError;
  if (!CL.SceneFile.empty()) {
    // A scene only removes checks: one that cannot be read is reported and
    // ignored, which keeps every check.
    static std::optional<Scene> Cached;
    static bool Read = false;
    if (!Read) {
      Read = true;
      Expected<Scene> Sc = readScene(CL.SceneFile);
      if (Sc)
        Cached = *Sc;
      else
        errs() << "fastpow: " << toString(Sc.takeError()) << "; ignoring it\n";
    }
    Opts.SceneFacts = Cached;
    Opts.ScenePath = CL.SceneFile;
  }
  Opts.MaxRelError = CL.MaxRelError;
  Opts.AllowDouble = CL.AllowDouble;
  Opts.UseCostModel = CL.CostModel;
  if (CL.MinGain.getNumOccurrences())
    Opts.MinGain = CL.MinGain.getValue();
  // After the vectorizer fastpow-finalize puts back the calls whose loops
  // stayed scalar (LoopChoice.h); the early run leaves them to the late one,
  // and before an LTO link (whose pipeline has the last word on vectorizing)
  // the sequence is emitted inline, as before.
  Opts.DeferLoopChoice = Late && !LTOPreLink;
  Opts.LeaveLoopChoices = !Late;
  Opts.MaxChainMultiplies = CL.MaxChain;
  Opts.OptInOnly = !CL.FastSpecular;
  Opts.ReportMissed = Late;
  Opts.XFastpow = CL.ISA == CommandLine::Extension::XFastpow;
  Opts.CheckTarget = Late;
  return Opts;
}

static bool parsePipelineElement(StringRef Name, FunctionPassManager &FPM) {
  if (Name == "fastpow-declared-variants") {
    FPM.addPass(FastpowDeclaredVariantsPass());
    return true;
  }
  if (!PassBuilder::checkParametrizedPassName(Name, "fastpow"))
    return false;
  auto Opts =
      PassBuilder::parsePassParameters(parseFastpowOptions, Name, "fastpow");
  if (!Opts) {
    errs() << "fastpow: " << toString(Opts.takeError()) << "\n";
    return false;
  }
  FPM.addPass(FastpowPass(*Opts));
  return true;
}

static void registerCallbacks(PassBuilder &PB) {
  PB.registerPipelineParsingCallback(
      [](StringRef Name, FunctionPassManager &FPM,
         ArrayRef<PassBuilder::PipelineElement>) {
        return parsePipelineElement(Name, FPM);
      });
  PB.registerPipelineParsingCallback(
      [](StringRef Name, ModulePassManager &MPM,
         ArrayRef<PassBuilder::PipelineElement>) {
        if (Name == "fastpow-widen-cold")
          MPM.addPass(FastpowWidenColdPass());
        else if (Name == "fastpow-hold-gpu-library")
          MPM.addPass(FastpowHoldGPULibraryPass());
        else if (Name == "fastpow-finalize")
          MPM.addPass(FastpowFinalizePass(0, commandLine()->InlineSites,
                                          commandLine()->DeclaredVariants));
        else
          return false;
        return true;
      });
  compat::registerEarlySimplification(
      PB, [](ModulePassManager &MPM, OptimizationLevel) {
        MPM.addPass(FastpowHoldGPULibraryPass());
        MPM.addPass(createModuleToFunctionPassAdaptor(
            FastpowPass(pipelineOptions(/*Late=*/false))));
      });
  compat::registerOptimizerEarly(
      PB, [](ModulePassManager &MPM, OptimizationLevel, bool LTOPreLink) {
        // The late run reports once per source call across the module.
        auto Remarks = std::make_shared<RemarkQueue>();
        MPM.addPass(createModuleToFunctionPassAdaptor(
            FastpowPass(pipelineOptions(/*Late=*/true, LTOPreLink), Remarks)));
        MPM.addPass(FastpowEmitRemarksPass(Remarks));
        MPM.addPass(FastpowWidenColdPass());
      });
  // Just before the loop vectorizer, after inlining has placed the calls.
  PB.registerVectorizerStartEPCallback([](FunctionPassManager &FPM, OptimizationLevel) {
    if (commandLine()->DeclaredVariants)
      FPM.addPass(FastpowDeclaredVariantsPass());
  });
  compat::registerOptimizerLast(PB, [](ModulePassManager &MPM, OptimizationLevel Level) {
    MPM.addPass(FastpowFinalizePass(Level.getSpeedupLevel(), commandLine()->InlineSites,
                                    commandLine()->DeclaredVariants));
  });
}

extern "C" LLVM_ATTRIBUTE_WEAK PassPluginLibraryInfo llvmGetPassPluginInfo() {
  // In another LLVM release, API version 0: the host refuses the plugin
  // with its own error after ours, and never calls into it.
  return {HostMatches ? LLVM_PLUGIN_API_VERSION : 0u, "fastpow",
          LLVM_VERSION_STRING, HostMatches ? registerCallbacks : nullptr};
}
