// A C++ ray tracer's shading, one hit at a time: the specular term as C++
// writes it, std::pow of std::max(0.f, dot) with the hit's material
// exponent. Compiled under each flag set like rows.c; KERNEL(n) names it.
#include <algorithm>
#include <cmath>

namespace {
struct Vec3 {
  float X, Y, Z;
};
float dot(const Vec3 &A, const Vec3 &B) { return A.X * B.X + A.Y * B.Y + A.Z * B.Z; }
} // namespace

struct Material {
  float Kd, Ks, Shininess;
};
struct Hit {
  Vec3 Normal, Light, Half;
  const Material *M;
};

__attribute__((noinline)) static float shadeHit(const Hit &H) {
  float Diffuse = H.M->Kd * std::max(0.f, dot(H.Normal, H.Light));
  return Diffuse + H.M->Ks * std::pow(std::max(0.f, dot(H.Normal, H.Half)), H.M->Shininess);
}

extern "C" void KERNEL(cxx_hits)(float *__restrict Out, const Hit *__restrict Hits, int N) {
  for (int I = 0; I < N; ++I)
    Out[I] = shadeHit(Hits[I]);
}

// A recursive ray tracer's per-hit shading, as public CPU ray tracers write
// it: each hit shades with std::pow(std::max(0.f, dot(n, h)), its material's
// exponent) and recurses through the ray cast for the reflection, so the
// pow sits in a hot recursive function, not in a vectorizable loop.
namespace {
Vec3 operator+(Vec3 A, Vec3 B) { return {A.X + B.X, A.Y + B.Y, A.Z + B.Z}; }
Vec3 operator-(Vec3 A, Vec3 B) { return {A.X - B.X, A.Y - B.Y, A.Z - B.Z}; }
Vec3 operator*(Vec3 A, float K) { return {A.X * K, A.Y * K, A.Z * K}; }
Vec3 normalize(Vec3 A) { return A * (1.f / std::sqrt(dot(A, A))); }

struct Sphere {
  Vec3 Centre;
  float Radius;
  float Reflect;
  Material M;
};
const Sphere Spheres[] = {{{0.f, 0.f, -3.f}, 1.f, 0.3f, {0.6f, 0.5f, 10.f}},
                          {{1.6f, 0.4f, -3.5f}, 0.7f, 0.5f, {0.5f, 0.8f, 60.f}},
                          {{-1.5f, -0.2f, -2.8f}, 0.6f, 0.2f, {0.7f, 0.3f, 23.7f}},
                          {{0.f, -101.f, -3.f}, 100.f, 0.1f, {0.8f, 0.1f, 4.5f}}};
const Vec3 LightDir = {-0.408f, 0.816f, 0.408f};

bool intersect(Vec3 O, Vec3 D, float &T, const Sphere *&Hit) {
  T = 1e30f;
  Hit = nullptr;
  for (const Sphere &S : Spheres) {
    Vec3 OC = O - S.Centre;
    float B = dot(OC, D), C = dot(OC, OC) - S.Radius * S.Radius, Disc = B * B - C;
    if (Disc < 0.f)
      continue;
    float Root = -B - std::sqrt(Disc);
    if (Root > 1e-3f && Root < T)
      T = Root, Hit = &S;
  }
  return Hit != nullptr;
}

float trace(Vec3 O, Vec3 D, int Depth) {
  float T;
  const Sphere *S;
  if (Depth > 4 || !intersect(O, D, T, S))
    return 0.1f;
  Vec3 P = O + D * T;
  Vec3 Normal = normalize(P - S->Centre);
  Vec3 Half = normalize(LightDir - D);
  float Diffuse = S->M.Kd * std::max(0.f, dot(Normal, LightDir));
  float Specular = S->M.Ks * std::pow(std::max(0.f, dot(Normal, Half)), S->M.Shininess);
  Vec3 R = D - Normal * (2.f * dot(D, Normal));
  return Diffuse + Specular + S->Reflect * trace(P, R, Depth + 1);
}
} // namespace

// One camera ray per output, from (0, 0, 0) through the given directions.
extern "C" void KERNEL(cxx_trace)(float *__restrict Out, const Vec3 *__restrict Dirs, int N) {
  for (int I = 0; I < N; ++I)
    Out[I] = trace({0.f, 0.f, 0.f}, Dirs[I], 0);
}
