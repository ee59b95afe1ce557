#include "runtime/control_log.h"

#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "core/status.h"

namespace omniumi::runtime {

namespace {

using nlohmann::json;

json Vec(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }
json Vec3(const Eigen::Vector3d& v) { return std::vector<double>{v[0], v[1], v[2]}; }

// Reads fields of one object, naming the path of what is missing or mistyped.
class Reader {
 public:
  Reader(const json& j, std::string path) : j_(j), path_(std::move(path)) {}
  [[nodiscard]] const json& At(const std::string& key) const {
    if (!j_.is_object() || !j_.contains(key))
      throw core::UserError("control spec: missing " + path_ + key);
    return j_.at(key);
  }
  [[nodiscard]] Reader Sub(const std::string& key) const { return {At(key), path_ + key + "."}; }
  [[nodiscard]] double D(const std::string& key) const {
    const json& v = At(key);
    if (!v.is_number()) throw core::UserError("control spec: " + path_ + key + ": not a number");
    return v.get<double>();
  }
  // An integer in [lo, hi] (a JSON number with no fraction).
  [[nodiscard]] long long I(const std::string& key, long long lo, long long hi) const {
    const double v = D(key);
    if (!(v >= static_cast<double>(lo) && v <= static_cast<double>(hi)) || v != std::floor(v))
      throw core::UserError("control spec: " + path_ + key + ": expected an integer in [" +
                            std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return static_cast<long long>(v);
  }
  // A finite number > 0.
  [[nodiscard]] double P(const std::string& key) const {
    const double v = D(key);
    if (!(v > 0.0) || !std::isfinite(v))
      throw core::UserError("control spec: " + path_ + key + ": expected a positive number");
    return v;
  }
  [[nodiscard]] bool B(const std::string& key) const {
    const json& v = At(key);
    if (!v.is_boolean()) throw core::UserError("control spec: " + path_ + key + ": not a bool");
    return v.get<bool>();
  }
  [[nodiscard]] std::string S(const std::string& key) const {
    const json& v = At(key);
    if (!v.is_string()) throw core::UserError("control spec: " + path_ + key + ": not a string");
    return v.get<std::string>();
  }
  [[nodiscard]] Eigen::VectorXd V(const std::string& key) const {
    const json& v = At(key);
    if (!v.is_array()) throw core::UserError("control spec: " + path_ + key + ": not a list");
    Eigen::VectorXd out(static_cast<Eigen::Index>(v.size()));
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (!v[i].is_number())
        throw core::UserError("control spec: " + path_ + key + ": not a list of numbers");
      out[static_cast<Eigen::Index>(i)] = v[i].get<double>();
    }
    return out;
  }
  [[nodiscard]] Eigen::Vector3d V3(const std::string& key) const {
    const Eigen::VectorXd v = V(key);
    if (v.size() != 3) throw core::UserError("control spec: " + path_ + key + ": expected 3");
    return v;
  }

