#pragma once
// A benchmark task: a scene, domain randomisation at reset(seed), observations through the
// sensing stack (and cameras when the policy wants them), actions executed by the
// virtual-target impedance controller, termination and the paper's metrics.
//
// Episode: load the scene -> randomise -> hold still for `settle` s (the F/T sensor is tared
// meanwhile) -> every 1/policy_hz s: observe, ask the policy for a chunk, execute its actions
// one per period (targets interpolated at 1 kHz) -> until the task says done or time runs out.
// A policy reply that is empty, non-finite or out of range ends the episode as a failure with
// the reason; the process goes on.

#include <array>
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "control/virtual_target.h"
#include "core/rng.h"
#include "runtime/control_log.h"
#include "runtime/executor.h"
#include "runtime/observer.h"
#include "sensors/depth_camera.h"
#include "sensors/observation.h"
#include "sim/camera_rig.h"
#include "sim/gl_context.h"
#include "sim/renderer.h"
#include "sim/sensing.h"
#include "sim/twin.h"
#include "tasks/action.h"
#include "tasks/action_noise.h"

namespace omniumi::sim {
class Film;
class VideoRecorder;
}  // namespace omniumi::sim

namespace omniumi::tasks {

// The runtime's observation (frame, TCP, gripper: what a robot program assembles) and the
// cameras' frames.
struct TaskObservation : runtime::Observation {
  const sim::CameraFrame* fisheye = nullptr;  // when the policy wants images
  const sim::CameraFrame* depth = nullptr;
  // The freshness check's flags of the camera frames (sensors::kFaultStale: no frame for 5 of the
  // camera's periods, e.g. dropped frames); 0 when fresh or not wanted.
  std::uint32_t fisheye_faults = 0, depth_faults = 0;
  sensors::PinholeIntrinsics depth_intrinsics;
  Eigen::Isometry3d T_tcp_depth = Eigen::Isometry3d::Identity();  // calibrated camera mount
};

struct ParamDoc {
  std::string key;
  double value, lo, hi;
  std::string doc;
};

// Task parameters: documented keys with defaults and ranges; --param key=value overrides.
class Params {
 public:
  explicit Params(std::vector<ParamDoc> docs);
  // core::UserError for an unknown key (listing the known ones) or a value out of range.
  void Set(const std::string& key, double value);
  // "key=value" as on the command line.
  void SetFromString(const std::string& assignment);
  [[nodiscard]] double Get(const std::string& key) const;
  [[nodiscard]] bool Has(const std::string& key) const;
  [[nodiscard]] const std::vector<ParamDoc>& docs() const { return docs_; }

 private:
  std::vector<ParamDoc> docs_;
};

// A policy may declare parameters of its own (e.g. a reference policy's force targets): `--param`
// sets a task's key first, else the policy's (ApplyParam in tasks/registry.h).
class Policy {
 public:
  Policy() : params_({}) {}
  explicit Policy(std::vector<ParamDoc> params) : params_(std::move(params)) {}
  virtual ~Policy() = default;
  [[nodiscard]] virtual std::string name() const = 0;
  virtual void Reset(std::uint64_t seed) = 0;
  // One chunk, executed one action per control period. Empty = the policy gave up (failure).
  virtual ActionChunk Act(const TaskObservation& obs) = 0;
  [[nodiscard]] virtual bool wants_depth() const { return false; }
  [[nodiscard]] virtual bool wants_fisheye() const { return false; }
  // A policy with an observation history sees every control period's observation: Act's, and
  // See's after each action of a chunk but the last.
  [[nodiscard]] virtual bool observes_every_step() const { return false; }
  virtual void See(const TaskObservation& /*obs*/) {}
  // Why the last Act returned no actions ("" = no reason given).
  [[nodiscard]] virtual std::string failure() const { return ""; }
  // The episode is over (e.g. a remote policy closes its session).
  virtual void End() {}
  // Actions per second it wants (> 0), else the task's control rate (10 Hz).
  [[nodiscard]] virtual double control_hz() const { return 0.0; }
  [[nodiscard]] Params& params() { return params_; }
  [[nodiscard]] const Params& params() const { return params_; }

