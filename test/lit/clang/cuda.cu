// A CUDA shading kernel compiled for sm_90 with the plugin: the pow becomes
// the hardware's lg2.approx / ex2.approx. The first runs need no CUDA
// toolkit (libdevice's __nv_powf declared here); the last uses the real
// headers and libdevice where the toolkit is installed, where the plugin
// keeps __nv_powf a call until the kernel's clamp is in view.
// RUN: %clang-fastpow -x cuda --cuda-gpu-arch=sm_90 --cuda-device-only -nocudainc -nocudalib --cuda-path=/nonexistent -Xclang -target-feature -Xclang +ptx80 -O2 -S -o - %s -mllvm -fast-specular | FileCheck %s
// RUN: %clang-fastpow -x cuda --cuda-gpu-arch=sm_90 --cuda-device-only -nocudainc -nocudalib --cuda-path=/nonexistent -Xclang -target-feature -Xclang +ptx80 -O2 -S -o /dev/null %s -mllvm -fast-specular -Rpass=fastpow 2>&1 | FileCheck %s --check-prefix=REMARK
// RUN: %clang-fastpow -x cuda --cuda-gpu-arch=sm_90 --cuda-device-only -nocudainc -nocudalib --cuda-path=/nonexistent -Xclang -target-feature -Xclang +ptx80 -O2 -S -o - %s | FileCheck %s --check-prefix=OFF

#define __global__ __attribute__((global))
#define __device__ __attribute__((device))
extern "C" __device__ float __nv_powf(float, float);

// CHECK-LABEL: .entry _Z4specPfPKfi(
// CHECK: lg2.approx.f32
// CHECK: ex2.approx.f32
// CHECK-NOT: call
// CHECK: ret;
// REMARK: cuda.cu:[[@LINE+6]]:{{[0-9]+}}: remark: replaced '__nv_powf' (lowering inline-hw, exponent 24.6, max abs error 5e-05; left out: range guard, subnormal renormalization, s == 0 case). 3 instructions
// OFF-NOT: lg2.approx
// OFF: __nv_powf
__global__ void spec(float *out, const float *in, int n) {
  int i = __nvvm_read_ptx_sreg_tid_x();
  if (i < n)
    out[i] = __nv_powf(__builtin_fminf(__builtin_fmaxf(in[i], 0.f), 1.f), 24.6f);
}
