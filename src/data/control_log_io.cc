#include "data/control_log_io.h"

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "core/status.h"

namespace omniumi::data {

namespace {

using core::UserError;

std::vector<double> Flatten(const Eigen::Isometry3d& T) {
  std::vector<double> v;
  for (int i = 0; i < 4; ++i)
    for (int k = 0; k < 4; ++k) v.push_back(T.matrix()(i, k));
  return v;
}

Eigen::Isometry3d Unflatten(const double* v) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 4; ++i)
    for (int k = 0; k < 4; ++k) T.matrix()(i, k) = v[4 * i + k];
  return T;
}

// The gripper stack's readings (the sensing pipeline's are dataset.cc's kSensingGripper).
const GripperColumns kControlGripper = {
    "control_gripper_stamp",   "control_gripper_angle",           "control_gripper_velocity",
    "control_gripper_current", "control_gripper_current_applied", "control_gripper_width"};

// A tick index stored as a double: a whole number in [-1, 1e12].
long Tick(double v, const std::string& what) {
  if (!(v >= -1.0 && v <= 1e12) || v != std::floor(v))
    throw UserError(what + ": " + std::to_string(v) + " is not a tick index");
  return static_cast<long>(v);
}

}  // namespace

void WriteGripperColumns(const H5Group& g, const std::vector<hal::GripperState>& readings,
                         const GripperColumns& names) {
  const auto m = static_cast<std::int64_t>(readings.size());
  std::vector<double> v(readings.size());
  const auto column = [&](const std::string& name, double hal::GripperState::*field) {
    for (std::size_t k = 0; k < readings.size(); ++k) v[k] = readings[k].*field;
    g.Write(name, H5Type::kF64, {m}, v.data());
  };
  column(names.stamp, &hal::GripperState::stamp);
  column(names.angle, &hal::GripperState::motor_angle);
  column(names.velocity, &hal::GripperState::motor_velocity);
  column(names.current, &hal::GripperState::motor_current);
  column(names.applied, &hal::GripperState::current_command);
  column(names.width, &hal::GripperState::width);
}

std::vector<hal::GripperState> ReadGripperColumns(const H5Group& g, const GripperColumns& names,
                                                  const std::string& file, bool older_ok,
                                                  bool* complete) {
  std::vector<std::int64_t> shape;
  const std::vector<double> stamp = g.Read(names.stamp, &shape);
  const auto column = [&](const std::string& name) {
    std::vector<double> v = g.Read(name, &shape);
    if (shape.size() != 1 || v.size() != stamp.size())
      throw UserError(file + ": " + g.path() + "/" + name + ": shape does not match its stamps");
    return v;
  };
  const bool has_motor = !older_ok || (g.Has(names.angle) && g.Has(names.applied));
  if (complete != nullptr) *complete = has_motor;
  const std::vector<double> velocity = column(names.velocity), current = column(names.current),
                            width = column(names.width);
  const std::vector<double> angle = has_motor ? column(names.angle) : std::vector<double>(),
                            applied = has_motor ? column(names.applied) : std::vector<double>();
  std::vector<hal::GripperState> out(stamp.size());
  for (std::size_t k = 0; k < stamp.size(); ++k) {
    hal::GripperState& s = out[k];
    s.stamp = stamp[k];
    s.motor_velocity = velocity[k];
    s.motor_current = current[k];
    s.width = width[k];
    if (has_motor) {
      s.motor_angle = angle[k];
      s.current_command = applied[k];
    }
  }
  return out;
}

void WriteControlLog(const H5Group& g, const runtime::ControlLog& log,
                     const runtime::ControlSpec& spec) {
  const auto n = static_cast<std::int64_t>(log.arm.size());
  const std::int64_t dof = n > 0 ? static_cast<std::int64_t>(log.arm.front().q.size()) : 0;
  std::vector<double> stamp, q, qd, tau_m, tau;
  for (std::size_t k = 0; k < log.arm.size(); ++k) {
    const hal::ArmState& s = log.arm[k];
    stamp.push_back(s.stamp);
    q.insert(q.end(), s.q.data(), s.q.data() + dof);
    qd.insert(qd.end(), s.qd.data(), s.qd.data() + dof);
    tau_m.insert(tau_m.end(), s.tau_measured.data(), s.tau_measured.data() + dof);
    const Eigen::VectorXd& c = log.arm_tau[k];
    tau.insert(tau.end(), c.data(), c.data() + dof);
  }
  g.Write("arm_stamp", H5Type::kF64, {n}, stamp.data());
  g.Write("arm_q", H5Type::kF64, {n, dof}, q.data());
  g.Write("arm_qd", H5Type::kF64, {n, dof}, qd.data());
  g.Write("arm_tau_measured", H5Type::kF64, {n, dof}, tau_m.data());
  g.Write("arm_tau_command", H5Type::kF64, {n, dof}, tau.data());
  WriteGripperColumns(g, log.gripper, kControlGripper);
  g.Write("gripper_current_command", H5Type::kF64,
          {static_cast<std::int64_t>(log.gripper_current.size())}, log.gripper_current.data());
  const auto a = static_cast<std::int64_t>(log.commands.size());
  std::vector<double> at, atick, goal, force;
  for (const auto& c : log.commands) {
    atick.push_back(static_cast<double>(c.tick));
    at.push_back(c.t);
    const auto T = Flatten(c.T_start_goal);
    goal.insert(goal.end(), T.begin(), T.end());
    force.insert(force.end(), c.f_start.data(), c.f_start.data() + 3);
  }
  g.Write("executor_tick", H5Type::kF64, {a}, atick.data());
  g.Write("executor_t", H5Type::kF64, {a}, at.data());
  g.Write("executor_goal_start", H5Type::kF64, {a, 4, 4}, goal.data());
  g.Write("executor_force_start", H5Type::kF64, {a, 3}, force.data());
  const auto w = static_cast<std::int64_t>(log.widths.size());
  std::vector<double> wtick, wv;
  for (const auto& c : log.widths) {
    wtick.push_back(static_cast<double>(c.tick));
    wv.push_back(c.width);
  }
  g.Write("width_command_tick", H5Type::kF64, {w}, wtick.data());
  g.Write("width_command", H5Type::kF64, {w}, wv.data());
  g.Attr("executor_start_tick", static_cast<std::int64_t>(log.started ? log.start_tick : -1));
  g.Attr("T_base_start", Flatten(log.T_base_start));
  g.Attr("control_spec", runtime::ControlSpecToJson(spec));
}

