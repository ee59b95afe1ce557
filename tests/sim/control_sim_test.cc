// The hardware-shared controllers driving the MuJoCo arm and gripper through the hal devices,
// in the one loop (read -> update -> write -> mj_step), as on hardware.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/mujoco_test.h"
#include "control/bilateral_gripper.h"
#include "control/execution.h"
#include "control/hybrid_impedance.h"
#include "control/kinematics.h"
#include "control/virtual_target.h"
#include "sim/bilateral_rig.h"
#include "sim/loop.h"
#include "sim/model.h"
#include "sim/mujoco_errors.h"
#include "sim/mujoco_hal.h"
#include "sim/scene.h"

namespace omniumi::sim {
namespace {

// TCP of the gripper on the flange: F/T sensor (15.7 mm) + gripper tcp site (105 mm) along z.
Eigen::Isometry3d FlangeToTcp() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() << 0, 0, 0.0157 + 0.105;
  return T;
}

class ArmRig {
 public:
  ArmRig()
      : cfg_(ResolveScene("arm_home")),
        m_(LoadModel(cfg_.mjcf_path)),
        d_(MakeData(m_.get())),
        robot_(control::RobotModel::FromUrdfFile(cfg_.arm->urdf, cfg_.arm->base_link,
                                                 cfg_.arm->tip_link)),
        arm_(m_.get(), d_.get(), cfg_.arm->joints, cfg_.arm->actuators, cfg_.mjcf_path),
        loop_(m_.get(), d_.get()) {
    robot_.AppendToolFrame(FlangeToTcp());
    mj_resetDataKeyframe(m_.get(), d_.get(), mj_name2id(m_.get(), mjOBJ_KEY, "home"));
    mj_forward(m_.get(), d_.get());
    state_.Resize(7);
    cmd_.Resize(7);
    tcp_ = RequireId(m_.get(), mjOBJ_SITE, "tcp", "arm_home");
    table_ = RequireId(m_.get(), mjOBJ_GEOM, "table", "arm_home");
  }
  Eigen::Vector3d Tcp() const { return SitePose(d_.get(), tcp_).translation(); }
  // Sum of the normal forces of all contacts with the table (N).
  double TableNormalForce() const {
    double f = 0.0;
    for (int i = 0; i < d_->ncon; ++i) {
      const mjContact& c = d_->contact[i];
      if (c.geom1 != table_ && c.geom2 != table_) continue;
      mjtNum wrench[6];
      mj_contactForce(m_.get(), d_.get(), i, wrench);
      f += wrench[0];
    }
    return f;
  }

