#include "core/rng.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace omniumi::core {
namespace {

TEST(Rng, SameSeedSameStream) {
  Rng a(42, 3, "noise"), b(42, 3, "noise");
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.Normal(), b.Normal());
}

TEST(Rng, StreamsDifferByEpisodeAndName) {
  EXPECT_NE(DeriveSeed(42, 3, "noise"), DeriveSeed(42, 4, "noise"));
  EXPECT_NE(DeriveSeed(42, 3, "noise"), DeriveSeed(42, 3, "bias"));
  EXPECT_NE(DeriveSeed(42, 3, "noise"), DeriveSeed(43, 3, "noise"));
}

TEST(Rng, KnownValuesAreStable) {
  // Guards against an accidental change of the derivation (it would change every benchmark).
  EXPECT_EQ(SplitMix64(0), 0xE220A8397B1DCDAFULL);
  EXPECT_EQ(Fnv1a("a", 1), 0xAF63DC4C8601EC8CULL);
}

TEST(Rng, NormalMoments) {
  Rng r(7);
  const int n = 200000;
  double s = 0, s2 = 0;
  for (int i = 0; i < n; ++i) {
    const double x = r.Normal(1.0, 2.0);
    s += x;
    s2 += x * x;
  }
  const double mean = s / n, var = s2 / n - mean * mean;
  EXPECT_NEAR(mean, 1.0, 0.03);
  EXPECT_NEAR(std::sqrt(var), 2.0, 0.03);
}

TEST(Rng, UniformRange) {
  Rng r(9);
  for (int i = 0; i < 10000; ++i) {
    const double u = r.Uniform(-1.0, 2.0);
    ASSERT_GE(u, -1.0);
    ASSERT_LT(u, 2.0);
  }
}

}  // namespace
}  // namespace omniumi::core
