// The report's C++ peers: what C++ renderers and image tools link for a
// fast pow, the same loop and chain as peer_kernels.c around each, compiled
// without the plugin once per flag set (tools/report/CMakeLists.txt), each
// where its Debian package is installed (FASTPOW_HAVE_<LIBRARY>):
//   xsimd::pow on xsimd::batch<float> (libxsimd-dev);
//   Eigen's array pow, ArrayXf::pow(s) (libeigen3-dev);
//   OpenImageIO's fast_pow_pos and fast_safe_pow (fmath.h, libopenimageio-dev);
//   Highway's Exp(d, Mul(Log(d, x), s)) from hwy/contrib/math (libhwy-dev),
//   at the static target the flags give.
// The vector libraries' loops take whole vectors and the rest through a
// padded vector; their chains one lane of a vector.
#include <algorithm>
#include <cmath>
#include <cstring>

#define CLAMP01(v) std::max(std::min((v), 1.f), 0.f)

// A dependent chain through one scalar pow, as peer_kernels.c's.
#define CHAIN(name, expr)                                                      \
  extern "C" float KERNEL(chain_##name)(float c0, float s, int n) {           \
    float c = c0;                                                              \
    for (int i = 0; i < n; ++i) {                                              \
      c = CLAMP01(c);                                                          \
      c = 0.25f + 0.5f * (expr);                                               \
    }                                                                          \
    return c;                                                                  \
  }

#ifdef FASTPOW_HAVE_XSIMD
#include <xsimd/xsimd.hpp>
namespace {
using XBatch = xsimd::batch<float>;
float xsimdPow(float c, float s) { return xsimd::pow(XBatch(c), XBatch(s)).get(0); }
} // namespace
extern "C" void KERNEL(loop_xsimd)(const float *x, float s, float *y, int n) {
  const XBatch S(s), Zero(0.f), One(1.f);
  int i = 0;
  for (; i + int(XBatch::size) <= n; i += XBatch::size) {
    XBatch C = xsimd::max(xsimd::min(XBatch::load_unaligned(x + i), One), Zero);
    xsimd::pow(C, S).store_unaligned(y + i);
  }
  if (i < n) {
    alignas(64) float In[XBatch::size] = {}, Out[XBatch::size];
    std::memcpy(In, x + i, sizeof(float) * (n - i));
    XBatch C = xsimd::max(xsimd::min(XBatch::load_aligned(In), One), Zero);
    xsimd::pow(C, S).store_aligned(Out);
    std::memcpy(y + i, Out, sizeof(float) * (n - i));
  }
}
CHAIN(xsimd, xsimdPow(c, s))
#endif

#ifdef FASTPOW_HAVE_EIGEN
#include <Eigen/Core>
extern "C" void KERNEL(loop_eigen)(const float *x, float s, float *y, int n) {
  Eigen::Map<const Eigen::ArrayXf> X(x, n);
  Eigen::Map<Eigen::ArrayXf> Y(y, n);
  Y = X.min(1.f).max(0.f).pow(s);
}
namespace {
float eigenPow(float c, float s) {
  Eigen::Array4f A = Eigen::Array4f::Constant(c);
  return A.pow(s)(0); // the packet path, as the loop takes it
}
} // namespace
CHAIN(eigen, eigenPow(c, s))
#endif

#ifdef FASTPOW_HAVE_OIIO
#include <OpenImageIO/fmath.h>
extern "C" void KERNEL(loop_oiio_fast_pow_pos)(const float *x, float s, float *y, int n) {
  for (int i = 0; i < n; ++i)
    y[i] = OIIO::fast_pow_pos(CLAMP01(x[i]), s);
}
CHAIN(oiio_fast_pow_pos, OIIO::fast_pow_pos(c, s))
extern "C" void KERNEL(loop_oiio_fast_safe_pow)(const float *x, float s, float *y, int n) {
  for (int i = 0; i < n; ++i)
    y[i] = OIIO::fast_safe_pow(CLAMP01(x[i]), s);
}
CHAIN(oiio_fast_safe_pow, OIIO::fast_safe_pow(c, s))
#endif

#ifdef FASTPOW_HAVE_HWY
#include <hwy/highway.h>
#include <hwy/contrib/math/math-inl.h>
namespace {
namespace hn = hwy::HWY_NAMESPACE;
using HTag = hn::ScalableTag<float>;
template <class V> V hwyPow(HTag D, V C, V S) { return hn::Exp(D, hn::Mul(hn::Log(D, C), S)); }
float hwyPowScalar(float c, float s) {
  const HTag D;
  return hn::GetLane(hwyPow(D, hn::Set(D, c), hn::Set(D, s)));
}
} // namespace
extern "C" void KERNEL(loop_hwy)(const float *x, float s, float *y, int n) {
  const HTag D;
  const size_t L = hn::Lanes(D);
  const auto S = hn::Set(D, s), Zero = hn::Zero(D), One = hn::Set(D, 1.f);
  size_t i = 0;
  for (; i + L <= size_t(n); i += L)
    hn::StoreU(hwyPow(D, hn::Max(hn::Min(hn::LoadU(D, x + i), One), Zero), S), D, y + i);
  if (i < size_t(n)) {
    alignas(64) float In[HWY_MAX_BYTES / sizeof(float)] = {}, Out[HWY_MAX_BYTES / sizeof(float)];
    std::memcpy(In, x + i, sizeof(float) * (n - i));
    hn::Store(hwyPow(D, hn::Max(hn::Min(hn::Load(D, In), One), Zero), S), D, Out);
    std::memcpy(y + i, Out, sizeof(float) * (n - i));
  }
}
CHAIN(hwy, hwyPowScalar(c, s))
#endif
