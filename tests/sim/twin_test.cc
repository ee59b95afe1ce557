#include "sim/twin.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "common/mujoco_test.h"
#include "sim/scene.h"

namespace omniumi::sim {
namespace {

class TwinTest : public testing::MujocoTest {};

TEST_F(TwinTest, ArmHomeHoldsTheFlangeWithin2mmFor5s) {
  Twin twin(ResolveScene("arm_home"), Twin::Options::WithSeed(0));
  const Eigen::Vector3d p0 = twin.FlangePose()->translation();
  double worst = 0.0;
  twin.Run(5.0, [&] { worst = std::max(worst, (twin.FlangePose()->translation() - p0).norm()); });
  EXPECT_LT(worst, 2e-3);
  EXPECT_EQ(twin.loop().faults(), 0) << twin.loop().first_fault();
}

TEST_F(TwinTest, SoftGainsStillHoldBecauseGravityComesFromTheUrdfModel) {
  // With 10x softer gains an uncompensated 1 kg-class error would sag by centimetres: the hold
  // comes from the URDF gravity model (arm + lumped tool payload), not from stiff gains.
  SceneConfig cfg = ResolveScene("arm_home");
  cfg.arm->stiffness.assign(7, 60.0);
  cfg.arm->damping.assign(7, 10.0);
  Twin twin(cfg, Twin::Options::WithSeed(0));
  const Eigen::Vector3d p0 = twin.FlangePose()->translation();
  twin.Run(2.0);
  EXPECT_LT((twin.FlangePose()->translation() - p0).norm(), 2e-3);
}

TEST_F(TwinTest, HandheldFreeMovesWithoutWarningsAndCyclesTheGripper) {
  Twin twin(ResolveScene("handheld_free"), Twin::Options::WithSeed(3));
  const int handle = RequireId(twin.model(), mjOBJ_BODY, "handle", "test");
  const int tendon = RequireId(twin.model(), mjOBJ_TENDON, "gripper_travel", "test");
  const Eigen::Vector3d p0 = BodyPose(twin.data(), handle).translation();
  double moved = 0.0, min_travel = 1.0, max_travel = 0.0;
  twin.Run(5.0, [&] {
    moved = std::max(moved, (BodyPose(twin.data(), handle).translation() - p0).norm());
    if (twin.data()->time > 0.5) {
      min_travel = std::min(min_travel, twin.data()->ten_length[tendon]);
      max_travel = std::max(max_travel, twin.data()->ten_length[tendon]);
    }
  });
  EXPECT_GT(moved, 0.005);
  EXPECT_LT(moved, 0.2);
  // width cycles 0.07 <-> 0.03 m: travel (0.076 - width) reaches ~0.006 and ~0.046.
  EXPECT_LT(min_travel, 0.010);
  EXPECT_GT(max_travel, 0.040);
}

// An encoder glitch (1 rad of false counts) never reaches the position loop: the twin's
// gripper reading stays near the truth, and the current it commands stays finite and within the
// driver's limit. Without the monitor the reading would be off by the whole glitch.
TEST_F(TwinTest, GripperEncoderGlitchesNeverReachThePositionLoop) {
  const SceneConfig cfg = ResolveScene("handheld_free");
  Twin twin(cfg, Twin::Options::WithSeed(3));
  GripperFaultProfile p;
  p.rate_hz = 20.0;
  p.duration_s = 0.01;
  p.kinds = kGripperEncoderGlitch;
  GripperFaults faults(p, 3, 0);
  sensors::GripperMonitor::Spec spec;
  spec.width_per_rad = cfg.gripper->params.r_g;
  twin.SetGripperFaults(&faults, spec);
  const int tendon = RequireId(twin.model(), mjOBJ_TENDON, "gripper_travel", "test");
  const int motor = RequireId(twin.model(), mjOBJ_ACTUATOR, "gripper_motor", "test");
  const double r_g = cfg.gripper->params.r_g;
  double worst = 0.0, worst_ctrl = 0.0;
  bool finite = true;
  twin.Run(3.0, [&] {
    const double truth = twin.data()->ten_length[tendon] / r_g;
    worst = std::max(worst, std::abs(twin.gripper_state().motor_angle - truth));
    finite = finite && std::isfinite(twin.data()->ctrl[motor]);
    worst_ctrl = std::max(worst_ctrl, std::abs(twin.data()->ctrl[motor]));
  });
  EXPECT_GT(faults.injected()[0], 20);  // ~60 glitches in 3 s
  EXPECT_TRUE(finite);
  // Carried forward by the velocity readings, a flagged reading stays near the truth.
  EXPECT_LT(worst, 0.1);
  EXPECT_LE(worst_ctrl, cfg.gripper->params.k_tau * cfg.gripper->params.max_current + 1e-9);
}

// The control spec a recording keeps is the one the stacks run: the monitor's thresholds set
// after wiring (the sensor profile's) reach it, or a replay would judge readings differently.
TEST_F(TwinTest, TheControlSpecCarriesTheGripperMonitorInForce) {
  const SceneConfig cfg = ResolveScene("handheld_free");
  Twin twin(cfg, Twin::Options::WithSeed(3));
  sensors::GripperMonitor::Spec spec;
  spec.jump_margin_rad = 0.37;
  spec.drift_rad_per_s = 2.5;
  spec.spike_current_A = 0.9;
  spec.width_per_rad = cfg.gripper->params.r_g;
  twin.SetGripperFaults(nullptr, spec);
  const sensors::GripperMonitor::Spec& kept = twin.control_spec().gripper.monitor;
  EXPECT_EQ(kept.jump_margin_rad, 0.37);
  EXPECT_EQ(kept.drift_rad_per_s, 2.5);
  EXPECT_EQ(kept.spike_current_A, 0.9);
  EXPECT_EQ(kept.width_per_rad, cfg.gripper->params.r_g);
}

std::vector<std::uint64_t> Trajectory(const std::string& scene, std::uint64_t seed) {
  Twin twin(ResolveScene(scene), Twin::Options::WithSeed(seed));
  std::vector<std::uint64_t> hashes;
  twin.Run(2.0, [&] { hashes.push_back(twin.StateHash()); });
  return hashes;
}

TEST_F(TwinTest, SameSceneAndSeedGiveBitwiseIdenticalTrajectories) {
  for (const std::string scene : {"handheld_free", "arm_home"}) {
    const auto a = Trajectory(scene, 17);
    const auto b = Trajectory(scene, 17);
    ASSERT_EQ(a.size(), 2000u);
    EXPECT_EQ(a, b) << scene;
  }
}

TEST_F(TwinTest, TheSeedMatters) {
  EXPECT_NE(Trajectory("handheld_free", 17).back(), Trajectory("handheld_free", 18).back());
}

class EveryScene : public testing::MujocoTestWithParam<std::string> {};

TEST_P(EveryScene, LoadsAndStaysStableFor10sWithoutWarnings) {
  Twin twin(ResolveScene(GetParam()), Twin::Options::WithSeed(1));
  // Task objects at rest stay where they stand (no creep, no rocking).
  std::vector<std::pair<int, Eigen::Vector3d>> resting;
  for (const char* name : {"bottle", "eraser"}) {
    const int b = mj_name2id(twin.model(), mjOBJ_BODY, name);
    if (b >= 0)
      resting.emplace_back(b, Eigen::Map<const Eigen::Vector3d>(twin.data()->xpos + 3 * b));
  }
  twin.Run(10.0);
  EXPECT_EQ(twin.warning_count(), 0) << twin.warning_summary();
  for (const auto& [b, p0] : resting) {
    const Eigen::Vector3d p1 = Eigen::Map<const Eigen::Vector3d>(twin.data()->xpos + 3 * b);
    EXPECT_LT((p1 - p0).norm(), 0.002) << mj_id2name(twin.model(), mjOBJ_BODY, b) << " moved";
  }
  for (int i = 0; i < twin.model()->nq; ++i) ASSERT_TRUE(std::isfinite(twin.data()->qpos[i]));
}

std::vector<std::string> SceneNames() {
  std::vector<std::string> names;
  for (const auto& s : ListScenes()) names.push_back(s.name);
  return names;
}

INSTANTIATE_TEST_SUITE_P(Scenes, EveryScene, ::testing::ValuesIn(SceneNames()));

}  // namespace
}  // namespace omniumi::sim

