#include "sim/gains.h"

#include <sstream>

#include <yaml-cpp/yaml.h>

#include "core/status.h"
#include "sim/yaml_node.h"

namespace omniumi::sim {

using control::StiffnessSchedule;

bool Gains::empty() const {
  return !k_min && !k_max && !f_scale && !shape && !damping_ratio && joint_stiffness.empty() &&
         joint_damping.empty() && !bilateral_kp && !bilateral_kd && !bilateral_a &&
         !bilateral_b_l && twin.empty();
}

namespace {

// The gains one value sets, in the order of their sections and of the files: one table for the
// parser, the writer and the list of keys a bench --param or --sweep may set. The shape is not a
// number (member null): FromNode and GainsToYaml handle it themselves.
struct ScalarGain {
  const char* section;
  const char* key;
  std::optional<double> Gains::*member;
  double lo, hi;
};
const ScalarGain kScalarGains[] = {
    {"virtual_target", "k_min", &Gains::k_min, 1e-6, INFINITY},
    {"virtual_target", "k_max", &Gains::k_max, 1e-6, INFINITY},
    {"virtual_target", "f_scale", &Gains::f_scale, 1e-6, INFINITY},
    {"virtual_target", "shape", nullptr, 0.0, 0.0},
    {"hybrid", "damping_ratio", &Gains::damping_ratio, 0.0, 100.0},
    {"bilateral", "kp", &Gains::bilateral_kp, 0.0, INFINITY},
    {"bilateral", "kd", &Gains::bilateral_kd, 0.0, INFINITY},
    {"bilateral", "a", &Gains::bilateral_a, 1e-9, INFINITY},
    {"bilateral", "b_l", &Gains::bilateral_b_l, 0.0, INFINITY},
};

std::optional<double> Opt(YamlNode& n, const std::string& key, double lo, double hi = INFINITY) {
  if (!n.Has(key)) return std::nullopt;
  return n.Number(key, std::nullopt, lo, hi);
}

void ReadScalars(YamlNode& n, const std::string& section, Gains* g) {
  for (const auto& f : kScalarGains)
    if (f.member != nullptr && f.section == section) g->*f.member = Opt(n, f.key, f.lo, f.hi);
}

Gains FromNode(const YAML::Node& root_node, const std::string& where) {
  if (!root_node || root_node.IsNull())
    throw core::UserError(
        where + ": empty gains file (expected virtual_target, hybrid, bilateral or twin)");
  YamlNode root(root_node, where, "");
  Gains g;
  g.source = where;
  if (root.Has("virtual_target")) {
    YamlNode v = root.Child("virtual_target");
    ReadScalars(v, "virtual_target", &g);
    if (v.Has("shape")) {
      const std::string s = v.String("shape", std::nullopt);
      if (s == "linear") {
        g.shape = StiffnessSchedule::Shape::kLinear;
      } else if (s == "exponential") {
        g.shape = StiffnessSchedule::Shape::kExponential;
      } else {
        v.Fail("shape", "'" + s + "' is not linear or exponential");
      }
    }
    v.Finish();
    if (g.k_min && g.k_max && *g.k_min > *g.k_max) v.Fail("k_min", "must not exceed k_max");
  }
  if (root.Has("hybrid")) {
    YamlNode h = root.Child("hybrid");
    ReadScalars(h, "hybrid", &g);
    if (h.Has("joint_stiffness")) g.joint_stiffness = h.Numbers("joint_stiffness", std::nullopt, 0);
    if (h.Has("joint_damping")) g.joint_damping = h.Numbers("joint_damping", std::nullopt, 0);
    h.Finish();
  }
  if (root.Has("bilateral")) {
    YamlNode b = root.Child("bilateral");
    ReadScalars(b, "bilateral", &g);
    b.Finish();
  }
  if (root.Has("twin")) {
    YamlNode t = root.Child("twin");
    g.twin = ParseTwinParams(t);
  }
  root.Finish();
  if (g.empty())
    throw core::UserError(where +
                          ": sets no gain (expected virtual_target, hybrid, bilateral or twin)");
  return g;
}

void Line(std::ostringstream& o, const char* key, const std::optional<double>& v) {
  if (v) o << "  " << key << ": " << *v << "\n";
}

void Lines(std::ostringstream& o, const std::string& section, const Gains& g) {
  for (const auto& f : kScalarGains)
    if (f.member != nullptr && f.section == section) Line(o, f.key, g.*f.member);
}

// Whether any scalar gain of the section is set.
bool AnyScalarIn(const std::string& section, const Gains& g) {
  for (const auto& f : kScalarGains)
    if (f.member != nullptr && f.section == section && (g.*f.member).has_value()) return true;
  return false;
}

void List(std::ostringstream& o, const char* key, const std::vector<double>& v) {
  if (v.empty()) return;
  o << "  " << key << ": [";
  for (size_t i = 0; i < v.size(); ++i) o << (i ? ", " : "") << v[i];
  o << "]\n";
}

}  // namespace

std::vector<std::string> GainsFieldNames() {
  std::vector<std::string> out;
  for (const auto& f : kScalarGains) out.push_back(std::string(f.section) + "." + f.key);
  for (const auto& info : TwinParamList()) out.push_back("twin." + info.name);
  return out;
}

Gains LoadGains(const std::string& path) { return FromNode(ParseYamlFile(path), path); }

Gains ParseGains(const std::string& yaml_text, const std::string& where) {
  return FromNode(ParseYamlText(yaml_text, where), where);
}

std::string GainsToYaml(const Gains& g, const std::string& comment) {
  std::ostringstream o;
  o.precision(10);
  std::istringstream lines(comment);
  for (std::string l; std::getline(lines, l);) o << "# " << l << "\n";
  if (AnyScalarIn("virtual_target", g) || g.shape) {
    o << "virtual_target:\n";
    Lines(o, "virtual_target", g);
    if (g.shape)
      o << "  shape: " << (*g.shape == StiffnessSchedule::Shape::kLinear ? "linear" : "exponential")
        << "\n";
  }
  if (AnyScalarIn("hybrid", g) || !g.joint_stiffness.empty() || !g.joint_damping.empty()) {
    o << "hybrid:\n";
    Lines(o, "hybrid", g);
    List(o, "joint_stiffness", g.joint_stiffness);
    List(o, "joint_damping", g.joint_damping);
  }
  if (AnyScalarIn("bilateral", g)) {
    o << "bilateral:\n";
    Lines(o, "bilateral", g);
  }
  if (!g.twin.empty()) o << "twin:\n" << TwinParamsToYaml(g.twin, 2);
  return o.str();
}

void ApplyGains(const Gains& g, StiffnessSchedule::Spec* s) {
  if (g.k_min) s->k_min = *g.k_min;
  if (g.k_max) s->k_max = *g.k_max;
  if (g.f_scale) s->f_scale = *g.f_scale;
  if (g.shape) s->shape = *g.shape;
}

void ApplyGains(const Gains& g, control::HybridImpedanceController::Spec* s) {
  if (g.damping_ratio) s->damping_ratio = *g.damping_ratio;
  if (!g.joint_stiffness.empty())
    s->joint_stiffness = Eigen::Map<const Eigen::VectorXd>(
        g.joint_stiffness.data(), static_cast<Eigen::Index>(g.joint_stiffness.size()));
  if (!g.joint_damping.empty())
    s->joint_damping = Eigen::Map<const Eigen::VectorXd>(
        g.joint_damping.data(), static_cast<Eigen::Index>(g.joint_damping.size()));
}

void ApplyGains(const Gains& g, control::BilateralGripper::Spec* s) {
  if (g.bilateral_kp) s->kp = *g.bilateral_kp;
  if (g.bilateral_kd) s->kd = *g.bilateral_kd;
  if (g.bilateral_a) s->a = *g.bilateral_a;
  if (g.bilateral_b_l) s->b_l = *g.bilateral_b_l;
}

}  // namespace omniumi::sim
