#include "sim/ft_calibration.h"

#include <cmath>
#include <numbers>

#include "control/joint_impedance.h"
#include "control/kinematics.h"
#include "control/robot_model.h"
#include "sim/loop.h"
#include "sim/model.h"
#include "sim/mujoco_errors.h"
#include "sim/mujoco_hal.h"
#include "sim/scene.h"
#include "sim/sensor_models.h"

namespace omniumi::sim {
namespace {

// Ten wrist configurations around the home pose that point the gripper in distinct directions
// (down, forward, back, both sides, up-tilted, rolled) without touching the table.
std::vector<Eigen::VectorXd> PoseTable(const Eigen::VectorXd& home, int n, std::uint64_t seed) {
  const double table[10][4] = {// q4, q5, q6, q7 offsets from home
                               {0, 0, 0, 0},          {0, 0, -0.97, 0},      {0, 0, 1.03, 0},
                               {0, 1.2, 0, 0},        {0, -1.2, 0, 0},       {0, 1.5, -0.57, 0.6},
                               {0, -1.5, 0.63, -0.6}, {0.3, 0, -0.67, -1.6}, {0.75, 0, 1.33, 1.2},
                               {0, 2.5, 0, 1.2}};
  std::vector<Eigen::VectorXd> out;
  core::Rng rng(seed, 0, "ft_calibration_poses");
  for (int k = 0; k < n; ++k) {
    Eigen::VectorXd q = home;
    for (int j = 0; j < 4; ++j) {
      q[3 + j] += k < 10 ? table[k][j] : rng.Uniform(-1.0, 1.0) * (j == 0 ? 0.5 : 1.2);
    }
    out.push_back(q);
  }
  return out;
}

}  // namespace

FtCalibrationResult RunFtCalibration(const FtCalibrationOptions& o,
                                     const std::function<void(int, int)>& progress) {
  if (o.poses < 6)
    throw core::UserError("--poses: need at least 6 static poses, got " + std::to_string(o.poses));
  if (!(o.seconds_per_pose > 0.0) || !(o.move_seconds > 0.0) || !(o.settle_seconds >= 0.0)) {
    throw core::UserError("--seconds-per-pose: must be > 0");
  }
  const SensorProfile profile =
      LoadSensorProfile(o.profile_path.empty() ? DefaultSensorProfilePath() : o.profile_path);
  const SceneConfig cfg = ResolveScene("arm_home");
  const ArmConfig& arm = *cfg.arm;
  InstallMujocoHandlers();
  ModelPtr m = LoadModel(cfg.mjcf_path);
  DataPtr d = MakeData(m.get());
  ScopedMujocoContext ctx(cfg.mjcf_path);
  mj_resetDataKeyframe(m.get(), d.get(), mj_name2id(m.get(), mjOBJ_KEY, cfg.keyframe.c_str()));
  mj_forward(m.get(), d.get());

  const auto robot = control::RobotModel::FromUrdfFile(arm.urdf, arm.base_link, arm.tip_link);
  control::KinematicsData kin(robot);
  MujocoArm hw(m.get(), d.get(), arm.joints, arm.actuators, cfg.mjcf_path);
  control::JointImpedanceController::Spec spec;
  spec.stiffness = Eigen::Map<const Eigen::VectorXd>(arm.stiffness.data(), 7);
  spec.damping = Eigen::Map<const Eigen::VectorXd>(arm.damping.data(), 7);
  spec.tau_rate_limit = arm.tau_rate_limit;
  control::JointImpedanceController ctrl(robot, spec);
  SimForceTorqueSensor ft(m.get(), d.get(), profile.ft, o.seed, 0, cfg.mjcf_path);

  // Sensor mount on the flange (models/ft_sensor/ft_sensor.xml): 15.7 mm along z, rotated 30 deg.
  Eigen::Isometry3d T_flange_sensor = Eigen::Isometry3d::Identity();
  T_flange_sensor.linear() =
      Eigen::AngleAxisd(std::numbers::pi / 6, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T_flange_sensor.translation() << 0, 0, 0.0157;

  // Ground truth beyond the sensing plane, for the report.
  FtCalibrationResult res;
  {
    const int root = RequireId(m.get(), mjOBJ_BODY, "ft_tool", cfg.mjcf_path);
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (int b = 0; b < m->nbody; ++b) {
      int a = b;
      while (a > 0 && a != root) a = m->body_parentid[a];
      if (a != root) continue;
      res.truth.mass += m->body_mass[b];
      c += m->body_mass[b] * Eigen::Vector3d(d->xipos + 3 * b);
    }
    c /= res.truth.mass;
    const Eigen::Isometry3d site = SitePose(d.get(), ft.site());
    res.truth.com = site.inverse() * c;
    res.truth.force_bias = ft.bias().head<3>();
    res.truth.torque_bias = ft.bias().tail<3>();
  }

  hal::ArmState state;
  hal::ArmCommand cmd;
  state.Resize(7);
  cmd.Resize(7);
  Eigen::VectorXd q_from = Eigen::Map<const Eigen::VectorXd>(arm.home.data(), 7), q_to = q_from;
  double move_start = 0.0;
  Loop loop(m.get(), d.get());
  loop.Add("arm.read", Stage::kRead, 1000, [&](double t, double) { return hw.Read(t, &state); });
  loop.Add("arm.move", Stage::kUpdate, 1000, [&](double t, double) {
    const double s = std::clamp((t - move_start) / o.move_seconds, 0.0, 1.0);
    const double w = 0.5 - 0.5 * std::cos(std::numbers::pi * s);
    (void)ctrl.SetTarget(q_from + w * (q_to - q_from), Eigen::VectorXd::Zero(7));
    return ctrl.Update(t, state, &cmd);
  });
  loop.Add("arm.write", Stage::kWrite, 1000, [&](double t, double) { return hw.Write(t, cmd); });

  const auto poses = PoseTable(q_from, o.poses, o.seed);
  sensors::PayloadIdentifier id;
  std::vector<Eigen::Matrix3d> R_pose;
  hal::WrenchSample w;
  for (int k = 0; k < o.poses; ++k) {
    if (progress) progress(k, o.poses);
    q_from = q_to;
    q_to = poses[static_cast<size_t>(k)];
    move_start = d->time;
    loop.Run(o.move_seconds + o.settle_seconds);
    core::Vector6d mean = core::Vector6d::Zero();
    Eigen::Matrix3d R_mean = Eigen::Matrix3d::Zero();
    const long n = std::lround(o.seconds_per_pose / loop.dt());
    for (long i = 0; i < n; ++i) {
      loop.Tick();
      (void)ft.Read(d->time, &w);
      control::ForwardKinematics(robot, kin, state.q);
      const Eigen::Matrix3d R = (kin.tip_pose * T_flange_sensor).linear();
      mean += w.w / static_cast<double>(n);
      R_mean += R / static_cast<double>(n);
      res.samples.push_back({k, d->time, w.w, core::Vector6d::Zero()});
      res.contacts += d->ncon;
    }
    // Project the averaged orientation back onto SO(3).
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(R_mean, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Eigen::Matrix3d R = svd.matrixU() * svd.matrixV().transpose();
    R_pose.push_back(R);
    id.AddPose(R, mean);
    res.raw_means.push_back(mean);
  }
  res.identified = id.Solve();
  res.rms_residual = id.rms_residual();
  for (auto& s : res.samples) {
    const Eigen::Matrix3d& R = R_pose[static_cast<size_t>(s.pose)];
    s.compensated = s.raw - sensors::PayloadWrench(res.identified, R, {0, 0, -9.81});
  }
  for (int k = 0; k < o.poses; ++k) {
    res.compensated_means.push_back(
        res.raw_means[static_cast<size_t>(k)] -
        sensors::PayloadWrench(res.identified, R_pose[static_cast<size_t>(k)], {0, 0, -9.81}));
  }
  auto spread = [&](const std::vector<core::Vector6d>& v) {
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
    for (const auto& x : v) {
      lo = lo.cwiseMin(x.head<3>());
      hi = hi.cwiseMax(x.head<3>());
    }
    return Eigen::Vector3d(hi - lo);
  };
  res.raw_spread = spread(res.raw_means);
  res.compensated_spread = spread(res.compensated_means);
  return res;
}

}  // namespace omniumi::sim
