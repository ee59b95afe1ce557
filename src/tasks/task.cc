#include "tasks/task.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>

#include "core/status.h"
#include "sim/cameras.h"
#include "sim/model.h"
#include "sim/mujoco_hal.h"
#include "sim/scene.h"
#include "sim/sensor_models.h"
#include "sim/video.h"

namespace omniumi::tasks {

using core::UserError;

Params::Params(std::vector<ParamDoc> docs) : docs_(std::move(docs)) {}

void Params::Set(const std::string& key, double value) {
  for (auto& d : docs_) {
    if (d.key != key) continue;
    if (!std::isfinite(value) || value < d.lo || value > d.hi)
      throw UserError("--param " + key + ": " + std::to_string(value) + " is outside [" +
                      std::to_string(d.lo) + ", " + std::to_string(d.hi) + "]");
    d.value = value;
    return;
  }
  std::string known;
  for (const auto& d : docs_) known += (known.empty() ? "" : ", ") + d.key;
  throw UserError("--param " + key + ": unknown key (this task has: " + known + ")");
}

void Params::SetFromString(const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw UserError("--param " + assignment + ": expected key=value");
  const std::string key = assignment.substr(0, eq), text = assignment.substr(eq + 1);
  size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size())
    throw UserError("--param " + key + ": '" + text + "' is not a number");
  Set(key, v);
}

bool Params::Has(const std::string& key) const {
  for (const auto& d : docs_)
    if (d.key == key) return true;
  return false;
}

double Params::Get(const std::string& key) const {
  for (const auto& d : docs_)
    if (d.key == key) return d.value;
  throw std::logic_error("task parameter '" + key + "' is not declared");
}

Task::Task(std::vector<ParamDoc> params) : params_(std::move(params)) {
  schedule_.k_max = 2000.0;
  schedule_.k_min = 400.0;
  schedule_.f_scale = 10.0;
}

void Task::ScaleBodyMass(mjModel* m, int body, double scale) {
  m->body_mass[body] *= scale;
  for (int i = 0; i < 3; ++i) m->body_inertia[3 * body + i] *= scale;
}

void Task::ScaleLights(core::Rng& rng, mjModel* m, double spread) {
  for (int l = 0; l < m->nlight; ++l) {
    const double s = rng.Uniform(1.0 - spread, 1.0 + spread);
    for (int i = 0; i < 3; ++i)
      m->light_diffuse[3 * l + i] = static_cast<float>(m->light_diffuse[3 * l + i] * s);
  }
}

namespace {

// Payload beyond the F/T sensor on the arm as `omniumi calibrate-ft` identifies it (seed 0,
// README "Sensing"): mass and centre of mass in the sensor frame. The bias is re-tared per
// episode.
sensors::PayloadParams CalibratedArmPayload() {
  sensors::PayloadParams p;
  p.mass = 0.64595;
  p.com = Eigen::Vector3d(0.0, 0.0, 0.043358);
  return p;
}

Eigen::Isometry3d Interpolate(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double s) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.translation() = a.translation() + s * (b.translation() - a.translation());
  out.linear() = Eigen::Quaterniond(a.linear())
                     .slerp(s, Eigen::Quaterniond(b.linear()))
                     .normalized()
                     .toRotationMatrix();
  return out;
}

}  // namespace

