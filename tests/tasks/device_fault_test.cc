// Device faults injected by the simulated F/T (sensor profile ft.faults, the ft_fault_* task
// parameters): each is flagged by the hardware-shared monitor in the observation and counted in
// the record; what would make the wrench unusable (dropout, NaN/Inf, a stuck reading) stops the
// episode safely once it outlasts ft.monitor.stop_after_s; no non-finite value reaches the
// observation or the actuators at any point.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "sensors/wrench_monitor.h"
#include "tasks/ref_policies.h"
#include "tasks/registry.h"
#include "tasks/task.h"

namespace omniumi::tasks {
namespace {

// Runs the episode to its end, one policy action per observation, calling watch on each
// observation first; every action must be accepted. Stops at the first failed check.
template <typename Watch>
EpisodeResult Drive(Episode& ep, Policy& policy, Watch&& watch) {
  while (!ep.done()) {
    const TaskObservation& obs = ep.Observe();
    watch(obs);
    const ActionChunk chunk = policy.Act(obs);
    EXPECT_EQ(chunk.size(), 1u);
    const std::string why = chunk.empty() ? "no action" : ep.Step(chunk[0]);
    EXPECT_EQ(why, "");
    if (!why.empty() || ::testing::Test::HasFailure()) break;
  }
  return ep.Finish();
}

// The record after injected faults: never a non-finite or out-of-range control (MuJoCo warns of
// bad controls, the loop counts non-OK statuses of the controllers); then either a safe stop
// named after its device, or no stop and the fault carried in the observation.
void ExpectSafe(const EpisodeResult& r, const Task& task, bool stops, bool flagged,
                const std::string& device) {
  EXPECT_EQ(r.metrics.at("mujoco_warnings"), 0.0);
  EXPECT_EQ(r.metrics.at("controller_faults"), 0.0);
  if (stops) {
    EXPECT_EQ(r.outcome, "device_fault") << r.reason;
    EXPECT_FALSE(r.success);
    EXPECT_EQ(r.reason.rfind(device + " ", 0), 0u) << r.reason;
    EXPECT_NE(r.reason.find("stopped"), std::string::npos) << r.reason;
    EXPECT_LT(r.sim_seconds, task.max_seconds());
  } else {
    EXPECT_NE(r.outcome, "device_fault") << r.reason;
    EXPECT_TRUE(flagged) << "the observation never carried the fault";
  }
}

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
  const EpisodeResult r = Drive(ep, *policy, [&](const TaskObservation& obs) {
    EXPECT_TRUE(obs.frame.wrench.allFinite()) << "t " << obs.t;
    flagged = flagged || obs.frame.status[sensors::kWrench].faults != 0;
  });
  EXPECT_GT(r.metrics.at("ft_fault_events"), 0.0);
  EXPECT_GT(r.metrics.at(c.metric), 0.0) << c.metric;
  ExpectSafe(r, *task, c.stops, flagged, "F/T");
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

// Gripper motor faults (profile gripper.faults, the gripper_fault_* task parameters): encoder
// glitches and current spikes are flagged in the observation's gripper status and counted in
// the record; short ones are ridden through on the last good reading, one that outlasts
// gripper.monitor.stop_after_s stops the episode safely.
struct GripperCase {
  int kind;            // gripper_fault_kind
  const char* metric;  // the monitor's count it must raise
  double duration_s;
  bool stops;
};

class GripperFaultKinds : public ::testing::TestWithParam<GripperCase> {};

TEST_P(GripperFaultKinds, AreFlaggedAndTheCommandStaysSafe) {
  const GripperCase& c = GetParam();
  auto task = MakeTask("bottle_pick_place");
  auto policy = MakeReferencePolicy("ref-grasp-force");
  ApplyParam(*task, *policy, "gripper_fault_rate_hz=2");
  ApplyParam(*task, *policy, "gripper_fault_kind=" + std::to_string(c.kind));
  ApplyParam(*task, *policy, "gripper_fault_duration_s=" + std::to_string(c.duration_s));
  Episode ep(*task, 11, *policy);
  policy->Reset(11);
  bool flagged = false;
  const EpisodeResult r = Drive(ep, *policy, [&](const TaskObservation& obs) {
    EXPECT_TRUE(std::isfinite(obs.gripper_width)) << "t " << obs.t;
    EXPECT_TRUE(std::isfinite(obs.frame.gripper.grasp_force)) << "t " << obs.t;
    flagged = flagged || obs.frame.status[sensors::kGripper].faults != 0;
  });
  EXPECT_GT(r.metrics.at("gripper_fault_events"), 0.0);
  EXPECT_GT(r.metrics.at(c.metric), 0.0) << c.metric;
  ExpectSafe(r, *task, c.stops, flagged, "gripper");
}

std::string GripperKindName(const ::testing::TestParamInfo<GripperCase>& info) {
  const std::string kind = info.param.kind == 1 ? "EncoderGlitch" : "CurrentSpike";
  return kind + (info.param.stops ? "Long" : "Short");
}

INSTANTIATE_TEST_SUITE_P(EachKind, GripperFaultKinds,
                         ::testing::Values(GripperCase{1, "gripper_faults_jump", 0.01, false},
                                           GripperCase{2, "gripper_faults_spike", 0.01, false},
                                           GripperCase{1, "gripper_faults_jump", 0.5, true},
                                           GripperCase{2, "gripper_faults_spike", 0.5, true}),
                         GripperKindName);

TEST(GripperFaultKinds, AStopWhileSettlingSaysSo) {
  auto task = MakeTask("bottle_pick_place");
  auto policy = MakeReferencePolicy("ref-grasp-force");
  ApplyParam(*task, *policy, "gripper_fault_rate_hz=1000");  // from the first milliseconds on
  ApplyParam(*task, *policy, "gripper_fault_kind=2");
  ApplyParam(*task, *policy, "gripper_fault_duration_s=60");
  const EpisodeResult r = task->Run(*policy, 11);
  EXPECT_EQ(r.outcome, "device_fault");
  EXPECT_NE(r.reason.find("gripper spike from t = -"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("while settling"), std::string::npos) << r.reason;
}

TEST(GripperFaultKinds, WithoutInjectionTheRecordHasNoGripperFaultCounts) {
  auto task = MakeTask("bottle_pick_place");
  auto policy = MakeReferencePolicy("ref-grasp-force");
  const EpisodeResult r = task->Run(*policy, 11);
  EXPECT_EQ(r.metrics.count("gripper_fault_events"), 0u);
  EXPECT_EQ(r.metrics.count("gripper_faults_jump"), 0u);
  // Nor does the hub's freshness check flag anything on a clean run.
  EXPECT_EQ(r.metrics.count("stale_observations_wrench"), 0u);
  EXPECT_EQ(r.metrics.count("hub_bursts"), 0u);
  EXPECT_TRUE(r.success) << r.outcome << ": " << r.reason;
}

// Tracking loss and hub latency bursts: the frame holds the newest sample it has, the hub's
// freshness check flags the modality stale in the observation, and the record counts the
// observations that held a stale modality. Neither stops the episode (the arm runs on its own
// joint encoders), and nothing non-finite reaches the policy.
struct LinkCase {
  const char* param;     // the rate parameter
  const char* extra;     // a second parameter
  const char* stale;     // the stale_observations_ metric it must raise
  const char* injected;  // the injection count
};

class LinkFaults : public ::testing::TestWithParam<LinkCase> {};

std::string LinkKindName(const ::testing::TestParamInfo<LinkCase>& info) {
  switch (info.param.injected[0]) {
    case 't':
      return "TrackerLoss";
    case 'h':
      return "HubBurst";
    default:
      return "HubDrops";
  }
}

TEST_P(LinkFaults, AreFlaggedStaleAndHeld) {
  const LinkCase& c = GetParam();
  auto task = MakeTask("bottle_pick_place");
  auto policy = MakeReferencePolicy("ref-grasp-force");
  ApplyParam(*task, *policy, std::string(c.param) + (c.injected[0] == 's' ? "=1" : "=2"));
  ApplyParam(*task, *policy, c.extra);
  Episode ep(*task, 12, *policy);
  policy->Reset(12);
  bool flagged = false;
  const EpisodeResult r = Drive(ep, *policy, [&](const TaskObservation& obs) {
    EXPECT_TRUE(obs.frame.wrench.allFinite()) << "t " << obs.t;
    EXPECT_TRUE(obs.frame.tcp_relative.matrix().allFinite()) << "t " << obs.t;
    for (const auto& st : obs.frame.status) flagged = flagged || (st.faults & sensors::kFaultStale);
  });
  EXPECT_TRUE(flagged);
  EXPECT_GT(r.metrics.at(c.injected), 0.0);
  EXPECT_GT(r.metrics.at(c.stale), 0.0) << c.stale;
  EXPECT_NE(r.outcome, "device_fault") << r.reason;
  EXPECT_EQ(r.metrics.at("mujoco_warnings"), 0.0);
  EXPECT_EQ(r.metrics.at("controller_faults"), 0.0);
}

INSTANTIATE_TEST_SUITE_P(
    EachKind, LinkFaults,
    ::testing::Values(LinkCase{"tracker_loss_rate_hz", "tracker_loss_duration_s=0.3",
                               "stale_observations_trajectory", "tracker_losses"},
                      LinkCase{"hub_burst_rate_hz", "hub_burst_latency_s=0.1",
                               "stale_observations_wrench", "hub_bursts"},
                      // Every sample of every link dropped: stale from the start, nothing new.
                      LinkCase{"hub_drop_probability", "hub_drop_probability=1",
                               "stale_observations_gripper", "stale_observations_tactile_left"}),
    LinkKindName);

// Camera frame drops: no frame is delivered while a drop lasts; the observation keeps the frame
// taken before and flags it stale once it is 5 periods old; the record counts both.
TEST(CameraDrops, AreFlaggedStaleAndTheFrameBeforeIsKept) {
  auto task = MakeTask("bottle_pick_place");
  auto policy = MakeReferencePolicy("ref-grasp-force");
  ApplyParam(*task, *policy, "camera_drop_rate_hz=2");
  ApplyParam(*task, *policy, "camera_drop_duration_s=0.5");
  RunOptions o;
  o.fisheye = o.depth = true;  // taken, never rendered: nobody reads the pixels
  Episode ep(*task, 13, *policy, o);
  policy->Reset(13);
  bool flagged_fisheye = false, flagged_depth = false;
  double oldest = 0.0;
  const EpisodeResult r = Drive(ep, *policy, [&](const TaskObservation& obs) {
    ASSERT_NE(obs.fisheye, nullptr);
    ASSERT_NE(obs.depth, nullptr);
    flagged_fisheye = flagged_fisheye || obs.fisheye_faults == sensors::kFaultStale;
    flagged_depth = flagged_depth || obs.depth_faults == sensors::kFaultStale;
    // A stale flag means an old frame, and an old frame a stale flag.
    const double age = obs.frame.t - obs.fisheye->stamp;
    oldest = std::max(oldest, age);
    EXPECT_EQ(obs.fisheye_faults != 0, age > 5.0 / 30.0 + 1e-9) << "t " << obs.t << " age " << age;
  });
  EXPECT_TRUE(flagged_fisheye);
  EXPECT_TRUE(flagged_depth);
  EXPECT_GT(oldest, 0.3);
  EXPECT_GT(r.metrics.at("camera_drop_events"), 0.0);
  EXPECT_GT(r.metrics.at("camera_frames_dropped"), 10.0);
  EXPECT_GT(r.metrics.at("stale_observations_fisheye"), 0.0);
  EXPECT_GT(r.metrics.at("stale_observations_depth"), 0.0);
  EXPECT_NE(r.outcome, "device_fault") << r.reason;
}

TEST(CameraDrops, WithoutDropsNoFrameIsStale) {
  auto task = MakeTask("bottle_pick_place");
  auto policy = MakeReferencePolicy("ref-grasp-force");
  RunOptions o;
  o.fisheye = o.depth = true;
  Episode ep(*task, 13, *policy, o);
  policy->Reset(13);
  const EpisodeResult r = Drive(ep, *policy, [&](const TaskObservation& obs) {
    EXPECT_EQ(obs.fisheye_faults, 0u) << "t " << obs.t;
    EXPECT_EQ(obs.depth_faults, 0u) << "t " << obs.t;
  });
  EXPECT_EQ(r.metrics.count("camera_frames_dropped"), 0u);
}

}  // namespace
}  // namespace omniumi::tasks