 private:
  const json& j_;
  std::string path_;
};

json Ik(const control::DlsIk::Spec& s) {
  return {{"damping", s.damping},
          {"max_step_pos", s.max_step_pos},
          {"max_step_rot", s.max_step_rot},
          {"max_iterations", s.max_iterations},
          {"tol_pos", s.tol_pos},
          {"tol_rot", s.tol_rot},
          {"limit_margin", s.limit_margin},
          {"restarts", s.restarts},
          {"seed", s.seed}};
}

control::DlsIk::Spec Ik(const Reader& r) {
  control::DlsIk::Spec s;
  s.damping = r.D("damping");
  s.max_step_pos = r.D("max_step_pos");
  s.max_step_rot = r.D("max_step_rot");
  s.max_iterations = static_cast<int>(r.I("max_iterations", 0, 1000000));
  s.tol_pos = r.D("tol_pos");
  s.tol_rot = r.D("tol_rot");
  s.limit_margin = r.D("limit_margin");
  s.restarts = static_cast<int>(r.I("restarts", 0, 1000000));
  const json& seed = r.At("seed");
  if (!seed.is_number_unsigned()) throw core::UserError("control spec: ik seed: not an unsigned");
  s.seed = seed.get<std::uint64_t>();
  return s;
}

}  // namespace

std::string ControlSpecToJson(const ControlSpec& c) {
  const ArmStack::Spec& a = c.arm;
  const auto& h = a.execution.hybrid;
  const auto& ci = a.execution.cartesian;
  const auto& ad = a.execution.admittance;
  const GripperStack::Spec& g = c.gripper;
  json tool = json::array();
  for (int i = 0; i < 4; ++i)
    for (int k = 0; k < 4; ++k) tool.push_back(a.tool.matrix()(i, k));
  const json j = {
      {"urdf", c.urdf},
      {"base_link", c.base_link},
      {"tip_link", c.tip_link},
      {"period_s", c.period_s},
      {"target_rate_hz", c.target_rate_hz},
      {"schedule",
       {{"k_max", c.schedule.k_max},
        {"k_min", c.schedule.k_min},
        {"f_scale", c.schedule.f_scale},
        {"exponential", c.schedule.shape == control::StiffnessSchedule::Shape::kExponential}}},
      {"arm",
       {{"controller", a.controller},
        {"home", Vec(a.home)},
        {"rate_hz", a.rate_hz},
        {"tool", tool},
        {"cartesian_stiffness", Vec3(a.cartesian_stiffness)},
        {"joint",
         {{"stiffness", Vec(a.joint.stiffness)},
          {"damping", Vec(a.joint.damping)},
          {"tau_limit", Vec(a.joint.tau_limit)},
          {"tau_rate_limit", a.joint.tau_rate_limit},
          {"gravity_compensation", a.joint.gravity_compensation},
          {"coriolis_compensation", a.joint.coriolis_compensation}}},
        {"hybrid",
         {{"rot_stiffness", Vec3(h.rot_stiffness)},
          {"damping_ratio", h.damping_ratio},
          {"joint_stiffness", Vec(h.joint_stiffness)},
          {"joint_damping", Vec(h.joint_damping)},
          {"tau_limit", Vec(h.tau_limit)},
          {"tau_rate_limit", h.tau_rate_limit},
          {"ik", Ik(h.ik)},
          {"coriolis_compensation", h.coriolis_compensation},
          {"hold_stiffness", h.hold_stiffness}}},
        {"cartesian",
         {{"stiffness", Vec3(ci.stiffness)},
          {"rot_stiffness", Vec3(ci.rot_stiffness)},
          {"damping_ratio", ci.damping_ratio},
          {"nullspace_stiffness", ci.nullspace_stiffness},
          {"q_nullspace", Vec(ci.q_nullspace)},
          {"filter_alpha", ci.filter_alpha},
          {"pinv_damping", ci.pinv_damping},
          {"tau_limit", Vec(ci.tau_limit)},
          {"tau_rate_limit", ci.tau_rate_limit}}},
        {"admittance",
         {{"mass", Vec3(ad.mass)},
          {"damping", Vec3(ad.damping)},
          {"stiffness", Vec3(ad.stiffness)},
          {"position_kp", Vec(ad.position_kp)},
          {"position_kd", Vec(ad.position_kd)},
          {"tau_limit", Vec(ad.tau_limit)},
          {"tau_rate_limit", ad.tau_rate_limit},
          {"ik", Ik(ad.ik)}}}}},
      {"gripper",
       {{"kp", g.controller.kp},
        {"kd", g.controller.kd},
        {"k_tau", g.controller.k_tau},
        {"max_current", g.controller.max_current},
        {"rate_hz", g.rate_hz},
        {"width_open", g.width_open},
        {"r_g", g.r_g},
        {"width_cycle_m", g.width_cycle_m},
        {"cycle_period_s", g.cycle_period_s},
        {"monitor",
         {{"jump_margin_rad", g.monitor.jump_margin_rad},
          {"drift_rad_per_s", g.monitor.drift_rad_per_s},
          {"spike_current_A", g.monitor.spike_current_A},
          {"width_per_rad", g.monitor.width_per_rad}}}}}};
  return j.dump();
}

ControlSpec ControlSpecFromJson(const std::string& text) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    throw core::UserError(std::string("control spec: not JSON: ") + e.what());
  }
  const Reader r(j, "");
  ControlSpec c;
  c.urdf = r.S("urdf");
  c.base_link = r.S("base_link");
  c.tip_link = r.S("tip_link");
  c.period_s = r.P("period_s");
  c.target_rate_hz = r.P("target_rate_hz");
  const Reader s = r.Sub("schedule");
  c.schedule.k_max = s.D("k_max");
  c.schedule.k_min = s.D("k_min");
  c.schedule.f_scale = s.D("f_scale");
  c.schedule.shape = s.B("exponential") ? control::StiffnessSchedule::Shape::kExponential
                                        : control::StiffnessSchedule::Shape::kLinear;
  const Reader a = r.Sub("arm");
  ArmStack::Spec& as = c.arm;
  as.controller = a.S("controller");
  as.home = a.V("home");
  as.rate_hz = a.P("rate_hz");
  const Eigen::VectorXd tool = a.V("tool");
  if (tool.size() != 16) throw core::UserError("control spec: arm.tool: expected 16 numbers");
  for (int i = 0; i < 4; ++i)
    for (int k = 0; k < 4; ++k) as.tool.matrix()(i, k) = tool[4 * i + k];
  as.cartesian_stiffness = a.V3("cartesian_stiffness");
  const Reader jt = a.Sub("joint");
  as.joint.stiffness = jt.V("stiffness");
  as.joint.damping = jt.V("damping");
  as.joint.tau_limit = jt.V("tau_limit");
  as.joint.tau_rate_limit = jt.D("tau_rate_limit");
  as.joint.gravity_compensation = jt.B("gravity_compensation");
  as.joint.coriolis_compensation = jt.B("coriolis_compensation");
  const Reader hy = a.Sub("hybrid");
  auto& h = as.execution.hybrid;
  h.rot_stiffness = hy.V3("rot_stiffness");
  h.damping_ratio = hy.D("damping_ratio");
  h.joint_stiffness = hy.V("joint_stiffness");
  h.joint_damping = hy.V("joint_damping");
  h.tau_limit = hy.V("tau_limit");
  h.tau_rate_limit = hy.D("tau_rate_limit");
  h.ik = Ik(hy.Sub("ik"));
  h.coriolis_compensation = hy.B("coriolis_compensation");
  h.hold_stiffness = hy.D("hold_stiffness");
  const Reader ca = a.Sub("cartesian");
  auto& ci = as.execution.cartesian;
  ci.stiffness = ca.V3("stiffness");
  ci.rot_stiffness = ca.V3("rot_stiffness");
  ci.damping_ratio = ca.D("damping_ratio");
  ci.nullspace_stiffness = ca.D("nullspace_stiffness");
  ci.q_nullspace = ca.V("q_nullspace");
  ci.filter_alpha = ca.D("filter_alpha");
  ci.pinv_damping = ca.D("pinv_damping");
  ci.tau_limit = ca.V("tau_limit");
  ci.tau_rate_limit = ca.D("tau_rate_limit");
  const Reader am = a.Sub("admittance");
  auto& ad = as.execution.admittance;
  ad.mass = am.V3("mass");
  ad.damping = am.V3("damping");
  ad.stiffness = am.V3("stiffness");
  ad.position_kp = am.V("position_kp");
  ad.position_kd = am.V("position_kd");
  ad.tau_limit = am.V("tau_limit");
  ad.tau_rate_limit = am.D("tau_rate_limit");
  ad.ik = Ik(am.Sub("ik"));
  const Reader gr = r.Sub("gripper");
  GripperStack::Spec& g = c.gripper;
  g.controller.kp = gr.D("kp");
  g.controller.kd = gr.D("kd");
  g.controller.k_tau = gr.D("k_tau");
  g.controller.max_current = gr.D("max_current");
  g.rate_hz = gr.P("rate_hz");
  g.width_open = gr.D("width_open");
  g.r_g = gr.P("r_g");
  const Eigen::VectorXd cycle = gr.V("width_cycle_m");
  g.width_cycle_m.assign(cycle.data(), cycle.data() + cycle.size());
  if (g.width_cycle_m.empty())
    throw core::UserError("control spec: gripper.width_cycle_m: expected at least one width");
  g.cycle_period_s = gr.P("cycle_period_s");
  const Reader mo = gr.Sub("monitor");
  g.monitor.jump_margin_rad = mo.D("jump_margin_rad");
  g.monitor.drift_rad_per_s = mo.D("drift_rad_per_s");
  g.monitor.spike_current_A = mo.D("spike_current_A");
  g.monitor.width_per_rad = mo.D("width_per_rad");
  return c;
}

}  // namespace omniumi::runtime
