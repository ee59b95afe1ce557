#include "tasks/task.h"

#include <bit>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>

#include "core/status.h"
#include "sim/cameras.h"
#include "sim/film.h"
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

namespace {

// Parameters every task has: F/T faults injected by the simulated device (sensor profile
// ft.faults), for studies of success against fault rate.
std::vector<ParamDoc> WithDeviceFaultParams(std::vector<ParamDoc> params) {
  params.push_back({"ft_fault_rate_hz", 0.0, 0.0, 1000.0,
                    "F/T fault events per second injected by the device (0: none)"});
  params.push_back({"ft_fault_kind", 0.0, 0.0, 5.0,
                    "0: any; 1 dropout, 2 nan, 3 saturation, 4 stuck, 5 bias_jump only"});
  params.push_back({"ft_fault_duration_s", 0.05, 1e-4, 60.0, "mean length of a fault event"});
  params.push_back({"gripper_fault_rate_hz", 0.0, 0.0, 1000.0,
                    "gripper motor fault events per second injected by the device (0: none)"});
  params.push_back(
      {"gripper_fault_kind", 0.0, 0.0, 2.0, "0: any; 1 encoder_glitch, 2 current_spike only"});
  params.push_back(
      {"gripper_fault_duration_s", 0.01, 1e-4, 60.0, "mean length of a gripper fault event"});
  params.push_back({"tracker_loss_rate_hz", 0.0, 0.0, 1000.0,
                    "tracking losses per second (no pose reported; 0: none)"});
  params.push_back({"tracker_loss_duration_s", 0.2, 1e-4, 60.0, "mean length of a loss"});
  params.push_back({"hub_burst_rate_hz", 0.0, 0.0, 1000.0,
                    "hub latency bursts per second (every sample delayed; 0: none)"});
  params.push_back({"hub_burst_latency_s", 0.05, 0.0, 10.0, "extra delay during a burst"});
  params.push_back({"hub_burst_duration_s", 0.05, 1e-4, 60.0, "mean length of a burst"});
  params.push_back({"hub_drop_probability", 0.0, 0.0, 1.0,
                    "probability the hub drops each sample (0: the profile's)"});
  params.push_back({"camera_drop_rate_hz", 0.0, 0.0, 1000.0,
                    "frame-drop events per second of each camera (no frames delivered; 0: none)"});
  params.push_back({"camera_drop_duration_s", 0.2, 1e-4, 60.0, "mean length of a drop event"});
  return params;
}

}  // namespace

Task::Task(std::vector<ParamDoc> params) : params_(WithDeviceFaultParams(std::move(params))) {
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

using Clock = std::chrono::steady_clock;
double Seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

// Payload beyond the F/T sensor on the arm as `omniumi calibrate-ft` identifies it (seed 0,
// README "Sensing"): mass and centre of mass in the sensor frame. The bias is re-tared per
// episode.
sensors::PayloadParams CalibratedArmPayload() {
  sensors::PayloadParams p;
  p.mass = 0.64595;
  p.com = Eigen::Vector3d(0.0, 0.0, 0.043358);
  return p;
}

}  // namespace

