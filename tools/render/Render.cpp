//===- tools/render/Render.cpp - The paper's experiment, as a renderer -----===//
//
// Renders each scene file twice, with shade.c compiled plainly (pow) and with
// the plugin and -fast-specular (the fast build specialized to the scene by
// -fast-specular-scene where one is bundled, the cost model off), and reports
// what the paper's Section V does: per-channel PSNR and maximum error over the
// Phong-shaded pixels, the count of those pixels, the frame time both ways,
// and the PNGs of image (a) with pow, image (b) with Fastpow and their
// difference. Then the same scene as real renderers shade many pixels
// (deferred.c: a G-buffer, then a lighting pass that vectorizes), built
// plainly and with -fast-specular at the defaults, at -O2 and -O2
// -march=native: the lighting pass's time both ways and the images' PSNR.
//
//===----------------------------------------------------------------------===//

#include "scene_abi.h"

#include "fastpow/Scene.h"

#include "llvm/Support/CommandLine.h"

#include <png.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using namespace fastpow;

using RenderFn = int (*)(const fp_scene *, unsigned char *);
using LightFn = void (*)(const fp_scene *, const fp_gbuffer *, unsigned char *);

extern "C" {
int libm_render(const fp_scene *, unsigned char *);
int fast_render(const fp_scene *, unsigned char *);
void libm_O2_gbuffer(const fp_scene *, fp_gbuffer *);
#define FASTPOW_DEFERRED(id, flags) void libm_##id##_light(const fp_scene *, const fp_gbuffer *, unsigned char *); \
  void fast_##id##_light(const fp_scene *, const fp_gbuffer *, unsigned char *);
#include "deferred.inc"
#undef FASTPOW_DEFERRED
#define FASTPOW_SCENE(id, file) int fast_##id##_render(const fp_scene *, unsigned char *);
#include "scenes.inc"
#undef FASTPOW_SCENE
}