 protected:
  Params params_;
};

struct EpisodeResult {
  std::string task, policy;
  std::uint64_t seed = 0;
  bool success = false;
  std::string outcome, reason;
  std::map<std::string, double> metrics;
  double sim_seconds = 0.0, wall_seconds = 0.0;
  std::vector<std::string> videos;  // the filmed videos written (RunOptions::video_path)
  std::string video_error;          // why one could not be written ("" = none)
};

// Where an episode's wall time went (s), from the loop's and the episode's own timers
// (`omniumi perf episode`). Stages do not overlap; other = wall - the rest (loop bookkeeping).
struct EpisodeStages {
  double wall = 0.0;
  double setup = 0.0;      // scene load, randomisation, sensors, renderer (not the settle physics)
  double physics = 0.0;    // mj_step
  double sensing = 0.0;    // sensor ticks and assembling observations
  double control = 0.0;    // arm and gripper controllers, target interpolation
  double rendering = 0.0;  // camera frames (taking, drawing when read), live video, textures
  double image_noise = 0.0;  // the depth noise model
  double monitor = 0.0;      // the task's privileged monitor (ink, contacts, metrics)
  double policy = 0.0;       // the policy's Act and See, less the images it caused to render
  double video = 0.0;        // filming and rendering the videos at the end
  double other = 0.0;
  long frames_taken = 0, frames_rendered = 0;
};

struct RunOptions {
  sim::GlBackend gl = sim::GlBackend::kOsmesa;
  std::string video;   // "" = none; else .mp4/.avi of the third-person view at 30 fps
  bool trace = false;  // one stderr line per control period: time, TCP, action, gripper, wrench
  sim::ModelCache* models = nullptr;       // shared compiled scene models (the benchmark's workers)
  sim::RendererPool* renderers = nullptr;  // this thread's kept renderers (a benchmark worker's)
  const sim::Gains* gains = nullptr;       // controller gains overriding the defaults (--gains)
  bool fisheye = false, depth = false;     // render these even when the policy does not want them
  sim::SensingLog* sensing_log = nullptr;  // every device reading, from the start (recording)
  // Every control-stack read, command and write from the start, and the settings of the stacks
  // (recording: a runtime replay reproduces the commands from them).
  runtime::ControlLog* control_log = nullptr;
  runtime::ControlSpec* control_spec = nullptr;
  // Before each executed action: the observation it follows (the latest control period's) and
  // the action (recording). Costs an observation per control period.
  std::function<void(const TaskObservation&, const Action&)> on_step;
  // Videos decided once the result is known (a benchmark keeps those of failed episodes): the
  // episode is filmed at film_fps from the start (sim/film.h: poses copied, nothing rendered
  // while it runs) and, after Finish, each camera's video is rendered where
  // video_path(result, camera) names a file ("" = none). Cameras: third (film_width x
  // film_height) and fisheye (the profile's size).
  std::vector<std::string> film_cameras;  // empty = no film
  double film_fps = 15.0;
  int film_width = 320, film_height = 240;
  std::function<std::string(const EpisodeResult&, const std::string& camera)> video_path;
  // Filled by Finish with where the wall time went (null = not wanted; the timers run anyway).
  EpisodeStages* stages = nullptr;
  // Every physics tick just before mj_step (sim::Loop::SetBeforeStep), e.g. to record the
  // states the bare physics of the episode steps from.
  std::function<void(const mjModel*, const mjData*)> before_physics_step;
  // Render every camera frame at its tick, read or not (the reference lazy rendering is compared
  // to; slower).
  bool render_every_frame = false;
  // Draw every geom in every camera view, lit (the render path before RenderSettings::lean; the
  // same pixels, slower), to measure what the lean path saves.
  bool plain_rendering = false;
  // Perturbed execution (recording with DART noise): the executed action is the policy's plus
  // this noise, on_step still sees the policy's. Off by default.
  ActionNoiseConfig action_noise;
};

// A column of the task's table in the paper's layout (benchmark summaries): the mean of a
// metric over the episodes, x scale, or as a rate with its interval when the metric is 0/1.
struct TableColumn {
  std::string header, metric;
  double scale = 1.0;
  int precision = 1;
  bool rate = false;
};

class Episode;

class Task {
 public:
  virtual ~Task() = default;
  [[nodiscard]] virtual std::string name() const = 0;
  [[nodiscard]] Params& params() { return params_; }
  // Metric columns of the task's table (after success and outcome rates).
  [[nodiscard]] virtual std::vector<TableColumn> table_columns() const { return {}; }
  [[nodiscard]] std::string scene_name() const { return scene(); }
  // Longest an episode runs after settling (s of simulated time).
  [[nodiscard]] double max_seconds() const { return time_limit(); }
  // One episode; deterministic for (seed, params, policy).
  EpisodeResult Run(Policy& policy, std::uint64_t seed, const RunOptions& options = {});

 protected:
  explicit Task(std::vector<ParamDoc> params);
  // Scene name (scenes/NAME.yaml).
  [[nodiscard]] virtual std::string scene() const = 0;
  // Domain randomisation after loading (model constants and initial state); Run then calls
  // mj_setConst (keeping the state) for changed masses and inertias.
  virtual void Randomize(core::Rng& rng, mjModel* m, mjData* d) = 0;
  // After randomisation, before the first tick: resolve names, reset metric state.
  virtual void Begin(const mjModel* m, mjData* d) = 0;
  // Every physics tick after settling (privileged state: metrics only, never observations).
  virtual void Monitor(double t, const mjModel* m, const mjData* d) = 0;
  [[nodiscard]] virtual bool Done(double t) const = 0;
  // Metrics, success, outcome and reason at the end (result has task/policy/seed filled).
  virtual void Finish(const mjModel* m, const mjData* d, EpisodeResult* result) = 0;
  [[nodiscard]] virtual double time_limit() const { return 25.0; }
  // The gripper width commanded while settling (< 0: open), e.g. a task that starts holding.
  [[nodiscard]] virtual double hold_width() const { return -1.0; }
  // After settling, before the policy's first step (e.g. switch off start-up welds).
  virtual void Start(mjModel* /*m*/, mjData* /*d*/) {}
  // Task state that is not geometry, shown as textures (e.g. ink on a board): a number that
  // changes whenever it changes, and painting it. Before images are taken (each control
  // period, video frame and film frame) the episode repaints each renderer or film whose
  // version is behind.
  [[nodiscard]] virtual long texture_version() const { return 0; }
  virtual void PaintTextures(sim::TextureSink* /*sink*/) {}

