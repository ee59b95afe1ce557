#pragma once
// Physical and sensor parameters of one device, as `omniumi calibrate` fits them: the section
// `twin:` of a gains file (`--gains FILE`), which overrides the model files and the sensor profile
// for every run, bench, record and tune that loads it. Every key is optional:
//
//   twin:
//     gripper:                     # the finger slides of models/gripper/gripper_top.xml
//       k_tau: 0.2                 # N m/A, the motor's true torque constant (the driver and the
//                                  #   grasp-force estimator keep models/gripper/gripper.yaml's)
//       coulomb_N: 0.1             # frictionloss of each finger slide (gearbox Coulomb friction)
//       load_friction: 0           # gearbox friction per N of motor force (1 - efficiency): the
//                                  #   grasp force's hysteresis (MujocoGripper::Spec)
//       viscous_Ns_per_m: 2.0      # damping of each finger slide
//       inertia_kg: 0.5            # armature of each finger slide (reflected motor inertia)
//     pad:                         # both gel pads (class gripper_pad)
//       timeconst_s: 0.002         # contact solref time constant: softness
//       friction: 0.5              # sliding friction
//     ft:                          # the sensor profile's ft section
//       noise_force_N: 0.03
//       noise_torque_Nm: 0.0005
//       drift_force_N_per_sqrt_s: 0.001
//       drift_torque_Nm_per_sqrt_s: 0.00002
//       bias_fx_N: 0.4             # the device's own zero offset (six keys, bias_fx_N ..
//                                  #   bias_tz_Nm): replaces the bias drawn from the seed
//     motor_current:
//       noise_A: 0.01
//     tactile:                     # the sensor profile's tactile section
//       youngs_modulus_Pa: 3.0e5   # the gel's stiffness in the elastic marker model
//       marker_noise_m: 0          # white noise of each tracked marker coordinate (std)
//       marker_quantization_m: 0   # step of each tracked marker coordinate (0: continuous)
//
// Parameters are named by their dotted path ("gripper.k_tau"), as in calibration specs.

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "sim/scene_config.h"
#include "sim/sensor_models.h"

namespace omniumi::sim {

// The F/T zero offset's six keys, force x y z then torque x y z (the sensor frame's axes).
inline constexpr const char* kFtBiasKeys[6] = {"ft.bias_fx_N",  "ft.bias_fy_N",  "ft.bias_fz_N",
                                               "ft.bias_tx_Nm", "ft.bias_ty_Nm", "ft.bias_tz_Nm"};

struct TwinParamInfo {
  std::string name;  // dotted path
  std::string unit, doc;
  double lo = 0.0;       // smallest accepted value (-inf: any)
  double hi = INFINITY;  // largest accepted value
  // Whether `omniumi calibrate` fits it: false where no protocol separates it from the others.
  bool fittable = true;
};
// Every parameter, in the order of the YAML section above.
const std::vector<TwinParamInfo>& TwinParamList();
// core::UserError naming the choices when `name` is not one of TwinParamList().
const TwinParamInfo& TwinParam(const std::string& name, const std::string& where);

struct TwinParams {
  std::map<std::string, double> values;  // dotted name -> value; absent keeps the default
  [[nodiscard]] bool empty() const { return values.empty(); }
  [[nodiscard]] bool Has(const std::string& name) const { return values.count(name) > 0; }
};

class YamlNode;
// The `twin:` mapping of a gains file (unknown keys and out-of-range values: core::UserError).
TwinParams ParseTwinParams(YamlNode& twin);
// YAML lines of the section (indented by `indent` spaces), "" when empty.
std::string TwinParamsToYaml(const TwinParams& p, int indent);

// The values the model files and the sensor profile give (every parameter of TwinParamList()):
// from the finger joints and pad geoms of `m`, the gripper parameters and the profile.
std::map<std::string, double> NominalTwinParams(const mjModel* m, const GripperParams& gripper,
                                                const SensorProfile& profile,
                                                const std::string& model_name);
// Writes the gripper and pad parameters into the model (core::UserError when the model has no
// finger slides or pads and the parameters name them).
void ApplyTwinParams(const TwinParams& p, mjModel* m, const std::string& model_name);
// Writes the sensor parameters into the profile.
void ApplyTwinParams(const TwinParams& p, SensorProfile* profile);

// The gearbox's load-dependent friction (gripper.load_friction; 0, an ideal gearbox, when unset):
// MujocoGripper::Spec::load_friction.
double LoadFriction(const TwinParams& p);
// The motor's true torque constant: gripper.k_tau when set, else the driver's.
double MotorConstant(const TwinParams& p, double driver_k_tau);
// The MJCF's torque range of `actuator` is the driver's current limit times the driver's
// constant; the same current limit on a motor of constant plant_k_tau gives this range scaled by
// plant / driver (exactly unchanged when they are equal).
void ScaleTorqueRange(mjModel* m, int actuator, double driver_k_tau, double plant_k_tau);

}  // namespace omniumi::sim
