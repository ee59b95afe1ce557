// The best run of a sweep: the constant a modality-free policy is given from training seeds is
// the midpoint of the longest run of values at the best success rate.
#include "bench/sweep.h"

#include <gtest/gtest.h>

#include "bench/html_report.h"

namespace omniumi::bench {
namespace {

Sweep Of(const std::vector<std::pair<double, int>>& points, int episodes) {
  Sweep s;
  s.task = "nested_cup_release";
  s.policy = "ref-no-tactile";
  s.key = "opening_m";
  for (const auto& [v, k] : points) s.points.push_back({v, "row", k, episodes});
  return s;
}

TEST(Sweep, TheBestRunIsTheLongestRunAtTheBestRateAndItsMidpoint) {
  // The cups' training sweep (README): 100 % from 6 to 20 mm -> 13 mm.
  const BestRun cups = BestRunOf(Of({{0.003, 0},
                                     {0.0045, 6},
                                     {0.005, 11},
                                     {0.0055, 19},
                                     {0.006, 20},
                                     {0.008, 20},
                                     {0.012, 20},
                                     {0.02, 20}},
                                    20));
  EXPECT_EQ(cups.values, 4);
  EXPECT_DOUBLE_EQ(cups.lo, 0.006);
  EXPECT_DOUBLE_EQ(cups.hi, 0.02);
  EXPECT_DOUBLE_EQ(cups.midpoint, 0.013);
  EXPECT_DOUBLE_EQ(cups.rate, 1.0);
  // A run broken by a lower value: the longer piece; on a tie the first.
  const BestRun broken = BestRunOf(Of({{1, 10}, {2, 9}, {3, 10}, {4, 10}, {5, 4}}, 10));
  EXPECT_EQ(broken.values, 2);
  EXPECT_DOUBLE_EQ(broken.midpoint, 3.5);
  const BestRun tie = BestRunOf(Of({{1, 8}, {2, 3}, {3, 8}}, 10));
  EXPECT_EQ(tie.values, 1);
  EXPECT_DOUBLE_EQ(tie.midpoint, 1.0);
  EXPECT_DOUBLE_EQ(tie.rate, 0.8);
  EXPECT_EQ(BestRunOf(Of({}, 10)).values, 0);
}

}  // namespace
}  // namespace omniumi::bench