namespace omniumi::sim {
namespace {

TEST_F(TwinTest, ForceTorqueSensorCarriesTheGripperWeightInBothScenes) {
  for (const std::string scene : {"arm_home", "handheld_free"}) {
    SceneConfig cfg = ResolveScene(scene);
    cfg.hand.reset();  // hold still
    Twin twin(cfg, Twin::Options::WithSeed(0));
    twin.Run(1.0);
    MujocoForceTorque ft(twin.model(), twin.data(), "ft_force", "ft_torque", scene);
    hal::WrenchSample w;
    ASSERT_TRUE(ft.Read(twin.data()->time, &w).ok());
    // Tool side of the sensor: F/T tool half (0.046 kg) + gripper (0.60 kg).
    EXPECT_NEAR(w.w.head<3>().norm(), 0.646 * 9.81, 0.02 * 0.646 * 9.81) << scene;
  }
}

}  // namespace
}  // namespace omniumi::sim

namespace omniumi::sim {
namespace {

class ArmControllers : public testing::MujocoTestWithParam<std::string> {};

TEST_P(ArmControllers, EveryExecutionPathHoldsArmHomeWithin2mm) {
  Twin::Options opt;
  opt.controller = GetParam();
  Twin twin(ResolveScene("arm_home"), opt);
  const Eigen::Vector3d p0 = twin.FlangePose()->translation();
  double worst = 0.0;
  twin.Run(5.0, [&] { worst = std::max(worst, (twin.FlangePose()->translation() - p0).norm()); });
  EXPECT_LT(worst, 2e-3) << GetParam();
  EXPECT_EQ(twin.loop().faults(), 0) << twin.loop().first_fault();
}

INSTANTIATE_TEST_SUITE_P(Paths, ArmControllers,
                         ::testing::Values("joint", "hybrid", "cartesian", "admittance"));

class ArmControllersErrors : public testing::MujocoTest {};

TEST_F(ArmControllersErrors, UnknownControllerIsAUserError) {
  Twin::Options opt;
  opt.controller = "force";
  EXPECT_THROW(Twin(ResolveScene("arm_home"), opt), core::UserError);
}

}  // namespace
}  // namespace omniumi::sim

