#include "core/parallel.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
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

TEST(ParallelForWithPoll, EachWorkerKeepsItsStateOnItsThreadAndPollSeesEveryJob) {
  for (const int threads : {1, 3}) {
    std::mutex mutex;
    std::vector<int> results, polled;
    std::set<std::thread::id> made, freed;
    const auto caller = std::this_thread::get_id();
    struct State {  // notes the thread it is destroyed on
      std::mutex* m;
      std::set<std::thread::id>* freed;
      ~State() {
        const std::lock_guard<std::mutex> lock(*m);
        freed->insert(std::this_thread::get_id());
      }
    };
    int polls = 0;
    ParallelForWithPoll(
        50, threads,
        [&]() -> std::function<void(int)> {
          auto state = std::make_shared<State>(State{&mutex, &freed});
          {
            const std::lock_guard<std::mutex> lock(mutex);
            made.insert(std::this_thread::get_id());
          }
          return [&, state](int i) {
            const std::lock_guard<std::mutex> lock(mutex);
            results.push_back(i);
          };
        },
        [&] {
          ++polls;
          EXPECT_EQ(std::this_thread::get_id(), caller);
          const std::lock_guard<std::mutex> lock(mutex);
          polled.insert(polled.end(), results.begin(), results.end());
          results.clear();
        });
    EXPECT_EQ(made.size(), static_cast<std::size_t>(threads));
    EXPECT_EQ(freed, made);  // every worker's state went on its own thread
    EXPECT_EQ(made.count(caller), 0U);
    EXPECT_EQ(polled.size(), 50U);
    EXPECT_EQ(std::set<int>(polled.begin(), polled.end()).size(), 50U);
    EXPECT_GE(polls, 1);
  }
}

TEST(ParallelForWithPoll, AThrowingJobIsRethrownAfterTheRestAndAThrowingPollStopsNewJobs) {
  std::atomic<int> ran{0};
  EXPECT_THROW(ParallelForWithPoll(
                   20, 2,
                   [&]() -> std::function<void(int)> {
                     return [&](int i) {
                       ++ran;
                       if (i == 3) throw std::runtime_error("job 3");
                     };
                   },
                   [] {}),
               std::runtime_error);
  EXPECT_EQ(ran.load(), 20);

  ran = 0;
  EXPECT_THROW(ParallelForWithPoll(
                   1000, 2,
                   [&]() -> std::function<void(int)> {
                     return [&](int) {
                       ++ran;
                       std::this_thread::sleep_for(std::chrono::milliseconds(1));
                     };
                   },
                   [&] {
                     if (ran > 0) throw std::runtime_error("disk full");
                   }),
               std::runtime_error);
  EXPECT_LT(ran.load(), 1000);

  int polls = 0;  // no job: no worker, one poll
  ParallelForWithPoll(
      0, 4, []() -> std::function<void(int)> { throw std::logic_error("no worker is made"); },
      [&] { ++polls; });
  EXPECT_EQ(polls, 1);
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
