#include "calib/protocol.h"

#include <algorithm>
#include <cmath>
#include <iterator>

#include "core/rng.h"
#include "core/status.h"
#include "sim/bilateral_rig.h"
#include "sim/contacts.h"
#include "sim/model.h"
#include "sim/mujoco_hal.h"
#include "sim/scene.h"
#include "sim/twin.h"

namespace omniumi::calib {

namespace {

constexpr double kDt = 0.001;        // s, the bench's physics step and sample period
constexpr double kSettleS = 0.3;     // s before the first sample, at the first sample's inputs
constexpr double kOpenWidth = 0.07;  // m
constexpr double kGraspZ = 0.8543;   // m, the block's centre between the pads (world z)
constexpr double kParkedX = 0.3;     // m, the block parked aside

void Hold(Script* s, double seconds, double width, bool block_in = false, double block_z = 0.0) {
  const int n = static_cast<int>(std::lround(seconds / kDt));
  const Eigen::Quaterniond q = s->hand.empty() ? Eigen::Quaterniond(0, 1, 0, 0) : s->hand.back();
  for (int i = 0; i < n; ++i) {
    s->width_command.push_back(width);
    s->block_in.push_back(block_in ? 1 : 0);
    s->block_z.push_back(block_z);
    s->hand.push_back(q);
    s->recorded.push_back(1);
  }
}

Script GripperFree(core::Rng& rng) {
  Script s;
  Hold(&s, 0.3, kOpenWidth);
  for (int k = 0; k < 6; ++k) Hold(&s, 0.4, rng.Uniform(0.015, 0.072));
  // A chirp around the mid width: the frequency from f0 to f1 over T.
  const double f0 = 0.5, f1 = 5.0, T = 1.3, mid = 0.045, amp = rng.Uniform(0.015, 0.025);
  for (int i = 0; i < static_cast<int>(std::lround(T / kDt)); ++i) {
    const double t = i * kDt;
    const double phase = 2.0 * M_PI * (f0 * t + 0.5 * (f1 - f0) * t * t / T);
    Hold(&s, kDt, mid + amp * std::sin(phase));
  }
  // A slow triangle (about 30 mm/s of width): Coulomb friction outweighs the viscous part.
  const double lo = rng.Uniform(0.018, 0.025), T2 = 1.5;
  const int n = static_cast<int>(std::lround(T2 / kDt));
  for (int i = 0; i <= n; ++i) Hold(&s, kDt, kOpenWidth + (lo - kOpenWidth) * i / n);
  for (int i = 0; i <= n; ++i) Hold(&s, kDt, lo + (kOpenWidth - lo) * i / n);
  return s;
}

// The width target from `from` to `to` in a straight line over `seconds`.
void Ramp(Script* s, double seconds, double from, double to, double block_z = 0.0) {
  const int n = static_cast<int>(std::lround(seconds / kDt));
  for (int i = 1; i <= n; ++i) Hold(s, kDt, from + (to - from) * i / n, true, block_z);
}

Script GripperBlock(core::Rng& rng) {
  Script s;
  const double near = kBlockWidth + 0.006;
  Hold(&s, 0.2, kOpenWidth, true);
  Ramp(&s, 0.2, kOpenWidth, near);
  // Squeezes: the width target ramps to this far inside the block (the P loop's torque grows
  // with it), so that the pads meet the block slowly: an impact's bounce would make the replay
  // hinge on the contact solver's transient rather than on the parameters.
  for (int k = 0; k < 4; ++k) {
    const double target = kBlockWidth - rng.Uniform(0.0005, 0.005);
    Ramp(&s, 0.25, near, target);
    Hold(&s, 0.35, target, true);
    Ramp(&s, 0.1, target, near);
  }
  // Slip: hold, then pull the block 8 mm down the approach axis at 4 mm/s. (Faster, 20 mm/s,
  // the pads' soft contacts lose the block for a few ms every 0.15 s: a stick-slip cycle of
  // the solver, not of the device.)
  const double squeeze = kBlockWidth - rng.Uniform(0.002, 0.004);
  Ramp(&s, 0.25, near, squeeze);
  Hold(&s, 0.3, squeeze, true);
  const int n = static_cast<int>(std::lround(2.0 / kDt));
  for (int i = 1; i <= n; ++i) Hold(&s, kDt, squeeze, true, -0.008 * i / n);
  Hold(&s, 0.2, squeeze, true, -0.008);
  Hold(&s, 0.3, kOpenWidth, true, -0.008);
  return s;
}

// Presses of the pads onto the block's faces at spots along the approach axis: the block moves to
// the spot while the gripper is open, then the pads close on it, hold and open again. Within
// +-8 mm the 16 mm block's face stays within the 32 mm pads' (scenes/calib_bench.xml says why).
Script PadPress(core::Rng& rng) {
  Script s;
  const double near = kBlockWidth + 0.006;
  double z = 0.0;
  Hold(&s, 0.2, kOpenWidth, true);
  for (int k = 0; k < 6; ++k) {
    const double z_next = rng.Uniform(-0.008, 0.008);
    const int move = static_cast<int>(std::lround(0.15 / kDt));
    for (int i = 1; i <= move; ++i) Hold(&s, kDt, kOpenWidth, true, z + (z_next - z) * i / move);
    z = z_next;
    Ramp(&s, 0.15, kOpenWidth, near, z);
    const double target = kBlockWidth - rng.Uniform(0.0005, 0.004);
    Ramp(&s, 0.25, near, target, z);
    Hold(&s, 0.2, target, true, z);
    Ramp(&s, 0.1, target, near, z);
    Ramp(&s, 0.05, near, kOpenWidth, z);
  }
  Hold(&s, 0.1, kOpenWidth, true, z);
  return s;
}

Script FtStatic(core::Rng& rng) {
  Script s;
  const Eigen::Quaterniond down(0, 1, 0, 0);  // the keyframe's hand: gripper pointing down
  Eigen::Quaterniond prev = down;
  for (int k = 0; k < 8; ++k) {
    // A random axis, up to 100 degrees from pointing down (the first pose: down itself).
    Eigen::Vector3d axis(rng.Normal(), rng.Normal(), rng.Normal());
    const double angle = k == 0 ? 0.0 : rng.Uniform(0.3, 1.75);
    const Eigen::Quaterniond q =
        Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis.normalized())) * down;
    // 0.3 s of slerp to the pose, 0.3 s still, then 1 s recorded.
    const int move = static_cast<int>(std::lround(0.3 / kDt));
    for (int i = 1; i <= move; ++i) {
      s.hand.push_back(prev.slerp(static_cast<double>(i) / move, q));
      s.width_command.push_back(kOpenWidth);
      s.block_in.push_back(0);
      s.block_z.push_back(0.0);
      s.recorded.push_back(0);
    }
    const std::size_t still = s.size();
    Hold(&s, 0.3, kOpenWidth);
    for (std::size_t i = still; i < s.size(); ++i) s.recorded[i] = 0;
    Hold(&s, 1.0, kOpenWidth);
    prev = q;
  }
  return s;
}

}  // namespace

