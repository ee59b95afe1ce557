// The cup task's reference policies read only what their names allow: ref-no-tactile's command
// is the same whatever the marker fields say, opens by its demonstrated opening and holds;
// ref-tactile stops loosening where the markers step and tightens by its margin. Driven with
// constructed observations (no physics), so each check is about the policy alone.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "tasks/demo_stats.h"
#include "tasks/ref_policies.h"
#include "tasks/task.h"

namespace omniumi::tasks {
namespace {

constexpr double kStartWidth = 0.05;  // m, the start-up squeeze's command

// The width the policy commands each 10 Hz period for 20 s; the gripper follows its command,
// held `deflection(t)` beyond it (m), the grasp force estimate reads `force(t)` (N) and
// `markers(t)` is the pads' marker motion (m, each marker, both pads).
template <typename Markers, typename Force, typename Deflection>
std::vector<double> Commands(Policy& policy, Markers markers, Force force, Deflection deflection) {
  policy.Reset(3);
  std::vector<double> out;
  TaskObservation o;
  o.gripper_command = kStartWidth;
  o.gripper_width = kStartWidth + deflection(0.0);
  for (int k = 0; k <= 200; ++k) {
    o.t = 0.1 * k;
    o.frame.tactile_left.setConstant(markers(o.t));
    o.frame.tactile_right.setConstant(markers(o.t));
    o.frame.gripper.grasp_force = force(o.t);
    const ActionChunk c = policy.Act(o);
    EXPECT_EQ(c.size(), 1u);
    out.push_back(c.at(0).w_g);
    o.gripper_command = c.at(0).w_g;
    o.gripper_width = c.at(0).w_g + deflection(o.t + 0.1);
  }
  return out;
}
template <typename Markers>
std::vector<double> Commands(Policy& policy, Markers markers) {
  return Commands(
      policy, markers, [](double) { return 0.5; }, [](double) { return 1e-4; });
}

TEST(CupPolicies, WithoutTactileTheCommandIgnoresTheMarkersOpensByItsOpeningAndHolds) {
  auto p = MakeReferencePolicy("ref-no-tactile");
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 2e-4);
  const auto quiet = Commands(*p, [](double) { return 1e-4; });
  const auto noisy = Commands(*p, [&](double) { return u(rng); });
  const auto stepped = Commands(*p, [](double t) { return t < 3.0 ? 1e-4 : 2e-5; });
  EXPECT_EQ(quiet, noisy);
  EXPECT_EQ(quiet, stepped);
  // 0.5 mm/s of width, up to the demonstrations' opening (models/policies/demo_stats.yaml),
  // then held.
  EXPECT_NEAR(quiet[1] - quiet[0], 0.00005, 1e-12);
  for (std::size_t i = 1; i < quiet.size(); ++i) EXPECT_GE(quiet[i], quiet[i - 1]);
  const double opening = DefaultDemoStats().Get("cup_release_opening_m");
  // The first period's command is already one step (0.05 mm) open.
  const auto reached = static_cast<std::size_t>(std::ceil(opening / 0.00005 - 1e-9)) - 1;
  ASSERT_LT(reached, quiet.size());
  EXPECT_NEAR(quiet.back(), kStartWidth + opening, 1e-12);
  EXPECT_NEAR(quiet[reached], kStartWidth + opening, 1e-12);    // reached at 0.5 mm/s ...
  EXPECT_LT(quiet[reached - 1], kStartWidth + opening - 1e-9);  // ... and not before
}

TEST(CupPolicies, TheOpeningIsAParameter) {
  auto p = MakeReferencePolicy("ref-no-tactile");
  p->params().SetFromString("opening_m=0.003");
  EXPECT_NEAR(Commands(*p, [](double) { return 1e-4; }).back(), kStartWidth + 0.003, 1e-12);
}

TEST(CupPolicies, WithTactileTheMarkersStepStopsTheLoosening) {
  auto p = MakeReferencePolicy("ref-tactile");
  // The inner cup leaves at 3 s: the load on the pads falls to a fifth.
  const auto stepped = Commands(*p, [](double t) { return t < 3.0 ? 1e-4 : 2e-5; });
  const auto quiet = Commands(*p, [](double) { return 1e-4; });
  ASSERT_NE(stepped, quiet);  // it reads the markers
  // Loosening until the step, 0.3 mm tighter on it, then held.
  const double at_step = stepped[29];
  EXPECT_NEAR(at_step, kStartWidth + 30 * 0.00005, 1e-9);
  EXPECT_NEAR(stepped[30], at_step - 0.0003, 1e-9);
  EXPECT_EQ(stepped.back(), stepped[30]);
  // Without a step it keeps loosening (to the gripper's open width).
  EXPECT_GT(quiet.back(), stepped.back() + 0.005);
  // A slow fall of a few per cent per period is loosening, not the inner cup: no stop.
  const auto slow = Commands(*p, [](double t) { return 1e-4 * (1.0 - 0.02 * t); });
  EXPECT_EQ(slow, quiet);
}

// The detectors without tactile: the same step rule on the motor-current grasp force and on the
// fingers' deflection beyond the command; each reads only its own signal.
TEST(CupPolicies, WithoutTactileTheForceOrTheWidthStepStopsTheLoosening) {
  const auto markers = [](double t) { return t < 3.0 ? 1e-4 : 2e-5; };  // ignored by both
  const auto flat_force = [](double) { return 0.5; };
  const auto flat_deflection = [](double) { return 1e-4; };
  const auto force_step = [](double t) { return t < 3.0 ? 0.5 : 0.3; };
  const auto deflection_step = [](double t) { return t < 3.0 ? 1e-4 : 5e-5; };
  for (const char* name : {"ref-force-release", "ref-width-release"}) {
    auto p = MakeReferencePolicy(name);
    const bool force = std::string(name) == "ref-force-release";
    const auto quiet = Commands(*p, markers, flat_force, flat_deflection);
    const auto stepped = force ? Commands(*p, markers, force_step, flat_deflection)
                               : Commands(*p, markers, flat_force, deflection_step);
    const auto other = force ? Commands(*p, markers, flat_force, deflection_step)
                             : Commands(*p, markers, force_step, flat_deflection);
    EXPECT_EQ(other, quiet) << name << " reads the other signal";
    EXPECT_GT(quiet.back(), kStartWidth + 0.009) << name;  // no step: it keeps loosening
    ASSERT_NE(stepped, quiet) << name;
    EXPECT_NEAR(stepped[30], stepped[29] - 0.0003, 1e-9) << name;  // tightened on the step
    EXPECT_EQ(stepped.back(), stepped[30]) << name;                // and held
  }
  // A fall below the minimum step is noise, not the inner cup (0.04 N of 0.15 N).
  auto f = MakeReferencePolicy("ref-force-release");
  const auto small = Commands(
      *f, markers, [](double t) { return t < 3.0 ? 0.15 : 0.11; }, flat_deflection);
  EXPECT_EQ(small, Commands(
                       *f, markers, [](double) { return 0.15; }, flat_deflection));
}

}  // namespace
}  // namespace omniumi::tasks
