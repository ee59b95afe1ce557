#include "runtime/scheduler.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace omniumi::runtime {
namespace {

TEST(Scheduler, TasksFireAtTheirRatesInStageOrderWithNoPhysics) {
  Scheduler s(0.001);
  std::vector<std::string> trace;
  int slow = 0, camera = 0;
  s.Add("write", Stage::kWrite, 1000, [&](double, double) {
    trace.push_back("w");
    return core::Status::Ok();
  });
  s.Add("update", Stage::kUpdate, 100, [&](double, double dt) {
    EXPECT_DOUBLE_EQ(dt, 0.01);
    ++slow;
    trace.push_back("u");
    return core::Status::Ok();
  });
  s.Add("read", Stage::kRead, 1000, [&](double, double) {
    trace.push_back("r");
    return core::Status::Ok();
  });
  s.Add("camera", Stage::kRead, 30, [&](double, double) {
    ++camera;
    return core::Status::Ok();
  });
  for (int k = 0; k < 1000; ++k) s.Tick(0.001 * k);
  EXPECT_EQ(s.ticks(), 1000);
  EXPECT_EQ(slow, 100);
  EXPECT_EQ(camera, 30);
  ASSERT_GE(trace.size(), 4u);
  EXPECT_EQ(trace[0], "r");
  EXPECT_EQ(trace[1], "u");
  EXPECT_EQ(trace[2], "w");
  EXPECT_EQ(trace[3], "r");
  const auto times = s.task_times();
  ASSERT_EQ(times.size(), 4u);
  EXPECT_EQ(times[0].name, "read");
  EXPECT_EQ(times[0].calls, 1000);
}

TEST(Scheduler, CountsFaultsAndKeepsTheFirst) {
  Scheduler s(0.001);
  int n = 0;
  s.Add("ctrl", Stage::kUpdate, 1000, [&](double, double) {
    return ++n % 2 == 0 ? core::Status{core::StatusCode::kFault, "torque limit"}
                        : core::Status::Ok();
  });
  for (int k = 0; k < 10; ++k) s.Tick(0.001 * k);
  EXPECT_EQ(s.faults(), 5);
  EXPECT_EQ(s.first_fault(), "ctrl: torque limit");
}

TEST(Scheduler, RefusesRatesAboveTheBaseRateAndBadPeriods) {
  Scheduler s(0.001);
  const auto ok = [](double, double) { return core::Status::Ok(); };
  EXPECT_THROW(s.Add("fast", Stage::kRead, 2000, ok), core::UserError);
  EXPECT_THROW(s.Add("zero", Stage::kRead, 0, ok), core::UserError);
  EXPECT_THROW(Scheduler(0.0), core::UserError);
  EXPECT_THROW(Scheduler(-1.0), core::UserError);
}

}  // namespace
}  // namespace omniumi::runtime
