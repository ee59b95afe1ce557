#include "sim/mujoco_hal.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/status.h"
#include "sim/model.h"

namespace omniumi::sim {

using core::Status;
using core::StatusCode;

MujocoArm::MujocoArm(const mjModel* m, mjData* d, const std::vector<std::string>& joints,
                     const std::vector<std::string>& actuators, const std::string& model_name)
    : m_(m), d_(d) {
  if (joints.size() != actuators.size()) {
    throw core::UserError(model_name + ": arm has " + std::to_string(joints.size()) +
                          " joints but " + std::to_string(actuators.size()) + " actuators");
  }
  for (size_t i = 0; i < joints.size(); ++i) {
    const int j = RequireId(m, mjOBJ_JOINT, joints[i], model_name);
    if (m->jnt_type[j] != mjJNT_HINGE && m->jnt_type[j] != mjJNT_SLIDE) {
      throw core::UserError(model_name + ": arm joint '" + joints[i] + "' is not hinge or slide");
    }
    qpos_adr_.push_back(m->jnt_qposadr[j]);
    dof_adr_.push_back(m->jnt_dofadr[j]);
    actuator_.push_back(RequireId(m, mjOBJ_ACTUATOR, actuators[i], model_name));
  }
}

Status MujocoArm::Read(double t, hal::ArmState* state) {
  const int n = dof();
  if (state->q.size() != n) return {StatusCode::kInvalidArgument, "arm state has the wrong size"};
  state->stamp = t;
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<size_t>(i);
    state->q[i] = d_->qpos[qpos_adr_[k]];
    state->qd[i] = d_->qvel[dof_adr_[k]];
    state->tau_measured[i] = d_->qfrc_actuator[dof_adr_[k]];
  }
  return Status::Ok();
}

Status MujocoArm::Write(double /*t*/, const hal::ArmCommand& command) {
  const int n = dof();
  if (command.tau.size() != n) return {StatusCode::kInvalidArgument, "arm command wrong size"};
  if (!command.tau.allFinite()) return {StatusCode::kFault, "arm command not finite, not sent"};
  for (int i = 0; i < n; ++i) d_->ctrl[actuator_[static_cast<size_t>(i)]] = command.tau[i];
  return Status::Ok();
}

MujocoGripper::MujocoGripper(const mjModel* m, mjData* d, const Spec& spec,
                             const std::string& model_name, mjModel* writable)
    : m_(m), d_(d), spec_(spec) {
  Resolve(model_name);
  if (writable != nullptr && writable != m)
    throw std::logic_error("MujocoGripper: the writable model is not the gripper's model");
  if (spec.load_friction > 0.0) {
    if (writable == nullptr)
      throw core::UserError(model_name + ": gripper '" + spec.actuator +
                            "': load_friction needs a writable model (it sets the frictionloss)");
    frictionloss_ = spec.is_tendon ? &writable->tendon_frictionloss[id_]
                                   : &writable->dof_frictionloss[dof_adr_];
    base_frictionloss_ = *frictionloss_;
    gear_ = std::abs(m->actuator_gear[6 * actuator_]);
  }
}

void MujocoGripper::Resolve(const std::string& model_name) {
  const Spec& spec = spec_;
  if (!(spec.k_tau > 0.0) || !(spec.length_per_rad > 0.0)) {
    throw core::UserError(model_name + ": gripper '" + spec.actuator +
                          "': k_tau and length_per_rad must be > 0");
  }
  if (!(spec.load_friction >= 0.0 && spec.load_friction < 1.0)) {
    throw core::UserError(model_name + ": gripper '" + spec.actuator + "': load_friction " +
                          std::to_string(spec.load_friction) + " must be in [0, 1)");
  }
  actuator_ = RequireId(m_, mjOBJ_ACTUATOR, spec.actuator, model_name);
  if (spec.is_tendon) {
    id_ = RequireId(m_, mjOBJ_TENDON, spec.transmission, model_name);
  } else {
    id_ = RequireId(m_, mjOBJ_JOINT, spec.transmission, model_name);
    qpos_adr_ = m_->jnt_qposadr[id_];
    dof_adr_ = m_->jnt_dofadr[id_];
  }
}

Status MujocoGripper::Read(double t, hal::GripperState* state) {
  const double length = spec_.is_tendon ? d_->ten_length[id_] : d_->qpos[qpos_adr_];
  const double rate = spec_.is_tendon ? d_->ten_velocity[id_] : d_->qvel[dof_adr_];
  state->stamp = t;
  state->motor_angle = length / spec_.length_per_rad;
  state->motor_velocity = rate / spec_.length_per_rad;
  state->motor_current = commanded_current_;  // ideal current loop; sensor models add noise
  state->width = spec_.width_open - spec_.width_per_rad * state->motor_angle;
  return Status::Ok();
}

Status MujocoGripper::Write(double /*t*/, const hal::GripperCommand& command) {
  if (!std::isfinite(command.motor_current)) {
    return {StatusCode::kFault, "gripper current command not finite, not sent"};
  }
  // The driver saturates at the actuator's torque range like a current limit would.
  double tau = spec_.k_tau * command.motor_current;
  if (m_->actuator_ctrllimited[actuator_]) {
    tau = std::clamp(tau, m_->actuator_ctrlrange[2 * actuator_],
                     m_->actuator_ctrlrange[2 * actuator_ + 1]);
  }
  commanded_current_ = tau / spec_.k_tau;
  d_->ctrl[actuator_] = tau;
  if (frictionloss_ != nullptr)
    *frictionloss_ = base_frictionloss_ + spec_.load_friction * gear_ * std::abs(tau);
  return Status::Ok();
}

MujocoForceTorque::MujocoForceTorque(const mjModel* m, const mjData* d,
                                     const std::string& force_sensor,
                                     const std::string& torque_sensor,
                                     const std::string& model_name)
    : d_(d) {
  const int f = RequireId(m, mjOBJ_SENSOR, force_sensor, model_name);
  const int tq = RequireId(m, mjOBJ_SENSOR, torque_sensor, model_name);
  if (m->sensor_type[f] != mjSENS_FORCE || m->sensor_type[tq] != mjSENS_TORQUE) {
    throw core::UserError(model_name + ": '" + force_sensor + "'/'" + torque_sensor +
                          "' must be a force and a torque sensor");
  }
  force_adr_ = m->sensor_adr[f];
  torque_adr_ = m->sensor_adr[tq];
}

Status MujocoForceTorque::Read(double t, hal::WrenchSample* sample) {
  sample->stamp = t;
  for (int i = 0; i < 3; ++i) {
    sample->w[i] = d_->sensordata[force_adr_ + i];
    sample->w[3 + i] = d_->sensordata[torque_adr_ + i];
  }
  return Status::Ok();
}

MujocoSiteTracker::MujocoSiteTracker(const mjModel* m, const mjData* d, const std::string& site,
                                     const std::string& model_name)
    : d_(d), site_(RequireId(m, mjOBJ_SITE, site, model_name)) {}

Status MujocoSiteTracker::Read(double t, hal::PoseSample* sample) {
  sample->stamp = t;
  sample->pose = SitePose(d_, site_);
  sample->valid = true;
  return Status::Ok();
}

}  // namespace omniumi::sim