  friend class Episode;
  // Shared randomisation helpers.
  static void ScaleBodyMass(mjModel* m, int body, double scale);
  static void ScaleLights(core::Rng& rng, mjModel* m, double spread);

  Params params_;
  // The gripper's TCP site and pad geoms (resolved before Begin).
  int tcp_site_ = -1, pad_left_ = -1, pad_right_ = -1;
  double settle_seconds_ = 0.5;
  double policy_hz_ = 10.0;
  control::StiffnessSchedule::Spec schedule_;
};

// One episode of a task, stepped from outside (Task::Run drives one with a Policy; an
// environment or a remote policy can drive one action at a time). The constructor loads,
// randomises and settles the scene; then Observe / Step until done(), then Finish once.
// Not movable: the simulation loop's tasks point into it. One thread: its renderer's GL context
// is current on the thread that constructed it.
class Episode {
 public:
  Episode(Task& task, std::uint64_t seed, const Policy& policy, const RunOptions& options = {});
  ~Episode();
  Episode(const Episode&) = delete;
  Episode& operator=(const Episode&) = delete;

  // The observation now (valid until the next call).
  const TaskObservation& Observe();
  // Executes one action over one control period (targets interpolated at 1 kHz); "" or why the
  // action was rejected (nothing is executed then).
  std::string Step(const Action& a);
  // The task says done, or its time limit has passed.
  [[nodiscard]] bool done() const;
  // Done because the time limit passed, not because the task said so.
  [[nodiscard]] bool timed_out() const;
  [[nodiscard]] double time() const;  // s since the episode started (after settling)
  [[nodiscard]] const sim::SensingStack& sensing() const { return *sensing_; }
  // --trace: one stderr line for the chunk about to be executed.
  void Trace(const ActionChunk& chunk) const;
  // Wall seconds spent drawing and noising camera frames so far (a policy's Act can cause it).
  [[nodiscard]] double image_seconds() const;
  // Wall seconds a policy took (its Act and See, less image_seconds() they caused).
  void AddPolicySeconds(double s) { policy_s_ += s; }
  // Metrics, success and outcome; a non-empty policy_error makes it a policy_error failure.
  EpisodeResult Finish(const std::string& policy_error = "");

 private:
  Task& task_;
  std::chrono::steady_clock::time_point wall0_;
  EpisodeResult result_;
  bool wants_depth_ = false, wants_fisheye_ = false, trace_ = false;
  std::unique_ptr<sim::Twin> twin_;
  std::unique_ptr<sim::GripperFaults> gripper_faults_;  // shared by twin and sensing: first
  std::unique_ptr<sim::SensingStack> sensing_;
  std::unique_ptr<sim::CameraRig> rig_;
  std::unique_ptr<sim::ThirdPersonCamera> third_;
  std::unique_ptr<sim::VideoRecorder> video_;
  std::vector<unsigned char> frame_;
  // Paints the task's textures into `sink` when *drawn is behind the task's version.
  void Paint(sim::TextureSink* sink, long* drawn);
  long rig_drawn_ = -1, film_drawn_ = -1;
  std::unique_ptr<sim::Film> film_;
  RunOptions options_;
  sim::FisheyeProfile fisheye_profile_;
  std::string model_name_;
  std::unique_ptr<runtime::TargetExecutor> executor_;  // actions -> the arm's virtual targets
  bool ft_faults_enabled_ = false, link_faults_enabled_ = false;
  std::unique_ptr<runtime::Observer> observer_;  // the frame, TCP and gripper of obs_
  long stale_fisheye_ = 0, stale_depth_ = 0;
  double fisheye_max_age_ = 0.0, depth_max_age_ = 0.0;
  bool camera_faults_enabled_ = false;
  double setup_s_ = 0.0, monitor_s_ = 0.0, policy_s_ = 0.0, observe_s_ = 0.0, paint_s_ = 0.0;
  Eigen::Isometry3d T_base_start_ = Eigen::Isometry3d::Identity();  // the start TCP in the base
  double period_ = 0.1, t0_ = 0.0, gripper_command_ = 0.0;
  TaskObservation obs_;
};

}  // namespace omniumi::tasks
