#include "sim/scene_config.h"

#include <cmath>
#include <filesystem>
#include <set>

#include <yaml-cpp/yaml.h>

#include "core/status.h"
#include "sim/yaml_node.h"

namespace omniumi::sim {
namespace {

namespace fs = std::filesystem;
using core::UserError;

std::string Resolve(const std::string& base_file, const std::string& rel) {
  const fs::path p(rel);
  return (p.is_absolute() ? p : fs::path(base_file).parent_path() / p).lexically_normal().string();
}

std::string RequireFile(YamlNode& n, const std::string& base_file, const std::string& key) {
  const std::string path = Resolve(base_file, n.String(key, std::nullopt));
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) n.Fail(key, "file not found: " + path);
  return path;
}

}  // namespace

GripperParams LoadGripperParams(const std::string& yaml_path) {
  YamlNode n(ParseYamlFile(yaml_path), yaml_path, "");
  GripperParams p;
  p.k_tau = n.Number("k_tau", std::nullopt, 1e-6);
  p.r_g = n.Number("r_g", std::nullopt, 1e-6);
  p.width_open = n.Number("width_open", std::nullopt, 0.0);
  p.max_current = n.Number("max_current", std::nullopt, 1e-6);
  n.Finish();
  return p;
}

control::BilateralGripper::Spec LoadBilateralSpec(const std::string& yaml_path) {
  YamlNode n(ParseYamlFile(yaml_path), yaml_path, "");
  control::BilateralGripper::Spec s;
  s.kp = n.Number("kp", std::nullopt, 0.0);
  s.kd = n.Number("kd", std::nullopt, 0.0);
  s.b = n.Number("b", std::nullopt, 1e-9);
  s.delta = n.Number("delta", std::nullopt);
  s.a = n.Number("a", std::nullopt, 1e-9);
  s.b_l = n.Number("b_l", std::nullopt, 0.0);
  s.filter_hz = n.Number("filter_hz", std::nullopt, 1e-3);
  s.rate_hz = n.Number("rate_hz", std::nullopt, 1e-3);
  s.k_tau_slave = n.Number("k_tau_slave", std::nullopt, 1e-9);
  s.k_tau_master = n.Number("k_tau_master", std::nullopt, 1e-9);
  s.max_current_slave = n.Number("max_current_slave", std::nullopt, 1e-9);
  s.max_current_master = n.Number("max_current_master", std::nullopt, 1e-9);
  n.Finish();
  if (!(s.filter_hz < 0.5 * s.rate_hz)) n.Fail("filter_hz", "must be below rate_hz / 2");
  return s;
}

SceneConfig LoadSceneConfig(const std::string& yaml_path) {
  YamlNode root(ParseYamlFile(yaml_path), yaml_path, "");
  SceneConfig c;
  c.name = fs::path(yaml_path).stem().string();
  c.yaml_path = yaml_path;
  c.mjcf_path = RequireFile(root, yaml_path, "mjcf");
  c.keyframe = root.String("keyframe", std::string());
  if (root.Has("arm")) {
    YamlNode a = root.Child("arm");
    ArmConfig arm;
    arm.urdf = RequireFile(a, yaml_path, "urdf");
    arm.base_link = a.String("base_link", std::nullopt);
    arm.tip_link = a.String("tip_link", std::nullopt);
    arm.joints = a.Strings("joints");
    arm.actuators = a.Strings("actuators");
    const size_t n = arm.joints.size();
    if (arm.actuators.size() != n) a.Fail("actuators", "expected one actuator per joint");
    arm.home = a.Numbers("home", n);
    arm.stiffness = a.Numbers("stiffness", n, 0.0);
    arm.damping = a.Numbers("damping", n, 0.0);
    arm.tau_rate_limit = a.Number("tau_rate_limit", 1000.0, 0.0);
    arm.rate_hz = a.Number("rate_hz", 1000.0, 1e-3);
    arm.flange_site = a.String("flange_site", std::string("flange"));
    arm.controller = a.String("controller", arm.controller);
    if (a.Has("tool_offset")) arm.tool_offset = a.Numbers("tool_offset", 3);
    if (a.Has("cartesian_stiffness"))
      arm.cartesian_stiffness = a.Numbers("cartesian_stiffness", 3, 0.0);
    if (a.Has("rotational_stiffness"))
      arm.rotational_stiffness = a.Numbers("rotational_stiffness", 3, 0.0);
    a.Finish();
    c.arm = arm;
  }
  if (root.Has("gripper")) {
    YamlNode g = root.Child("gripper");
    GripperConfig gc;
    gc.params_file = RequireFile(g, yaml_path, "params");
    gc.params = LoadGripperParams(gc.params_file);
    gc.tendon = g.String("tendon", gc.tendon);
    gc.actuator = g.String("actuator", gc.actuator);
    gc.kp = g.Number("kp", gc.kp, 0.0);
    gc.kd = g.Number("kd", gc.kd, 0.0);
    gc.width_cycle_m = g.Numbers("width_cycle_m", std::nullopt, 0.0);
    if (gc.width_cycle_m.empty()) g.Fail("width_cycle_m", "expected at least one width");
    for (double w : gc.width_cycle_m) {
      if (w > gc.params.width_open)
        g.Fail("width_cycle_m", "width above width_open of the gripper");
    }
    gc.cycle_period_s = g.Number("cycle_period_s", gc.cycle_period_s, 1e-3);
    gc.rate_hz = g.Number("rate_hz", gc.rate_hz, 1e-3);
    g.Finish();
    c.gripper = gc;
  }
  if (root.Has("hand")) {
    YamlNode h = root.Child("hand");
    HandConfig hc;
    hc.body = h.String("body", hc.body);
    hc.amplitude_m = h.Number("amplitude_m", 0.0, 0.0, 1.0);
    hc.rotation_amplitude_rad = h.Number("rotation_amplitude_rad", 0.0, 0.0, 1.0);
    hc.frequency_hz = h.Number("frequency_hz", hc.frequency_hz, 0.0, 10.0);
    hc.rate_hz = h.Number("rate_hz", hc.rate_hz, 1e-3);
    h.Finish();
    c.hand = hc;
  }
  root.Finish();
  return c;
}

}  // namespace omniumi::sim
