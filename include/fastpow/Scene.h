//===- fastpow/Scene.h - What a scene's specular terms need ------*- C++ -*-===//
//
// A scene file names the materials of a scene (their exponents, constant or
// as a range) and the range of the base, cos(alpha). The report restricts
// its metrics to it; the pass, given one, takes it as a promise about the
// scene's pow calls and leaves out the checks and pieces it settles. Format
// (docs/SCENES.md):
//
//   # a comment
//   base 0 1                 # the base's range (default 0 1)
//   material plastic 10      # a constant exponent
//   material metal 60 300    # a range of run-time exponents
//
//===----------------------------------------------------------------------===//

#ifndef FASTPOW_SCENE_H
#define FASTPOW_SCENE_H

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace fastpow {

struct SceneMaterial {
  std::string Name;
  double Lo, Hi; // Equal for a constant exponent.
};

struct Scene {
  std::vector<SceneMaterial> Materials;
  double BaseLo = 0, BaseHi = 1;

  double minExponent() const {
    double M = std::numeric_limits<double>::infinity();
    for (const SceneMaterial &Mat : Materials)
      M = std::min(M, Mat.Lo);
    return M;
  }
  double maxExponent() const {
    double M = -std::numeric_limits<double>::infinity();
    for (const SceneMaterial &Mat : Materials)
      M = std::max(M, Mat.Hi);
    return M;
  }
  /// Whether \p S is one of the scene's exponents (a constant or in a range).
  bool hasExponent(double S) const {
    for (const SceneMaterial &Mat : Materials)
      if (S >= Mat.Lo && S <= Mat.Hi)
        return true;
    return false;
  }
};

/// Parses a scene file's text; on error, nullopt and \p Error names the line.
inline std::optional<Scene> parseScene(const std::string &Text, std::string &Error) {
  Scene Sc;
  std::istringstream In(Text);
  std::string Line;
  for (unsigned LineNo = 1; std::getline(In, Line); ++LineNo) {
    Line = Line.substr(0, Line.find('#'));
    std::istringstream Words(Line);
    std::string Kind;
    if (!(Words >> Kind))
      continue;
    auto Fail = [&](const std::string &Why) {
      Error = "line " + std::to_string(LineNo) + ": " + Why;
      return std::nullopt;
    };
    std::string Extra;
    if (Kind == "base") {
      if (!(Words >> Sc.BaseLo >> Sc.BaseHi) || (Words >> Extra))
        return Fail("expected 'base LO HI'");
      if (!(Sc.BaseLo <= Sc.BaseHi) || !std::isfinite(Sc.BaseLo) || !std::isfinite(Sc.BaseHi))
        return Fail("the base range must be finite with LO <= HI");
    } else if (Kind == "material") {
      SceneMaterial M;
      if (!(Words >> M.Name >> M.Lo))
        return Fail("expected 'material NAME S' or 'material NAME LO HI'");
      if (!(Words >> M.Hi))
        M.Hi = M.Lo;
      if (Words >> Extra)
        return Fail("expected 'material NAME S' or 'material NAME LO HI'");
      if (!(M.Lo >= 0 && M.Lo <= M.Hi && std::isfinite(M.Hi)))
        return Fail("an exponent range must be finite with 0 <= LO <= HI");
      Sc.Materials.push_back(M);
    } else {
      return Fail("unknown entry '" + Kind + "' (expected base or material)");
    }
  }
  if (Sc.Materials.empty()) {
    Error = "no material: a scene needs at least one";
    return std::nullopt;
  }
  return Sc;
}

} // namespace fastpow

#endif // FASTPOW_SCENE_H