bool HasControlLog(const std::string& path, int demo) {
  const H5File f = H5File::OpenReadOnly(path);
  const H5Group data = f.Root().Open("data");
  const std::string name = "demo_" + std::to_string(demo);
  if (!data.Has(name)) return false;
  const H5Group demo_g = data.Open(name);
  return demo_g.Has("raw") && demo_g.Open("raw").Has("arm_tau_command");
}

ControlRecording LoadControlLog(const std::string& path, int demo) {
  const H5File f = H5File::OpenReadOnly(path);
  const H5Group data = f.Root().Open("data");
  const std::string name = "demo_" + std::to_string(demo);
  if (!data.Has(name)) throw UserError(path + ": no /data/" + name);
  const H5Group raw = data.Open(name).Open("raw");
  if (!raw.Has("arm_tau_command"))
    throw UserError(path + ": " + raw.path() +
                    " has no control log (recorded before omniumi kept one; record it again)");
  ControlRecording out;
  out.spec = runtime::ControlSpecFromJson(raw.AttrString("control_spec"));
  std::vector<std::int64_t> shape;
  const auto read = [&](const std::string& ds, std::int64_t rows, std::int64_t cols) {
    std::vector<double> v = raw.Read(ds, &shape);
    const bool ok =
        !shape.empty() && shape[0] == rows &&
        (cols < 0 || (shape.size() == 2 && shape[1] == cols) || (cols == 0 && shape.size() == 1));
    if (!ok)
      throw UserError(path + ": " + raw.path() + "/" + ds + ": shape does not match its stamps");
    return v;
  };
  const std::vector<double> t = raw.Read("arm_stamp", &shape);
  const auto n = static_cast<std::int64_t>(t.size());
  const auto dof = static_cast<std::int64_t>(out.spec.arm.home.size());
  const auto q = read("arm_q", n, dof), qd = read("arm_qd", n, dof),
             tm = read("arm_tau_measured", n, dof), tau = read("arm_tau_command", n, dof);
  for (std::int64_t k = 0; k < n; ++k) {
    hal::ArmState s;
    s.Resize(dof);
    s.stamp = t[static_cast<std::size_t>(k)];
    const auto o = static_cast<std::size_t>(k * dof);
    s.q = Eigen::Map<const Eigen::VectorXd>(q.data() + o, dof);
    s.qd = Eigen::Map<const Eigen::VectorXd>(qd.data() + o, dof);
    s.tau_measured = Eigen::Map<const Eigen::VectorXd>(tm.data() + o, dof);
    out.log.arm.push_back(s);
    out.log.arm_tau.emplace_back(Eigen::Map<const Eigen::VectorXd>(tau.data() + o, dof));
  }
  out.log.gripper = ReadGripperColumns(raw, kControlGripper, path);
  out.log.gripper_current =
      read("gripper_current_command", static_cast<std::int64_t>(out.log.gripper.size()), 0);
  const std::vector<double> at = raw.Read("executor_t", &shape);
  const auto a = static_cast<std::int64_t>(at.size());
  const auto atick = read("executor_tick", a, 0), force = read("executor_force_start", a, 3);
  const std::vector<double> goal = raw.Read("executor_goal_start", &shape);
  if (shape.size() != 3 || shape[0] != a || shape[1] != 4 || shape[2] != 4)
    throw UserError(path + ": " + raw.path() + "/executor_goal_start: expected [" +
                    std::to_string(a) + ", 4, 4]");
  for (std::size_t k = 0; k < at.size(); ++k) {
    runtime::ExecutorCommand c;
    c.tick = Tick(atick[k], path + ": " + raw.path() + "/executor_tick");
    c.t = at[k];
    c.T_start_goal = Unflatten(goal.data() + 16 * k);
    c.f_start = Eigen::Map<const Eigen::Vector3d>(force.data() + 3 * k);
    out.log.commands.push_back(c);
  }
  const std::vector<double> wv = raw.Read("width_command", &shape);
  const auto wtick = read("width_command_tick", static_cast<std::int64_t>(wv.size()), 0);
  for (std::size_t k = 0; k < wv.size(); ++k)
    out.log.widths.push_back(
        {Tick(wtick[k], path + ": " + raw.path() + "/width_command_tick"), wv[k]});
  const long start = Tick(raw.AttrDouble("executor_start_tick"),
                          path + ": " + raw.path() + "/executor_start_tick");
  out.log.started = start >= 0;
  out.log.start_tick = start;
  const std::vector<double> T0 = raw.AttrVector("T_base_start");
  if (T0.size() != 16) throw UserError(path + ": " + raw.path() + ": T_base_start: expected 16");
  out.log.T_base_start = Unflatten(T0.data());
  return out;
}

}  // namespace omniumi::data
