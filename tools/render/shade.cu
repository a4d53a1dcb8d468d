// The CUDA version of shade.c: the same Phong shading (phong.h), one thread
// a pixel. Built with CUDA's headers, powf is libdevice's __nv_powf; without
// them (-DFASTPOW_NO_CUDA_HEADERS, as the tests compile it where no toolkit
// is installed) the kernel declares __nv_powf itself. With -fpass-plugin and
// -mllvm -fast-specular the pow becomes the GPU's lg2.approx / ex2.approx
// (test/lit/clang/cuda-shade.cu).
#ifdef FASTPOW_NO_CUDA_HEADERS
#define __global__ __attribute__((global))
#define __device__ __attribute__((device))
extern "C" __device__ float __nv_powf(float, float);
#define FP_POW __nv_powf
#define THREAD_X (__nvvm_read_ptx_sreg_ctaid_x() * __nvvm_read_ptx_sreg_ntid_x() + __nvvm_read_ptx_sreg_tid_x())
#define THREAD_Y (__nvvm_read_ptx_sreg_ctaid_y() * __nvvm_read_ptx_sreg_ntid_y() + __nvvm_read_ptx_sreg_tid_y())
#else
#define FP_POW powf
#define THREAD_X (blockIdx.x * blockDim.x + threadIdx.x)
#define THREAD_Y (blockIdx.y * blockDim.y + threadIdx.y)
#endif
#define FP_FUNC __device__ static inline
#include "phong.h"

__global__ void shade(fp_scene sc, unsigned char *rgb) {
  int x = THREAD_X, y = THREAD_Y;
  if (x < sc.width && y < sc.height)
    fp_shade_pixel(&sc, x, y, rgb + 3 * (y * sc.width + x));
}
