// std::pow as C++ shading code writes it: clamped from below only.
#include <algorithm>
#include <cmath>

extern "C" float KERNEL(std_pow)(float d) {
  return std::pow(std::max(0.f, d), 47.3f);
}

struct material {
  float kd, shininess;
};

// A per-material exponent, clamped from below only: two guards.
extern "C" float KERNEL(std_material)(const material *m, float d) {
  return std::pow(std::max(0.f, d), m->shininess);
}