const std::vector<std::string>& ProtocolNames() {
  static const std::vector<std::string> names = {"gripper_free", "gripper_block", "pad_press",
                                                 "ft_static"};
  return names;
}

void CheckProtocol(const std::string& name, const std::string& where) {
  std::string choices;
  for (const auto& n : ProtocolNames()) {
    if (n == name) return;
    choices += (choices.empty() ? "" : ", ") + n;
  }
  throw core::UserError(where + ": unknown protocol '" + name + "' (choose " + choices + ")");
}

bool HasTactile(const std::string& protocol) { return protocol == "pad_press"; }

Script MakeScript(const std::string& protocol, std::uint64_t seed) {
  CheckProtocol(protocol, "protocol");
  core::Rng rng(seed, 0, "protocol." + protocol);
  Script s = protocol == "gripper_free"    ? GripperFree(rng)
             : protocol == "gripper_block" ? GripperBlock(rng)
             : protocol == "pad_press"     ? PadPress(rng)
                                           : FtStatic(rng);
  s.protocol = protocol;
  return s;
}

std::map<std::string, double> BenchNominal() {
  const sim::SceneConfig cfg = sim::ResolveScene("calib_bench");
  const sim::Twin twin(cfg, sim::Twin::Options::WithSeed(0));
  return sim::NominalTwinParams(twin.model(), cfg.gripper->params,
                                sim::LoadSensorProfile(sim::DefaultSensorProfilePath()),
                                cfg.mjcf_path);
}

