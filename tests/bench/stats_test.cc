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
