#include "sim/twin.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/rng.h"
#include "core/rotation.h"
#include "core/status.h"
#include "sim/mujoco_errors.h"

namespace omniumi::sim {

using core::UserError;

Twin::Twin(const SceneConfig& config, const Options& options) : config_(config) {
  InstallMujocoHandlers();
  model_ = options.models ? CopyModel(*options.models->Get(config.mjcf_path))
                          : LoadModel(config.mjcf_path);
  // A fitted device's parameters (gains file `twin:`) before anything reads the model.
  if (options.gains != nullptr && !options.gains->twin.empty()) {
    ApplyTwinParams(options.gains->twin, model_.get(), config.mjcf_path);
    const auto k = options.gains->twin.values.find("gripper.k_tau");
    if (k != options.gains->twin.values.end()) plant_k_tau_ = k->second;
    load_friction_ = LoadFriction(options.gains->twin);
  }
  data_ = MakeData(model_.get());
  const std::string where = config.yaml_path.empty() ? config.mjcf_path : config.yaml_path;
  ScopedMujocoContext ctx(config.mjcf_path);
  if (!config.keyframe.empty()) {
    const int key = mj_name2id(model_.get(), mjOBJ_KEY, config.keyframe.c_str());
    if (key < 0)
      throw UserError(where + ": keyframe: no keyframe named '" + config.keyframe + "' in " +
                      config.mjcf_path);
    mj_resetDataKeyframe(model_.get(), data_.get(), key);
  }
  mj_forward(model_.get(), data_.get());
  loop_ = std::make_unique<Loop>(model_.get(), data_.get());
  if (config.arm)
    WireArm(*config.arm, options.controller.empty() ? config.arm->controller : options.controller,
            options.gains);
  if (config.gripper) WireGripper(*config.gripper);
  if (config.hand) WireHand(*config.hand, options.seed);
  const WarningReport w = TakeMujocoWarnings();
  handler_warnings_ += w.count;
  if (!w.last.empty()) last_handler_warning_ = w.last;
}

void Twin::WireArm(const ArmConfig& arm, const std::string& controller, const Gains* gains) {
  const std::string& where = config_.yaml_path;
  robot_ = std::make_unique<control::RobotModel>(
      control::RobotModel::FromUrdfFile(arm.urdf, arm.base_link, arm.tip_link));
  if (static_cast<size_t>(robot_->nq()) != arm.joints.size()) {
    throw UserError(where + ": arm.joints: lists " + std::to_string(arm.joints.size()) +
                    " joints but the URDF chain " + arm.base_link + " -> " + arm.tip_link +
                    " has " + std::to_string(robot_->nq()));
  }
  arm_ = std::make_unique<MujocoArm>(model_.get(), data_.get(), arm.joints, arm.actuators,
                                     config_.mjcf_path);
  flange_site_ = RequireId(model_.get(), mjOBJ_SITE, arm.flange_site, config_.mjcf_path);
  for (const auto& name : arm.actuators)
    arm_actuators_.push_back(RequireId(model_.get(), mjOBJ_ACTUATOR, name, config_.mjcf_path));
  const auto n = static_cast<Eigen::Index>(robot_->nq());
  runtime::ArmStack::Spec spec;
  runtime::ArmStack::FtInput ft_input;
  bool have_ft = false;
  spec.controller = controller;
  spec.home = Eigen::Map<const Eigen::VectorXd>(arm.home.data(), n);
  spec.rate_hz = arm.rate_hz;
  if (controller == "joint") {
    spec.joint.stiffness = Eigen::Map<const Eigen::VectorXd>(arm.stiffness.data(), n);
    spec.joint.damping = Eigen::Map<const Eigen::VectorXd>(arm.damping.data(), n);
    spec.joint.tau_rate_limit = arm.tau_rate_limit;
  } else {
    spec.tool.translation() = Eigen::Map<const Eigen::Vector3d>(arm.tool_offset.data());
    const Eigen::Vector3d k_rot =
        Eigen::Map<const Eigen::Vector3d>(arm.rotational_stiffness.data());
    spec.execution.hybrid.rot_stiffness = k_rot;
    spec.execution.hybrid.joint_damping = Eigen::VectorXd::Constant(n, 2.0);
    spec.execution.hybrid.tau_rate_limit = arm.tau_rate_limit;
    if (gains != nullptr) ApplyGains(*gains, &spec.execution.hybrid);
    spec.execution.cartesian.rot_stiffness = k_rot;
    spec.execution.cartesian.tau_rate_limit = arm.tau_rate_limit;
    spec.cartesian_stiffness = Eigen::Map<const Eigen::Vector3d>(arm.cartesian_stiffness.data());
    // The F/T for the admittance path's external force and the sensing pipeline's
    // compensation. Its orientation comes from the URDF FK of the joint readings, as on the
    // robot; its mount on the tip link and the base's place in the world are read off the
    // model once, as a robot's calibration gives them.
    const mjModel* m = model_.get();
    if (mj_name2id(m, mjOBJ_SENSOR, "ft_force") >= 0 &&
        mj_name2id(m, mjOBJ_SENSOR, "ft_torque") >= 0) {
      ft_ = std::make_unique<MujocoForceTorque>(m, data_.get(), "ft_force", "ft_torque",
                                                config_.mjcf_path);
      const int ft_site = m->sensor_objid[mj_name2id(m, mjOBJ_SENSOR, "ft_force")];
      const int base = RequireId(m, mjOBJ_BODY, arm.base_link, config_.mjcf_path);
      const int tip = RequireId(m, mjOBJ_BODY, arm.tip_link, config_.mjcf_path);
      ft_input.sensor = ft_.get();
      ft_input.mount.T_world_base = BodyPose(data_.get(), base);
      ft_input.mount.T_tip_frame =
          BodyPose(data_.get(), tip).inverse() * SitePose(data_.get(), ft_site);
      // MuJoCo's sensors after mj_step describe the state at the start of that step.
      ft_input.mount.lag_s = m->opt.timestep;
      have_ft = true;
    }
  }
  control_spec_.urdf = arm.urdf;
  control_spec_.base_link = arm.base_link;
  control_spec_.tip_link = arm.tip_link;
  control_spec_.arm = spec;
  arm_stack_ = std::make_unique<runtime::ArmStack>(arm_.get(), robot_.get(), spec,
                                                   have_ft ? &ft_input : nullptr);
  arm_stack_->Register(&loop_->scheduler());
}

void Twin::WireGripper(const GripperConfig& g) {
  const mjModel* m = model_.get();
  const int act = RequireId(m, mjOBJ_ACTUATOR, g.actuator, config_.mjcf_path);
  const double gear = m->actuator_gear[6 * act];
  if (std::abs(gear * g.params.r_g - 1.0) > 1e-6) {
    throw UserError(g.params_file + ": r_g = " + std::to_string(g.params.r_g) +
                    " m does not match the MJCF motor gear " + std::to_string(gear) +
                    " (expected 1/r_g) in " + config_.mjcf_path);
  }
  MujocoGripper::Spec spec;
  spec.transmission = g.tendon;
  spec.is_tendon = true;
  spec.actuator = g.actuator;
  // The motor's own constant; the driver (position loop, grasp-force estimate) keeps the file's.
  // The MJCF's torque range is the driver's current limit times the file's constant: the same
  // current limit gives this motor's torque.
  spec.k_tau = plant_k_tau_ ? *plant_k_tau_ : g.params.k_tau;
  if (plant_k_tau_) ScaleTorqueRange(model_.get(), act, g.params.k_tau, spec.k_tau);
  spec.length_per_rad = g.params.r_g;
  spec.width_open = g.params.width_open;
  spec.width_per_rad = g.params.r_g;
  spec.load_friction = load_friction_;
  gripper_ = std::make_unique<MujocoGripper>(model_.get(), data_.get(), spec, config_.mjcf_path,
                                             model_.get());
  faulty_gripper_ = std::make_unique<FaultyGripper>(gripper_.get(), g.params.r_g);
  runtime::GripperStack::Spec gs;
  gs.controller.kp = g.kp;
  gs.controller.kd = g.kd;
  gs.controller.k_tau = g.params.k_tau;
  gs.controller.max_current = g.params.max_current;
  gs.rate_hz = g.rate_hz;
  gs.width_open = g.params.width_open;
  gs.r_g = g.params.r_g;
  gs.width_cycle_m = g.width_cycle_m;
  gs.cycle_period_s = g.cycle_period_s;
  gs.monitor.width_per_rad = g.params.r_g;
  control_spec_.gripper = gs;
  gripper_stack_ = std::make_unique<runtime::GripperStack>(faulty_gripper_.get(), gs);
  gripper_stack_->Register(&loop_->scheduler());
}

void Twin::SetGripperFaults(GripperFaults* faults, const sensors::GripperMonitor::Spec& monitor) {
  if (!gripper_stack_) return;
  faulty_gripper_->SetFaults(faults);
  gripper_stack_->SetMonitor(monitor);
  control_spec_.gripper.monitor = monitor;  // what a replay of the control log must run
}

void Twin::WireHand(const HandConfig& h, std::uint64_t seed) {
  const mjModel* m = model_.get();
  const int body = RequireId(m, mjOBJ_BODY, h.body, config_.mjcf_path);
  const int mocap = m->body_mocapid[body];
  if (mocap < 0)
    throw UserError(config_.yaml_path + ": hand.body: body '" + h.body + "' is not a mocap body");
  const Eigen::Vector3d p0 = Eigen::Map<const Eigen::Vector3d>(data_->mocap_pos + 3 * mocap);
  const double* q = data_->mocap_quat + 4 * mocap;
  const Eigen::Quaterniond q0(q[0], q[1], q[2], q[3]);
  // Random phases per axis and harmonic, seeded: the same seed gives the same path.
  core::Rng rng(seed, 0, "hand_motion");
  Eigen::Matrix<double, 6, 2> phase;
  for (int i = 0; i < 6; ++i) {
    for (int k = 0; k < 2; ++k) phase(i, k) = rng.Uniform(0.0, 2.0 * std::numbers::pi);
  }
  mjData* d = data_.get();
  loop_->Add("hand.motion", Stage::kWrite, h.rate_hz, [=](double t, double) {
    Eigen::Matrix<double, 6, 1> s;
    const double w = 2.0 * std::numbers::pi * h.frequency_hz;
    for (int i = 0; i < 6; ++i) {
      // Starts at rest at the keyframe pose: (1 - cos) ramps from zero.
      s[i] = 0.5 * (std::sin(w * t + phase(i, 0)) - std::sin(phase(i, 0))) +
             0.5 * (std::sin(1.7 * w * t + phase(i, 1)) - std::sin(phase(i, 1)));
    }
    const Eigen::Vector3d p = p0 + h.amplitude_m * s.head<3>();
    const Eigen::Quaterniond qt =
        q0 * Eigen::Quaterniond(core::ExpSO3(h.rotation_amplitude_rad * s.tail<3>()));
    for (int i = 0; i < 3; ++i) d->mocap_pos[3 * mocap + i] = p[i];
    d->mocap_quat[4 * mocap + 0] = qt.w();
    d->mocap_quat[4 * mocap + 1] = qt.x();
    d->mocap_quat[4 * mocap + 2] = qt.y();
    d->mocap_quat[4 * mocap + 3] = qt.z();
    return core::Status::Ok();
  });
}

void Twin::Run(double seconds, const std::function<void()>& after_tick) {
  ScopedMujocoContext ctx(config_.mjcf_path);
  if (arm_actuators_.empty()) {
    loop_->Run(seconds, after_tick);
  } else {
    const mjModel* m = model_.get();
    const mjData* d = data_.get();
    loop_->Run(seconds, [&] {
      // Torque saturation: any arm motor at (98 % of) its limit this tick.
      bool saturated = false;
      for (const int a : arm_actuators_) {
        const double lo = m->actuator_ctrlrange[2 * a], hi = m->actuator_ctrlrange[2 * a + 1];
        const double u = d->ctrl[a];
        if (m->actuator_ctrllimited[a] && (u >= 0.98 * hi || u <= 0.98 * lo)) saturated = true;
      }
      saturated_s_ = saturated ? saturated_s_ + m->opt.timestep : 0.0;
      longest_saturation_s_ = std::max(longest_saturation_s_, saturated_s_);
      if (after_tick) after_tick();
    });
  }
  const WarningReport w = TakeMujocoWarnings();
  handler_warnings_ += w.count;
  if (!w.last.empty()) last_handler_warning_ = w.last;
}

std::optional<Eigen::Isometry3d> Twin::FlangePose() const {
  if (flange_site_ < 0) return std::nullopt;
  return SitePose(data_.get(), flange_site_);
}

std::optional<Eigen::Isometry3d> Twin::TcpPose() {
  if (!arm_stack_) return std::nullopt;
  return arm_stack_->TcpPose();
}

core::Status Twin::SetArmTarget(const Eigen::Isometry3d& T_base_tcp,
                                const Eigen::Vector3d& stiffness) {
  if (!arm_stack_ || !arm_stack_->cartesian())
    throw UserError(config_.yaml_path +
                    ": the arm runs joint impedance; a Cartesian target needs "
                    "arm.controller hybrid, cartesian or admittance");
  return arm_stack_->SetTarget(T_base_tcp, stiffness);
}

std::uint64_t Twin::StateHash() const {
  const mjModel* m = model_.get();
  const mjData* d = data_.get();
  std::uint64_t h = core::Fnv1a(d->qpos, sizeof(mjtNum) * static_cast<size_t>(m->nq));
  h = core::Fnv1a(d->qvel, sizeof(mjtNum) * static_cast<size_t>(m->nv), h);
  return core::Fnv1a(&d->time, sizeof(d->time), h);
}

int Twin::warning_count() const { return handler_warnings_ + DataWarningCount(data_.get()); }

std::string Twin::warning_summary() const {
  std::string s = DataWarningSummary(data_.get());
  if (!last_handler_warning_.empty()) {
    s += (s.empty() ? "" : "; ") + std::to_string(handler_warnings_) +
         " reported, last: " + last_handler_warning_;
  }
  return s;
}

}  // namespace omniumi::sim
