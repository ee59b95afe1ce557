#pragma once
// Scene runtime configuration (scenes/<name>.yaml): which MJCF to load, the start keyframe, and
// the devices and controllers the twin runs on it. Validated on load: an unknown key, a missing
// field, a wrong type or length, or a bad value gives core::UserError naming the file and the
// field ("scenes/arm_home.yaml: arm.stiffness: expected 7 numbers, got 6").

#include <optional>
#include <string>
#include <vector>

#include "control/bilateral_gripper.h"

namespace omniumi::sim {

// Parameters of the physical gripper shared with the hardware driver
// (models/gripper/gripper.yaml).
struct GripperParams {
  double k_tau = 0.0;        // N m/A, motor torque constant at the gearbox output
  double r_g = 0.0;          // m, effective meshing radius: width closes r_g per motor radian
  double width_open = 0.0;   // m, pad distance at motor angle 0
  double max_current = 0.0;  // A, driver current limit
};

struct ArmConfig {
  std::string urdf;  // absolute path
  std::string base_link, tip_link;
  std::vector<std::string> joints, actuators;  // MJCF names in URDF q order
  std::vector<double> home, stiffness, damping;
  double tau_rate_limit = 1000.0;  // N m/s
  double rate_hz = 1000.0;
  std::string flange_site = "flange";
  // Execution path: "joint" (joint impedance to `home`), or a Cartesian path holding the TCP
  // pose at `home` ("hybrid", "cartesian", "admittance"; see control/execution.h).
  std::string controller = "joint";
  std::vector<double> tool_offset{0.0, 0.0, 0.1207};  // m, flange -> TCP (F/T 15.7 + 105 mm)
  std::vector<double> cartesian_stiffness{2000.0, 2000.0, 2000.0};  // N/m
  std::vector<double> rotational_stiffness{150.0, 150.0, 150.0};    // N m/rad
};

struct GripperConfig {
  std::string params_file;  // absolute path of the GripperParams YAML
  GripperParams params;
  std::string tendon = "gripper_travel";
  std::string actuator = "gripper_motor";
  double kp = 0.5, kd = 0.02;         // position loop on the motor angle
  std::vector<double> width_cycle_m;  // widths visited in turn (one entry: hold)
  double cycle_period_s = 1.0;        // time at each width of the cycle
  double rate_hz = 1000.0;
};

// A mocap "hand" moving the handheld device on a smooth random path (seeded): per axis a sum of
// two sinusoids with random phases.
struct HandConfig {
  std::string body = "hand";
  double amplitude_m = 0.0;
  double rotation_amplitude_rad = 0.0;
  double frequency_hz = 0.5;
  double rate_hz = 1000.0;
};

struct SceneConfig {
  std::string name;       // scene name (file stem)
  std::string yaml_path;  // "" when loaded from a bare MJCF
  std::string mjcf_path;  // absolute
  std::string keyframe;   // "" = qpos0
  std::optional<ArmConfig> arm;
  std::optional<GripperConfig> gripper;
  std::optional<HandConfig> hand;
};

SceneConfig LoadSceneConfig(const std::string& yaml_path);
GripperParams LoadGripperParams(const std::string& yaml_path);

// Parameters of the bilateral master-slave gripper (models/gripper/bilateral.yaml); every field
// of control::BilateralGripper::Spec, all required.
control::BilateralGripper::Spec LoadBilateralSpec(const std::string& yaml_path);

}  // namespace omniumi::sim