// A device drawn around the nominal twin: every parameter times U(1 - range, 1 + range), the F/T
// zero offset from the profile's device-to-device spread.
sim::TwinParams RandomDevice(std::uint64_t seed, double range) {
  const std::map<std::string, double> nominal = BenchNominal();
  const sim::SensorProfile profile = sim::LoadSensorProfile(sim::DefaultSensorProfilePath());
  core::Rng rng(seed, 0, "calibration.device");
  sim::TwinParams p;
  for (const auto& info : sim::TwinParamList()) {
    if (std::find(std::begin(sim::kFtBiasKeys), std::end(sim::kFtBiasKeys), info.name) !=
        std::end(sim::kFtBiasKeys)) {  // a zero offset, drawn as the profile draws a session's
      p.values[info.name] =
          rng.Normal(0.0, info.unit == "N" ? profile.ft.bias_force : profile.ft.bias_torque);
    } else {
      const double base =
          info.name == "tactile.marker_noise_m" ? kDeviceMarkerNoiseM : nominal.at(info.name);
      // A parameter the nominal twin does not have (an ideal gearbox, continuous marker
      // coordinates) stays off and draws nothing, so the other draws do not move.
      p.values[info.name] = base == 0.0 ? 0.0 : base * rng.Uniform(1.0 - range, 1.0 + range);
    }
  }
  // MuJoCo keeps a contact's time constant at two physics steps or more (refsafe): a stiffer
  // draw would act as that, so the device file says what the device is.
  double& tc = p.values["pad.timeconst_s"];
  tc = std::max(tc, 2.0 * kBenchTimestep);
  return p;
}

