// The CUDA version of shade.c: the same Phong shading (Eq. 1 of the
// paper), one thread a pixel. Built with CUDA's headers, powf is libdevice's
// __nv_powf; without them (-DFASTPOW_NO_CUDA_HEADERS, as the tests compile
// it where no toolkit is installed) the kernel declares __nv_powf itself.
// With -fpass-plugin and -mllvm -fast-specular the pow becomes the GPU's
// lg2.approx / ex2.approx (test/lit/clang/cuda-shade.cu).
#include "scene_abi.h"

#ifdef FASTPOW_NO_CUDA_HEADERS
#define __global__ __attribute__((global))
#define __device__ __attribute__((device))
extern "C" __device__ float __nv_powf(float, float);
#define SPEC_POW __nv_powf
#define THREAD_X (__nvvm_read_ptx_sreg_ctaid_x() * __nvvm_read_ptx_sreg_ntid_x() + __nvvm_read_ptx_sreg_tid_x())
#define THREAD_Y (__nvvm_read_ptx_sreg_ctaid_y() * __nvvm_read_ptx_sreg_ntid_y() + __nvvm_read_ptx_sreg_tid_y())
#else
#define SPEC_POW powf
#define THREAD_X (blockIdx.x * blockDim.x + threadIdx.x)
#define THREAD_Y (blockIdx.y * blockDim.y + threadIdx.y)
#endif

__device__ static float dot3(const float *a, const float *b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

__global__ void shade(fp_scene sc, unsigned char *rgb) {
  int x = THREAD_X, y = THREAD_Y;
  if (x >= sc.width || y >= sc.height)
    return;
  const float view[3] = {0.f, 0.f, 1.f};
  float aspect = (float)sc.width / (float)sc.height;
  float px = ((x + 0.5f) / sc.width * 2.f - 1.f) * aspect * sc.view;
  float py = (1.f - (y + 0.5f) / sc.height * 2.f) * sc.view;
  int hit = -1;
  float best = -__builtin_inff(), n[3] = {0, 0, 0};
  for (int s = 0; s < sc.nspheres; ++s) {
    const fp_sphere *sp = &sc.spheres[s];
    float dx = px - sp->centre[0], dy = py - sp->centre[1];
    float h = sp->radius * sp->radius - dx * dx - dy * dy;
    if (h < 0.f)
      continue;
    float z = sp->centre[2] + __builtin_sqrtf(h);
    if (z > best) {
      best = z, hit = s;
      n[0] = dx / sp->radius, n[1] = dy / sp->radius, n[2] = (z - sp->centre[2]) / sp->radius;
    }
  }
  unsigned char *out = rgb + 3 * (y * sc.width + x);
  if (hit < 0) {
    out[0] = out[1] = out[2] = 0;
    return;
  }
  const fp_material *m = &sc.materials[sc.spheres[hit].material];
  float c[3];
  for (int k = 0; k < 3; ++k)
    c[k] = sc.ambient[k] * m->ka[k];
  for (int l = 0; l < sc.nlights; ++l) {
    const fp_light *li = &sc.lights[l];
    float ndl = dot3(n, li->dir);
    if (ndl <= 0.f)
      continue;
    float r[3] = {2.f * ndl * n[0] - li->dir[0], 2.f * ndl * n[1] - li->dir[1],
                  2.f * ndl * n[2] - li->dir[2]};
    float spec = SPEC_POW(__builtin_fmaxf(dot3(r, view), 0.f), m->shininess);
    for (int k = 0; k < 3; ++k)
      c[k] += li->color[k] * (m->kd[k] * ndl + m->ks[k] * spec);
  }
  for (int k = 0; k < 3; ++k) {
    float v = c[k] < 1.f ? c[k] : 1.f;
    out[k] = (unsigned char)(v * 255.f + 0.5f);
  }
}
