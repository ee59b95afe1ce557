#pragma once
// The bilateral master-slave gripper in a handheld scene (handheld_free: fingers in free air;
// handheld_block: a rigid 40 mm block between them): the slave gripper and the master trigger
// as hal grippers, control::BilateralGripper between them, and an operator finger on the
// trigger (a spring-damper hand pulling it towards theta_h(t)), all in one Loop at 1 kHz.
// Used by the controller tests and `omniumi tune --problem bilateral_gripper`.

#include <functional>
#include <string>

#include "control/bilateral_gripper.h"
#include "hal/types.h"
#include "sim/loop.h"
#include "sim/model.h"
#include "sim/mujoco_hal.h"
#include "sim/scene_config.h"
#include "sim/twin_params.h"

namespace omniumi::sim {

// Privileged: the grasp force of the gripper's pads (N): half the normal force of all their
// contacts (the two pads squeeze with the same force).
double PadGraspForce(const mjModel* m, const mjData* d, int pad_left, int pad_right);

class BilateralRig {
 public:
  struct Operator {
    double stiffness = 0.5;               // N m/rad of the finger on the trigger
    double damping = 0.01;                // N m s/rad
    std::function<double(double)> theta;  // trigger angle the operator aims at (rad) vs time
  };
  // twin: a fitted device's parameters (gains file `twin:`), written into the slave gripper's
  // model; gripper.k_tau is the slave motor's true constant (the driver keeps gripper.yaml's,
  // and the torque range follows the same current limit), as in Twin.
  BilateralRig(const std::string& scene, const control::BilateralGripper::Spec& spec, Operator op,
               const TwinParams* twin = nullptr);
  BilateralRig(const BilateralRig&) = delete;
  BilateralRig& operator=(const BilateralRig&) = delete;

  void Run(double seconds, const std::function<void()>& after_tick = {});

  [[nodiscard]] const hal::GripperState& master() const { return master_state_; }
  [[nodiscard]] const hal::GripperState& slave() const { return slave_state_; }
  [[nodiscard]] const control::BilateralGripper& bilateral() const { return bilateral_; }
  [[nodiscard]] const GripperParams& params() const { return params_; }
  [[nodiscard]] const mjModel* model() const { return m_.get(); }
  [[nodiscard]] mjData* data() const { return d_.get(); }
  // Slave width the master commands now: width_open - r_g (b theta_m - delta) (m).
  [[nodiscard]] double commanded_width() const;
  // Torque the trigger motor applies on the operator's finger (N m, MuJoCo actuator force).
  [[nodiscard]] double rendered_torque() const;
  // Slave motor torque (N m, its ctrl).
  [[nodiscard]] double slave_torque() const;
  // Privileged: total normal force of the pads' contacts with anything but the gripper (N).
  [[nodiscard]] double grasp_force() const;
  [[nodiscard]] double slave_torque_limit() const;

 private:
  SceneConfig cfg_;
  GripperParams params_;
  ModelPtr m_;
  DataPtr d_;
  control::BilateralGripper bilateral_;
  MujocoGripper slave_, master_;
  Loop loop_;
  Operator op_;
  int finger_ = -1, master_act_ = -1, slave_act_ = -1, pad_left_ = -1, pad_right_ = -1;
  hal::GripperState master_state_, slave_state_;
  hal::GripperCommand master_cmd_, slave_cmd_;
};

}  // namespace omniumi::sim