Streams Simulate(const Script& script, const sim::TwinParams& params, const SimOptions& options) {
  const sim::SceneConfig cfg = sim::ResolveScene("calib_bench");
  sim::Gains gains;
  gains.twin = params;
  sim::Twin::Options to = sim::Twin::Options::WithSeed(options.device_seed);
  to.gains = &gains;
  to.models = options.models;
  sim::Twin twin(cfg, to);
  // On the bench the device is clamped, not hand-held: the hand's weld as stiff as the block's.
  mjModel* mm = twin.mutable_model();
  mm->eq_solref[mjNREF * sim::RequireId(mm, mjOBJ_EQUALITY, "hand_grip", cfg.mjcf_path)] = 0.002;
  const mjModel* m = mm;
  mjData* d = twin.data();

  sim::SensorProfile profile = sim::LoadSensorProfile(sim::DefaultSensorProfilePath());
  sim::ApplyTwinParams(params, &profile);
  if (!options.noise) {
    profile.ft.noise_force = profile.ft.noise_torque = 0.0;
    profile.ft.drift_force = profile.ft.drift_torque = 0.0;
    profile.ft.device_bias_set = true;
    profile.ft.device_bias.fill(0.0);
    profile.motor_current.noise = profile.motor_current.quantization = 0.0;
    profile.tactile.marker_noise = profile.tactile.marker_quantization = 0.0;
  }
  const bool tactile = HasTactile(script.protocol);
  const sensors::ElasticMarkerModel gel(
      sensors::ElasticMarkerModel::Spec{.youngs_modulus = profile.tactile.youngs_modulus});
  sim::SimTactileSensor tac_l(m, d, "pad_left_geom", "pad_left", gel, cfg.mjcf_path);
  sim::SimTactileSensor tac_r(m, d, "pad_right_geom", "pad_right", gel, cfg.mjcf_path);
  core::Rng marker_noise(options.device_seed, 0, "tactile_marker_noise");
  tac_l.SetMarkerNoise(profile.tactile.marker_noise, &marker_noise);
  tac_r.SetMarkerNoise(profile.tactile.marker_noise, &marker_noise);
  tac_l.SetMarkerQuantization(profile.tactile.marker_quantization);
  tac_r.SetMarkerQuantization(profile.tactile.marker_quantization);
  const long frame_every =
      std::max(1L, std::lround(1.0 / (profile.tactile.rate_hz * kBenchTimestep)));
  sensors::MarkerField dm;
  sim::SimForceTorqueSensor ft(m, d, profile.ft, options.device_seed, 0, cfg.mjcf_path);
  sim::CurrentSensorModel current(profile.motor_current, options.device_seed, 0, "motor_current");
  core::Rng load_cell(options.device_seed, 0, "load_cell");
  const int block = m->body_mocapid[sim::RequireId(m, mjOBJ_BODY, "block_mount", cfg.mjcf_path)];
  const int hand = m->body_mocapid[sim::RequireId(m, mjOBJ_BODY, "hand", cfg.mjcf_path)];
  const int block_body = sim::RequireId(m, mjOBJ_BODY, "block", cfg.mjcf_path);
  const int pad_l = sim::RequireId(m, mjOBJ_GEOM, "pad_left_geom", cfg.mjcf_path);
  const int pad_r = sim::RequireId(m, mjOBJ_GEOM, "pad_right_geom", cfg.mjcf_path);

  const auto set_inputs = [&](std::size_t k) {
    twin.SetGripperWidth(script.width_command[k]);
    d->mocap_pos[3 * block + 0] = script.block_in[k] ? 0.0 : kParkedX;
    d->mocap_pos[3 * block + 2] = kGraspZ + script.block_z[k];
    const Eigen::Quaterniond& q = script.hand[k];
    d->mocap_quat[4 * hand + 0] = q.w();
    d->mocap_quat[4 * hand + 1] = q.x();
    d->mocap_quat[4 * hand + 2] = q.y();
    d->mocap_quat[4 * hand + 3] = q.z();
  };
  const std::size_t n = script.size();
  Streams s;
  if (n == 0) return s;
  set_inputs(0);
  // The block starts where its mount is, at rest (the weld then only holds it).
  const int block_jnt = sim::RequireId(m, mjOBJ_JOINT, "block_free", cfg.mjcf_path);
  for (int i = 0; i < 3; ++i) d->qpos[m->jnt_qposadr[block_jnt] + i] = d->mocap_pos[3 * block + i];
  for (int i = 0; i < 6; ++i) d->qvel[m->jnt_dofadr[block_jnt] + i] = 0.0;
  mj_forward(m, d);
  twin.Run(kSettleS);
  const double t0 = d->time;
  std::size_t k = 0;
  twin.Run(static_cast<double>(n) * m->opt.timestep, [&] {
    if (k >= n) return;
    const hal::GripperState& g = twin.gripper_state();
    s.t.push_back(d->time - t0);
    s.gripper_width.push_back(g.width);
    s.motor_velocity.push_back(g.motor_velocity);
    s.current_command.push_back(g.motor_current);
    s.motor_current.push_back(current.Measure(g.motor_current));
    double squeeze = sim::PadGraspForce(m, d, pad_l, pad_r);
    double shear = sim::ContactForceOnBody(m, d, block_body).z();
    if (options.noise) {
      squeeze += load_cell.Normal(0.0, kLoadCellNoiseN);
      shear += load_cell.Normal(0.0, kLoadCellNoiseN);
    }
    s.block_force.push_back(squeeze);
    s.block_shear.push_back(shear);
    hal::WrenchSample w;
    (void)ft.Read(d->time, &w);
    s.ft.push_back(w.w);
    s.ft_pose.push_back(sim::SitePose(d, ft.site()));
    if (tactile && static_cast<long>(k) % frame_every == 0) {
      s.tactile_t.push_back(d->time - t0);
      for (sim::SimTactileSensor* pad : {&tac_l, &tac_r}) {
        (void)pad->Read(d->time, dm.data());
        s.tactile_markers.insert(s.tactile_markers.end(), dm.data(), dm.data() + dm.size());
      }
    }
    if (++k < n) set_inputs(k);
  });
  return s;
}

}  // namespace omniumi::calib
