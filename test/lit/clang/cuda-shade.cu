// The renderer's shading kernel in CUDA (tools/render/shade.cu), for sm_90:
// with the plugin, the per-material pow (clamped from below only, exponent
// read at run time) becomes the GPU's units behind its checks.
// RUN: %clang-fastpow -x cuda --cuda-gpu-arch=sm_90 --cuda-device-only -nocudainc -nocudalib --cuda-path=/nonexistent -Xclang -target-feature -Xclang +ptx80 -DFASTPOW_NO_CUDA_HEADERS -I%S/../../../tools/render -O2 -S -o - %S/../../../tools/render/shade.cu -mllvm -fast-specular | FileCheck %s
// RUN: %clang-fastpow -x cuda --cuda-gpu-arch=sm_90 --cuda-device-only -nocudainc -nocudalib --cuda-path=/nonexistent -Xclang -target-feature -Xclang +ptx80 -DFASTPOW_NO_CUDA_HEADERS -I%S/../../../tools/render -O2 -S -o /dev/null %S/../../../tools/render/shade.cu -mllvm -fast-specular -Rpass=fastpow 2>&1 | FileCheck %s --check-prefix=REMARK

// CHECK-LABEL: .entry _Z5shade8fp_scenePh(
// CHECK: lg2.approx.f32
// CHECK: ex2.approx.f32
// REMARK: phong.h:{{[0-9]+}}:{{[0-9]+}}: remark: replaced '__nv_powf' (lowering guarded-inline-hw, run-time exponent, multiplied in float, max abs error 5e-05; guarded by x <= 1, 0 < s < 256; the original call otherwise; left out: s == 0 case)