Episode::Episode(Task& task, std::uint64_t seed, const Policy& policy, const RunOptions& options)
    : task_(task), wall0_(Clock::now()), options_(options) {
  result_.task = task.name();
  result_.policy = policy.name();
  result_.seed = seed;
  wants_depth_ = policy.wants_depth() || options.depth;
  wants_fisheye_ = policy.wants_fisheye() || options.fisheye;
  trace_ = options.trace;

  const sim::SceneConfig cfg = sim::ResolveScene(task.scene());
  if (!cfg.arm || !cfg.gripper)
    throw std::logic_error(task.name() + ": task scenes need an arm and a gripper");
  sim::Twin::Options twin_options = sim::Twin::Options::WithSeed(seed);
  twin_options.models = options.models;
  twin_options.gains = options.gains;
  twin_ = std::make_unique<sim::Twin>(cfg, twin_options);
  mjModel* m = twin_->mutable_model();
  mjData* d = twin_->data();
  core::Rng rng(seed, 0, "randomize." + task.name());
  task.Randomize(rng, m, d);
  // Derived constants after mass changes; mj_setConst works at qpos0, so keep the state.
  const std::vector<mjtNum> qpos(d->qpos, d->qpos + m->nq), qvel(d->qvel, d->qvel + m->nv);
  mj_setConst(m, d);
  std::copy(qpos.begin(), qpos.end(), d->qpos);
  std::copy(qvel.begin(), qvel.end(), d->qvel);
  mj_forward(m, d);
  task.tcp_site_ = sim::RequireId(m, mjOBJ_SITE, "tcp", cfg.mjcf_path);
  task.pad_left_ = sim::RequireId(m, mjOBJ_GEOM, "pad_left_geom", cfg.mjcf_path);
  task.pad_right_ = sim::RequireId(m, mjOBJ_GEOM, "pad_right_geom", cfg.mjcf_path);
  task.Begin(m, d);

  // Sensing: the default profile with the noise levels randomised +-20 %; the device's bias
  // comes from the seed (sensor_models.h) and is tared while settling.
  sim::SensorProfile profile = sim::LoadSensorProfile(sim::DefaultSensorProfilePath());
  const double noise_scale = rng.Uniform(0.8, 1.2);
  profile.ft.noise_force *= noise_scale;
  profile.ft.noise_torque *= noise_scale;
  profile.motor_current.noise *= noise_scale;
  profile.depth.noise.sigma_at_1m *= noise_scale;
  // A fitted device (gains file `twin:`) replaces the randomised noise and the drawn bias.
  if (options.gains != nullptr) sim::ApplyTwinParams(options.gains->twin, &profile);
  if (const double rate = task.params_.Get("ft_fault_rate_hz"); rate > 0.0) {
    profile.ft.faults.rate_hz = rate;
    profile.ft.faults.duration_s = task.params_.Get("ft_fault_duration_s");
    if (const int kind = static_cast<int>(task.params_.Get("ft_fault_kind")); kind > 0)
      profile.ft.faults.kinds = 1u << (kind - 1);
  }
  ft_faults_enabled_ = profile.ft.faults.rate_hz > 0.0;
  if (const double rate = task.params_.Get("gripper_fault_rate_hz"); rate > 0.0) {
    profile.gripper.faults.rate_hz = rate;
    profile.gripper.faults.duration_s = task.params_.Get("gripper_fault_duration_s");
    if (const int kind = static_cast<int>(task.params_.Get("gripper_fault_kind")); kind > 0)
      profile.gripper.faults.kinds = 1u << (kind - 1);
  }
  if (const double rate = task.params_.Get("tracker_loss_rate_hz"); rate > 0.0) {
    profile.tracker.faults.rate_hz = rate;
    profile.tracker.faults.duration_s = task.params_.Get("tracker_loss_duration_s");
  }
  if (const double rate = task.params_.Get("hub_burst_rate_hz"); rate > 0.0) {
    profile.hub.burst_rate_hz = rate;
    profile.hub.burst_latency_s = task.params_.Get("hub_burst_latency_s");
    profile.hub.burst_duration_s = task.params_.Get("hub_burst_duration_s");
  }
  if (const double p = task.params_.Get("hub_drop_probability"); p > 0.0)
    profile.hub.drop_probability = p;
  if (const double rate = task.params_.Get("camera_drop_rate_hz"); rate > 0.0) {
    profile.fisheye.faults = {rate, task.params_.Get("camera_drop_duration_s")};
    profile.depth.faults = profile.fisheye.faults;
  }
  link_faults_enabled_ = profile.tracker.faults.rate_hz > 0.0 || profile.hub.burst_rate_hz > 0.0 ||
                         profile.hub.drop_probability > 0.0;
  gripper_faults_ = std::make_unique<sim::GripperFaults>(profile.gripper.faults, seed, 0);
  twin_->SetGripperFaults(gripper_faults_.get(), sim::GripperMonitorSpec(profile.gripper.monitor,
                                                                         cfg.gripper->params.r_g));
  sim::SensingStack::Spec ss;
  ss.profile = profile;
  ss.gripper = cfg.gripper->params;
  ss.payload = CalibratedArmPayload();
  ss.seed = seed;
  ss.tare_seconds = 0.8 * task.settle_seconds_;
  ss.log = options.sensing_log;
  ss.gripper_faults = gripper_faults_.get();
  ss.motor_k_tau = twin_->motor_k_tau();
  ss.ft_pose = twin_->arm_stack()->ft_pose();
  sensing_ = std::make_unique<sim::SensingStack>(m, d, &twin_->loop(), ss, cfg.mjcf_path);

  if (wants_depth_ || wants_fisheye_ || !options.video.empty()) {
    sim::CameraRig::Spec cs;
    cs.fisheye = wants_fisheye_;
    cs.depth = wants_depth_;
    cs.backend = options.gl;
    cs.fisheye_profile = profile.fisheye;
    cs.depth_profile = profile.depth;
    cs.seed = seed;
    cs.render_every_frame = options.render_every_frame;
    cs.settings.lean = !options.plain_rendering;
    cs.renderers = options.renderers;
    rig_ = std::make_unique<sim::CameraRig>(m, d, &twin_->loop(), cs, cfg.mjcf_path);
    // The freshness check of the frames: 5 of the camera's periods, as the hub's (no latency).
    fisheye_max_age_ = profile.hub.stale_periods / profile.fisheye.rate_hz;
    depth_max_age_ = profile.hub.stale_periods / profile.depth.rate_hz;
    camera_faults_enabled_ =
        profile.fisheye.faults.rate_hz > 0.0 || profile.depth.faults.rate_hz > 0.0;
  }
  if (!options.video.empty()) {
    third_ = std::make_unique<sim::ThirdPersonCamera>(&rig_->renderer(), d, 640, 480);
    video_ = std::make_unique<sim::VideoRecorder>(options.video, 30.0, 640, 480);
    frame_.resize(640 * 480 * 3);
    twin_->loop().Add("task.video", sim::Stage::kRead, 30.0, [this](double t, double) {
      Paint(rig_.get(), &rig_drawn_);
      hal::ImageView v{640, 480, 3, frame_.data(), nullptr};
      const core::Status st = third_->Grab(t, &v);
      if (st.ok()) video_->Write(frame_.data());
      return st;
    });
  }

  // The film for videos decided at the end: the same ticks a live video grabs.
  if (!options.film_cameras.empty()) {
    for (const auto& c : options.film_cameras)
      if (c != "third" && c != "fisheye")
        throw UserError("video camera '" + c + "': expected third or fisheye");
    if (!(options.film_fps > 0.0 && options.film_fps <= 120.0))
      throw UserError("video fps " + std::to_string(options.film_fps) + ": expected (0, 120]");
    film_ = std::make_unique<sim::Film>(m);
    fisheye_profile_ = profile.fisheye;
    model_name_ = cfg.mjcf_path;
    twin_->loop().Add("task.film", sim::Stage::kRead, options.film_fps, [this](double t, double) {
      Paint(film_.get(), &film_drawn_);
      film_->Capture(t, twin_->data());
      return core::Status::Ok();
    });
  }

  // Targets: the policy's pose for the end of each control period, interpolated at 1 kHz.
  control::StiffnessSchedule::Spec schedule = task.schedule_;
  if (options.gains != nullptr) sim::ApplyGains(*options.gains, &schedule);
  const double hz = policy.control_hz() > 0.0 ? policy.control_hz() : task.policy_hz_;
  period_ = 1.0 / hz;
  executor_ = std::make_unique<runtime::TargetExecutor>(schedule, period_);
  runtime::ArmStack* arm = twin_->arm_stack();
  if (!arm->cartesian())
    throw UserError(cfg.yaml_path +
                    ": the arm runs joint impedance; a Cartesian target needs "
                    "arm.controller hybrid, cartesian or admittance");
  constexpr double kTargetHz = 1000.0;
  executor_->Register(&twin_->loop().scheduler(), arm, kTargetHz);
  if (options.control_log != nullptr) {
    arm->SetLog(options.control_log);
    twin_->gripper_stack()->SetLog(options.control_log);
    executor_->SetLog(options.control_log);
  }
  if (options.control_spec != nullptr) {
    *options.control_spec = twin_->control_spec();
    options.control_spec->schedule = schedule;
    options.control_spec->period_s = period_;
    options.control_spec->target_rate_hz = kTargetHz;
  }

  gripper_command_ = task.hold_width() >= 0.0 ? task.hold_width() : cfg.gripper->params.width_open;
  twin_->SetGripperWidth(gripper_command_);
  if (options.before_physics_step) twin_->loop().SetBeforeStep(options.before_physics_step);
  setup_s_ = Seconds(Clock::now() - wall0_);
  twin_->Run(task.settle_seconds_);
  task.Start(m, d);
  observer_ = std::make_unique<runtime::Observer>(&sensing_->pipeline(), twin_->arm_stack(),
                                                  twin_->gripper_stack());
  T_base_start_ = observer_->Start();
  executor_->Start(T_base_start_);
  t0_ = d->time;

  // Depth camera mount in the TCP frame (a fixed calibration on the real device).
  obs_.T_base_start = T_base_start_;
  obs_.control_hz = 1.0 / period_;
  if (rig_ && wants_depth_) {
    const int cam = mj_name2id(m, mjOBJ_CAMERA, "depth_mount");
    const int tcp_site = mj_name2id(m, mjOBJ_SITE, "tcp");
    Eigen::Isometry3d T_cam = Eigen::Isometry3d::Identity();
    Eigen::Matrix3d R;
    Eigen::Vector3d p;
    sim::OpenCvCameraPose(d, cam, &R, &p);
    T_cam.linear() = R;
    T_cam.translation() = p;
    obs_.T_tcp_depth = sim::SitePose(d, tcp_site).inverse() * T_cam;
    obs_.depth_intrinsics = profile.depth.intrinsics;
  }
}