EpisodeResult Task::Run(Policy& policy, std::uint64_t seed, const RunOptions& options) {
  const auto wall0 = std::chrono::steady_clock::now();
  EpisodeResult result;
  result.task = name();
  result.policy = policy.name();
  result.seed = seed;

  const sim::SceneConfig cfg = sim::ResolveScene(scene());
  if (!cfg.arm || !cfg.gripper)
    throw std::logic_error(name() + ": task scenes need an arm and a gripper");
  sim::Twin::Options twin_options = sim::Twin::Options::WithSeed(seed);
  twin_options.models = options.models;
  sim::Twin twin(cfg, twin_options);
  mjModel* m = twin.mutable_model();
  mjData* d = twin.data();
  core::Rng rng(seed, 0, "randomize." + name());
  Randomize(rng, m, d);
  // Derived constants after mass changes; mj_setConst works at qpos0, so keep the state.
  const std::vector<mjtNum> qpos(d->qpos, d->qpos + m->nq), qvel(d->qvel, d->qvel + m->nv);
  mj_setConst(m, d);
  std::copy(qpos.begin(), qpos.end(), d->qpos);
  std::copy(qvel.begin(), qvel.end(), d->qvel);
  mj_forward(m, d);
  tcp_site_ = sim::RequireId(m, mjOBJ_SITE, "tcp", cfg.mjcf_path);
  pad_left_ = sim::RequireId(m, mjOBJ_GEOM, "pad_left_geom", cfg.mjcf_path);
  pad_right_ = sim::RequireId(m, mjOBJ_GEOM, "pad_right_geom", cfg.mjcf_path);
  Begin(m, d);

  // Sensing: the default profile with the noise levels randomised +-20 %; the device's bias
  // comes from the seed (sensor_models.h) and is tared while settling.
  sim::SensorProfile profile = sim::LoadSensorProfile(sim::DefaultSensorProfilePath());
  const double noise_scale = rng.Uniform(0.8, 1.2);
  profile.ft.noise_force *= noise_scale;
  profile.ft.noise_torque *= noise_scale;
  profile.motor_current.noise *= noise_scale;
  profile.depth.noise.sigma_at_1m *= noise_scale;
  sim::SensingStack::Spec ss;
  ss.profile = profile;
  ss.gripper = cfg.gripper->params;
  ss.payload = CalibratedArmPayload();
  ss.seed = seed;
  ss.tare_seconds = 0.8 * settle_seconds_;
  sim::SensingStack sensing(m, d, &twin.loop(), ss, cfg.mjcf_path);

  std::unique_ptr<sim::CameraRig> rig;
  if (policy.wants_depth() || policy.wants_fisheye() || !options.video.empty()) {
    sim::CameraRig::Spec cs;
    cs.fisheye = policy.wants_fisheye();
    cs.depth = policy.wants_depth();
    cs.backend = options.gl;
    cs.fisheye_profile = profile.fisheye;
    cs.depth_profile = profile.depth;
    cs.seed = seed;
    rig = std::make_unique<sim::CameraRig>(m, d, &twin.loop(), cs, cfg.mjcf_path);
  }
  std::unique_ptr<sim::ThirdPersonCamera> third;
  std::unique_ptr<sim::VideoRecorder> video;
  std::vector<unsigned char> frame;
  if (!options.video.empty()) {
    third = std::make_unique<sim::ThirdPersonCamera>(&rig->renderer(), d, 640, 480);
    video = std::make_unique<sim::VideoRecorder>(options.video, 30.0, 640, 480);
    frame.resize(640 * 480 * 3);
    twin.loop().Add("task.video", sim::Stage::kRead, 30.0, [&](double t, double) {
      Visualize(&rig->renderer());
      hal::ImageView v{640, 480, 3, frame.data(), nullptr};
      const core::Status st = third->Grab(t, &v);
      if (st.ok()) video->Write(frame.data());
      return st;
    });
  }

  // Targets: the policy's pose for the end of each control period, interpolated at 1 kHz.
  const control::StiffnessSchedule schedule(schedule_);
  bool active = false;
  Eigen::Isometry3d from = Eigen::Isometry3d::Identity(), to = from;
  Eigen::Vector3d k_from = Eigen::Vector3d::Constant(schedule_.k_max), k_to = k_from;
  double seg_t0 = 0.0;
  const double period = 1.0 / policy_hz_;
  twin.loop().Add("task.target", sim::Stage::kRead, 1000.0, [&](double t, double) {
    if (!active) return core::Status::Ok();
    const double s = std::clamp((t - seg_t0) / period, 0.0, 1.0);
    return twin.SetArmTarget(Interpolate(from, to, s), k_from + s * (k_to - k_from));
  });

  double gripper_command = hold_width() >= 0.0 ? hold_width() : cfg.gripper->params.width_open;
  twin.SetGripperWidth(gripper_command);
  twin.Run(settle_seconds_);
  Start(m, d);
  const Eigen::Isometry3d T_start = *twin.TcpPose();
  from = to = T_start;
  active = true;
  const double t0 = d->time;
  policy.Reset(seed);

  // Depth camera mount in the TCP frame (a fixed calibration on the real device).
  TaskObservation obs;
  obs.T_base_start = T_start;
  if (rig && policy.wants_depth()) {
    const int cam = mj_name2id(m, mjOBJ_CAMERA, "depth_mount");
    const int tcp = mj_name2id(m, mjOBJ_SITE, "tcp");
    Eigen::Isometry3d T_cam = Eigen::Isometry3d::Identity();
    Eigen::Matrix3d R;
    Eigen::Vector3d p;
    sim::OpenCvCameraPose(d, cam, &R, &p);
    T_cam.linear() = R;
    T_cam.translation() = p;
    obs.T_tcp_depth = sim::SitePose(d, tcp).inverse() * T_cam;
    obs.depth_intrinsics = profile.depth.intrinsics;
  }

  std::string policy_error;
  const auto monitor = [&] { Monitor(d->time - t0, m, d); };
  while (policy_error.empty()) {
    const double t = d->time - t0;
    if (Done(t) || t >= time_limit()) break;
    obs.t = t;
    if (rig) Visualize(&rig->renderer());
    sensing.Assemble(d->time, &obs.frame);
    obs.tcp = T_start.inverse() * *twin.TcpPose();
    obs.gripper_width = twin.gripper_state().width;
    obs.gripper_command = gripper_command;
    obs.fisheye = rig && policy.wants_fisheye() ? &rig->fisheye() : nullptr;
    obs.depth = rig && policy.wants_depth() ? &rig->depth() : nullptr;
    const ActionChunk chunk = policy.Act(obs);
    if (options.trace) {
      const Eigen::Vector3d p = (T_start * obs.tcp).translation();
      const Eigen::Vector3d c =
          chunk.empty() ? Eigen::Vector3d::Zero() : (T_start * chunk[0].d).eval();
      std::fprintf(stderr,
                   "t %6.2f tcp %.4f %.4f %.4f cmd %.4f %.4f %.4f w %.4f w_g %.4f F_int %6.2f "
                   "wrench %6.2f %6.2f %6.2f tactile %7.2f %7.2f um\n",
                   t, p.x(), p.y(), p.z(), c.x(), c.y(), c.z(), obs.gripper_width,
                   chunk.empty() ? 0.0 : chunk[0].w_g, obs.frame.gripper.grasp_force,
                   obs.frame.wrench[0], obs.frame.wrench[1], obs.frame.wrench[2],
                   1e6 * obs.frame.tactile_left.norm(), 1e6 * obs.frame.tactile_right.norm());
    }
    if (chunk.empty()) policy_error = "the policy returned no actions";
    for (const Action& a : chunk) {
      if (const std::string why = CheckAction(a); !why.empty()) {
        policy_error = "invalid action: " + why;
        break;
      }
      Eigen::Isometry3d rel = Eigen::Isometry3d::Identity();
      rel.linear() = core::FromRot6d(a.r6d);
      rel.translation() = a.d;
      const control::VirtualTarget vt =
          control::ComputeVirtualTarget(schedule, T_start * rel, T_start.linear() * a.f);
      from = Interpolate(from, to, std::clamp((d->time - seg_t0) / period, 0.0, 1.0));
      k_from = k_to;
      to = vt.pose;
      k_to = vt.stiffness;
      seg_t0 = d->time;
      twin.SetGripperWidth(a.w_g);
      gripper_command = a.w_g;
      twin.Run(period, monitor);
      if (Done(d->time - t0) || d->time - t0 >= time_limit()) break;
    }
  }
  Finish(m, d, &result);
  if (!policy_error.empty()) {
    result.success = false;
    result.outcome = "policy_error";
    result.reason = policy_error;
  }
  result.metrics["mujoco_warnings"] = twin.warning_count();
  result.metrics["controller_faults"] = static_cast<double>(twin.loop().faults());
  result.sim_seconds = d->time - t0;
  if (video) video->Commit();
  result.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return result;
}

}  // namespace omniumi::tasks
