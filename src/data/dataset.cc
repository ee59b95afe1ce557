#include "data/dataset.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>

#include <nlohmann/json.hpp>

#include "core/status.h"
#include "data/control_log_io.h"
#include "data/hdf5.h"
#include "policy/episode_setup.h"
#include "policy/observation.h"
#include "runtime/sensing.h"
#include "sim/sensing.h"
#include "sim/sensor_models.h"

namespace omniumi::data {

namespace fs = std::filesystem;
using core::UserError;

namespace {

// The sensing pipeline's gripper readings in raw/ (the gripper stack's: control_log_io.cc).
const GripperColumns kSensingGripper = {"gripper_stamp", "motor_angle",           "motor_velocity",
                                        "motor_current", "motor_current_applied", "gripper_width"};

H5Type ToH5(policy::DType t) {
  switch (t) {
    case policy::DType::kU8:
      return H5Type::kU8;
    case policy::DType::kF32:
      return H5Type::kF32;
    case policy::DType::kF64:
      return H5Type::kF64;
  }
  return H5Type::kF64;
}

struct Column {
  policy::DType dtype = policy::DType::kF64;
  std::vector<std::int64_t> shape;  // one step
  std::vector<unsigned char> bytes;
};

void WriteArrays(const H5Group& g, const policy::ArrayMap& m) {
  for (const auto& [k, a] : m) g.Write(k, ToH5(a.dtype), a.shape, a.data.data());
}

std::vector<double> Flatten(const Eigen::Isometry3d& T) {
  const Eigen::Matrix<double, 4, 4, Eigen::RowMajor> m = T.matrix();
  return {m.data(), m.data() + 16};
}

Eigen::Isometry3d Unflatten(const std::vector<double>& v, const std::string& what) {
  if (v.size() != 16) throw UserError(what + ": expected 16 values");
  Eigen::Matrix<double, 4, 4, Eigen::RowMajor> m;
  std::copy(v.begin(), v.end(), m.data());
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.matrix() = m;
  return T;
}

void WriteRaw(const H5Group& g, const sim::SensingLog& log) {
  const auto n = static_cast<std::int64_t>(log.raw.ft.size());
  const auto m = static_cast<std::int64_t>(log.raw.gripper.size());
  std::vector<double> stamp, ft, pose, wee;
  for (std::int64_t i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    stamp.push_back(log.raw.ft[k].stamp);
    for (int j = 0; j < 6; ++j) ft.push_back(log.raw.ft[k].w[j]);
    const auto p = Flatten(log.raw.ft_pose[k].pose);
    pose.insert(pose.end(), p.begin(), p.end());
    for (int j = 0; j < 6; ++j) wee.push_back(log.wrench_ee[k][j]);
  }
  g.Write("ft_stamp", H5Type::kF64, {n}, stamp.data());
  g.Write("ft", H5Type::kF64, {n, 6}, ft.data());
  g.Write("ft_pose", H5Type::kF64, {n, 4, 4}, pose.data());
  g.Write("ft_wrench_ee", H5Type::kF64, {n, 6}, wee.data());
  WriteGripperColumns(g, log.raw.gripper, kSensingGripper);
  g.Write("grasp_force", H5Type::kF64, {m}, log.grasp_force.data());
  const auto& c = log.compensator;
  g.Attr("payload_mass_kg", c.payload.mass);
  g.Attr("payload_com_m", std::vector<double>(c.payload.com.data(), c.payload.com.data() + 3));
  g.Attr("force_bias_N",
         std::vector<double>(c.payload.force_bias.data(), c.payload.force_bias.data() + 3));
  g.Attr("torque_bias_Nm",
         std::vector<double>(c.payload.torque_bias.data(), c.payload.torque_bias.data() + 3));
  g.Attr("T_sensor_ee", Flatten(c.T_sensor_ee));
  g.Attr("g_world", std::vector<double>(c.g_world.data(), c.g_world.data() + 3));
  g.Attr("ft_cutoff_hz", c.cutoff_hz);
  g.Attr("ft_rate_hz", c.rate_hz);
  g.Attr("k_tau_Nm_per_A", log.grasp.k_tau);
  g.Attr("r_g_m", log.grasp.r_g);
  g.Attr("grasp_cutoff_hz", log.grasp.cutoff_hz);
  g.Attr("grasp_rate_hz", log.grasp.rate_hz);
  g.Attr("grasp_friction_compensation",
         static_cast<std::int64_t>(log.grasp.friction_compensation ? 1 : 0));
  g.Attr("coulomb_Nm", log.grasp.coulomb_Nm);
  g.Attr("viscous_Nms", log.grasp.viscous_Nms);
  g.Attr("velocity_deadband", log.grasp.velocity_deadband);
  const auto& mo = log.gripper_monitor;
  g.Attr("gripper_monitor_jump_margin_rad", mo.jump_margin_rad);
  g.Attr("gripper_monitor_drift_rad_per_s", mo.drift_rad_per_s);
  g.Attr("gripper_monitor_spike_current_A", mo.spike_current_A);
  g.Attr("gripper_monitor_width_per_rad", mo.width_per_rad);
}

// [T, H, W] depth -> [T, H/f, W/f]: the mean of the valid (> 0) pixels of each f x f block,
// 0 where a block has none (omniumi_learn's downsample_depth, which the served frames get).
std::vector<unsigned char> DownsampleDepth(const std::vector<unsigned char>& bytes, std::int64_t t,
                                           std::int64_t h, std::int64_t w, int f) {
  const std::int64_t oh = h / f, ow = w / f;
  std::vector<float> in(static_cast<std::size_t>(t * h * w)),
      out(static_cast<std::size_t>(t * oh * ow));
  std::memcpy(in.data(), bytes.data(), in.size() * sizeof(float));
  for (std::int64_t k = 0; k < t; ++k) {
    for (std::int64_t by = 0; by < oh; ++by) {
      for (std::int64_t bx = 0; bx < ow; ++bx) {
        double sum = 0.0;
        int n = 0;
        for (int y = 0; y < f; ++y) {
          for (int x = 0; x < f; ++x) {
            const float v = in[static_cast<std::size_t>((k * h + by * f + y) * w + bx * f + x)];
            if (v > 0.0f) {
              sum += v;
              ++n;
            }
          }
        }
        out[static_cast<std::size_t>((k * oh + by) * ow + bx)] =
            n > 0 ? static_cast<float>(sum / n) : 0.0f;
      }
    }
  }
  std::vector<unsigned char> o(out.size() * sizeof(float));
  std::memcpy(o.data(), out.data(), o.size());
  return o;
}

}  // namespace

RecordSummary Record(
    const RecordRequest& r,
    const std::function<void(int, const tasks::EpisodeResult&, std::int64_t)>& progress) {
  if (r.episodes < 1) throw UserError("--episodes must be at least 1");
  if (const std::string why = r.noise.Check(); !why.empty()) throw UserError("--noise: " + why);
  if (r.depth_downsample < 1) throw UserError("--depth-downsample must be at least 1");
  if (r.depth_downsample > 1) {
    const auto& in = sim::LoadSensorProfile(sim::DefaultSensorProfilePath()).depth.intrinsics;
    if (in.height % r.depth_downsample != 0 || in.width % r.depth_downsample != 0)
      throw UserError("--depth-downsample " + std::to_string(r.depth_downsample) +
                      ": does not divide the depth image (" + std::to_string(in.width) + " x " +
                      std::to_string(in.height) + ")");
  }
  const fs::path out(r.out);
  if (out.extension() != ".hdf5" && out.extension() != ".h5")
    throw UserError("--out " + r.out + ": expected a .hdf5 (or .h5) file name");
  const fs::path dir = out.has_parent_path() ? out.parent_path() : fs::path(".");
  if (!fs::is_directory(dir)) throw UserError("--out " + r.out + ": no directory " + dir.string());
  {  // names and parameters before any work
    (void)policy::MakeTaskAndPolicy(r.task, r.policy, r.params);
  }
  RecordSummary sum;
  WriteHdf5Atomically(r.out, [&](H5File& file) {
    const H5Group root = file.Root();
    const H5Group data = root.Create("data");
    nlohmann::json kwargs = {{"policy", r.policy}, {"seed", r.seed}};
    // The noise the executed actions carried (the actions stored are the policy's commands).
    kwargs["action_noise"] = {{"pos_sigma_m", r.noise.pos_sigma_m},
                              {"rot_sigma_rad", r.noise.rot_sigma_rad},
                              {"width_sigma_m", r.noise.width_sigma_m},
                              {"tau_s", r.noise.tau_s},
                              {"seed", r.noise.seed}};
    policy::ObsSpec spec;
    spec.horizon = 1;
    spec.rgb = r.rgb;
    spec.depth = r.depth;
    for (int e = 0; e < r.episodes; ++e) {
      auto [task, pol] = policy::MakeTaskAndPolicy(r.task, r.policy, r.params);
      if (e == 0) {
        nlohmann::json tp, pp;
        for (const auto& p : task->params().docs()) tp[p.key] = p.value;
        for (const auto& p : pol->params().docs()) pp[p.key] = p.value;
        kwargs["task_params"] = tp;
        kwargs["policy_params"] = pp;
        kwargs["obs_spec"] = spec.ToJson();
        kwargs["depth_downsample"] = r.depth_downsample;
        if (!r.gains_file.empty()) kwargs["gains"] = r.gains_file;
      }
      policy::ObsHistory history(spec);
      std::map<std::string, Column> cols;
      std::vector<double> actions;
      policy::ArrayMap context;
      std::int64_t steps = 0;
      sim::SensingLog log;
      tasks::RunOptions opt;
      opt.gl = r.gl;
      opt.fisheye = r.rgb;
      opt.depth = r.depth;
      opt.sensing_log = &log;
      runtime::ControlLog control_log;
      runtime::ControlSpec control_spec;
      opt.control_log = &control_log;
      opt.control_spec = &control_spec;
      opt.action_noise = r.noise;
      opt.gains = r.gains;
      opt.on_step = [&](const tasks::TaskObservation& o, const tasks::Action& a) {
        if (steps == 0) context = policy::ObsHistory::Context(o);
        history.Push(o);
        for (auto& [k, v] : history.Latest()) {
          Column& c = cols[k];
          c.dtype = v.dtype;
          c.shape = v.shape;
          c.bytes.insert(c.bytes.end(), v.data.begin(), v.data.end());
        }
        const auto x = a.ToArray();
        actions.insert(actions.end(), x.begin(), x.end());
        ++steps;
      };
      const std::uint64_t seed = r.seed + static_cast<std::uint64_t>(e);
      const tasks::EpisodeResult res = task->Run(*pol, seed, opt);

      const H5Group demo = data.Create("demo_" + std::to_string(e));
      const H5Group obs = demo.Create("obs");
      for (auto& [k, c] : cols) {
        std::vector<std::int64_t> shape = {steps};
        shape.insert(shape.end(), c.shape.begin(), c.shape.end());
        if (k == "depth" && r.depth_downsample > 1 && shape.size() == 3) {
          c.bytes = DownsampleDepth(c.bytes, shape[0], shape[1], shape[2], r.depth_downsample);
          shape[1] /= r.depth_downsample;
          shape[2] /= r.depth_downsample;
        }
        obs.Write(k, ToH5(c.dtype), shape, c.bytes.data());
      }
      demo.Write("actions", H5Type::kF64, {steps, tasks::kActionDim}, actions.data());
      std::vector<double> rewards(static_cast<std::size_t>(steps), 0.0);
      std::vector<std::int64_t> dones(static_cast<std::size_t>(steps), 0);
      if (steps > 0) {
        rewards.back() = res.success ? 1.0 : 0.0;
        dones.back() = 1;
      }
      demo.Write("rewards", H5Type::kF64, {steps}, rewards.data());
      demo.Write("dones", H5Type::kI64, {steps}, dones.data());
      WriteArrays(demo.Create("context"), context);
      const H5Group raw = demo.Create("raw");
      WriteRaw(raw, log);
      WriteControlLog(raw, control_log, control_spec);
      demo.Attr("num_samples", steps);
      demo.Attr("seed", static_cast<std::int64_t>(seed));
      demo.Attr("success", static_cast<std::int64_t>(res.success ? 1 : 0));
      demo.Attr("outcome", res.outcome);
      demo.Attr("reason", res.reason);
      sum.episodes += 1;
      sum.successes += res.success ? 1 : 0;
      sum.samples += steps;
      if (progress) progress(e, res, steps);
    }
    nlohmann::json env_args = {{"env_name", r.task}, {"type", "omniumi"}, {"env_kwargs", kwargs}};
    data.Attr("env_args", env_args.dump());
    data.Attr("total", sum.samples);
    data.Attr("omniumi_spec_version", static_cast<std::int64_t>(policy::kSpecVersion));
    data.Attr("depth_downsample", static_cast<std::int64_t>(r.depth_downsample));
  });
  sum.bytes = fs::file_size(out);
  return sum;
}

ReplayLog LoadReplayLog(const std::string& path, int demo) {
  const H5File file = H5File::OpenReadOnly(path);
  const H5Group data = file.Root().Open("data");
  const std::string name = "demo_" + std::to_string(demo);
  if (!data.Has(name)) {
    const auto kids = data.Children();
    throw UserError(path + ": no data/" + name + " (it has " + std::to_string(kids.size()) +
                    " demos)");
  }
  const H5Group raw = data.Open(name).Open("raw");
  ReplayLog out;
  std::vector<std::int64_t> shape;
  auto need = [&](const std::string& ds, std::int64_t n, std::int64_t cols) {
    std::vector<double> v = raw.Read(ds, &shape);
    if (shape.empty() || shape[0] != n ||
        (cols > 0 && v.size() != static_cast<std::size_t>(n * cols)))
      throw UserError(path + ": " + raw.path() + "/" + ds + ": shape does not match ft_stamp");
    return v;
  };
  // Replay looks readings up by time: stamps must be finite and never go back.
  auto check_stamps = [&](const std::vector<double>& t, const std::string& ds) {
    for (std::size_t i = 0; i < t.size(); ++i) {
      if (!std::isfinite(t[i]))
        throw UserError(path + ": " + raw.path() + "/" + ds + ": reading " + std::to_string(i) +
                        " has a non-finite stamp");
      if (i > 0 && t[i] < t[i - 1])
        throw UserError(path + ": " + raw.path() + "/" + ds + ": reading " + std::to_string(i) +
                        " goes back in time (stamps must not decrease)");
    }
  };
  const std::vector<double> ft_t = raw.Read("ft_stamp", &shape);
  check_stamps(ft_t, "ft_stamp");
  const auto n = static_cast<std::int64_t>(ft_t.size());
  const std::vector<double> ft = need("ft", n, 6), pose = need("ft_pose", n, 16),
                            wee = need("ft_wrench_ee", n, 6);
  for (std::int64_t i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    hal::WrenchSample w;
    w.stamp = ft_t[k];
    for (int j = 0; j < 6; ++j) w.w[j] = ft[6 * k + static_cast<std::size_t>(j)];
    out.log.ft.push_back(w);
    hal::PoseSample p;
    p.stamp = ft_t[k];
    p.valid = true;
    p.pose = Unflatten(
        {pose.begin() + static_cast<long>(16 * k), pose.begin() + static_cast<long>(16 * k + 16)},
        "ft_pose");
    out.log.ft_pose.push_back(p);
    core::Vector6d e;
    for (int j = 0; j < 6; ++j) e[j] = wee[6 * k + static_cast<std::size_t>(j)];
    out.wrench_ee.push_back(e);
  }
  const std::vector<double> g_t = raw.Read("gripper_stamp", &shape);
  check_stamps(g_t, "gripper_stamp");
  const auto m = static_cast<std::int64_t>(g_t.size());
  auto need_g = [&](const std::string& ds) {
    std::vector<double> v = raw.Read(ds, &shape);
    if (static_cast<std::int64_t>(v.size()) != m)
      throw UserError(path + ": " + raw.path() + "/" + ds + ": length does not match");
    return v;
  };
  out.grasp_force = need_g("grasp_force");
  // The encoder angle, the driver's applied current and the monitor that judged them: logs
  // recorded before omniumi kept them replay every reading as used.
  bool monitored = false;
  out.log.gripper = ReadGripperColumns(raw, kSensingGripper, path, true, &monitored);
  if (monitored) {
    sensors::GripperMonitor::Spec mo;
    mo.jump_margin_rad = raw.AttrDouble("gripper_monitor_jump_margin_rad");
    mo.drift_rad_per_s = raw.AttrDouble("gripper_monitor_drift_rad_per_s");
    mo.spike_current_A = raw.AttrDouble("gripper_monitor_spike_current_A");
    mo.width_per_rad = raw.AttrDouble("gripper_monitor_width_per_rad");
    try {
      (void)sensors::GripperMonitor(mo);  // the checks' own validation
    } catch (const UserError& e) {
      throw UserError(path + ": " + raw.path() + ": gripper_monitor_*: " + e.what());
    }
    out.gripper_monitor = mo;
  }
  auto vec3 = [&](const std::string& a) {
    const auto v = raw.AttrVector(a);
    if (v.size() != 3) throw UserError(path + ": " + raw.path() + ": " + a + ": expected 3");
    return Eigen::Vector3d(v[0], v[1], v[2]);
  };
  auto& c = out.compensator;
  c.payload.mass = raw.AttrDouble("payload_mass_kg");
  c.payload.com = vec3("payload_com_m");
  c.payload.force_bias = vec3("force_bias_N");
  c.payload.torque_bias = vec3("torque_bias_Nm");
  c.T_sensor_ee = Unflatten(raw.AttrVector("T_sensor_ee"), "T_sensor_ee");
  c.g_world = vec3("g_world");
  c.cutoff_hz = raw.AttrDouble("ft_cutoff_hz");
  c.rate_hz = raw.AttrDouble("ft_rate_hz");
  auto& g = out.grasp;
  g.k_tau = raw.AttrDouble("k_tau_Nm_per_A");
  g.r_g = raw.AttrDouble("r_g_m");
  g.cutoff_hz = raw.AttrDouble("grasp_cutoff_hz");
  g.rate_hz = raw.AttrDouble("grasp_rate_hz");
  g.friction_compensation = raw.AttrDouble("grasp_friction_compensation") > 0.5;
  g.coulomb_Nm = raw.AttrDouble("coulomb_Nm");
  g.viscous_Nms = raw.AttrDouble("viscous_Nms");
  g.velocity_deadband = raw.AttrDouble("velocity_deadband");
  return out;
}

ReplayResult Replay(const ReplayLog& in) {
  ReplayResult out;
  hal::ReplayForceTorqueSensor ft(in.log.ft);
  hal::ReplayPoseTracker pose(in.log.ft_pose);
  hal::ReplayGripper gripper(in.log.gripper);
  sensors::WrenchCompensator comp(in.compensator);
  sensors::GraspForceEstimator grasp(in.grasp);
  hal::WrenchSample w;
  hal::PoseSample p;
  for (std::size_t i = 0; i < in.log.ft.size(); ++i) {
    const double t = in.log.ft[i].stamp;
    if (!ft.Read(t, &w).ok() || !pose.Read(t, &p).ok()) continue;
    core::Vector6d w_ee;
    (void)comp.Update(p.pose.linear(), w.w, &w_ee);
    out.ft_stamp.push_back(t);
    out.wrench_ee.push_back(w_ee);
    out.max_wrench_diff =
        std::max(out.max_wrench_diff, (w_ee - in.wrench_ee[i]).cwiseAbs().maxCoeff());
  }
  if (in.gripper_monitor) {
    // The robot's own gripper read (runtime::SensingPipeline): the monitor first, then the
    // estimate from the readings it passed, as online.
    runtime::SensingDevices dev;
    dev.gripper = &gripper;
    runtime::SensingPipeline::Spec ps;
    ps.grasp = in.grasp;
    ps.gripper_monitor = *in.gripper_monitor;
    runtime::SensingLog replayed;
    ps.log = &replayed;
    runtime::SensingPipeline pipeline(dev, ps);
    for (std::size_t i = 0; i < in.log.gripper.size(); ++i) {
      const double t = in.log.gripper[i].stamp;
      (void)pipeline.ReadGripper(t);
      const double f = replayed.grasp_force.back();
      out.gripper_stamp.push_back(t);
      out.grasp_force.push_back(f);
      out.max_grasp_diff = std::max(out.max_grasp_diff, std::abs(f - in.grasp_force[i]));
    }
    return out;
  }
  hal::GripperState g;
  for (std::size_t i = 0; i < in.log.gripper.size(); ++i) {
    const double t = in.log.gripper[i].stamp;
    if (!gripper.Read(t, &g).ok()) continue;
    double f = 0.0;
    (void)grasp.Update(g.motor_current, g.motor_velocity, &f);
    out.gripper_stamp.push_back(t);
    out.grasp_force.push_back(f);
    out.max_grasp_diff = std::max(out.max_grasp_diff, std::abs(f - in.grasp_force[i]));
  }
  return out;
}

}  // namespace omniumi::data