Episode::~Episode() = default;

void Episode::Paint(sim::TextureSink* sink, long* drawn) {
  const long v = task_.texture_version();
  if (v == *drawn) return;
  task_.PaintTextures(sink);
  *drawn = v;
}

double Episode::time() const { return twin_->data()->time - t0_; }

bool Episode::done() const {
  const double t = time();
  return task_.Done(t) || t >= task_.time_limit() || sensing_->ft_unusable() ||
         sensing_->gripper_unusable();
}

bool Episode::timed_out() const {
  const double t = time();
  return !task_.Done(t) && t >= task_.time_limit();
}

double Episode::image_seconds() const {
  if (!rig_) return 0.0;
  const sim::CameraRig::Timing t = rig_->timing();
  return t.render_s + t.noise_s;
}

const TaskObservation& Episode::Observe() {
  const mjData* d = twin_->data();
  const auto t0 = Clock::now();
  const double img0 = image_seconds();
  if (rig_) Paint(rig_.get(), &rig_drawn_);  // may draw a fisheye frame taken before
  const auto t1 = Clock::now();
  paint_s_ += Seconds(t1 - t0) - (image_seconds() - img0);
  observer_->Observe(d->time, time(), gripper_command_, &obs_);
  obs_.fisheye = rig_ && wants_fisheye_ ? &rig_->fisheye() : nullptr;
  obs_.depth = rig_ && wants_depth_ ? &rig_->depth() : nullptr;
  const auto fresh = [&](const sim::CameraFrame* f, double max_age, long* stale) {
    if (f == nullptr) return std::uint32_t{0};
    const std::uint32_t faults = sensors::Freshness(d->time, f->stamp >= 0.0, f->stamp, max_age);
    if (faults != 0) ++*stale;
    return faults;
  };
  obs_.fisheye_faults = fresh(obs_.fisheye, fisheye_max_age_, &stale_fisheye_);
  obs_.depth_faults = fresh(obs_.depth, depth_max_age_, &stale_depth_);
  observe_s_ += Seconds(Clock::now() - t1);
  return obs_;
}

