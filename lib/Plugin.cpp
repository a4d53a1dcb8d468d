//===- lib/Plugin.cpp - Registering fastpow with the pass builder ----------===//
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

#include "ColdCalls.h"
#include "Compat.h"
#include "Finalize.h"
#include "FastpowPass.h"
#include "Options.h"

#include "llvm/Support/CommandLine.h"
#include "llvm/Support/raw_ostream.h"

using namespace llvm;
using namespace fastpow;

static cl::opt<bool> FastSpecular(
    "fast-specular", cl::init(false),
    cl::desc("Replace pow(x, s) for x in [0, 1] by the Fastpow approximation "
             "(max abs error 0.0197) in the optimization pipeline"));

static cl::opt<MissingFactPolicy> Policy(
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
                          "leave such calls alone")));

static cl::opt<CoreChoice> Core(
    "fast-specular-variant", cl::init(CoreChoice::Fmul),
    cl::desc("How s * log2(x) is multiplied in float pow calls"),
    cl::values(clEnumValN(CoreChoice::Fmul, "fmul",
                          "the log in float times s: every s >= 0, no "
                          "64-bit multiply (default)"),
               clEnumValN(CoreChoice::Paper, "paper",
                          "the paper's 8.16 integer datapath, bit for bit "
                          "(the wide core for s >= 256)")));

static cl::opt<bool> CostModel(
    "fast-specular-cost-model", cl::init(true),
    cl::desc("Leave a call where the replacement would cost more than the "
             "call on this target (default on)"));

static cl::opt<bool> AllowDouble(
    "fast-specular-double", cl::init(false),
    cl::desc("Also compute double pow in single precision (without this, "
             "only double calls with the afn flag are)"));

static cl::opt<unsigned> MaxChain(
    "fast-specular-max-chain", cl::init(DefaultMaxChainMultiplies),
    cl::desc("Longest multiply chain used for an integer exponent"));

/// The early run only takes what the IR already proves: a clamp in a helper
/// not yet inlined would otherwise get a guard it does not need. The late
/// run applies the policy and reports.
static FastpowOptions pipelineOptions(bool Late) {
  FastpowOptions Opts;
  Opts.Policy = Late ? Policy.getValue() : MissingFactPolicy::Leave;
  Opts.Core = Core;
  Opts.AllowDouble = AllowDouble;
  Opts.UseCostModel = CostModel;
  Opts.MaxChainMultiplies = MaxChain;
  Opts.OptInOnly = !FastSpecular;
  Opts.ReportMissed = Late;
  return Opts;
}

static bool parsePipelineElement(StringRef Name, FunctionPassManager &FPM) {
  if (!PassBuilder::checkParametrizedPassName(Name, "fastpow"))
    return false;
  auto Opts = PassBuilder::parsePassParameters(parseFastpowOptions, Name, "fastpow");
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
        else if (Name == "fastpow-finalize")
          MPM.addPass(FastpowFinalizePass());
        else
          return false;
        return true;
      });
  compat::registerEarlySimplification(
      PB, [](ModulePassManager &MPM, OptimizationLevel) {
        MPM.addPass(createModuleToFunctionPassAdaptor(
            FastpowPass(pipelineOptions(/*Late=*/false))));
      });
  compat::registerOptimizerEarly(PB, [](ModulePassManager &MPM, OptimizationLevel) {
    MPM.addPass(createModuleToFunctionPassAdaptor(
        FastpowPass(pipelineOptions(/*Late=*/true))));
    MPM.addPass(FastpowWidenColdPass());
  });
  compat::registerOptimizerLast(PB, [](ModulePassManager &MPM, OptimizationLevel) {
    MPM.addPass(FastpowFinalizePass());
  });
}

extern "C" LLVM_ATTRIBUTE_WEAK PassPluginLibraryInfo llvmGetPassPluginInfo() {
  return {LLVM_PLUGIN_API_VERSION, "fastpow", LLVM_VERSION_STRING,
          registerCallbacks};
}
