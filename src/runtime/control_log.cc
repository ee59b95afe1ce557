#include "runtime/control_log.h"

#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "core/status.h"

namespace omniumi::runtime {

namespace {

using nlohmann::json;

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
  [[nodiscard]] const std::string& path() const { return path_; }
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

// The two directions over one list of the fields (Fields below): Write puts each into a JSON
// object, Read takes each from one through a Reader (which names what is missing or mistyped).
class Write {
 public:
  explicit Write(json* j) : j_(j) {}
  void Num(const char* k, double v) { (*j_)[k] = v; }
  void Positive(const char* k, double v) { (*j_)[k] = v; }
  void Int(const char* k, int v, long long /*lo*/, long long /*hi*/) { (*j_)[k] = v; }
  void Seed(const char* k, std::uint64_t v) { (*j_)[k] = v; }
  void Bool(const char* k, bool v) { (*j_)[k] = v; }
  void Str(const char* k, const std::string& v) { (*j_)[k] = v; }
  void Vec(const char* k, const Eigen::VectorXd& v) {
    (*j_)[k] = std::vector<double>(v.data(), v.data() + v.size());
  }
  void Vec3(const char* k, const Eigen::Vector3d& v) {
    (*j_)[k] = std::vector<double>{v[0], v[1], v[2]};
  }
  void Widths(const char* k, const std::vector<double>& v) { (*j_)[k] = v; }
  void Pose(const char* k, const Eigen::Isometry3d& T) {  // the 4 x 4 matrix, row by row
    json m = json::array();
    for (int i = 0; i < 4; ++i)
      for (int c = 0; c < 4; ++c) m.push_back(T.matrix()(i, c));
    (*j_)[k] = m;
  }
  void Exponential(const char* k, control::StiffnessSchedule::Shape v) {
    (*j_)[k] = v == control::StiffnessSchedule::Shape::kExponential;
  }
  template <typename F>
  void Sub(const char* k, F fields) {
    Write sub(&(*j_)[k]);
    fields(sub);
  }

 private:
  json* j_;
};

class Read {
 public:
  explicit Read(Reader r) : r_(std::move(r)) {}
  void Num(const char* k, double& v) { v = r_.D(k); }
  void Positive(const char* k, double& v) { v = r_.P(k); }
  void Int(const char* k, int& v, long long lo, long long hi) {
    v = static_cast<int>(r_.I(k, lo, hi));
  }
  void Seed(const char* k, std::uint64_t& v) {
    const json& seed = r_.At(k);
    if (!seed.is_number_unsigned()) throw core::UserError("control spec: ik seed: not an unsigned");
    v = seed.get<std::uint64_t>();
  }
  void Bool(const char* k, bool& v) { v = r_.B(k); }
  void Str(const char* k, std::string& v) { v = r_.S(k); }
  void Vec(const char* k, Eigen::VectorXd& v) { v = r_.V(k); }
  void Vec3(const char* k, Eigen::Vector3d& v) { v = r_.V3(k); }
  void Widths(const char* k, std::vector<double>& v) {
    const Eigen::VectorXd w = r_.V(k);
    v.assign(w.data(), w.data() + w.size());
    if (v.empty())
      throw core::UserError("control spec: " + r_.path() + k + ": expected at least one width");
  }
  void Pose(const char* k, Eigen::Isometry3d& T) {
    const Eigen::VectorXd m = r_.V(k);
    if (m.size() != 16)
      throw core::UserError("control spec: " + r_.path() + k + ": expected 16 numbers");
    for (int i = 0; i < 4; ++i)
      for (int c = 0; c < 4; ++c) T.matrix()(i, c) = m[4 * i + c];
  }
  void Exponential(const char* k, control::StiffnessSchedule::Shape& v) {
    v = r_.B(k) ? control::StiffnessSchedule::Shape::kExponential
                : control::StiffnessSchedule::Shape::kLinear;
  }
  template <typename F>
  void Sub(const char* k, F fields) {
    Read sub(r_.Sub(k));
    fields(sub);
  }