namespace {

llvm::cl::OptionCategory Category("fastpow-render options");
llvm::cl::list<std::string> SceneFiles(llvm::cl::Positional, llvm::cl::OneOrMore,
                                       llvm::cl::desc("<scene files>"), llvm::cl::cat(Category));
llvm::cl::opt<std::string> OutDir("out", llvm::cl::desc("Directory for the PNGs"),
                                  llvm::cl::value_desc("DIR"), llvm::cl::init("render"),
                                  llvm::cl::cat(Category));
llvm::cl::opt<unsigned> Frames("frames", llvm::cl::desc("Frames timed each way"),
                               llvm::cl::init(15), llvm::cl::cat(Category));

/// The fast build specialized to a bundled scene (by the file's name), or
/// the general one.
struct FastBuild {
  RenderFn Render;
  std::string Id, Remarks;
};

FastBuild fastBuildFor(const std::string &Path) {
  std::string Base = Path.substr(Path.find_last_of('/') + 1);
#define FASTPOW_SCENE(id, file)                                                \
  if (Base == file)                                                            \
    return {fast_##id##_render, #id, std::string(FASTPOW_REMARKS_DIR) + "/remarks_" #id ".txt"};
#include "scenes.inc"
#undef FASTPOW_SCENE
  return {fast_render, "", ""};
}

bool writePNG(const std::string &Path, const std::vector<unsigned char> &RGB, int W, int H) {
  png_image Image{};
  Image.version = PNG_IMAGE_VERSION;
  Image.width = W;
  Image.height = H;
  Image.format = PNG_FORMAT_RGB;
  return png_image_write_to_file(&Image, Path.c_str(), 0, RGB.data(), 0, nullptr) != 0;
}

struct Compared {
  int MaxErr[3] = {0, 0, 0};
  double PSNR[3], PSNRWhole[3];
};

double psnr(double SumSq, size_t N) {
  if (SumSq == 0)
    return INFINITY;
  return 10 * std::log10(255.0 * 255.0 / (SumSq / double(N)));
}

/// Per channel, over the shaded pixels (the paper's 12261) and over the
/// whole image; a pixel is shaded where either image is not background.
Compared compare(const std::vector<unsigned char> &A, const std::vector<unsigned char> &B,
                 size_t &Shaded) {
  Compared C;
  double Sum[3] = {0, 0, 0};
  Shaded = 0;
  size_t Pixels = A.size() / 3;
  for (size_t P = 0; P < Pixels; ++P) {
    bool IsShaded = A[3 * P] | A[3 * P + 1] | A[3 * P + 2] | B[3 * P] | B[3 * P + 1] | B[3 * P + 2];
    Shaded += IsShaded;
    for (int K = 0; K < 3; ++K) {
      int D = std::abs(int(A[3 * P + K]) - int(B[3 * P + K]));
      C.MaxErr[K] = std::max(C.MaxErr[K], D);
      Sum[K] += double(D) * D;
    }
  }
  for (int K = 0; K < 3; ++K) {
    C.PSNR[K] = psnr(Sum[K], Shaded);
    C.PSNRWhole[K] = psnr(Sum[K], Pixels);
  }
  return C;
}

template <class Fn> double timed(Fn &&F) {
  using Clock = std::chrono::steady_clock;
  auto Start = Clock::now();
  F();
  return std::chrono::duration<double, std::milli>(Clock::now() - Start).count();
}

double median(std::vector<double> V) {
  std::sort(V.begin(), V.end());
  return V[V.size() / 2];
}

std::string fmt(const char *F, double V) {
  char Buf[32];
  std::snprintf(Buf, sizeof Buf, F, V);
  return Buf;
}

/// A table cell of three channels: "R, G, B" levels, or "R, G, B dB".
std::string levels(const int E[3]) {
  return std::to_string(E[0]) + ", " + std::to_string(E[1]) + ", " + std::to_string(E[2]);
}
std::string decibels(const double P[3]) {
  return fmt("%.2f", P[0]) + ", " + fmt("%.2f", P[1]) + ", " + fmt("%.2f", P[2]) + " dB";
}

/// The deferred builds: the lighting pass compiled plainly and with
/// -fast-specular at the defaults, under one set of flags.
struct DeferredBuild {
  const char *Flags;
  LightFn Libm, Fast;
};
const DeferredBuild DeferredBuilds[] = {
#define FASTPOW_DEFERRED(id, flags) {flags, libm_##id##_light, fast_##id##_light},
#include "deferred.inc"
#undef FASTPOW_DEFERRED
};

/// The scene's deferred rows: its G-buffer once, then each build's lighting
/// pass both ways (timed alternating), compared with each other and with
/// the per-pixel render's pow image \p PerPixel.
void deferredRows(const fp_scene &S, const std::string &Name,
                  const std::vector<unsigned char> &PerPixel, std::ostream &Table) {
  size_t Pixels = size_t(S.width) * S.height;
  std::vector<float> Planes(13 * Pixels);
  auto Plane = [&](int I) { return Planes.data() + I * Pixels; };
  fp_gbuffer G{int(Pixels), Plane(0), Plane(1), Plane(2),
               {Plane(3), Plane(4), Plane(5)}, {Plane(6), Plane(7), Plane(8)},
               {Plane(9), Plane(10), Plane(11)}, Plane(12)};
  libm_O2_gbuffer(&S, &G);
  std::vector<unsigned char> A(3 * Pixels), B(3 * Pixels);
  for (const DeferredBuild &D : DeferredBuilds) {
    D.Libm(&S, &G, A.data());
    D.Fast(&S, &G, B.data());
    std::vector<double> TA, TB;
    for (unsigned I = 0; I < Frames; ++I) {
      TA.push_back(timed([&] { D.Libm(&S, &G, A.data()); }));
      TB.push_back(timed([&] { D.Fast(&S, &G, B.data()); }));
    }
    size_t Shaded;
    Compared C = compare(A, B, Shaded);
    size_t Differ = 0;
    for (size_t I = 0; I < A.size(); ++I)
      Differ += A[I] != PerPixel[I];
    double MA = median(TA), MB = median(TB);
    Table << "| " << Name << " | " << D.Flags << " | " << fmt("%.3f", MA) << " / " << fmt("%.3f", MB)
          << " ms | " << fmt("%.2fx", MA / MB) << " | " << levels(C.MaxErr) << " | "
          << decibels(C.PSNR) << " | "
          << (Differ ? std::to_string(Differ) + " bytes differ" : std::string("equal")) << " |\n";
  }
}

/// The paper's Section V figures for its two images.
struct PaperFigures {
  double S;
  int MaxErr[3];
  double PSNR[3];
};
const PaperFigures Paper[] = {{10, {3, 3, 3}, {53.96, 61.27, 59.35}},
                              {60, {2, 1, 1}, {68.05, 89.01, 75.59}}};

} // namespace

int main(int argc, char **argv) {
  llvm::cl::HideUnrelatedOptions(Category);
  llvm::cl::ParseCommandLineOptions(
      argc, argv,
      "fastpow-render: the paper's experiment. Renders each scene with pow and "
      "with Fastpow (the same shading code compiled twice) and reports PSNR, "
      "maximum error, shaded pixels and frame time; writes DIR/<scene>-pow.png, "
      "-fastpow.png and -diff.png (the difference times 32).\n");
  if (std::system(("mkdir -p '" + OutDir + "'").c_str()) != 0)
    return 1;
  std::ostringstream Table, Deferred;
  Table << "| scene | shaded pixels | max error R, G, B | PSNR R, G, B (shaded pixels) | PSNR "
           "(whole image) | paper: max error, PSNR | frame pow / Fastpow (forced: cost model "
           "off, -O2) |\n"
        << "|---|---|---|---|---|---|---|\n";
  Deferred << "| scene | flags | lighting pass pow / Fastpow | speed-up | max error R, G, B | "
              "PSNR R, G, B (shaded pixels) | pow image against the per-pixel one |\n"
           << "|---|---|---|---|---|---|---|\n";
  for (const std::string &Path : SceneFiles) {
    std::string Error;
    std::optional<Scene> Sc = readSceneFile(Path, Error);
    if (!Sc) {
      std::fprintf(stderr, "fastpow-render: %s: %s\n", Path.c_str(), Error.c_str());
      return 1;
    }
    std::vector<fp_material> Mats;
    for (const SceneMaterial &M : Sc->Materials) {
      fp_material F{};
      for (int K = 0; K < 3; ++K)
        F.ka[K] = M.Ka[K], F.kd[K] = M.Kd[K], F.ks[K] = M.Ks[K];
      F.shininess = float(M.Lo);
      Mats.push_back(F);
    }
    std::vector<fp_light> Lights;
    for (const SceneLight &L : Sc->Lights) {
      fp_light F{};
      float Len = std::sqrt(L.Dir[0] * L.Dir[0] + L.Dir[1] * L.Dir[1] + L.Dir[2] * L.Dir[2]);
      for (int K = 0; K < 3; ++K)
        F.dir[K] = L.Dir[K] / Len, F.color[K] = L.Color[K];
      Lights.push_back(F);
    }
    std::vector<fp_sphere> Spheres;
    for (const SceneSphere &S : Sc->Spheres)
      Spheres.push_back({{S.Centre[0], S.Centre[1], S.Centre[2]}, S.Radius, int(S.Material)});
    fp_scene S{int(Sc->Width), int(Sc->Height), Sc->ViewHalfHeight,
               {Sc->Ambient[0], Sc->Ambient[1], Sc->Ambient[2]},
               int(Lights.size()), int(Spheres.size()), Lights.data(), Spheres.data(),
               Mats.data()};

    FastBuild Fast = fastBuildFor(Path);
    size_t Bytes = size_t(S.width) * S.height * 3;
    std::vector<unsigned char> A(Bytes), B(Bytes), Scratch(Bytes);
    int ShadedA = libm_render(&S, A.data());
    int ShadedB = Fast.Render(&S, B.data());
    // Frame times, alternating so that the machine's load falls on both.
    std::vector<double> TA, TB;
    for (unsigned I = 0; I < Frames; ++I) {
      TA.push_back(timed([&] { libm_render(&S, Scratch.data()); }));
      TB.push_back(timed([&] { Fast.Render(&S, Scratch.data()); }));
    }
    size_t Shaded;
    Compared C = compare(A, B, Shaded);
    std::vector<unsigned char> Diff(Bytes);
    for (size_t I = 0; I < Bytes; ++I)
      Diff[I] = (unsigned char)std::min(255, 32 * std::abs(int(A[I]) - int(B[I])));

    std::string Name = Path.substr(Path.find_last_of('/') + 1);
    Name = Name.substr(0, Name.rfind('.'));
    bool Wrote = writePNG(OutDir + "/" + Name + "-pow.png", A, S.width, S.height) &&
                 writePNG(OutDir + "/" + Name + "-fastpow.png", B, S.width, S.height) &&
                 writePNG(OutDir + "/" + Name + "-diff.png", Diff, S.width, S.height);
    if (!Wrote) {
      std::fprintf(stderr, "fastpow-render: cannot write the PNGs into %s\n", OutDir.c_str());
      return 1;
    }
    std::string PaperCol = "";
    if (Sc->Materials.size() == 1)
      for (const PaperFigures &P : Paper)
        if (P.S == Sc->Materials[0].Lo)
          PaperCol = levels(P.MaxErr) + "; " + decibels(P.PSNR);
    double MA = median(TA), MB = median(TB);
    Table << "| " << Name << " | " << Shaded << " (" << ShadedA << " / " << ShadedB << ") | "
          << levels(C.MaxErr) << " | " << decibels(C.PSNR) << " | " << decibels(C.PSNRWhole) << " | "
          << (PaperCol.empty() ? "-" : PaperCol) << " | " << fmt("%.3f", MA) << " / "
          << fmt("%.3f", MB) << " ms (" << fmt("%.2fx", MA / MB) << ") |\n";
    deferredRows(S, Name, A, Deferred);
    // What the fast build emitted for this scene, call site by call site.
    if (!Fast.Remarks.empty()) {
      std::ifstream R(Fast.Remarks);
      std::printf("%s: the fast build, specialized by -fast-specular-scene:\n", Name.c_str());
      for (std::string Line; std::getline(R, Line);)
        if (size_t At = Line.find(" remark:"); At != std::string::npos) {
          size_t Slash = Line.rfind('/', At); // From the file's own name on.
          std::printf("  %s\n", Line.substr(Slash == std::string::npos ? 0 : Slash + 1).c_str());
        }
    }
  }
  std::printf("\n%s\nPSNR = 10 log10(255^2 / MSE) per channel, MSE over the pixels either "
              "image shades (and, for the whole image, over every pixel); frame times are "
              "medians of %u frames each way, alternating. PNGs in %s/.\n",
              Table.str().c_str(), unsigned(Frames), OutDir.c_str());
  std::printf("\nDeferred (deferred.c): the G-buffer once, then the lighting pass over it, "
              "one light at a time over every pixel, built plainly and with -fast-specular at "
              "the defaults (the cost model decides; where the loop does not vectorize it "
              "leaves powf):\n\n%s\nLighting-pass times are medians of %u passes each way, "
              "alternating.\n",
              Deferred.str().c_str(), unsigned(Frames));
  return 0;
}