void Episode::Trace(const ActionChunk& chunk) const {
  if (!trace_) return;
  const Eigen::Vector3d p_base_tcp = (T_base_start_ * obs_.T_start_tcp).translation();
  const Eigen::Vector3d p_base_cmd =
      chunk.empty() ? Eigen::Vector3d::Zero() : (T_base_start_ * chunk[0].d).eval();
  std::fprintf(stderr,
               "t %6.2f tcp %.4f %.4f %.4f cmd %.4f %.4f %.4f w %.4f w_g %.4f F_int %6.2f "
               "wrench %6.2f %6.2f %6.2f tactile %7.2f %7.2f um\n",
               obs_.t, p_base_tcp.x(), p_base_tcp.y(), p_base_tcp.z(), p_base_cmd.x(),
               p_base_cmd.y(), p_base_cmd.z(), obs_.gripper_width,
               chunk.empty() ? 0.0 : chunk[0].w_g, obs_.frame.gripper.grasp_force,
               obs_.frame.wrench[0], obs_.frame.wrench[1], obs_.frame.wrench[2],
               1e6 * obs_.frame.tactile_left.norm(), 1e6 * obs_.frame.tactile_right.norm());
}

std::string Episode::Step(const Action& a) {
  if (std::string why = CheckAction(a); !why.empty()) return "invalid action: " + why;
  const mjData* d = twin_->data();
  Eigen::Isometry3d rel = Eigen::Isometry3d::Identity();
  rel.linear() = core::FromRot6d(a.r6d);
  rel.translation() = a.d;
  executor_->Command(d->time, rel, a.f);
  twin_->SetGripperWidth(a.w_g);
  gripper_command_ = a.w_g;
  const mjModel* m = twin_->model();
  twin_->Run(period_, [this, m, d] {
    const auto t0 = Clock::now();
    task_.Monitor(d->time - t0_, m, d);
    monitor_s_ += Seconds(Clock::now() - t0);
  });
  return "";
}