 private:
  Reader r_;
};

// Every field of the IK spec, once (S: the spec, const when written).
template <typename Io, typename S>
void IkFields(Io& io, S& s) {
  io.Num("damping", s.damping);
  io.Num("max_step_pos", s.max_step_pos);
  io.Num("max_step_rot", s.max_step_rot);
  io.Int("max_iterations", s.max_iterations, 0, 1000000);
  io.Num("tol_pos", s.tol_pos);
  io.Num("tol_rot", s.tol_rot);
  io.Num("limit_margin", s.limit_margin);
  io.Int("restarts", s.restarts, 0, 1000000);
  io.Seed("seed", s.seed);
}

// Every field of the control spec, once, in the order a reader reports the first bad one.
template <typename Io, typename C>
void Fields(Io& io, C& c) {
  io.Str("urdf", c.urdf);
  io.Str("base_link", c.base_link);
  io.Str("tip_link", c.tip_link);
  io.Positive("period_s", c.period_s);
  io.Positive("target_rate_hz", c.target_rate_hz);
  io.Sub("schedule", [&](Io& s) {
    s.Num("k_max", c.schedule.k_max);
    s.Num("k_min", c.schedule.k_min);
    s.Num("f_scale", c.schedule.f_scale);
    s.Exponential("exponential", c.schedule.shape);
  });
  auto& a = c.arm;
  io.Sub("arm", [&](Io& ar) {
    ar.Str("controller", a.controller);
    ar.Vec("home", a.home);
    ar.Positive("rate_hz", a.rate_hz);
    ar.Pose("tool", a.tool);
    ar.Vec3("cartesian_stiffness", a.cartesian_stiffness);
    ar.Sub("joint", [&](Io& j) {
      j.Vec("stiffness", a.joint.stiffness);
      j.Vec("damping", a.joint.damping);
      j.Vec("tau_limit", a.joint.tau_limit);
      j.Num("tau_rate_limit", a.joint.tau_rate_limit);
      j.Bool("gravity_compensation", a.joint.gravity_compensation);
      j.Bool("coriolis_compensation", a.joint.coriolis_compensation);
    });
    auto& h = a.execution.hybrid;
    ar.Sub("hybrid", [&](Io& hy) {
      hy.Vec3("rot_stiffness", h.rot_stiffness);
      hy.Num("damping_ratio", h.damping_ratio);
      hy.Vec("joint_stiffness", h.joint_stiffness);
      hy.Vec("joint_damping", h.joint_damping);
      hy.Vec("tau_limit", h.tau_limit);
      hy.Num("tau_rate_limit", h.tau_rate_limit);
      hy.Sub("ik", [&](Io& ik) { IkFields(ik, h.ik); });
      hy.Bool("coriolis_compensation", h.coriolis_compensation);
      hy.Num("hold_stiffness", h.hold_stiffness);
    });
    auto& ci = a.execution.cartesian;
    ar.Sub("cartesian", [&](Io& ca) {
      ca.Vec3("stiffness", ci.stiffness);
      ca.Vec3("rot_stiffness", ci.rot_stiffness);
      ca.Num("damping_ratio", ci.damping_ratio);
      ca.Num("nullspace_stiffness", ci.nullspace_stiffness);
      ca.Vec("q_nullspace", ci.q_nullspace);
      ca.Num("filter_alpha", ci.filter_alpha);
      ca.Num("pinv_damping", ci.pinv_damping);
      ca.Vec("tau_limit", ci.tau_limit);
      ca.Num("tau_rate_limit", ci.tau_rate_limit);
    });
    auto& ad = a.execution.admittance;
    ar.Sub("admittance", [&](Io& am) {
      am.Vec3("mass", ad.mass);
      am.Vec3("damping", ad.damping);
      am.Vec3("stiffness", ad.stiffness);
      am.Vec("position_kp", ad.position_kp);
      am.Vec("position_kd", ad.position_kd);
      am.Vec("tau_limit", ad.tau_limit);
      am.Num("tau_rate_limit", ad.tau_rate_limit);
      am.Sub("ik", [&](Io& ik) { IkFields(ik, ad.ik); });
    });
  });
  auto& g = c.gripper;
  io.Sub("gripper", [&](Io& gr) {
    gr.Num("kp", g.controller.kp);
    gr.Num("kd", g.controller.kd);
    gr.Num("k_tau", g.controller.k_tau);
    gr.Num("max_current", g.controller.max_current);
    gr.Positive("rate_hz", g.rate_hz);
    gr.Num("width_open", g.width_open);
    gr.Positive("r_g", g.r_g);
    gr.Widths("width_cycle_m", g.width_cycle_m);
    gr.Positive("cycle_period_s", g.cycle_period_s);
    gr.Sub("monitor", [&](Io& mo) {
      mo.Num("jump_margin_rad", g.monitor.jump_margin_rad);
      mo.Num("drift_rad_per_s", g.monitor.drift_rad_per_s);
      mo.Num("spike_current_A", g.monitor.spike_current_A);
      mo.Num("width_per_rad", g.monitor.width_per_rad);
    });
  });
}

}  // namespace

std::string ControlSpecToJson(const ControlSpec& c) {
  json j = json::object();
  Write w(&j);
  Fields(w, c);
  return j.dump();
}

ControlSpec ControlSpecFromJson(const std::string& text) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    throw core::UserError(std::string("control spec: not JSON: ") + e.what());
  }
  ControlSpec c;
  Read r(Reader(j, ""));
  Fields(r, c);
  return c;
}

}  // namespace omniumi::runtime
