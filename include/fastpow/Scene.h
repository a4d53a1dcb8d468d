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
// The renderer (tools/render) reads the same file, with the picture's
// entries, which the pass and the report ignore:
//
//   image 160 160                          # width and height in pixels
//   camera 1                               # orthographic, down -z: the
//                                          # half-height of the view
//   ambient 0.1 0.1 0.1                    # ambient light, per channel
//   light 1 1 2  1 1 1                     # direction to the light, colour
//   sphere 0 0 0 0.8 plastic               # centre, radius, material
//   material plastic 10 ka=0.2,0.1,0.1 kd=0.6,0.2,0.2 ks=0.8,0.8,0.8
//
//===----------------------------------------------------------------------===//

#ifndef FASTPOW_SCENE_H
#define FASTPOW_SCENE_H

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace fastpow {

struct SceneMaterial {
  std::string Name;
  double Lo, Hi; // Equal for a constant exponent.
  // Phong's coefficients per channel (the renderer's; Eq. 1 of the paper).
  float Ka[3] = {0.1f, 0.1f, 0.1f}, Kd[3] = {0.6f, 0.6f, 0.6f}, Ks[3] = {1, 1, 1};
};

struct SceneLight {
  float Dir[3], Color[3];
};

struct SceneSphere {
  float Centre[3], Radius;
  unsigned Material;
};

struct Scene {
  std::vector<SceneMaterial> Materials;
  double BaseLo = 0, BaseHi = 1;
  // The picture (tools/render): an orthographic view down -z.
  unsigned Width = 160, Height = 160;
  float ViewHalfHeight = 1;
  float Ambient[3] = {1, 1, 1};
  std::vector<SceneLight> Lights;
  std::vector<SceneSphere> Spheres;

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
      std::vector<std::string> Rest;
      for (std::string W; Words >> W;)
        Rest.push_back(W);
      size_t Next = 0;
      M.Hi = M.Lo;
      if (!Rest.empty() && Rest[0].find('=') == std::string::npos) {
        std::istringstream Hi(Rest[0]);
        if (!(Hi >> M.Hi) || (Hi >> Extra))
          return Fail("expected 'material NAME S' or 'material NAME LO HI'");
        Next = 1;
      }
      for (; Next < Rest.size(); ++Next) {
        const std::string &W = Rest[Next];
        size_t Eq = W.find('=');
        float *Target = nullptr;
        std::string Key = W.substr(0, Eq);
        if (Key == "ka")
          Target = M.Ka;
        else if (Key == "kd")
          Target = M.Kd;
        else if (Key == "ks")
          Target = M.Ks;
        if (Eq == std::string::npos || !Target)
          return Fail("unknown material attribute '" + W + "' (expected ka=, kd=, ks=)");
        std::string Values = W.substr(Eq + 1);
        for (char &C : Values)
          C = C == ',' ? ' ' : C;
        std::istringstream V(Values);
        if (!(V >> Target[0] >> Target[1] >> Target[2]) || (V >> Extra))
          return Fail("'" + Key + "=' takes three numbers, R,G,B");
      }
      if (!(M.Lo >= 0 && M.Lo <= M.Hi && std::isfinite(M.Hi)))
        return Fail("an exponent range must be finite with 0 <= LO <= HI");
      Sc.Materials.push_back(M);
    } else if (Kind == "image") {
      if (!(Words >> Sc.Width >> Sc.Height) || (Words >> Extra) || !Sc.Width ||
          !Sc.Height || Sc.Width > 8192 || Sc.Height > 8192)
        return Fail("expected 'image WIDTH HEIGHT' (1 to 8192)");
    } else if (Kind == "camera") {
      if (!(Words >> Sc.ViewHalfHeight) || (Words >> Extra) || !(Sc.ViewHalfHeight > 0))
        return Fail("expected 'camera HALF-HEIGHT' (an orthographic view down -z)");
    } else if (Kind == "ambient") {
      if (!(Words >> Sc.Ambient[0] >> Sc.Ambient[1] >> Sc.Ambient[2]) || (Words >> Extra))
        return Fail("expected 'ambient R G B'");
    } else if (Kind == "light") {
      SceneLight L;
      if (!(Words >> L.Dir[0] >> L.Dir[1] >> L.Dir[2] >> L.Color[0] >> L.Color[1] >>
            L.Color[2]) ||
          (Words >> Extra))
        return Fail("expected 'light X Y Z R G B' (the direction to the light)");
      Sc.Lights.push_back(L);
    } else if (Kind == "sphere") {
      SceneSphere Sp;
      std::string Name;
      if (!(Words >> Sp.Centre[0] >> Sp.Centre[1] >> Sp.Centre[2] >> Sp.Radius >> Name) ||
          (Words >> Extra) || !(Sp.Radius > 0))
        return Fail("expected 'sphere X Y Z RADIUS MATERIAL'");
      auto It = std::find_if(Sc.Materials.begin(), Sc.Materials.end(),
                             [&](const SceneMaterial &M) { return M.Name == Name; });
      if (It == Sc.Materials.end())
        return Fail("no material '" + Name + "' above this line");
      Sp.Material = unsigned(It - Sc.Materials.begin());
      Sc.Spheres.push_back(Sp);
    } else {
      return Fail("unknown entry '" + Kind +
                  "' (expected base, material, image, camera, ambient, light or sphere)");
    }
  }
  if (Sc.Materials.empty()) {
    Error = "no material: a scene needs at least one";
    return std::nullopt;
  }
  return Sc;
}

/// Reads and parses a scene file; on error, nullopt and \p Error says why.
inline std::optional<Scene> readSceneFile(const std::string &Path, std::string &Error) {
  std::ifstream In(Path);
  if (!In) {
    Error = "cannot read it";
    return std::nullopt;
  }
  std::stringstream Text;
  Text << In.rdbuf();
  return parseScene(Text.str(), Error);
}

} // namespace fastpow

#endif // FASTPOW_SCENE_H
