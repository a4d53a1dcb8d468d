//===- lib/Options.cpp - What the user asked fastpow to do -----------------===//

#include "Options.h"

#include "llvm/ADT/StringSwitch.h"
#include "llvm/Support/FormatVariadic.h"
#include "llvm/Support/MemoryBuffer.h"

#include <optional>

using namespace llvm;

namespace fastpow {

StringRef policyName(MissingFactPolicy P) {
  switch (P) {
  case MissingFactPolicy::Guard:
    return "guard";
  case MissingFactPolicy::Total:
    return "total";
  case MissingFactPolicy::Leave:
    return "leave";
  }
  return "guard";
}

std::string rungNames() {
  std::string Names;
  for (const Rung &R : Rungs)
    Names += (Names.empty() ? "" : "|") + std::string(R.Name);
  return Names;
}

bool parseBudget(StringRef Text, double &Budget) {
  double D;
  if (Text.getAsDouble(D) || !(D > 0 && D <= 1))
    return false;
  Budget = D;
  return true;
}

bool parseMinGain(StringRef Text, double &Gain) {
  double D;
  if (Text.getAsDouble(D) || !(D >= 0.5 && D <= 100))
    return false;
  Gain = D;
  return true;
}

Expected<Scene> readScene(StringRef Path) {
  auto Buffer = MemoryBuffer::getFile(Path, /*IsText=*/true);
  if (!Buffer)
    return createStringError(Buffer.getError(), "cannot read scene file '%s': %s",
                             Path.str().c_str(), Buffer.getError().message().c_str());
  std::string Error;
  std::optional<Scene> Sc = parseScene((*Buffer)->getBuffer().str(), Error);
  if (!Sc)
    return createStringError(inconvertibleErrorCode(), "scene file '%s', %s",
                             Path.str().c_str(), Error.c_str());
  return *Sc;
}

static Error invalid(StringRef Param, StringRef Why) {
  return make_error<StringError>(
      formatv("invalid fastpow pass parameter '{0}': {1} (expected "
              "policy=guard|total|leave, variant={2}, max-abs-error=E, "
              "max-rel-error=E, scene=FILE, double, no-double, max-chain=N, "
              "min-gain=G, opt-in-only, no-missed-remarks, no-cost-model, "
              "defer-loop-choice, isa=xfastpow|none)",
              Param, Why, rungNames())
          .str(),
      inconvertibleErrorCode());
}

Expected<FastpowOptions> parseFastpowOptions(StringRef Params) {
  FastpowOptions Opts;
  while (!Params.empty()) {
    StringRef Param;
    std::tie(Param, Params) = Params.split(';');
    if (Param.consume_front("policy=")) {
      auto Policy = StringSwitch<std::optional<MissingFactPolicy>>(Param)
                        .Case("guard", MissingFactPolicy::Guard)
                        .Case("total", MissingFactPolicy::Total)
                        .Case("leave", MissingFactPolicy::Leave)
                        .Default(std::nullopt);
      if (!Policy)
        return invalid(Param, "unknown policy");
      Opts.Policy = *Policy;
    } else if (Param.consume_front("variant=")) {
      const Rung *R = findRung(Param.str().c_str());
      if (!R)
        return invalid(Param, "unknown variant");
      Opts.Rung = R->Id;
    } else if (Param.consume_front("max-abs-error=")) {
      if (!parseBudget(Param, Opts.MaxAbsError))
        return invalid(Param, "not an error bound in (0, 1]");
    } else if (Param.consume_front("scene=")) {
      Expected<Scene> Sc = readScene(Param);
      if (!Sc)
        return invalid(Param, toString(Sc.takeError()));
      Opts.SceneFacts = *Sc;
      Opts.ScenePath = Param.str();
    } else if (Param.consume_front("max-rel-error=")) {
      if (!parseBudget(Param, Opts.MaxRelError))
        return invalid(Param, "not an error bound in (0, 1]");
    } else if (Param.consume_front("max-chain=")) {
      unsigned N;
      if (Param.getAsInteger(10, N) || N > 64)
        return invalid(Param, "not a number of multiplies in 0..64");
      Opts.MaxChainMultiplies = N;
    } else if (Param.consume_front("min-gain=")) {
      double Gain;
      if (!parseMinGain(Param, Gain))
        return invalid(Param, "not a speed-up in [0.5, 100]");
      Opts.MinGain = Gain;
    } else if (Param.consume_front("isa=")) {
      if (Param != "xfastpow" && Param != "none")
        return invalid(Param, "unknown instruction set extension (xfastpow or none)");
      Opts.XFastpow = Param == "xfastpow";
    } else if (Param == "defer-loop-choice") {
      Opts.DeferLoopChoice = true;
    } else if (Param == "double") {
      Opts.AllowDouble = true;
    } else if (Param == "no-double") {
      Opts.AllowDouble = false;
    } else if (Param == "opt-in-only") {
      Opts.OptInOnly = true;
    } else if (Param == "no-missed-remarks") {
      Opts.ReportMissed = false;
    } else if (Param == "no-cost-model") {
      Opts.UseCostModel = false;
    } else {
      return invalid(Param, "unknown parameter");
    }
  }
  return Opts;
}

} // namespace fastpow
