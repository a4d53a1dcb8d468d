// Where the pass leaves every call, the code is the plain build's, byte for
// byte, and each call gets one remark with the true reason. A per-hit
// shader as renderers write it: a loop over the lights that asks the scene
// for shadows (a call the vectorizer cannot widen), a recursive reflection,
// std::pow with the material's exponent. The loop is seen to stay scalar
// before anything is emitted (LoopShape.h), so no loop choice is made and
// put back.
// RUN: rm -rf %t && mkdir %t
// RUN: for f in "-O2" "-O3" "-O3 -march=native" "-O3 -ffast-math"; do \
// RUN:   clang++ $f -c %s -o %t/plain.o && \
// RUN:   %clang-fastpow $f -mllvm -fast-specular -Rpass=fastpow -Rpass-missed=fastpow -c %s -o %t/fast.o 2> %t/remarks && \
// RUN:   llvm-objcopy -O binary -j .text %t/plain.o %t/plain.text && \
// RUN:   llvm-objcopy -O binary -j .text %t/fast.o %t/fast.text && \
// RUN:   cmp %t/plain.text %t/fast.text && \
// RUN:   FileCheck %s < %t/remarks || exit 1; \
// RUN: done
// REQUIRES: x86_64

// CHECK: leave-no-trace.cpp:[[#@LINE+18]]:{{[0-9]+}}: remark: left '{{powf|llvm.pow.f32}}' alone: the loop calls 'occluded(vec3, vec3)', which the vectorizer cannot widen, and the scalar sequence would cost {{[0-9]+}} against the call's {{[0-9]+}} on {{.*}} (reciprocal throughput); it must be predicted at least 1.25x faster (min-gain)
// CHECK-NOT: remark:
#include <algorithm>
#include <cmath>
struct vec3 { float x, y, z; };
static inline float dot(vec3 a, vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
struct material { float kd, ks, shininess; };
struct light { vec3 dir; float intensity; };
bool occluded(vec3 p, vec3 dir);
vec3 reflect_dir(vec3 d, vec3 n);
float trace(vec3 o, vec3 d, int depth);

float shade(const material &m, vec3 p, vec3 n, vec3 v, const light *ls, int nl, int depth) {
  float c = 0.f;
  for (int i = 0; i < nl; ++i) {
    if (occluded(p, ls[i].dir))
      continue;
    float nh = std::max(0.f, dot(n, {ls[i].dir.x + v.x, ls[i].dir.y + v.y, ls[i].dir.z + v.z}));
    c += ls[i].intensity * (m.kd * std::max(0.f, dot(n, ls[i].dir)) + m.ks * std::pow(nh, m.shininess));
  }
  if (depth > 0)
    c += 0.3f * trace(p, reflect_dir(v, n), depth - 1);
  return c;
}
