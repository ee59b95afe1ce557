#include "core/parallel.h"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <vector>

#include "core/interpolation.h"

namespace omniumi::core {
namespace {

TEST(ParallelFor, RunsEveryJobOnceWhateverTheThreadCount) {
  for (const int threads : {1, 2, 7}) {
    std::vector<int> hits(100, 0);
    ParallelFor(100, threads, [&](int i) { ++hits[static_cast<std::size_t>(i)]; });
    for (const int h : hits) EXPECT_EQ(h, 1) << threads << " threads";
  }
  ParallelFor(0, 4, [](int) { FAIL() << "no job to run"; });
}

TEST(ParallelFor, AThrowingJobLetsTheOthersRunThenRethrows) {
  std::atomic<int> ran{0};
  EXPECT_THROW(ParallelFor(20, 2,
                           [&](int i) {
                             ++ran;
                             if (i == 3) throw std::runtime_error("job 3");
                           }),
               std::runtime_error);
  EXPECT_EQ(ran.load(), 20);
}

TEST(DefaultThreads, IsTheRequestOrOnePerHardwareThread) {
  EXPECT_EQ(DefaultThreads(3), 3);
  EXPECT_GE(DefaultThreads(0), 1);
  EXPECT_EQ(DefaultThreads(-1), DefaultThreads(0));
}

TEST(MinJerk, StartsAndEndsAtRestAndClamps) {
  EXPECT_DOUBLE_EQ(MinJerk(0.0), 0.0);
  EXPECT_DOUBLE_EQ(MinJerk(1.0), 1.0);
  EXPECT_DOUBLE_EQ(MinJerk(0.5), 0.5);
  EXPECT_DOUBLE_EQ(MinJerk(-1.0), 0.0);
  EXPECT_DOUBLE_EQ(MinJerk(2.0), 1.0);
  const double h = 1e-5;  // zero slope at both ends
  EXPECT_NEAR(MinJerk(h) / h, 0.0, 1e-8);
  EXPECT_NEAR((1.0 - MinJerk(1.0 - h)) / h, 0.0, 1e-8);
}

}  // namespace
}  // namespace omniumi::core
