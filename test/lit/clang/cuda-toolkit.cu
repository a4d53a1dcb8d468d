// The same kernel through CUDA's own headers and libdevice (powf is
// __nv_powf, linked into the module before optimization and held as a call
// until the kernel's clamp is in view): 21 PTX lines against libdevice's 97.
// (clang 19 does not parse CUDA 13's headers.)
// REQUIRES: cuda-toolkit, llvm22
// RUN: %clang-fastpow -x cuda --cuda-gpu-arch=sm_90 --cuda-path=/usr/local/cuda --cuda-device-only -Wno-unknown-cuda-version -O2 -S -o - %s -mllvm -fast-specular | FileCheck %s
// RUN: %clang-fastpow -x cuda --cuda-gpu-arch=sm_90 --cuda-path=/usr/local/cuda --cuda-device-only -Wno-unknown-cuda-version -O2 -S -o /dev/null %s -mllvm -fast-specular -Rpass=fastpow 2>&1 | FileCheck %s --check-prefix=REMARK

// CHECK-LABEL: .entry _Z4specPfPKfi(
// CHECK: lg2.approx.f32
// CHECK-NEXT: mul{{(.rn)?}}.f32
// CHECK-NEXT: ex2.approx.f32
// CHECK-NOT: fma.rn.f32
// CHECK: ret;
// REMARK: cuda-toolkit.cu:[[@LINE+3]]:{{[0-9]+}}: remark: replaced '__nv_powf' (lowering inline-hw, exponent 24.6
__global__ void spec(float *out, const float *in, int n) {
  int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i < n) out[i] = powf(fminf(fmaxf(in[i], 0.f), 1.f), 24.6f);
}
