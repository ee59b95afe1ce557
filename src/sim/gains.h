#pragma once
// Gains files (`--gains FILE`, written by `omniumi tune` as best.yaml): controller gains that
// override the defaults of the twin and the tasks, loaded into the same controller specs the
// hardware drivers build. Every section and every field is optional; what is absent keeps the
// default (scene file, models/gripper/bilateral.yaml, the task's schedule):
//
//   virtual_target:   # control::StiffnessSchedule (the tasks' force-scheduled stiffness)
//     k_min: 400      # N/m
//     k_max: 2000     # N/m
//     f_scale: 10     # N
//     shape: exponential  # or linear
//   hybrid:           # control::HybridImpedanceController (arm execution path "hybrid")
//     damping_ratio: 1.0
//     joint_stiffness: [0, 0, 0, 0, 0, 0, 0]  # K_q, N m/rad (one per joint)
//     joint_damping: [2, 2, 2, 2, 2, 2, 2]    # K_qd, N m s/rad
//   bilateral:        # control::BilateralGripper
//     kp: 0.5
//     kd: 0.01
//     a: 5.0
//     b_l: 0.001
//   twin:             # a fitted device's physical and sensor parameters (sim/twin_params.h,
//     gripper: {k_tau: 0.21, coulomb_N: 0.12}  #   written by omniumi calibrate)
//
// An unknown key, a bad value or an empty file is a core::UserError naming the file and field.

#include <optional>
#include <string>
#include <vector>

#include "control/bilateral_gripper.h"
#include "control/hybrid_impedance.h"
#include "control/virtual_target.h"
#include "sim/twin_params.h"

namespace omniumi::sim {

struct Gains {
  std::optional<double> k_min, k_max, f_scale;
  std::optional<control::StiffnessSchedule::Shape> shape;
  std::optional<double> damping_ratio;
  std::vector<double> joint_stiffness, joint_damping;  // empty: default
  std::optional<double> bilateral_kp, bilateral_kd, bilateral_a, bilateral_b_l;
  TwinParams twin;     // empty: the model files' and the sensor profile's values
  std::string source;  // the file it came from ("" when built in code)

  [[nodiscard]] bool empty() const;
};

Gains LoadGains(const std::string& path);
// The same from YAML text (`where` names it in errors).
Gains ParseGains(const std::string& yaml_text, const std::string& where);
// The fields one value sets, as SECTION.FIELD in the file's order: the scalar gains, the
// schedule's shape and the twin section's device parameters as twin.NAME (sim/twin_params.h).
// What a bench row's gains.* keys and sweeps may set (bench/suite.h).
std::vector<std::string> GainsFieldNames();
// YAML in the format above (only the fields that are set), after `comment` lines ("# ...").
std::string GainsToYaml(const Gains& gains, const std::string& comment = "");

// Overrides what the file sets; the result is checked by the controller's own constructor.
void ApplyGains(const Gains& gains, control::StiffnessSchedule::Spec* spec);
void ApplyGains(const Gains& gains, control::HybridImpedanceController::Spec* spec);
void ApplyGains(const Gains& gains, control::BilateralGripper::Spec* spec);

}  // namespace omniumi::sim