EpisodeResult Episode::Finish(const std::string& policy_error) {
  EpisodeResult result = result_;
  task_.Finish(twin_->model(), twin_->data(), &result);
  if (!policy_error.empty()) {
    result.success = false;
    result.outcome = "policy_error";
    result.reason = policy_error;
  } else if (const sim::UnusableStreak* streak = sensing_->ft_unusable() ? &sensing_->ft_streak()
                                                 : sensing_->gripper_unusable()
                                                     ? &sensing_->gripper_streak()
                                                     : nullptr) {
    // Stopped safely: no action after the fault was taken; the arm holds its last target.
    // A streak begun while the scene settled (t < 0) stopped the episode before its first
    // action.
    char why[200];
    std::snprintf(why, sizeof why,
                  "%s %s from t = %.3f s%s for %.3f s: the episode stopped, holding its last "
                  "target",
                  sensing_->ft_unusable() ? "F/T" : "gripper", streak->fault, streak->since - t0_,
                  streak->since < t0_ ? " (while settling, before the first action)" : "",
                  twin_->data()->time - streak->since);
    result.success = false;
    result.outcome = "device_fault";
    result.reason = why;
  }
  // The gripper monitor's flags per fault (encoder: non-finite, jump; current: non-finite,
  // spike) and the events injected, when any were injected or flagged.
  {
    const auto& g = sensing_->gripper_fault_counts();
    long events = 0;
    for (long c : gripper_faults_->injected()) events += c;
    long flagged = 0;
    for (long c : g) flagged += c;
    const auto count = [&g](std::uint32_t bit) {
      return static_cast<double>(g[static_cast<std::size_t>(std::countr_zero(bit))]);
    };
    if (gripper_faults_->enabled() || flagged > 0) {
      result.metrics["gripper_faults_non_finite"] = count(sensors::kFaultNonFinite);
      result.metrics["gripper_faults_jump"] = count(sensors::kFaultJump);
      result.metrics["gripper_faults_spike"] = count(sensors::kFaultSpike);
      result.metrics["gripper_fault_events"] = static_cast<double>(events);
    }
  }
  // Observations that held a stale modality (the hub's freshness check), per modality, and the
  // tracking losses and hub bursts injected, when any were injected or flagged.
  {
    long stale = 0;
    const auto& stale_observations = observer_->stale_observations();
    for (long c : stale_observations) stale += c;
    if (link_faults_enabled_ || stale > 0) {
      for (int k = 0; k < sensors::kModalities; ++k)
        result.metrics[std::string("stale_observations_") + sensors::ModalityName(k)] =
            static_cast<double>(stale_observations[static_cast<std::size_t>(k)]);
      result.metrics["tracker_losses"] = static_cast<double>(sensing_->tracker_losses());
      result.metrics["hub_bursts"] = static_cast<double>(sensing_->hub_bursts());
    }
  }
  // The same for the camera frames: observations that held a stale one, and the frames dropped.
  if (rig_ && (camera_faults_enabled_ || stale_fisheye_ > 0 || stale_depth_ > 0)) {
    if (wants_fisheye_)
      result.metrics["stale_observations_fisheye"] = static_cast<double>(stale_fisheye_);
    if (wants_depth_)
      result.metrics["stale_observations_depth"] = static_cast<double>(stale_depth_);
    result.metrics["camera_frames_dropped"] = static_cast<double>(rig_->dropped());
    result.metrics["camera_drop_events"] = static_cast<double>(rig_->drop_events());
  }
  // Device health: readings the F/T monitor flagged, per fault, and the events injected.
  const auto& counts = sensing_->ft_fault_counts();
  bool any = ft_faults_enabled_;
  for (long c : counts) any = any || c > 0;
  if (any) {
    static constexpr const char* kNames[] = {"stale", "non_finite", "saturated", "stuck", "jump"};
    for (std::size_t b = 0; b < counts.size(); ++b)
      result.metrics[std::string("ft_faults_") + kNames[b]] = static_cast<double>(counts[b]);
    long injected = 0;
    for (long c : sensing_->ft().injected()) injected += c;
    result.metrics["ft_fault_events"] = static_cast<double>(injected);
  }
  result.metrics["mujoco_warnings"] = twin_->warning_count();
  result.metrics["controller_faults"] = static_cast<double>(twin_->loop().faults());
  result.metrics["torque_saturation_max_s"] = twin_->longest_saturation_s();
  result.sim_seconds = time();
  const auto video0 = Clock::now();
  if (video_) video_->Commit();
  if (film_ && options_.video_path) {
    // A video that cannot be written is reported, never a reason to lose the result.
    for (const auto& camera : options_.film_cameras) {
      const std::string path = options_.video_path(result, camera);
      if (path.empty()) continue;
      try {
        sim::FilmVideo v;
        v.path = path;
        v.camera = camera;
        v.width = options_.film_width;
        v.height = options_.film_height;
        v.fps = options_.film_fps;
        v.backend = options_.gl;
        v.fisheye = fisheye_profile_;
        v.model_name = model_name_;
        sim::RenderFilm(twin_->model(), *film_, v);
        result.videos.push_back(path);
      } catch (const std::exception& e) {
        result.video_error = e.what();
      }
    }
  }
  const auto end = Clock::now();
  result.wall_seconds = Seconds(end - wall0_);
  if (options_.stages != nullptr) {
    EpisodeStages& st = *options_.stages;
    st = EpisodeStages{};
    st.wall = result.wall_seconds;
    st.setup = setup_s_;
    st.physics = twin_->loop().physics_seconds();
    st.monitor = monitor_s_;
    st.policy = policy_s_;
    st.sensing = observe_s_;
    st.rendering = paint_s_;
    st.video = Seconds(end - video0);
    for (const auto& t : twin_->loop().task_times()) {
      const auto starts = [&](const char* p) { return t.name.rfind(p, 0) == 0; };
      if (starts("sensing.")) {
        st.sensing += t.seconds;
      } else if (starts("camera.") || t.name == "task.video") {
        st.rendering += t.seconds;
      } else if (t.name == "task.film") {
        st.video += t.seconds;
      } else {
        st.control += t.seconds;  // arm.*, gripper.*, hand.*, task.target
      }
    }
    if (rig_) {
      // Frames drawn when read were drawn inside Observe or the policy, already counted there
      // less image_seconds(); frames drawn at their ticks are inside the camera tasks.
      const sim::CameraRig::Timing t = rig_->timing();
      st.image_noise = t.noise_s;
      st.frames_taken = t.taken;
      st.frames_rendered = t.rendered;
      if (!options_.render_every_frame)
        st.rendering += t.render_s;
      else
        st.rendering -= t.noise_s;
    }
    st.other = st.wall - (st.setup + st.physics + st.sensing + st.control + st.rendering +
                          st.image_noise + st.monitor + st.policy + st.video);
  }
  return result;
}