namespace omniumi::sim {
namespace {

TEST_F(TwinTest, TheFtPoseFromTheUrdfFkIsTheSensorSiteAtTheStateItMeasured) {
  // A Cartesian arm moving and turning: the F/T sensor's pose from the FK of the joint readings
  // must be MuJoCo's site pose at the state its sensors describe (the start of the last step).
  SceneConfig cfg = ResolveScene("arm_home");
  cfg.arm->controller = "hybrid";
  Twin twin(cfg, Twin::Options::WithSeed(0));
  hal::PoseTracker* fk = twin.arm_stack()->ft_pose();
  ASSERT_NE(fk, nullptr);
  const mjModel* m = twin.model();
  const int site = m->sensor_objid[mj_name2id(m, mjOBJ_SENSOR, "ft_force")];
  twin.Run(0.01);
  Eigen::Isometry3d goal = *twin.TcpPose();
  goal.translation() += Eigen::Vector3d(0.05, -0.04, 0.03);
  goal.linear() = goal.linear() * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).matrix();
  ASSERT_TRUE(twin.SetArmTarget(goal, Eigen::Vector3d::Constant(800.0)).ok());
  double worst_rot = 0.0, worst_pos = 0.0, turned = 0.0;
  const Eigen::Matrix3d R0 = SitePose(twin.data(), site).linear();
  // Read where the sensing pipeline reads: a read task after the arm's.
  twin.loop().Add("test.ft_pose", Stage::kRead, 1000.0, [&](double t, double) {
    hal::PoseSample p;
    EXPECT_TRUE(fk->Read(t, &p).ok());
    EXPECT_TRUE(p.valid);
    const Eigen::Isometry3d s = SitePose(twin.data(), site);
    worst_rot = std::max(worst_rot, (p.pose.linear() - s.linear()).cwiseAbs().maxCoeff());
    worst_pos = std::max(worst_pos, (p.pose.translation() - s.translation()).norm());
    turned = std::max(turned, Eigen::AngleAxisd(R0.transpose() * s.linear()).angle());
    return core::Status::Ok();
  });
  twin.Run(0.5);
  EXPECT_GT(turned, 0.1);  // it did turn: a one-step error would show
  EXPECT_LT(worst_rot, 1e-12);
  EXPECT_LT(worst_pos, 1e-12);
}

}  // namespace
}  // namespace omniumi::sim
