// Wilson intervals and the gate's one-sided Fisher exact test against hand-computed values.
#include "bench/stats.h"

#include <gtest/gtest.h>

namespace omniumi::bench {
namespace {

TEST(Wilson, MatchesTheClosedForm) {
  const auto all = Wilson(50, 50);
  EXPECT_NEAR(all.first, 0.9287, 1e-4);  // the README's "100 % [93, 100]"
  EXPECT_DOUBLE_EQ(all.second, 1.0);
  const auto half = Wilson(5, 10);
  EXPECT_NEAR(half.first, 0.2366, 1e-4);
  EXPECT_NEAR(half.second, 0.7634, 1e-4);
  const auto none = Wilson(0, 0);
  EXPECT_EQ(none.first, 0.0);
  EXPECT_EQ(none.second, 0.0);
}

TEST(NewcombeDifference, MatchesNewcombesPublishedIntervals) {
  // Newcombe (1998), Stat. Med. 17:873-890, Table II, method 10 (hybrid score), to 4 places.
  struct Case {
    int k1, n1, k0, n0;
    double lo, hi;
  };
  for (const Case& c : {Case{56, 70, 48, 80, 0.0524, 0.3339}, Case{9, 10, 3, 10, 0.1705, 0.8090},
                        Case{6, 7, 2, 7, 0.0582, 0.8062}, Case{5, 56, 0, 29, -0.0381, 0.1926},
                        Case{0, 10, 0, 20, -0.1611, 0.2775}, Case{0, 10, 0, 10, -0.2775, 0.2775}}) {
    const auto [lo, hi] = NewcombeDifference(c.k1, c.n1, c.k0, c.n0);
    EXPECT_NEAR(lo, c.lo, 5e-5) << c.k1 << "/" << c.n1 << " - " << c.k0 << "/" << c.n0;
    EXPECT_NEAR(hi, c.hi, 5e-5) << c.k1 << "/" << c.n1 << " - " << c.k0 << "/" << c.n0;
  }
  const auto none = NewcombeDifference(3, 0, 1, 5);
  EXPECT_EQ(none.first, 0.0);
  EXPECT_EQ(none.second, 0.0);
}

TEST(FisherLowerP, HypergeometricTail) {
  // 0/4 now vs 4/4 before: the one table of 8 with 4 successes this extreme, 1 / C(8, 4).
  EXPECT_NEAR(FisherLowerP(0, 4, 4, 4), 1.0 / 70.0, 1e-12);
  // 2/4 vs 4/4: (C(6,2) C(2,2) + 0) / C(8,4) = 15 / 70.
  EXPECT_NEAR(FisherLowerP(2, 4, 4, 4), 15.0 / 70.0, 1e-12);
  EXPECT_NEAR(FisherLowerP(4, 4, 4, 4), 1.0, 1e-12);
  EXPECT_NEAR(FisherLowerP(3, 6, 0, 6), 1.0, 1e-12);  // better than the baseline
  EXPECT_EQ(FisherLowerP(0, 0, 5, 5), 1.0);
  // More evidence, smaller p for the same rates.
  EXPECT_LT(FisherLowerP(25, 50, 45, 50), FisherLowerP(5, 10, 9, 10));
}

}  // namespace
}  // namespace omniumi::bench
