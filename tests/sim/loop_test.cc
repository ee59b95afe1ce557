#include "sim/loop.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "common/mujoco_test.h"
#include "core/status.h"
#include "sim/model.h"

namespace omniumi::sim {
namespace {

ModelPtr Pendulum() {
  return LoadModelFromString(
      "<mujoco><option timestep='0.001'/><worldbody><body><joint name='j' type='hinge' axis='0 1 "
      "0'/>"
      "<geom type='capsule' fromto='0 0 0 0 0 -0.3' size='0.02'/></body></worldbody>"
      "<actuator><motor joint='j' name='m'/></actuator></mujoco>");
}

class LoopTest : public testing::MujocoTest {};

TEST_F(LoopTest, TasksFireAtTheirRatesInStageOrder) {
  auto m = Pendulum();
  auto d = MakeData(m.get());
  Loop loop(m.get(), d.get());
  std::vector<std::string> trace;
  int fast = 0, slow = 0;
  loop.Add("write", Stage::kWrite, 1000, [&](double, double) {
    trace.push_back("w");
    return core::Status::Ok();
  });
  loop.Add("update", Stage::kUpdate, 100, [&](double t, double dt) {
    EXPECT_NEAR(dt, 0.01, 1e-12);
    EXPECT_NEAR(std::fmod(t + 1e-9, 0.01), 0.0, 1e-6);
    ++slow;
    trace.push_back("u");
    return core::Status::Ok();
  });
  loop.Add("read", Stage::kRead, 1000, [&](double, double) {
    ++fast;
    trace.push_back("r");
    return core::Status::Ok();
  });
  loop.Run(1.0);
  EXPECT_EQ(loop.ticks(), 1000);
  EXPECT_EQ(fast, 1000);
  EXPECT_EQ(slow, 100);
  ASSERT_GE(trace.size(), 4u);
  EXPECT_EQ(trace[0], "r");
  EXPECT_EQ(trace[1], "u");
  EXPECT_EQ(trace[2], "w");
  EXPECT_EQ(trace[3], "r");
  EXPECT_NEAR(d->time, 1.0, 1e-9);
}

TEST_F(LoopTest, RatesThatDoNotDivideThePhysicsRateKeepTheirLongRunRate) {
  auto m = Pendulum();
  auto d = MakeData(m.get());
  Loop loop(m.get(), d.get());
  std::vector<long> ticks;
  loop.Add("camera", Stage::kUpdate, 30.0, [&](double, double) {
    ticks.push_back(loop.ticks());
    return core::Status::Ok();
  });
  loop.Run(2.0);
  ASSERT_EQ(ticks.size(), 60u);
  for (size_t i = 1; i < ticks.size(); ++i) {
    const long gap = ticks[i] - ticks[i - 1];
    EXPECT_TRUE(gap == 33 || gap == 34) << gap;
  }
}

TEST_F(LoopTest, RatesOutsideTheRangeAreRejected) {
  auto m = Pendulum();
  auto d = MakeData(m.get());
  Loop loop(m.get(), d.get());
  auto noop = [](double, double) { return core::Status::Ok(); };
  EXPECT_THROW(loop.Add("too_fast", Stage::kUpdate, 2000.0, noop), core::UserError);
  EXPECT_THROW(loop.Add("zero", Stage::kUpdate, 0.0, noop), core::UserError);
}

TEST_F(LoopTest, FaultsAreCountedWithTheFirstMessage) {
  auto m = Pendulum();
  auto d = MakeData(m.get());
  Loop loop(m.get(), d.get());
  loop.Add("ctrl", Stage::kUpdate, 1000, [](double, double) {
    return core::Status(core::StatusCode::kFault, "non-finite state");
  });
  loop.Run(0.01);
  EXPECT_EQ(loop.faults(), 10);
  EXPECT_EQ(loop.first_fault(), "ctrl: non-finite state");
}

TEST_F(LoopTest, ControlWrittenBeforeTheStepActsInIt) {
  auto m = Pendulum();
  auto d = MakeData(m.get());
  Loop loop(m.get(), d.get());
  loop.Add("torque", Stage::kWrite, 1000, [&](double, double) {
    d->ctrl[0] = 1.0;
    return core::Status::Ok();
  });
  loop.Tick();
  EXPECT_GT(d->qvel[0], 0.0);
}

}  // namespace
}  // namespace omniumi::sim
