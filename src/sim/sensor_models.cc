#include "sim/sensor_models.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "sim/model.h"
#include "sim/mujoco_hal.h"
#include "sim/scene.h"
#include "sim/yaml_node.h"

namespace omniumi::sim {

namespace {
// A faults section's `kinds` list as bits of the names' order.
template <std::size_t N>
std::uint32_t KindBits(YamlNode& z, const char* const (&names)[N]) {
  std::uint32_t bits = 0;
  for (const std::string& k : z.Strings("kinds")) {
    std::uint32_t bit = 0;
    std::string known;
    for (std::size_t i = 0; i < N; ++i) {
      if (k == names[i]) bit = 1u << i;
      known += (i > 0 ? ", " : "") + std::string(names[i]);
    }
    if (bit == 0) z.Fail("kinds", "unknown kind '" + k + "' (known: " + known + ")");
    bits |= bit;
  }
  return bits;
}

// A camera's optional frame-drop section.
CameraFaultProfile CameraFaults(YamlNode z) {
  CameraFaultProfile q;
  q.rate_hz = z.Number("rate_hz", std::nullopt, 0.0, 1000.0);
  q.duration_s = z.Number("duration_s", q.duration_s, 1e-4, 60.0);
  z.Finish();
  return q;
}
}  // namespace

SensorProfile LoadSensorProfile(const std::string& yaml_path) {
  YamlNode root(ParseYamlFile(yaml_path), yaml_path, "");
  SensorProfile p;
  p.path = yaml_path;
  {
    YamlNode f = root.Child("ft");
    p.ft.rate_hz = f.Number("rate_hz", std::nullopt, 1e-3);
    p.ft.latency = f.Number("latency_s", std::nullopt, 0.0);
    p.ft.noise_force = f.Number("noise_force_N", std::nullopt, 0.0);
    p.ft.noise_torque = f.Number("noise_torque_Nm", std::nullopt, 0.0);
    p.ft.bias_force = f.Number("bias_force_N", std::nullopt, 0.0);
    p.ft.bias_torque = f.Number("bias_torque_Nm", std::nullopt, 0.0);
    p.ft.drift_force = f.Number("drift_force_N_per_sqrt_s", std::nullopt, 0.0);
    p.ft.drift_torque = f.Number("drift_torque_Nm_per_sqrt_s", std::nullopt, 0.0);
    const auto rf = f.Numbers("range_force_N", 3, 1e-9);
    const auto rt = f.Numbers("range_torque_Nm", 3, 1e-9);
    std::copy(rf.begin(), rf.end(), p.ft.range_force.begin());
    std::copy(rt.begin(), rt.end(), p.ft.range_torque.begin());
    if (f.Has("faults")) {  // optional: none when absent
      YamlNode z = f.Child("faults");
      FtFaultProfile& q = p.ft.faults;
      q.rate_hz = z.Number("rate_hz", std::nullopt, 0.0, 1000.0);
      q.duration_s = z.Number("duration_s", q.duration_s, 1e-4, 60.0);
      if (z.Has("kinds")) q.kinds = KindBits(z, kFtFaultNames);
      q.bias_jump_force = z.Number("bias_jump_force_N", q.bias_jump_force, 0.0, 1e4);
      q.bias_jump_torque = z.Number("bias_jump_torque_Nm", q.bias_jump_torque, 0.0, 1e3);
      q.seed = static_cast<std::uint64_t>(z.Number("seed", 0.0, 0.0, 9007199254740992.0));
      z.Finish();
    }
    if (f.Has("monitor")) {  // optional: the defaults when absent
      YamlNode z = f.Child("monitor");
      FtMonitorProfile& q = p.ft.monitor;
      q.stale_after_s = z.Number("stale_after_s", q.stale_after_s, 1e-5, 10.0);
      q.stuck_samples = static_cast<int>(z.Number("stuck_samples", q.stuck_samples, 2.0, 1e6));
      q.jump_force = z.Number("jump_force_N", q.jump_force, 1e-6, 1e6);
      q.jump_torque = z.Number("jump_torque_Nm", q.jump_torque, 1e-6, 1e6);
      q.stop_after_s = z.Number("stop_after_s", q.stop_after_s, 1e-3, 60.0);
      z.Finish();
    }
    f.Finish();
  }
  {
    YamlNode c = root.Child("motor_current");
    p.motor_current.rate_hz = c.Number("rate_hz", std::nullopt, 1e-3);
    p.motor_current.latency = c.Number("latency_s", std::nullopt, 0.0);
    p.motor_current.noise = c.Number("noise_A", std::nullopt, 0.0);
    p.motor_current.quantization = c.Number("quantization_A", std::nullopt, 0.0);
    c.Finish();
  }
  if (root.Has("gripper")) {  // optional: no faults and the default monitor when absent
    YamlNode g = root.Child("gripper");
    if (g.Has("faults")) {
      YamlNode z = g.Child("faults");
      GripperFaultProfile& q = p.gripper.faults;
      q.rate_hz = z.Number("rate_hz", std::nullopt, 0.0, 1000.0);
      q.duration_s = z.Number("duration_s", q.duration_s, 1e-4, 60.0);
      if (z.Has("kinds")) q.kinds = KindBits(z, kGripperFaultNames);
      q.glitch_rad = z.Number("glitch_rad", q.glitch_rad, 0.0, 1e3);
      q.spike_A = z.Number("spike_A", q.spike_A, 0.0, 1e3);
      q.seed = static_cast<std::uint64_t>(z.Number("seed", 0.0, 0.0, 9007199254740992.0));
      z.Finish();
    }
    if (g.Has("monitor")) {
      YamlNode z = g.Child("monitor");
      GripperMonitorProfile& q = p.gripper.monitor;
      q.jump_margin_rad = z.Number("jump_margin_rad", q.jump_margin_rad, 1e-9, 1e3);
      q.drift_rad_per_s = z.Number("drift_rad_per_s", q.drift_rad_per_s, 0.0, 1e3);
      q.spike_current_A = z.Number("spike_current_A", q.spike_current_A, 1e-9, 1e3);
      q.stop_after_s = z.Number("stop_after_s", q.stop_after_s, 1e-3, 60.0);
      z.Finish();
    }
    g.Finish();
  }
  {
    YamlNode t = root.Child("tactile");
    p.tactile.rate_hz = t.Number("rate_hz", std::nullopt, 1e-3);
    p.tactile.latency = t.Number("latency_s", std::nullopt, 0.0);
    p.tactile.youngs_modulus = t.Number("youngs_modulus_Pa", p.tactile.youngs_modulus, 1e3, 1e9);
    p.tactile.marker_noise = t.Number("marker_noise_m", p.tactile.marker_noise, 0.0, 1e-2);
    p.tactile.marker_quantization =
        t.Number("marker_quantization_m", p.tactile.marker_quantization, 0.0, 1e-2);
    t.Finish();
  }
  {
    YamlNode t = root.Child("tracker");
    p.tracker.rate_hz = t.Number("rate_hz", std::nullopt, 1e-3);
    p.tracker.latency = t.Number("latency_s", std::nullopt, 0.0);
    p.tracker.noise_position = t.Number("noise_position_m", std::nullopt, 0.0);
    p.tracker.noise_rotation = t.Number("noise_rotation_rad", std::nullopt, 0.0);
    if (t.Has("faults")) {  // optional: no tracking loss when absent
      YamlNode z = t.Child("faults");
      p.tracker.faults.rate_hz = z.Number("rate_hz", std::nullopt, 0.0, 1000.0);
      p.tracker.faults.duration_s = z.Number("duration_s", p.tracker.faults.duration_s, 1e-4, 60.0);
      z.Finish();
    }
    t.Finish();
  }
  {
    YamlNode h = root.Child("hub");
    p.hub.jitter = h.Number("jitter_s", std::nullopt, 0.0);
    p.hub.drop_probability = h.Number("drop_probability", std::nullopt, 0.0, 1.0);
    if (h.Has("bursts")) {  // optional: none when absent
      YamlNode z = h.Child("bursts");
      p.hub.burst_rate_hz = z.Number("rate_hz", std::nullopt, 0.0, 1000.0);
      p.hub.burst_duration_s = z.Number("duration_s", p.hub.burst_duration_s, 1e-4, 60.0);
      p.hub.burst_latency_s = z.Number("latency_s", p.hub.burst_latency_s, 0.0, 10.0);
      z.Finish();
    }
    if (h.Has("monitor")) {
      YamlNode z = h.Child("monitor");
      p.hub.stale_periods = z.Number("stale_periods", p.hub.stale_periods, 1.0, 1e6);
      z.Finish();
    }
    h.Finish();
  }
  {
    YamlNode f = root.Child("fisheye");
    p.fisheye.rate_hz = f.Number("rate_hz", std::nullopt, 1e-3);
    p.fisheye.width = static_cast<int>(f.Number("width", std::nullopt, 8, 4096));
    p.fisheye.height = static_cast<int>(f.Number("height", std::nullopt, 8, 4096));
    p.fisheye.face_scale = f.Number("face_scale", std::nullopt, 0.1, 4.0);
    if (f.Has("faults")) p.fisheye.faults = CameraFaults(f.Child("faults"));
    YamlNode c = f.Child("calibration");
    auto& kb = p.fisheye.native;
    kb.width = static_cast<int>(c.Number("width", std::nullopt, 8, 16384));
    kb.height = static_cast<int>(c.Number("height", std::nullopt, 8, 16384));
    kb.fx = kb.fy = c.Number("f", std::nullopt, 1.0);
    kb.cx = c.Number("cx", std::nullopt, 0.0, kb.width);
    kb.cy = c.Number("cy", std::nullopt, 0.0, kb.height);
    const auto k = c.Numbers("k", 4);
    std::copy(k.begin(), k.end(), kb.k.begin());
    c.Finish();
    f.Finish();
  }
  {
    YamlNode d = root.Child("depth");
    p.depth.rate_hz = d.Number("rate_hz", std::nullopt, 1e-3);
    if (d.Has("faults")) p.depth.faults = CameraFaults(d.Child("faults"));
    auto& in = p.depth.intrinsics;
    in.width = static_cast<int>(d.Number("width", std::nullopt, 8, 4096));
    in.height = static_cast<int>(d.Number("height", std::nullopt, 8, 4096));
    in.f = d.Number("focal_px", std::nullopt, 1.0);
    in.cx = d.Number("cx", std::nullopt, -0.5, in.width - 0.5);
    in.cy = d.Number("cy", std::nullopt, -0.5, in.height - 0.5);
    auto& n = p.depth.noise;
    n.min_range = d.Number("min_range_m", std::nullopt, 1e-3);
    n.max_range = d.Number("max_range_m", std::nullopt, n.min_range);
    YamlNode z = d.Child("noise");
    n.enabled = z.Bool("enabled", std::nullopt);
    n.sigma_at_1m = z.Number("sigma_at_1m_m", std::nullopt, 0.0);
    n.edge_threshold = z.Number("edge_threshold_m", std::nullopt, 1e-6);
    z.Finish();
    d.Finish();
  }
  root.Finish();
  return p;
}

std::string DefaultSensorProfilePath() { return DataDir() + "/models/sensors/default.yaml"; }

SimForceTorqueSensor::SimForceTorqueSensor(const mjModel* m, const mjData* d,
                                           const FtProfile& profile, std::uint64_t seed,
                                           std::uint64_t episode, const std::string& model_name)
    : d_(d),
      p_(profile),
      noise_(seed, episode, "ft_noise"),
      faults_(seed, episode, "ft_faults/" + std::to_string(profile.faults.seed)) {
  const int f = RequireId(m, mjOBJ_SENSOR, "ft_force", model_name);
  const int tq = RequireId(m, mjOBJ_SENSOR, "ft_torque", model_name);
  force_adr_ = m->sensor_adr[f];
  torque_adr_ = m->sensor_adr[tq];
  site_ = m->sensor_objid[f];
  core::Rng bias(seed, episode, "ft_bias");
  for (int i = 0; i < 3; ++i) bias_[i] = bias.Normal(0.0, p_.bias_force);
  for (int i = 3; i < 6; ++i) bias_[i] = bias.Normal(0.0, p_.bias_torque);
  if (p_.device_bias_set)
    for (int i = 0; i < 6; ++i) bias_[i] = p_.device_bias[static_cast<std::size_t>(i)];
  if (p_.faults.rate_hz > 0.0 && p_.faults.kinds != 0)
    next_event_t_ = -std::log1p(-faults_.Uniform()) / p_.faults.rate_hz;
}

void SimForceTorqueSensor::Inject(double t, hal::WrenchSample* sample) {
  const FtFaultProfile& q = p_.faults;
  if (active_ != 0 && t >= event_end_t_) active_ = 0;
  if (active_ == 0 && t >= next_event_t_) {
    int enabled[5], n = 0;
    for (int i = 0; i < 5; ++i)
      if (q.kinds & (1u << i)) enabled[n++] = i;
    const int kind = enabled[std::min(n - 1, static_cast<int>(faults_.Uniform() * n))];
    ++injected_[static_cast<std::size_t>(kind)];
    axis_ = std::min(5, static_cast<int>(faults_.Uniform() * 6));
    sign_ = faults_.Uniform() < 0.5 ? -1.0 : 1.0;
    if ((1u << kind) == kFtBiasJump) {
      // A random direction, the profile's size, for the force and the torque: it stays.
      Eigen::Vector3d df(faults_.Normal(), faults_.Normal(), faults_.Normal());
      Eigen::Vector3d dt(faults_.Normal(), faults_.Normal(), faults_.Normal());
      bias_.head<3>() += q.bias_jump_force * df.normalized();
      bias_.tail<3>() += q.bias_jump_torque * dt.normalized();
      sample->w.head<3>() += q.bias_jump_force * df.normalized();
      sample->w.tail<3>() += q.bias_jump_torque * dt.normalized();
    } else {
      active_ = 1u << kind;
      held_ = *sample;
      event_end_t_ = t - std::log1p(-faults_.Uniform()) * q.duration_s;
    }
    next_event_t_ = t - std::log1p(-faults_.Uniform()) / q.rate_hz;
  }
  const auto k = static_cast<std::size_t>(axis_ % 3);
  switch (active_) {
    case kFtDropout:
      *sample = held_;
      break;
    case kFtNan:
      sample->w[axis_] = sign_ > 0 ? std::numeric_limits<double>::quiet_NaN()
                                   : std::numeric_limits<double>::infinity();
      break;
    case kFtSaturation:
      sample->w[axis_] = sign_ * (axis_ < 3 ? p_.range_force[k] : p_.range_torque[k]);
      break;
    case kFtStuck:
      sample->w = held_.w;
      break;
    default:
      break;
  }
}

hal::Status SimForceTorqueSensor::Read(double t, hal::WrenchSample* sample) {
  const double dt = t_prev_ < 0.0 ? 0.0 : std::max(t - t_prev_, 0.0);
  t_prev_ = t;
  const double sq = std::sqrt(dt);
  sample->stamp = t;
  for (int i = 0; i < 3; ++i) {
    drift_[i] += noise_.Normal(0.0, p_.drift_force * sq);
    drift_[3 + i] += noise_.Normal(0.0, p_.drift_torque * sq);
    const double f =
        -d_->sensordata[force_adr_ + i] + bias_[i] + drift_[i] + noise_.Normal(0.0, p_.noise_force);
    const double tq = -d_->sensordata[torque_adr_ + i] + bias_[3 + i] + drift_[3 + i] +
                      noise_.Normal(0.0, p_.noise_torque);
    const auto k = static_cast<size_t>(i);
    sample->w[i] = std::clamp(f, -p_.range_force[k], p_.range_force[k]);
    sample->w[3 + i] = std::clamp(tq, -p_.range_torque[k], p_.range_torque[k]);
  }
  if (p_.faults.rate_hz > 0.0 && p_.faults.kinds != 0) Inject(t, sample);
  return hal::Status::Ok();
}

GripperFaults::GripperFaults(const GripperFaultProfile& p, std::uint64_t seed,
                             std::uint64_t episode)
    : p_(p),
      events_(p.kinds != 0 ? p.rate_hz : 0.0, p.duration_s,
              core::Rng(seed, episode, "gripper_faults/" + std::to_string(p.seed))) {}

std::uint32_t GripperFaults::Active(double t) {
  bool began = false;
  if (!events_.Active(t, &began)) return 0;
  if (began) {  // its kind among those enabled, and its sign
    int enabled_kinds[2], n = 0;
    for (int i = 0; i < 2; ++i)
      if (p_.kinds & (1u << i)) enabled_kinds[n++] = i;
    core::Rng& rng = events_.rng();
    const int kind = enabled_kinds[std::min(n - 1, static_cast<int>(rng.Uniform() * n))];
    ++injected_[static_cast<std::size_t>(kind)];
    kind_ = 1u << kind;
    sign_ = rng.Uniform() < 0.5 ? -1.0 : 1.0;
  }
  return kind_;
}

void GripperFaults::Encoder(double t, double r_g, hal::GripperState* s) {
  if (Active(t) != kGripperEncoderGlitch) return;
  s->motor_angle += sign_ * p_.glitch_rad;
  s->width -= sign_ * p_.glitch_rad * r_g;
}

void GripperFaults::Current(double t, double* current) {
  if (Active(t) == kGripperCurrentSpike) *current += sign_ * p_.spike_A;
}

SimTactileSensor::SimTactileSensor(const mjModel* m, const mjData* d, const std::string& pad_geom,
                                   const std::string& pad_site,
                                   const sensors::ElasticMarkerModel& model,
                                   const std::string& model_name)
    : m_(m), d_(d), model_(model) {
  geom_ = RequireId(m, mjOBJ_GEOM, pad_geom, model_name);
  site_ = RequireId(m, mjOBJ_SITE, pad_site, model_name);
}

hal::Status SimTactileSensor::Read(double /*t*/, double* marker_offsets) {
  const Eigen::Isometry3d pad = SitePose(d_, site_);
  const Eigen::Matrix3d Rt = pad.linear().transpose();
  nloads_ = 0;
  for (int i = 0; i < d_->ncon && nloads_ < static_cast<int>(loads_.size()); ++i) {
    const mjContact& c = d_->contact[i];
    if (c.geom1 != geom_ && c.geom2 != geom_) continue;
    mjtNum f[6];
    mj_contactForce(m_, d_, i, f);
    // Contact frame rows: normal (from geom1 to geom2), then the two tangents. The force acts on
    // geom2 along +normal; on geom1 it is the opposite.
    Eigen::Vector3d fw = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) fw += f[k] * Eigen::Map<const Eigen::Vector3d>(c.frame + 3 * k);
    if (c.geom1 == geom_) fw = -fw;
    sensors::PadLoad& l = loads_[static_cast<size_t>(nloads_++)];
    const Eigen::Vector3d p = Rt * (Eigen::Map<const Eigen::Vector3d>(c.pos) - pad.translation());
    l.position = p.head<2>();
    l.force = Rt * fw;
  }
  model_.Compute(loads_.data(), nloads_, &dm_, &depth_);
  Eigen::Map<sensors::MarkerField> out(marker_offsets);
  out = dm_;
  if (noise_sd_ > 0.0 && noise_rng_ != nullptr)
    for (Eigen::Index i = 0; i < out.size(); ++i) out[i] += noise_rng_->Normal(0.0, noise_sd_);
  if (quantum_ > 0.0) {
    const auto& rest = model_.markers();
    for (int k = 0; k < sensors::kMarkers; ++k) {
      for (int j = 0; j < 2; ++j) {
        const double p = rest[static_cast<size_t>(k)][j] + out[2 * k + j];
        out[2 * k + j] = quantum_ * std::round(p / quantum_) - rest_on_grid_[2 * k + j];
      }
    }
  }
  return hal::Status::Ok();
}

void SimTactileSensor::SetMarkerQuantization(double step) {
  quantum_ = step;
  if (step <= 0.0) return;
  const auto& rest = model_.markers();
  for (int k = 0; k < sensors::kMarkers; ++k)
    for (int j = 0; j < 2; ++j)
      rest_on_grid_[2 * k + j] = step * std::round(rest[static_cast<size_t>(k)][j] / step);
}

double SimTactileSensor::normal_force() const {
  double f = 0.0;
  for (int i = 0; i < nloads_; ++i) f += -loads_[static_cast<size_t>(i)].force.z();
  return f;
}

double CurrentSensorModel::Measure(double current) {
  double i = current + rng_.Normal(0.0, p_.noise);
  if (p_.quantization > 0.0) i = p_.quantization * std::round(i / p_.quantization);
  return i;
}

}  // namespace omniumi::sim
