#pragma once
// MuJoCo implementations of the hal device interfaces ("just another hardware plugin"). They read
// the state MuJoCo holds after the last mj_step and write actuator controls for the next one.
// Constructors resolve names (throwing core::UserError naming the missing one); Read/Write do not
// allocate or throw.

#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "hal/devices.h"
#include "sim/pose.h"

namespace omniumi::sim {

class MujocoArm final : public hal::Arm {
 public:
  // joints/actuators: MJCF names, in the controller's q order (hinge or slide joints).
  MujocoArm(const mjModel* m, mjData* d, const std::vector<std::string>& joints,
            const std::vector<std::string>& actuators, const std::string& model_name);
  [[nodiscard]] int dof() const override { return static_cast<int>(qpos_adr_.size()); }
  hal::Status Read(double t, hal::ArmState* state) override;
  hal::Status Write(double t, const hal::ArmCommand& command) override;

 private:
  const mjModel* m_;
  mjData* d_;
  std::vector<int> qpos_adr_, dof_adr_, actuator_;
};

// A current-controlled gripper motor whose transmission is a fixed tendon (the slave gripper:
// tendon length = r_g * theta) or a joint (the master trigger: theta = joint angle).
class MujocoGripper final : public hal::Gripper {
 public:
  struct Spec {
    std::string transmission;  // tendon or joint name
    bool is_tendon = true;
    std::string actuator;            // motor actuator whose ctrl is the motor torque (N m)
    double k_tau = 0.2;              // N m/A
    double length_per_rad = 0.0125;  // transmission length per motor radian (r_g), 1 for a joint
    double width_open = 0.0;         // m, finger opening at theta = 0 (0 for the master)
    double width_per_rad = 0.0;      // m of width closed per motor radian
    // Gearbox friction that grows with the load: each Write sets the transmission's
    // frictionloss to the model's own plus this fraction of the motor's force (1 - efficiency).
    // Dry friction holds the fingers where they are within +-that band, so the force on an
    // object at one current depends on whether the fingers last closed (F = (1 - e) F_motor) or
    // were pushed open (F = (1 + e) F_motor): the hysteresis a real gearbox shows. In [0, 1).
    double load_friction = 0.0;
  };
  // Load friction writes the model: with spec.load_friction > 0, pass the same model as
  // `writable` (Write then sets the transmission's frictionloss); without it that is a
  // core::UserError. A gripper given no writable model never changes the model.
  MujocoGripper(const mjModel* m, mjData* d, const Spec& spec, const std::string& model_name,
                mjModel* writable = nullptr);
  hal::Status Read(double t, hal::GripperState* state) override;
  hal::Status Write(double t, const hal::GripperCommand& command) override;
  [[nodiscard]] const Spec& spec() const { return spec_; }

 private:
  void Resolve(const std::string& model_name);  // checks the spec, finds the ids

  const mjModel* m_;
  mjData* d_;
  Spec spec_;
  int id_ = -1, actuator_ = -1, qpos_adr_ = -1, dof_adr_ = -1;
  double commanded_current_ = 0.0;
  double* frictionloss_ = nullptr;  // the transmission's frictionloss slot in the model
  double base_frictionloss_ = 0.0, gear_ = 1.0;
};

// Raw 6-axis wrench at an F/T site from MuJoCo force + torque sensors (site frame). This is the
// ideal transducer output; bias, noise and drift are added by the sensor models.
class MujocoForceTorque final : public hal::ForceTorqueSensor {
 public:
  MujocoForceTorque(const mjModel* m, const mjData* d, const std::string& force_sensor,
                    const std::string& torque_sensor, const std::string& model_name);
  hal::Status Read(double t, hal::WrenchSample* sample) override;

 private:
  const mjData* d_;
  int force_adr_ = -1, torque_adr_ = -1;
};

// Pose of a site in the world frame (a tracker's report, ideal).
class MujocoSiteTracker final : public hal::PoseTracker {
 public:
  MujocoSiteTracker(const mjModel* m, const mjData* d, const std::string& site,
                    const std::string& model_name);
  MujocoSiteTracker(const mjData* d, int site) : d_(d), site_(site) {}
  hal::Status Read(double t, hal::PoseSample* sample) override;

 private:
  const mjData* d_;
  int site_ = -1;
};

}  // namespace omniumi::sim