EpisodeResult Task::Run(Policy& policy, std::uint64_t seed, const RunOptions& options) {
  Episode episode(*this, seed, policy, options);
  policy.Reset(seed);
  std::string policy_error;
  const bool every_step = policy.observes_every_step() || options.on_step;
  // The policy's own time, less the camera frames its reading drew (counted as rendering).
  const auto timed = [&episode](auto&& fn) {
    const double img0 = episode.image_seconds();
    const auto t0 = Clock::now();
    fn();
    episode.AddPolicySeconds(Seconds(Clock::now() - t0) - (episode.image_seconds() - img0));
  };
  std::optional<ActionNoise> noise;
  while (policy_error.empty() && !episode.done()) {
    const TaskObservation* obs = &episode.Observe();
    if (options.action_noise.enabled() && !noise)
      noise.emplace(options.action_noise, seed, obs->control_hz);
    ActionChunk chunk;
    timed([&] { chunk = policy.Act(*obs); });
    episode.Trace(chunk);
    if (chunk.empty())
      policy_error = policy.failure().empty() ? "the policy returned no actions" : policy.failure();
    for (std::size_t i = 0; i < chunk.size(); ++i) {
      if (options.on_step && CheckAction(chunk[i]).empty()) options.on_step(*obs, chunk[i]);
      policy_error =
          episode.Step(noise && CheckAction(chunk[i]).empty() ? noise->Apply(chunk[i]) : chunk[i]);
      if (!policy_error.empty() || episode.done()) break;
      if (i + 1 < chunk.size() && every_step) {
        obs = &episode.Observe();
        if (policy.observes_every_step()) timed([&] { policy.See(*obs); });
      }
    }
  }
  policy.End();
  return episode.Finish(policy_error);
}

}  // namespace omniumi::tasks