  SceneConfig cfg_;
  ModelPtr m_;
  DataPtr d_;
  control::RobotModel robot_;
  MujocoArm arm_;
  Loop loop_;
  hal::ArmState state_;
  hal::ArmCommand cmd_;
  int tcp_ = -1, table_ = -1;
};

class ControlSim : public testing::MujocoTest {};

TEST_F(ControlSim, UrdfTcpMatchesTheMjcfTcpSite) {
  ArmRig rig;
  control::KinematicsData kin(rig.robot_);
  control::ForwardKinematics(rig.robot_, kin,
                             Eigen::Map<const Eigen::VectorXd>(rig.cfg_.arm->home.data(), 7));
  EXPECT_LT((kin.tip_pose.translation() - rig.Tcp()).norm(), 1e-9);
}

TEST_F(ControlSim, HybridImpedanceTracksAFigureEightAt0p1MetresPerSecond) {
  ArmRig rig;
  control::HybridImpedanceController::Spec spec;
  spec.rot_stiffness = Eigen::Vector3d::Constant(150.0);
  spec.joint_damping = Eigen::VectorXd::Constant(7, 2.0);
  spec.joint_stiffness = Eigen::VectorXd::Constant(7, 2.0);
  control::HybridImpedanceController ctrl(rig.robot_, spec);
  const Eigen::Vector3d c = rig.Tcp();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  {
    control::KinematicsData kin(rig.robot_);
    control::ForwardKinematics(rig.robot_, kin,
                               Eigen::Map<const Eigen::VectorXd>(rig.cfg_.arm->home.data(), 7));
    pose = kin.tip_pose;
  }
  // Figure eight in the y-z plane: y = A sin(wt), z = A/2 sin(2wt); peak speed A w sqrt(2).
  const double A = 0.1, w = 0.1 / (A * std::numbers::sqrt2);
  const Eigen::Vector3d stiffness = Eigen::Vector3d::Constant(3000.0);
  double sq = 0.0, peak_speed = 0.0;
  long n = 0;
  Eigen::Vector3d desired = c;
  rig.loop_.Add("read", Stage::kRead, 1000,
                [&](double t, double) { return rig.arm_.Read(t, &rig.state_); });
  rig.loop_.Add("hybrid", Stage::kUpdate, 1000, [&](double t, double) {
    desired = c + Eigen::Vector3d(0, A * std::sin(w * t), 0.5 * A * std::sin(2 * w * t));
    core::Vector6d twist = core::Vector6d::Zero();
    twist.head<3>() << 0, A * w * std::cos(w * t), A * w * std::cos(2 * w * t);
    peak_speed = std::max(peak_speed, twist.head<3>().norm());
    Eigen::Isometry3d target = pose;
    target.translation() = desired;
    (void)ctrl.SetTarget(target, stiffness, twist);
    return ctrl.Update(t, rig.state_, &rig.cmd_);
  });
  rig.loop_.Add("write", Stage::kWrite, 1000,
                [&](double t, double) { return rig.arm_.Write(t, rig.cmd_); });
  const double period = 2 * std::numbers::pi / w;
  rig.loop_.Run(period + 1.0, [&] {
    if (rig.d_->time < 1.0) return;
    sq += (rig.Tcp() - desired).squaredNorm();
    ++n;
  });
  const double rms = std::sqrt(sq / static_cast<double>(n));
  std::printf("figure eight: peak speed %.3f m/s, RMS tracking error %.2f mm over %.1f s\n",
              peak_speed, 1e3 * rms, period);
  EXPECT_NEAR(peak_speed, 0.1, 1e-3);
  EXPECT_LT(rms, 5e-3);
  EXPECT_EQ(rig.loop_.faults(), 0);
  EXPECT_EQ(DataWarningCount(rig.d_.get()), 0);
}

TEST_F(ControlSim, VirtualTargetPushOf8NewtonsGives8NewtonsOnTheTable) {
  ArmRig rig;
  control::HybridImpedanceController::Spec spec;
  spec.rot_stiffness = Eigen::Vector3d::Constant(150.0);
  spec.joint_damping = Eigen::VectorXd::Constant(7, 2.0);
  control::HybridImpedanceController ctrl(rig.robot_, spec);
  control::StiffnessSchedule schedule(
      {2000.0, 300.0, 10.0, control::StiffnessSchedule::Shape::kExponential});
  control::KinematicsData kin(rig.robot_);
  control::ForwardKinematics(rig.robot_, kin,
                             Eigen::Map<const Eigen::VectorXd>(rig.cfg_.arm->home.data(), 7));
  const Eigen::Isometry3d start = kin.tip_pose;
  // The fingertips reach 47 mm beyond the TCP: the reference is the TCP on the surface.
  const double z_touch = 0.047;
  const Eigen::Vector3d f_contact(0, 0, 8.0);  // table pushes up with 8 N
  rig.loop_.Add("read", Stage::kRead, 1000,
                [&](double t, double) { return rig.arm_.Read(t, &rig.state_); });
  rig.loop_.Add("vt", Stage::kUpdate, 1000, [&](double t, double) {
    Eigen::Isometry3d ref = start;
    const double s = std::min(t / 3.0, 1.0);  // descend over 3 s, then press
    ref.translation().z() = start.translation().z() + s * (z_touch - start.translation().z());
    const Eigen::Vector3d f = t < 3.0 ? Eigen::Vector3d::Zero() : f_contact;
    (void)ctrl.SetTarget(control::ComputeVirtualTarget(schedule, ref, f));
    return ctrl.Update(t, rig.state_, &rig.cmd_);
  });
  rig.loop_.Add("write", Stage::kWrite, 1000,
                [&](double t, double) { return rig.arm_.Write(t, rig.cmd_); });
  double sum = 0.0, lo = 1e9, hi = -1e9;
  long n = 0;
  rig.loop_.Run(6.0, [&] {
    if (rig.d_->time < 5.0) return;
    const double f = rig.TableNormalForce();
    sum += f;
    lo = std::min(lo, f);
    hi = std::max(hi, f);
    ++n;
  });
  const double mean = sum / static_cast<double>(n);
  std::printf(
      "virtual-target push: commanded 8 N, steady table force %.2f N (min %.2f, max %.2f), k_z "
      "%.0f N/m\n",
      mean, lo, hi, schedule.Stiffness(8.0));
  EXPECT_NEAR(mean, 8.0, 1.0);
  EXPECT_GT(lo, 7.0);
  EXPECT_LT(hi, 9.0);
  EXPECT_EQ(DataWarningCount(rig.d_.get()), 0);
}

// The same 8 N virtual-target push through each execution path: the admittance path uses the
// F/T wrench (tared before contact, rotated to the base frame) as f_ext.
class ExecutionPaths : public testing::MujocoTestWithParam<control::ExecutionPath> {};

TEST_P(ExecutionPaths, VirtualTargetPushThroughEachPath) {
  ArmRig rig;
  control::ExecutionSpecs specs;
  specs.hybrid.rot_stiffness = Eigen::Vector3d::Constant(150.0);
  specs.hybrid.joint_damping = Eigen::VectorXd::Constant(7, 2.0);
  specs.cartesian.rot_stiffness = Eigen::Vector3d::Constant(150.0);
  specs.cartesian.filter_alpha = 0.01;
  auto exec = control::MakeExecution(GetParam(), rig.robot_, specs);
  control::StiffnessSchedule schedule(
      {2000.0, 300.0, 10.0, control::StiffnessSchedule::Shape::kExponential});
  control::KinematicsData kin(rig.robot_);
  control::ForwardKinematics(rig.robot_, kin,
                             Eigen::Map<const Eigen::VectorXd>(rig.cfg_.arm->home.data(), 7));
  const Eigen::Isometry3d start = kin.tip_pose;
  MujocoForceTorque ft(rig.m_.get(), rig.d_.get(), "ft_force", "ft_torque", "arm_home");
  const int ft_site = RequireId(rig.m_.get(), mjOBJ_SITE, "ft_site", "arm_home");
  hal::WrenchSample w;
  Eigen::Vector3d tare = Eigen::Vector3d::Zero(), f_ext = Eigen::Vector3d::Zero();
  rig.loop_.Add("read", Stage::kRead, 1000, [&](double t, double) {
    (void)ft.Read(t, &w);
    // MuJoCo's force sensor gives the force the tool exerts on the sensor, in the site frame:
    // the external force on the tool is the change of its negative, in the base frame.
    const Eigen::Vector3d f_world = -(SitePose(rig.d_.get(), ft_site).linear() * w.w.head<3>());
    if (t < 2.5) tare = f_world;
    f_ext = f_world - tare;
    return rig.arm_.Read(t, &rig.state_);
  });
  rig.loop_.Add("exec", Stage::kUpdate, 1000, [&](double t, double) {
    Eigen::Isometry3d ref = start;
    const double s = std::min(t / 3.0, 1.0);
    ref.translation().z() = start.translation().z() + s * (0.047 - start.translation().z());
    const Eigen::Vector3d f = t < 3.0 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(0, 0, 8.0);
    const auto vt = control::ComputeVirtualTarget(schedule, ref, f);
    (void)exec->SetTarget(vt.pose, vt.stiffness);
    return exec->Update(t, rig.state_, f_ext, &rig.cmd_);
  });
  rig.loop_.Add("write", Stage::kWrite, 1000,
                [&](double t, double) { return rig.arm_.Write(t, rig.cmd_); });
  double sum = 0.0, ft_sum = 0.0;
  long n = 0;
  rig.loop_.Run(7.0, [&] {
    if (rig.d_->time < 6.0) return;
    sum += rig.TableNormalForce();
    ft_sum += f_ext.z();
    ++n;
  });
  const double mean = sum / static_cast<double>(n);
  std::printf("%s path: commanded 8 N, table force %.2f N, F/T f_ext z %.2f N\n",
              control::ExecutionPathName(GetParam()), mean, ft_sum / static_cast<double>(n));
  EXPECT_FALSE(exec->faulted());
  EXPECT_EQ(DataWarningCount(rig.d_.get()), 0);
  // The F/T reading (tared) agrees with the contact force whatever the path.
  EXPECT_NEAR(ft_sum / static_cast<double>(n), mean, 0.3);
  EXPECT_NEAR(mean, 8.0, 1.0);
}

INSTANTIATE_TEST_SUITE_P(Paths, ExecutionPaths,
                         ::testing::Values(control::ExecutionPath::kHybrid,
                                           control::ExecutionPath::kCartesian,
                                           control::ExecutionPath::kAdmittance),
                         [](const auto& p) {
                           return std::string(control::ExecutionPathName(p.param));
                         });

class ExecutionPathNames : public testing::MujocoTest {};

TEST_F(ExecutionPathNames, ParseAndReject) {
  EXPECT_EQ(control::ParseExecutionPath("admittance"), control::ExecutionPath::kAdmittance);
  EXPECT_THROW(control::ParseExecutionPath("force"), core::UserError);
}

control::BilateralGripper::Spec BilateralSpec() {
  return LoadBilateralSpec(std::string(OMNIUMI_SOURCE_DIR) + "/models/gripper/bilateral.yaml");
}

TEST_F(ControlSim, BilateralSlaveTracksTheMasterWithin1mmInFreeMotion) {
  BilateralRig rig(
      "handheld_free", BilateralSpec(),
      {0.5, 0.01, [](double t) { return 0.15 + 0.1 * std::sin(2 * std::numbers::pi * 0.25 * t); }});
  double worst = 0.0;
  rig.Run(8.0, [&] {
    if (rig.data()->time < 1.0) return;
    const double target_width =
        rig.params().width_open - rig.params().r_g * 10.0 * rig.master().motor_angle;
    worst = std::max(worst, std::abs(rig.slave().width - target_width));
  });
  std::printf("bilateral free motion: worst slave width error %.3f mm\n", 1e3 * worst);
  EXPECT_LT(worst, 1e-3);
  EXPECT_EQ(DataWarningCount(rig.data()), 0);
}

TEST_F(ControlSim, BilateralMasterRendersOneOverATimesTheSlaveTorqueOnARigidGrasp) {
  BilateralRig rig("handheld_block", BilateralSpec(),
                   {0.5, 0.01, [](double t) { return std::min(0.4, 0.1 * t); }});  // squeeze, hold
  double rendered = 0, slave = 0;
  long n = 0;
  rig.Run(7.0, [&] {
    if (rig.data()->time < 6.0) return;
    rendered += rig.rendered_torque();  // N m on the trigger
    slave += rig.slave_torque();        // N m of the slave motor
    ++n;
  });
  rendered /= static_cast<double>(n);
  slave /= static_cast<double>(n);
  std::printf(
      "bilateral rigid grasp: slave %.4f N m, master renders %.4f N m, ratio %.3f (1/a = 0.2); "
      "width %.1f mm\n",
      slave, rendered, -rendered / slave, 1e3 * rig.slave().width);
  EXPECT_GT(slave, 0.05);                // really squeezing the block
  EXPECT_LT(rig.slave().width, 0.0405);  // fingers on the 40 mm block
  EXPECT_NEAR(-rendered, slave / 5.0, 0.05 * slave / 5.0);
  EXPECT_EQ(DataWarningCount(rig.data()), 0);
}

// A fitted device's twin: section reaches the rig's slave gripper: a motor 1.5x as strong as the
// driver believes squeezes the block harder for the same commands, and friction written into the
// finger slides is in the model.
TEST_F(ControlSim, BilateralRigRunsOnAFittedDevice) {
  const auto squeeze = [](const TwinParams* twin) {
    BilateralRig rig("handheld_block", BilateralSpec(),
                     {0.5, 0.01, [](double t) { return std::min(0.4, 0.1 * t); }}, twin);
    double force = 0.0;
    long n = 0;
    rig.Run(7.0, [&] {
      if (rig.data()->time < 6.0) return;
      force += rig.grasp_force();
      ++n;
    });
    EXPECT_EQ(DataWarningCount(rig.data()), 0);
    return force / static_cast<double>(n);
  };
  TwinParams device;
  device.values["gripper.k_tau"] = 0.3;
  device.values["gripper.coulomb_N"] = 0.2;
  const double nominal = squeeze(nullptr), strong = squeeze(&device);
  std::printf("bilateral rigid grasp: %.2f N nominal, %.2f N with k_tau 0.3\n", nominal, strong);
  EXPECT_GT(nominal, 1.0);
  EXPECT_GT(strong, 1.2 * nominal);
  BilateralRig rig("handheld_free", BilateralSpec(), {}, &device);
  const int j = mj_name2id(rig.model(), mjOBJ_JOINT, "finger_left");
  ASSERT_GE(j, 0);
  EXPECT_DOUBLE_EQ(rig.model()->dof_frictionloss[rig.model()->jnt_dofadr[j]], 0.2);
}

}  // namespace
}  // namespace omniumi::sim
