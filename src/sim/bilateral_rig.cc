#include "sim/bilateral_rig.h"

#include "sim/contacts.h"
#include "sim/mujoco_errors.h"
#include "sim/scene.h"

namespace omniumi::sim {
namespace {

// The scene's model with a device's parameters written in (the slave motor's torque range scaled
// to its constant at the driver's current limit).
ModelPtr LoadRigModel(const SceneConfig& cfg, const GripperParams& params, const TwinParams* twin) {
  ModelPtr m = LoadModel(cfg.mjcf_path);
  if (twin == nullptr || twin->empty()) return m;
  ApplyTwinParams(*twin, m.get(), cfg.mjcf_path);
  ScaleTorqueRange(m.get(), RequireId(m.get(), mjOBJ_ACTUATOR, "gripper_motor", cfg.mjcf_path),
                   params.k_tau, MotorConstant(*twin, params.k_tau));
  return m;
}

double PlantKTau(const GripperParams& params, const TwinParams* twin) {
  return twin == nullptr ? params.k_tau : MotorConstant(*twin, params.k_tau);
}

}  // namespace

BilateralRig::BilateralRig(const std::string& scene, const control::BilateralGripper::Spec& spec,
                           Operator op, const TwinParams* twin)
    : cfg_(ResolveScene(scene)),
      params_(LoadGripperParams(DataDir() + "/models/gripper/gripper.yaml")),
      m_(LoadRigModel(cfg_, params_, twin)),
      d_(MakeData(m_.get())),
      bilateral_(spec),
      slave_(m_.get(), d_.get(),
             {"gripper_travel", true, "gripper_motor", PlantKTau(params_, twin), params_.r_g,
              params_.width_open, params_.r_g, twin == nullptr ? 0.0 : LoadFriction(*twin)},
             cfg_.mjcf_path, m_.get()),
      master_(m_.get(), d_.get(),
              {"master_trigger", false, "master_motor", spec.k_tau_master, 1.0, 0.0, 0.0},
              cfg_.mjcf_path),
      loop_(m_.get(), d_.get()),
      op_(std::move(op)) {
  finger_ = RequireId(m_.get(), mjOBJ_ACTUATOR, "operator_finger", cfg_.mjcf_path);
  master_act_ = RequireId(m_.get(), mjOBJ_ACTUATOR, "master_motor", cfg_.mjcf_path);
  slave_act_ = RequireId(m_.get(), mjOBJ_ACTUATOR, "gripper_motor", cfg_.mjcf_path);
  pad_left_ = RequireId(m_.get(), mjOBJ_GEOM, "pad_left_geom", cfg_.mjcf_path);
  pad_right_ = RequireId(m_.get(), mjOBJ_GEOM, "pad_right_geom", cfg_.mjcf_path);
  mj_resetDataKeyframe(m_.get(), d_.get(), RequireId(m_.get(), mjOBJ_KEY, "start", cfg_.mjcf_path));
  mj_forward(m_.get(), d_.get());
  loop_.Add("read", Stage::kRead, spec.rate_hz, [this](double t, double) {
    (void)master_.Read(t, &master_state_);
    return slave_.Read(t, &slave_state_);
  });
  loop_.Add("bilateral", Stage::kUpdate, spec.rate_hz, [this](double t, double) {
    return bilateral_.Update(t, master_state_, slave_state_, &master_cmd_, &slave_cmd_);
  });
  loop_.Add("write", Stage::kWrite, spec.rate_hz, [this](double t, double) {
    const double target = op_.theta ? op_.theta(t) : 0.0;
    d_->ctrl[finger_] = op_.stiffness * (target - master_state_.motor_angle) -
                        op_.damping * master_state_.motor_velocity;
    (void)master_.Write(t, master_cmd_);
    return slave_.Write(t, slave_cmd_);
  });
}

void BilateralRig::Run(double seconds, const std::function<void()>& after_tick) {
  ScopedMujocoContext ctx(cfg_.mjcf_path);
  loop_.Run(seconds, after_tick);
}

double BilateralRig::commanded_width() const {
  const auto& s = bilateral_.spec();
  return params_.width_open - params_.r_g * (s.b * master_state_.motor_angle - s.delta);
}

double BilateralRig::rendered_torque() const { return d_->actuator_force[master_act_]; }

double BilateralRig::slave_torque() const { return d_->ctrl[slave_act_]; }

double BilateralRig::slave_torque_limit() const {
  return bilateral_.spec().max_current_slave * bilateral_.spec().k_tau_slave;
}

double BilateralRig::grasp_force() const {
  return PadGraspForce(m_.get(), d_.get(), pad_left_, pad_right_);
}

double PadGraspForce(const mjModel* m, const mjData* d, int pad_left, int pad_right) {
  return 0.5 * NormalForceOnGeoms(m, d, pad_left, pad_right);
}

}  // namespace omniumi::sim
