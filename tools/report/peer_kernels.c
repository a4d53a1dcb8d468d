/* The report's peer kernels, the same loop and chain as rung_kernels.c
 * around each peer of Peers.h (and glibc's powf), compiled without the
 * plugin once per flag set. libmvec's build of the powf loop is this file
 * with -fno-math-errno -fveclib=libmvec (PEERS_LIBMVEC_ONLY). */
#include "Peers.h"

#include <math.h>

#define CLAMP01(v) fmaxf(fminf((v), 1.f), 0.f)

#define KERNELS(name, expr)                                                    \
  void KERNEL(loop_##name)(const float *restrict x, float s,                  \
                           float *restrict y, int n) {                        \
    for (int i = 0; i < n; ++i) {                                              \
      float c = CLAMP01(x[i]);                                                 \
      y[i] = (expr);                                                           \
    }                                                                          \
  }                                                                            \
  float KERNEL(chain_##name)(float c0, float s, int n) {                       \
    float c = c0;                                                              \
    for (int i = 0; i < n; ++i) {                                              \
      c = CLAMP01(c);                                                          \
      c = 0.25f + 0.5f * (expr);                                               \
    }                                                                          \
    return c;                                                                  \
  }

KERNELS(powf, powf(c, s))
#ifndef PEERS_LIBMVEC_ONLY
KERNELS(exp2log2, peer_exp2log2(c, s))
KERNELS(mineiro_fastpow, peer_mineiro_fastpow(c, s))
KERNELS(mineiro_fasterpow, peer_mineiro_fasterpow(c, s))
KERNELS(schraudolph, peer_schraudolph(c, s))
KERNELS(schlick, peer_schlick(c, s))
KERNELS(squaring4, peer_squaring4(c, s))
KERNELS(squaring8, peer_squaring8(c, s))

/* The table is built once per exponent, outside the timed loop (as a
 * renderer would per material). */
static peer_table512 Table;
static float TableS = -1.0f;
void KERNEL(prepare_table512)(float s) {
  if (s != TableS) {
    peer_table512_build(&Table, s);
    TableS = s;
  }
}
KERNELS(table512, peer_table512_eval(&Table, c))
#endif
