#include "sim/scene_config.h"

#include <cmath>
#include <filesystem>
#include <set>

#include <yaml-cpp/yaml.h>

#include "core/status.h"

namespace omniumi::sim {
namespace {

namespace fs = std::filesystem;
using core::UserError;

// A YAML mapping with the file and key path for messages; records which keys were used so that
// unknown keys are reported.
class Node {
 public:
  Node(YAML::Node node, std::string file, std::string path)
      : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {
    if (!node_.IsMap()) Fail("", "expected a mapping of keys to values");
  }

  [[noreturn]] void Fail(const std::string& key, const std::string& what) const {
    const std::string field = path_.empty() ? key : (key.empty() ? path_ : path_ + "." + key);
    throw UserError(file_ + ": " + (field.empty() ? "" : field + ": ") + what);
  }

  bool Has(const std::string& key) const { return static_cast<bool>(node_[key]); }

  YAML::Node Get(const std::string& key, bool required) {
    used_.insert(key);
    YAML::Node v = node_[key];
    if (!v && required) Fail(key, "missing required field");
    return v;
  }

  double Number(const std::string& key, std::optional<double> fallback, double lo = -INFINITY,
                double hi = INFINITY) {
    YAML::Node v = Get(key, !fallback.has_value());
    if (!v) return *fallback;
    double x = 0.0;
    if (!v.IsScalar() || !YAML::convert<double>::decode(v, x) || !std::isfinite(x)) {
      Fail(key, "expected a finite number");
    }
    if (x < lo || x > hi) {
      Fail(key, "value " + std::to_string(x) + " is outside [" + std::to_string(lo) + ", " +
                    std::to_string(hi) + "]");
    }
    return x;
  }

  std::string String(const std::string& key, std::optional<std::string> fallback) {
    YAML::Node v = Get(key, !fallback.has_value());
    if (!v) return *fallback;
    if (!v.IsScalar()) Fail(key, "expected a string");
    return v.as<std::string>();
  }

  std::vector<double> Numbers(const std::string& key, std::optional<size_t> size,
                              double lo = -INFINITY) {
    YAML::Node v = Get(key, true);
    if (!v.IsSequence()) Fail(key, "expected a list of numbers");
    if (size && v.size() != *size) {
      Fail(key, "expected " + std::to_string(*size) + " numbers, got " + std::to_string(v.size()));
    }
    std::vector<double> out;
    for (size_t i = 0; i < v.size(); ++i) {
      double x = 0.0;
      if (!v[i].IsScalar() || !YAML::convert<double>::decode(v[i], x) || !std::isfinite(x)) {
        Fail(key, "entry " + std::to_string(i) + " is not a finite number");
      }
      if (x < lo) Fail(key, "entry " + std::to_string(i) + " must be >= " + std::to_string(lo));
      out.push_back(x);
    }
    return out;
  }

  std::vector<std::string> Strings(const std::string& key) {
    YAML::Node v = Get(key, true);
    if (!v.IsSequence() || v.size() == 0) Fail(key, "expected a non-empty list of names");
    std::vector<std::string> out;
    for (size_t i = 0; i < v.size(); ++i) {
      if (!v[i].IsScalar()) Fail(key, "entry " + std::to_string(i) + " is not a name");
      out.push_back(v[i].as<std::string>());
    }
    return out;
  }

  Node Child(const std::string& key) {
    return Node(Get(key, true), file_, path_.empty() ? key : path_ + "." + key);
  }

  // Call after reading every field: unknown keys are errors (they are usually typos).
  void Finish() const {
    for (const auto& kv : node_) {
      const auto key = kv.first.as<std::string>();
      if (!used_.count(key)) Fail(key, "unknown key");
    }
  }

 private:
  YAML::Node node_;
  std::string file_, path_;
  std::set<std::string> used_;
};

YAML::Node ParseFile(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw UserError(path + ": file not found");
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw UserError(path + ": invalid YAML: " + e.msg + " (line " +
                    std::to_string(e.mark.line + 1) + ")");
  }
}

std::string Resolve(const std::string& base_file, const std::string& rel) {
  const fs::path p(rel);
  return (p.is_absolute() ? p : fs::path(base_file).parent_path() / p).lexically_normal().string();
}

std::string RequireFile(Node& n, const std::string& base_file, const std::string& key) {
  const std::string path = Resolve(base_file, n.String(key, std::nullopt));
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) n.Fail(key, "file not found: " + path);
  return path;
}

}  // namespace

GripperParams LoadGripperParams(const std::string& yaml_path) {
  Node n(ParseFile(yaml_path), yaml_path, "");
  GripperParams p;
  p.k_tau = n.Number("k_tau", std::nullopt, 1e-6);
  p.r_g = n.Number("r_g", std::nullopt, 1e-6);
  p.width_open = n.Number("width_open", std::nullopt, 0.0);
  p.max_current = n.Number("max_current", std::nullopt, 1e-6);
  n.Finish();
  return p;
}

SceneConfig LoadSceneConfig(const std::string& yaml_path) {
  Node root(ParseFile(yaml_path), yaml_path, "");
  SceneConfig c;
  c.name = fs::path(yaml_path).stem().string();
  c.yaml_path = yaml_path;
  c.mjcf_path = RequireFile(root, yaml_path, "mjcf");
  c.keyframe = root.String("keyframe", std::string());
  if (root.Has("arm")) {
    Node a = root.Child("arm");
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
    a.Finish();
    c.arm = arm;
  }
  if (root.Has("gripper")) {
    Node g = root.Child("gripper");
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
    Node h = root.Child("hand");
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
