// PeersTest.cpp - sanity and accuracy bounds for the peer approximations in
// tools/report/Peers.h, on x = i/2000 (i = 0..2000) and the S values below.
//
// Maximum absolute error against double pow over the whole grid, as measured
// (g++ 12 -O2 and clang 19 -O2 agree), and the limit set at ~1.5x:
//   exp2log2          4.89e-8  (x=0.9155, s=4.2)    limit 7.5e-8
//   mineiro_fastpow   1.273e-3 (x=0.9965, s=255.5)  limit 1.9e-3
//   mineiro_fasterpow 0.99938  (x=0.9715, s=255.5)  limit 1.5 (vacuous: the
//                     bias in fasterlog2 is amplified by s; useless for s >~ 10)
//   schraudolph       0.1146   (x=0.996,  s=255.5)  limit 0.17
//   schlick           0.2026   (x=0.99,   s=255.5)  limit 0.30
//   squaring4         0.3561   (x=0,      s=1)      limit 0.53
//   squaring8         0.3672   (x=0,      s=1)      limit 0.55
//   table512          0.02427  (x=0.999,  s=255.5)  limit 0.036
#include "Peers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

namespace {

using PeerFn = float (*)(float, float);

// Adapter so the table peer fits the (x, s) signature; rebuilds on a new s.
float table512(float x, float s) {
  static peer_table512 t;
  static float built_for = -1.0f;
  if (s != built_for) {
    peer_table512_build(&t, s);
    built_for = s;
  }
  return peer_table512_eval(&t, x);
}

struct Peer {
  const char *name;
  PeerFn fn;
  double limit;    // bound on the max abs error over the grid
  bool exact_at_1; // f(1, s) == 1 exactly for every tested s
};

// exact_at_1 is false only for mineiro_fastpow: fastlog2(1) = -2.4e-6, so
// f(1, s) drifts below 1 for s >= 10 (0.99958 at s = 255.5).  For
// mineiro_fasterpow the raw formula gives 2^(0.0573 s) >= 1 at x = 1; it is
// exactly 1 only through the clamp to 1 (and only for s >= 1).
const Peer kPeers[] = {
    {"exp2log2", peer_exp2log2, 7.5e-8, true},
    {"mineiro_fastpow", peer_mineiro_fastpow, 1.9e-3, false},
    {"mineiro_fasterpow", peer_mineiro_fasterpow, 1.5, true},
    {"schraudolph", peer_schraudolph, 0.17, true},
    {"schlick", peer_schlick, 0.30, true},
    {"squaring4", peer_squaring4, 0.53, true},
    {"squaring8", peer_squaring8, 0.55, true},
    {"table512", table512, 0.036, true},
};

const float kS[] = {1.0f, 2.0f, 4.2f, 10.0f, 24.6f, 60.0f, 128.0f, 255.5f};
constexpr int kN = 2000;

class PeersTest : public ::testing::TestWithParam<Peer> {};

TEST_P(PeersTest, FiniteInRangeAndAccurate) {
  const Peer &p = GetParam();
  double max_err = 0.0;
  float worst_x = 0.0f, worst_s = 0.0f;
  for (float s : kS) {
    for (int i = 0; i <= kN; ++i) {
      const float x = static_cast<float>(i / double(kN));
      const float r = p.fn(x, s);
      ASSERT_TRUE(std::isfinite(r)) << p.name << " x=" << x << " s=" << s;
      ASSERT_GE(r, 0.0f) << p.name << " x=" << x << " s=" << s;
      ASSERT_LE(r, 1.0001f) << p.name << " x=" << x << " s=" << s;
      const double err = std::fabs(double(r) - std::pow(double(x), double(s)));
      if (err > max_err) {
        max_err = err;
        worst_x = x;
        worst_s = s;
      }
    }
  }
  std::printf("  %-18s max abs error %.4g at x=%g s=%g (limit %g)\n", p.name,
              max_err, worst_x, worst_s, p.limit);
  EXPECT_LT(max_err, p.limit) << p.name << " worst at x=" << worst_x
                              << " s=" << worst_s;
}

TEST_P(PeersTest, ExactlyOneAtOne) {
  const Peer &p = GetParam();
  if (!p.exact_at_1)
    GTEST_SKIP() << p.name << " is not exactly 1 at x = 1 by its formula";
  for (float s : kS)
    EXPECT_EQ(p.fn(1.0f, s), 1.0f) << p.name << " s=" << s;
}

INSTANTIATE_TEST_SUITE_P(All, PeersTest, ::testing::ValuesIn(kPeers),
                         [](const ::testing::TestParamInfo<Peer> &info) {
                           return std::string(info.param.name);
                         });

} // namespace
