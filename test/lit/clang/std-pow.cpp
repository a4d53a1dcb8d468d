// C++ as shading code writes it: std::pow reaches IR through libstdc++'s
// inline wrapper and is seen after inlining; -ffast-math's flags are kept.
// (Straight-line calls with a constant exponent take the cheaper scalar form
// on x86-64, the paper's integer datapath.)
// RUN: %clang-fastpow -x c++ -O2 -mllvm -fast-specular -mllvm -fast-specular-min-gain=0.5 -Rpass=fastpow -Rpass-missed=fastpow -S -o /dev/null %s 2>&1 | FileCheck %s
// RUN: %clang-fastpow -x c++ -O2 -ffast-math -mllvm -fast-specular -mllvm -fast-specular-min-gain=0.5 -Rpass=fastpow -S -o /dev/null %s 2>&1 | FileCheck %s --check-prefix=FASTMATH

#include <algorithm>
#include <cmath>

struct Material {
  float Kd, Shininess;
};

// The remark points at the user's std::pow call, not into libstdc++'s
// wrapper (the call's own, inlined location).
// CHECK-NOT: cmath:{{[0-9]+}}:{{[0-9]+}}: remark
// CHECK: std-pow.cpp:[[@LINE+2]]:{{[0-9]+}}: remark: replaced 'powf' (lowering guarded-inline-integer, exponent 47.3 = 0x2f4ccd in 8.16, max abs error 0.0197; guarded by x <= 1; the original call otherwise
float specular(float d) {
  return std::pow(std::max(0.f, d), 47.3f);
}

// CHECK: std-pow.cpp:[[@LINE+2]]:{{[0-9]+}}: remark: replaced 'powf' (lowering guarded-inline-fmul, run-time exponent, multiplied in float, max abs error 0.0197; guarded by x <= 1, 0 < s < 65536; the original call otherwise; left out: s == 0 case)
float material(const Material &M, float d) {
  return std::pow(std::max(0.f, d), M.Shininess);
}

// Under -ffast-math (nnan, no errno) the clamp alone suffices for NaN.
// FASTMATH: remark: replaced 'llvm.pow.f32' (lowering guarded-inline-integer, exponent 47.3
float specular_fast(float d) {
  return std::pow(std::max(0.f, d), 47.3f);
}

// One source call inlined three times into one function gives one remark
// that counts the copies.
static inline float highlight(float d) { return std::pow(std::max(0.f, d), 31.5f); }
// CHECK: std-pow.cpp:[[@LINE-1]]:{{[0-9]+}}: remark: replaced 'powf' (lowering guarded-inline-integer, exponent 31.5 = 0x1f8000 in 8.16, {{.*}} (6 inlined copies of one source call)
// CHECK-NOT: exponent 31.5
float three_lights(float a, float b, float c) {
  return highlight(a) + highlight(b) + highlight(c);
}

// Across functions too: the helper inlined into two more functions gives no
// second remark (the module's remarks are emitted once per source call).
float one_light(float a) { return highlight(a); }
float two_lights(float a, float b) { return highlight(a) * highlight(b); }
