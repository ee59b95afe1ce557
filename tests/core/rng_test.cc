#include "core/rng.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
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

double NormalCdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

TEST(InverseNormalCdf, InvertsTheCdfToDoublePrecision) {
  for (double p : {1e-12, 1e-6, 0.001, 0.02425, 0.1, 0.5, 0.7, 0.97575, 0.999, 1 - 1e-9}) {
    const double x = InverseNormalCdf(p);
    EXPECT_NEAR(NormalCdf(x), p, 1e-13 + 1e-10 * p) << "p = " << p;
  }
  EXPECT_NEAR(InverseNormalCdf(0.975), 1.959963984540054, 1e-12);
}

// A million draws over the SplitMix64 counter: moments of N(0, 1) and a Kolmogorov-Smirnov
// distance below the 0.1 % critical value.
TEST(NormalFromBits, MomentsAndKolmogorovSmirnov) {
  const int n = 1000000;
  std::vector<double> x(n);
  double s1 = 0, s2 = 0, s3 = 0, s4 = 0;
  for (int i = 0; i < n; ++i) {
    const double v =
        NormalFromBits(SplitMix64(std::uint64_t{0x1234567} + static_cast<std::uint64_t>(i)));
    x[static_cast<std::size_t>(i)] = v;
    s1 += v, s2 += v * v, s3 += v * v * v, s4 += v * v * v * v;
  }
  const double mean = s1 / n, var = s2 / n - mean * mean;
  EXPECT_NEAR(mean, 0.0, 4.0 / std::sqrt(n));
  EXPECT_NEAR(var, 1.0, 0.005);
  EXPECT_NEAR(s3 / n, 0.0, 0.012);  // skewness: sd sqrt(6/n) = 0.0024
  EXPECT_NEAR(s4 / n, 3.0, 0.03);   // kurtosis: sd sqrt(24/n) = 0.005; tails cut at 4.4 sigma
  std::sort(x.begin(), x.end());
  double ks = 0.0;
  for (int i = 0; i < n; ++i) {
    const double f = NormalCdf(x[static_cast<std::size_t>(i)]);
    ks = std::max({ks, std::abs(f - static_cast<double>(i) / n),
                   std::abs(f - static_cast<double>(i + 1) / n)});
  }
  EXPECT_LT(ks, 1.95 / std::sqrt(n)) << "KS distance " << ks;
  EXPECT_GT(x.front(), -4.5);
  EXPECT_LT(x.back(), 4.5);
}

TEST(NormalFromBits, ABadTableWouldFail) {
  // The test above can fail: a uniform in place of the normal is far outside its KS bound.
  const int n = 10000;
  double ks = 0.0;
  std::vector<double> u(n);
  for (int i = 0; i < n; ++i)
    u[static_cast<std::size_t>(i)] =
        2.0 * static_cast<double>(SplitMix64(static_cast<std::uint64_t>(i)) >> 11) * 0x1.0p-53 - 1;
  std::sort(u.begin(), u.end());
  for (int i = 0; i < n; ++i)
    ks = std::max(ks,
                  std::abs(NormalCdf(u[static_cast<std::size_t>(i)]) - static_cast<double>(i) / n));
  EXPECT_GT(ks, 1.95 / std::sqrt(n));
}

}  // namespace
}  // namespace omniumi::core

namespace omniumi::core {
namespace {

// The injected faults' schedule: the event rate and the mean length match, events never
// overlap, the same seed gives the same events, asking twice at one tick changes nothing, and a
// rate of 0 draws nothing.
TEST(PoissonEvents, RateDurationAndDeterminism) {
  PoissonEvents a(4.0, 0.05, Rng(9, 0, "events")), b(4.0, 0.05, Rng(9, 0, "events"));
  long on = 0, began_count = 0;
  const int n = 1000000;  // 1000 s at 1 kHz
  for (int k = 0; k < n; ++k) {
    const double t = 1e-3 * k;
    bool began = false;
    const bool x = a.Active(t, &began);
    ASSERT_EQ(x, a.Active(t));  // the same tick again
    ASSERT_EQ(x, b.Active(t));
    on += x ? 1 : 0;
    began_count += began ? 1 : 0;
    if (began) {
      ASSERT_TRUE(x);
    }
  }
  EXPECT_EQ(began_count, a.events());
  // The next arrival is drawn from an event's start and waits for its end: starts are
  // max(X, D) apart, X ~ Exp(mean 0.25 s), D ~ Exp(mean 0.05 s): E = 0.25 + 0.05 - 1 / (4 + 20).
  EXPECT_NEAR(static_cast<double>(a.events()) / 1000.0, 1.0 / (0.3 - 1.0 / 24.0), 0.15);
  // Time on: events x mean length (+ the tick each rounds up to).
  EXPECT_NEAR(static_cast<double>(on) / static_cast<double>(a.events()), 50.5, 4.0);
  PoissonEvents c(4.0, 0.05, Rng(10, 0, "events"));
  int differ = 0;
  PoissonEvents a2(4.0, 0.05, Rng(9, 0, "events"));
  for (int k = 0; k < 10000; ++k) differ += a2.Active(1e-3 * k) != c.Active(1e-3 * k);
  EXPECT_GT(differ, 0);
  PoissonEvents off(0.0, 0.05, Rng(9, 0, "events"));
  Rng fresh(9, 0, "events");
  for (int k = 0; k < 100; ++k) EXPECT_FALSE(off.Active(1e-3 * k));
  EXPECT_EQ(off.events(), 0);
  EXPECT_EQ(off.rng().Uniform(), fresh.Uniform());  // nothing was drawn
}

}  // namespace
}  // namespace omniumi::core
