// Shading code of an older C++ project: std::pow on a clamped cosine, a row
// at a time (so the loop vectorizes and the cost model takes it).
#include <algorithm>
#include <cmath>

void shadeSpecular(float *out, const float *cosAlpha, int n) {
  for (int i = 0; i < n; ++i)
    out[i] = std::pow(std::min(std::max(cosAlpha[i], 0.f), 1.f), 24.6f);
}
