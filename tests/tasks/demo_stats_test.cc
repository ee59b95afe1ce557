// Demonstration statistics: each one read from constructed demonstration traces (no physics), the
// file's format and its checks, and (integration) the committed file recomputed from its training
// seeds, so a change that moves a demonstration fails here until the file is remade.
#include "tasks/demo_stats.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/status.h"
#include "tasks/ref_policies.h"

namespace omniumi::tasks {
namespace {

// A bottle grasp: closing at 4 mm a period onto a 60 mm bottle, the stall, the regulation 3 mm
// inside with the pads 0.4 mm compressed, the lift (z up 0.16 m), the release.
DemoTrace BottleTrace() {
  DemoTrace tr;
  double cmd = 0.076, w = 0.076, z = 0.0;
  for (int k = 0; k < 80; ++k) {
    DemoStep s;
    s.t = 0.1 * k;
    if (k < 10) {
      w = cmd;  // free closing: the fingers follow
      cmd -= 0.004;
    } else if (k < 15) {
      w = 0.060;  // blocked by the bottle; the command goes on in
      cmd = std::max(cmd - 0.004, 0.057);
    } else {
      w = 0.0596;  // held: compressed 0.4 mm, commanded 3 mm inside the stall width
      cmd = 0.057;
      if (k >= 25) z = std::min(0.16, z + 0.02);
    }
    if (k >= 70) cmd = 0.076;  // released
    s.width = w;
    s.command = cmd;
    s.T_start_tcp.translation() = Eigen::Vector3d(0, 0, z);
    s.action.w_g = cmd;
    tr.push_back(s);
  }
  return tr;
}

TEST(DemoStats, TheBottleSqueezesAreReadFromTheStallAndTheCarry) {
  const BottleSqueeze b = BottleSqueezeOf(BottleTrace());
  EXPECT_NEAR(b.measured, 0.0004, 1e-12);  // 60 mm at the stall, 59.6 mm in the air
  EXPECT_NEAR(b.command, 0.003, 1e-12);    // commanded 57 mm in the air
  // Without a lift there is no carry to read.
  DemoTrace flat = BottleTrace();
  for (auto& s : flat) s.T_start_tcp.translation().z() = 0.0;
  EXPECT_TRUE(std::isnan(BottleSqueezeOf(flat).measured));
  EXPECT_TRUE(GraspStalled(0.060, 0.060, 0.057));
  EXPECT_FALSE(GraspStalled(0.060, 0.062, 0.057));  // still closing
  EXPECT_FALSE(GraspStalled(0.060, 0.060, 0.059));  // the command is not inside yet
}

TEST(DemoStats, TheCupOpeningIsTheCommandInForceWhenTheInnerCupDropped) {
  DemoTrace tr;
  for (int k = 0; k < 100; ++k) {
    DemoStep s;
    s.t = 0.1 * k;
    s.command = 0.05 + 0.00005 * k;  // the command now: the last action's
    s.action.w_g = 0.05 + 0.00005 * (k + 1);
    tr.push_back(s);
  }
  // Dropped at 5.03 s: the action sent at 5.0 s (5.05 mm over the start) was in force.
  EXPECT_NEAR(CupReleaseOpeningOf(tr, 5.03), 0.00005 * 51, 1e-12);
  EXPECT_TRUE(std::isnan(CupReleaseOpeningOf(tr, -1.0)));  // never dropped
}

TEST(DemoStats, ThePressDepthIsVerticalBelowTheCommandWhileThePadPresses) {
  // A board tilted 10 deg about x (start frame = base frame); the TCP sits 2 mm along the
  // normal behind its command while the F/T reads the full predicted force; lateral lag along
  // the board drops out.
  const double tilt = 10.0 * M_PI / 180.0;
  const Eigen::Vector3d n(0, -std::sin(tilt), std::cos(tilt));
  const Eigen::Vector3d along(0, std::cos(tilt), std::sin(tilt));
  DemoTrace tr;
  for (int k = 0; k < 40; ++k) {
    DemoStep s;
    s.t = 0.1 * k;
    s.force = Eigen::Vector3d(0.1, 0.2, 0.3);  // the tare: weight and bias in the air
    const Eigen::Vector3d cmd = Eigen::Vector3d(0.5, 0, 0.2) + 0.01 * k * along;
    s.action.d = cmd;
    s.T_start_tcp.translation() = cmd;
    if (k >= 10) {
      s.action.f = 10.0 * n;
      s.T_start_tcp.translation() = cmd - 0.002 * n - 0.005 * along;  // behind it, and lagging
      if (k >= 15) s.force += (k < 35 ? 10.0 : 2.0) * n;              // pressing; lifting off at 35
    }
    tr.push_back(s);
  }
  EXPECT_NEAR(PressDepthOf(tr), 0.002 / std::cos(tilt), 1e-12);
  for (auto& s : tr) s.force = Eigen::Vector3d(0.1, 0.2, 0.3);  // never touches the board
  EXPECT_TRUE(std::isnan(PressDepthOf(tr)));
}

TEST(DemoStats, TheFileRoundTripsAndItsChecksNameTheKey) {
  DemoStats s;
  s.seed = 123;
  s.episodes = 4;
  s.stats = DemoStatisticKeys();
  double v = 0.001;
  for (auto& st : s.stats) {
    st.value = v;
    st.lo = v / 2;
    st.hi = 2 * v;
    st.episodes = 4;
    v += 0.001;
  }
  const std::string text = FormatDemoStats(s, "omniumi demo-stats --seed 123 --episodes 4");
  const DemoStats back = ParseDemoStats(text, "x.yaml");
  EXPECT_EQ(back.seed, 123u);
  EXPECT_EQ(back.episodes, 4);
  for (const auto& st : s.stats) EXPECT_EQ(back.Get(st.key), st.value) << st.key;
  EXPECT_THROW((void)back.Get("no_such_key"), core::UserError);

  const auto expect_error = [&](std::string bad, const std::string& needle) {
    try {
      (void)ParseDemoStats(bad, "x.yaml");
      ADD_FAILURE() << "accepted: " << needle;
    } catch (const core::UserError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  std::string t = text;
  t.replace(t.find("policy: ref-tactile"), 19, "policy: ref-no-tactile");
  expect_error(t, "cup_release_opening_m.from.policy");
  t = text;
  t.erase(t.find("  whiteboard_press_depth_m:"));
  expect_error(t, "whiteboard_press_depth_m");
  t = text;
  t.replace(t.find("value: 0.001"), 12, "value: 0.009");
  expect_error(t, "must lie between lo and hi");
  expect_error(text + "extra: 1\n", "extra");
}

TEST(DemoStats, TheModalityFreePoliciesTakeTheirDefaultsFromTheFile) {
  const DemoStats& d = DefaultDemoStats();
  EXPECT_EQ(MakeReferencePolicy("ref-no-grasp-force")->params().Get("squeeze_m"),
            d.Get("bottle_measured_squeeze_m"));
  EXPECT_EQ(MakeReferencePolicy("ref-demo-command")->params().Get("squeeze_m"),
            d.Get("bottle_command_squeeze_m"));
  EXPECT_EQ(MakeReferencePolicy("ref-no-tactile")->params().Get("opening_m"),
            d.Get("cup_release_opening_m"));
  EXPECT_EQ(MakeReferencePolicy("ref-no-wrench")->params().Get("press_depth_m"),
            d.Get("whiteboard_press_depth_m"));
}

// The committed file is what its command computes now: on its own training seeds, every value to
// the file's nine digits. When a change moves a demonstration this fails; remake the file with the
// command its header names and say so (the modality-free policies' defaults move with it).
TEST(DemoStats, TheCommittedFileIsRecomputedFromItsTrainingSeeds) {
  const DemoStats& file = DefaultDemoStats();
  const DemoStats now = ComputeDemoStats(file.seed, file.episodes, 2);
  ASSERT_EQ(now.stats.size(), file.stats.size());
  for (std::size_t i = 0; i < now.stats.size(); ++i) {
    const auto& a = now.stats[i];
    const auto& b = file.stats[i];
    EXPECT_EQ(a.key, b.key);
    EXPECT_NEAR(a.value, b.value, 1e-8 * std::abs(b.value) + 1e-15) << a.key;
    EXPECT_NEAR(a.lo, b.lo, 1e-8 * std::abs(b.lo) + 1e-15) << a.key;
    EXPECT_NEAR(a.hi, b.hi, 1e-8 * std::abs(b.hi) + 1e-15) << a.key;
    EXPECT_EQ(a.episodes, b.episodes) << a.key;
  }
}

}  // namespace
}  // namespace omniumi::tasks
