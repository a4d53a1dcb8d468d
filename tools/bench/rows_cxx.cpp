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
