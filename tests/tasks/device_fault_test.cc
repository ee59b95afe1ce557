// Device faults injected by the simulated F/T (sensor profile ft.faults, the ft_fault_* task
// parameters): each is flagged by the hardware-shared monitor in the observation and counted in
// the record; what would make the wrench unusable (dropout, NaN/Inf, a stuck reading) stops the
// episode safely once it outlasts ft.monitor.stop_after_s; no non-finite value reaches the
// observation or the actuators at any point.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "sensors/wrench_monitor.h"
#include "tasks/ref_policies.h"
#include "tasks/registry.h"
#include "tasks/task.h"

namespace omniumi::tasks {
namespace {

struct FaultCase {
  int kind;            // ft_fault_kind
  const char* metric;  // the monitor's count it must raise
  bool stops;          // the episode must end as device_fault
};

class FtFaults : public ::testing::TestWithParam<FaultCase> {};

TEST_P(FtFaults, AreFlaggedAndTheCommandStaysSafe) {
  const FaultCase& c = GetParam();
  auto task = MakeTask("nested_cup_release");
  auto policy = MakeReferencePolicy("ref-tactile");
  ApplyParam(*task, *policy, "ft_fault_rate_hz=1");
  ApplyParam(*task, *policy, "ft_fault_kind=" + std::to_string(c.kind));
  ApplyParam(*task, *policy, "ft_fault_duration_s=0.3");
  Episode ep(*task, 11, *policy);
  policy->Reset(11);
  bool flagged = false;
  int steps = 0;
  while (!ep.done()) {
    const TaskObservation& obs = ep.Observe();
    ASSERT_TRUE(obs.frame.wrench.allFinite()) << "t " << obs.t;
    flagged = flagged || obs.frame.status[sensors::kWrench].faults != 0;
    const ActionChunk chunk = policy->Act(obs);
    ASSERT_EQ(chunk.size(), 1u);
    ASSERT_EQ(ep.Step(chunk[0]), "");
    ++steps;
  }
  const EpisodeResult r = ep.Finish();
  EXPECT_GT(r.metrics.at("ft_fault_events"), 0.0);
  EXPECT_GT(r.metrics.at(c.metric), 0.0) << c.metric;
  // Never a non-finite or out-of-range control: MuJoCo warns of bad controls, the loop counts
  // non-OK statuses of the controllers.
  EXPECT_EQ(r.metrics.at("mujoco_warnings"), 0.0);
  EXPECT_EQ(r.metrics.at("controller_faults"), 0.0);
  if (c.stops) {
    EXPECT_EQ(r.outcome, "device_fault") << r.reason;
    EXPECT_FALSE(r.success);
    EXPECT_NE(r.reason.find("stopped"), std::string::npos) << r.reason;
    EXPECT_LT(r.sim_seconds, task->max_seconds());
  } else {
    EXPECT_NE(r.outcome, "device_fault") << r.reason;
    EXPECT_TRUE(flagged) << "the observation never carried the fault";
  }
}

std::string KindName(const ::testing::TestParamInfo<FaultCase>& info) {
  static const char* const kKinds[] = {"",           "Dropout", "NanOrInf",
                                       "Saturation", "Stuck",   "BiasJump"};
  return kKinds[info.param.kind];
}

INSTANTIATE_TEST_SUITE_P(EachKind, FtFaults,
                         ::testing::Values(FaultCase{1, "ft_faults_stale", true},
                                           FaultCase{2, "ft_faults_non_finite", true},
                                           FaultCase{3, "ft_faults_saturated", false},
                                           FaultCase{4, "ft_faults_stuck", true},
                                           FaultCase{5, "ft_faults_jump", false}),
                         KindName);

TEST(FtFaults, WithoutInjectionTheRecordHasNoFaultCounts) {
  auto task = MakeTask("nested_cup_release");
  auto policy = MakeReferencePolicy("ref-tactile");
  const EpisodeResult r = task->Run(*policy, 11);
  EXPECT_EQ(r.metrics.count("ft_fault_events"), 0u);
  EXPECT_NE(r.outcome, "device_fault");
}

TEST(FtFaults, SameSeedSameFaults) {
  auto task = MakeTask("nested_cup_release");
  auto policy = MakeReferencePolicy("ref-tactile");
  ApplyParam(*task, *policy, "ft_fault_rate_hz=5");
  ApplyParam(*task, *policy, "ft_fault_kind=3");
  const EpisodeResult a = task->Run(*policy, 4);
  const EpisodeResult b = task->Run(*policy, 4);
  EXPECT_EQ(a.metrics, b.metrics);
  EXPECT_EQ(a.outcome, b.outcome);
}

}  // namespace
}  // namespace omniumi::tasks
