//===- lib/Plugin.cpp - Registering fastpow with the pass builder ----------===//
//
// opt:   -load-pass-plugin=libFastpow.so -passes=fastpow
// clang: -fpass-plugin=libFastpow.so -mllvm -fast-specular
//
// In clang's pipeline the pass runs twice, both times only under
// -fast-specular:
//  - at the early-simplification point: after SROA and EarlyCSE have joined
//    a clamp to the pow it feeds, before the first InstCombine rewrites
//    pow(x, c) (into sqrt, powi, multiplies) or reshapes the clamps;
//  - at the start of the vectorizer pipeline: after inlining has exposed
//    clamps written in helper functions, before the loop vectorizer, which
//    then sees only integer code. Only this run reports missed calls.
//
//===----------------------------------------------------------------------===//

#include "Compat.h"
#include "FastpowPass.h"

#include "llvm/Config/llvm-config.h"
#include "llvm/Support/CommandLine.h"

using namespace llvm;

static cl::opt<bool> FastSpecular(
    "fast-specular", cl::init(false),
    cl::desc("Replace pow(x, s) with x proven in [0, 1] by the Fastpow "
             "approximation (max abs error 0.0197) in the optimization "
             "pipeline"));

static void registerCallbacks(PassBuilder &PB) {
  PB.registerPipelineParsingCallback(
      [](StringRef Name, FunctionPassManager &FPM,
         ArrayRef<PassBuilder::PipelineElement>) {
        if (Name != "fastpow")
          return false;
        FPM.addPass(fastpow::FastpowPass());
        return true;
      });

  fastpow::compat::registerEarlySimplification(
      PB, [](ModulePassManager &MPM, OptimizationLevel) {
        if (!FastSpecular)
          return;
        fastpow::FastpowOptions Early;
        Early.ReportMissed = false;
        MPM.addPass(createModuleToFunctionPassAdaptor(
            fastpow::FastpowPass(Early)));
      });
  PB.registerVectorizerStartEPCallback(
      [](FunctionPassManager &FPM, OptimizationLevel) {
        if (FastSpecular)
          FPM.addPass(fastpow::FastpowPass());
      });
}

extern "C" LLVM_ATTRIBUTE_WEAK PassPluginLibraryInfo llvmGetPassPluginInfo() {
  return {LLVM_PLUGIN_API_VERSION, "fastpow", LLVM_VERSION_STRING,
          registerCallbacks};
}
