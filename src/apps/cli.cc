#include "apps/cli.h"

#include <unistd.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <system_error>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "control/kinematics.h"
#include "control/robot_model.h"

#include "apps/bench_cmds.h"
#include "apps/calib_cmds.h"
#include "apps/data_cmds.h"
#include "apps/demo_cmds.h"
#include "apps/files.h"
#include "apps/render_cmds.h"
#include "apps/task_cmds.h"
#include "apps/tune_cmds.h"
#include "bench/suite.h"
#include "core/atomic_file.h"
#include "core/status.h"
#include "sim/ft_calibration.h"
#include "sim/gains.h"
#include "sim/mujoco_errors.h"
#include "sim/scene.h"
#include "sim/scene_run.h"
#include "sim/tactile_fit.h"

namespace omniumi::app {
namespace {

namespace fs = std::filesystem;

// Every numeric flag of every subcommand, checked where CLI11's own conversion is lenient:
// floating-point values must be finite (CLI11 takes "nan" and "inf", and NaN passes its range
// checks), integers must be written out and fit their type (strtoll saturates silently). Added
// as transforms, which run before a flag's own range check, so the message says what is wrong.
void RequireNumbersInRange(CLI::App* app) {
  const CLI::Validator finite(
      [](std::string& v) -> std::string {
        char* end = nullptr;
        const double x = std::strtod(v.c_str(), &end);
        if (end != v.c_str() && *end == '\0' && !std::isfinite(x))
          return "'" + v + "' is not a finite number";
        return "";
      },
      "", "FINITE");
  const auto whole = [](bool is_unsigned) {
    return CLI::Validator(
        [is_unsigned](std::string& v) -> std::string {
          if (v.empty()) return "an empty value is not an integer";
          std::string digits = v[0] == '+' ? v.substr(1) : v;
          std::from_chars_result r{};
          if (is_unsigned) {
            if (!digits.empty() && digits[0] == '-') return "'" + v + "' is negative";
            std::uint64_t u = 0;
            r = std::from_chars(digits.data(), digits.data() + digits.size(), u);
          } else {
            std::int64_t i = 0;
            r = std::from_chars(digits.data(), digits.data() + digits.size(), i);
          }
          if (r.ec == std::errc::result_out_of_range) return "'" + v + "' is out of range";
          return "";
        },
        "", is_unsigned ? "WHOLE_UNSIGNED" : "WHOLE");
  };
  for (CLI::Option* opt : app->get_options()) {
    const std::string type = opt->get_type_name().substr(0, opt->get_type_name().find(':'));
    if (type == "FLOAT") opt->transform(finite);
    if (type == "INT") opt->transform(whole(false));
    if (type == "UINT") opt->transform(whole(true));
  }
  for (CLI::App* sub : app->get_subcommands([](CLI::App*) { return true; }))
    RequireNumbersInRange(sub);
}

// Writes a file through a temporary sibling renamed into place on Commit(), so that a failed run
// leaves no partial output.
class AtomicFile {
 public:
  explicit AtomicFile(const std::string& path) : path_(path) {
    RequireParentDirectory("--log", path);
    tmp_ = core::TemporaryBeside(path);
    out_.open(tmp_);
    if (!out_) throw core::UserError("--log: cannot write " + path);
  }
  ~AtomicFile() {
    if (!committed_) {
      out_.close();
      std::error_code ec;
      fs::remove(tmp_, ec);
    }
  }
  std::ofstream& stream() { return out_; }
  void Commit() {
    out_.close();
    if (!out_) throw std::runtime_error("writing " + tmp_ + " failed");
    std::string why;
    committed_ = true;  // a failed commit has removed the temporary
    if (!core::CommitTemporary(tmp_, path_, &why))
      throw core::UserError("--log: cannot write " + path_ + ": " + why);
  }

 private:
  std::string path_, tmp_;
  std::ofstream out_;
  bool committed_ = false;
};

struct RunArgs {
  std::string scene;
  double seconds = 0.0;
  std::uint64_t seed = 0;
  std::string log;
  std::string controller, gains;
  std::string video, video_camera = "third", gl = "osmesa", quality = "fast";
  double video_fps = 30.0;
};

int CmdList() {
  std::cout << "scenes (--scene NAME, from " << sim::DataDir() << "/scenes):\n";
  for (const auto& s : sim::ListScenes()) {
    std::printf("  %-16s %s\n", s.name.c_str(), s.description.c_str());
  }
  std::cout << DescribeTasks();
  std::cout << "sweep keys (bench --sweep KEY=v1,v2,... or a suite row's sweep: {KEY: [...]}): "
               "every --param key above, and the controller gains (sim/gains.h; default: the "
               "scene's and the task's):\n";
  for (const auto& k : bench::GainsKeys()) std::printf("      %s\n", k.c_str());
  return 0;
}

struct KinematicsArgs {
  std::string urdf, base, tip;
  std::vector<double> q;
  bool json = false;
};

int CmdKinematics(const KinematicsArgs& a) {
  const auto model = control::RobotModel::FromUrdfFile(a.urdf, a.base, a.tip);
  if (static_cast<int>(a.q.size()) != model.nq()) {
    std::string names;
    for (const auto& n : model.q_names()) names += (names.empty() ? "" : ", ") + n;
    throw core::UserError("--q: expected " + std::to_string(model.nq()) + " values for the chain " +
                          a.base + " -> " + a.tip + " (" + names + "), got " +
                          std::to_string(a.q.size()));
  }
  for (double v : a.q) {
    if (!std::isfinite(v)) throw core::UserError("--q: values must be finite");
  }
  control::KinematicsData data(model);
  const Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(a.q.data(), model.nq());
  control::ForwardKinematics(model, data, q);
  const Eigen::Matrix4d T = data.tip_pose.matrix();
  const control::Matrix6Xd J = control::TipJacobian(model, data);
  const Eigen::VectorXd g = control::GravityTorques(model, data, q);
  if (a.json) {
    nlohmann::json j;
    j["urdf"] = a.urdf;
    j["base"] = a.base;
    j["tip"] = a.tip;
    j["joints"] = model.q_names();
    j["q"] = a.q;
    j["pose"] = nlohmann::json::array();
    for (int r = 0; r < 4; ++r) j["pose"].push_back({T(r, 0), T(r, 1), T(r, 2), T(r, 3)});
    j["jacobian"] = nlohmann::json::array();
    for (int r = 0; r < 6; ++r) {
      std::vector<double> row(static_cast<size_t>(J.cols()));
      for (Eigen::Index c = 0; c < J.cols(); ++c) row[static_cast<size_t>(c)] = J(r, c);
      j["jacobian"].push_back(row);
    }
    j["gravity_torques"] = std::vector<double>(g.data(), g.data() + g.size());
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::printf("chain %s -> %s: %d joints (", a.base.c_str(), a.tip.c_str(), model.nq());
  for (size_t i = 0; i < model.q_names().size(); ++i) {
    std::printf("%s%s", i ? ", " : "", model.q_names()[i].c_str());
  }
  std::printf(")\ntip pose in the base frame (4x4, m):\n");
  for (int r = 0; r < 4; ++r) {
    std::printf("  % .9f % .9f % .9f % .9f\n", T(r, 0), T(r, 1), T(r, 2), T(r, 3));
  }
  std::printf("geometric Jacobian (6x%d; rows vx vy vz wx wy wz, base frame):\n", model.nq());
  for (int r = 0; r < 6; ++r) {
    std::printf(" ");
    for (Eigen::Index c = 0; c < J.cols(); ++c) std::printf(" % .6f", J(r, c));
    std::printf("\n");
  }
  std::printf("gravity torques g(q) (N m or N; gravity -9.81 m/s^2 along base z):\n ");
  for (Eigen::Index i = 0; i < g.size(); ++i) std::printf(" % .6f", g[i]);
  std::printf("\n");
  return 0;
}

struct CalibrateFtArgs {
  int poses = 10;
  double seconds_per_pose = 1.0;
  std::uint64_t seed = 0;
  std::string out, profile;
};

nlohmann::json Vec3(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

int CmdCalibrateFt(const CalibrateFtArgs& a) {
  std::error_code ec;
  fs::create_directories(a.out, ec);
  if (ec || !fs::is_directory(a.out))
    throw core::UserError("--out: cannot create directory " + a.out);
  sim::FtCalibrationOptions o;
  o.poses = a.poses;
  o.seconds_per_pose = a.seconds_per_pose;
  o.seed = a.seed;
  o.profile_path = a.profile;
  const auto res = sim::RunFtCalibration(
      o, [](int k, int n) { std::fprintf(stderr, "calibrate-ft: pose %d/%d\n", k + 1, n); });
  nlohmann::json j;
  j["poses"] = a.poses;
  j["seconds_per_pose"] = a.seconds_per_pose;
  j["seed"] = a.seed;
  j["frame"] = "sensor (ft_site): force load on the sensor, N";
  j["raw_spread_N"] = Vec3(res.raw_spread);
  j["compensated_spread_N"] = Vec3(res.compensated_spread);
  j["mass_true_kg"] = res.truth.mass;
  j["mass_identified_kg"] = res.identified.mass;
  j["com_true_m"] = Vec3(res.truth.com);
  j["com_identified_m"] = Vec3(res.identified.com);
  j["force_bias_true_N"] = Vec3(res.truth.force_bias);
  j["force_bias_identified_N"] = Vec3(res.identified.force_bias);
  j["torque_bias_true_Nm"] = Vec3(res.truth.torque_bias);
  j["torque_bias_identified_Nm"] = Vec3(res.identified.torque_bias);
  j["fit_rms_residual"] = res.rms_residual;
  j["contacts_while_recording"] = res.contacts;
  std::ostringstream csv;
  csv.precision(9);
  csv << "pose,time,raw_fx,raw_fy,raw_fz,raw_tx,raw_ty,raw_tz,comp_fx,comp_fy,comp_fz,comp_tx,comp_"
         "ty,comp_tz\n";
  for (const auto& s : res.samples) {
    csv << s.pose << ',' << s.t;
    for (int i = 0; i < 6; ++i) csv << ',' << s.raw[i];
    for (int i = 0; i < 6; ++i) csv << ',' << s.compensated[i];
    csv << '\n';
  }
  const fs::path dir(a.out);
  WriteFileAtomically("--out", dir / "samples.csv", csv.str());
  WriteFileAtomically("--out", dir / "summary.json", j.dump(2) + "\n");
  const int plot_rc = RunPlotScript("plot_ft_calibration.py", a.out);
  std::printf("raw force spread over %d poses (sensor frame): [%.3f, %.3f, %.3f] N\n", a.poses,
              res.raw_spread.x(), res.raw_spread.y(), res.raw_spread.z());
  std::printf("compensated spread:                         [%.3f, %.3f, %.3f] N\n",
              res.compensated_spread.x(), res.compensated_spread.y(), res.compensated_spread.z());
  std::printf("payload mass: true %.4f kg, identified %.4f kg (%+.2f %%)\n", res.truth.mass,
              res.identified.mass, 100.0 * (res.identified.mass / res.truth.mass - 1.0));
  std::printf("payload com:  true [%.4f, %.4f, %.4f] m, identified [%.4f, %.4f, %.4f] m\n",
              res.truth.com.x(), res.truth.com.y(), res.truth.com.z(), res.identified.com.x(),
              res.identified.com.y(), res.identified.com.z());
  std::printf("results: %s/summary.json, %s/samples.csv%s\n", a.out.c_str(), a.out.c_str(),
              plot_rc == 0 ? (", " + a.out + "/forces.png").c_str() : "");
  if (plot_rc != 0) return 1;
  return 0;
}

struct FitTactileArgs {
  double seconds = 60.0;
  int dims = 16;
  std::uint64_t seed = 0;
  std::string out;
};

int CmdFitTactile(const FitTactileArgs& a) {
  RequireParentDirectory("--out", a.out);
  const auto r = sim::FitTactileEmbedding(a.seconds, a.dims, a.seed);
  r.pca.Save(a.out);
  std::printf(
      "tactile embedding: %d components fitted on %d marker fields (%.0f s at 30 Hz, both pads)\n",
      a.dims, r.samples, a.seconds);
  std::printf("largest ||dm|| recorded: %.2f mm\n", 1e3 * r.max_norm);
  std::printf("explained variance: %.2f %%; first components:", 100.0 * r.explained);
  for (int i = 0; i < std::min(4, a.dims); ++i) std::printf(" %.3g", r.pca.explained_variance()[i]);
  std::printf(" m^2\nwritten: %s\n", a.out.c_str());
  return 0;
}

int CmdRun(const RunArgs& a) {
  const sim::SceneConfig cfg = sim::ResolveScene(a.scene);
  std::unique_ptr<AtomicFile> log;
  if (!a.log.empty()) log = std::make_unique<AtomicFile>(a.log);
  std::optional<sim::Gains> gains;
  if (!a.gains.empty()) gains = sim::LoadGains(a.gains);
  sim::SceneRunOptions o;
  o.seconds = a.seconds;
  o.seed = a.seed;
  o.controller = a.controller;
  o.gains = gains ? &*gains : nullptr;
  o.log = log ? &log->stream() : nullptr;
  o.video = a.video;
  o.video_camera = a.video_camera;
  o.gl = a.gl;
  o.quality = a.quality;
  o.video_fps = a.video_fps;
  bool reported = false;
  if (::isatty(STDERR_FILENO) != 0 && a.seconds >= 10.0) {
    o.progress = [&](double done, double t) {
      std::fprintf(stderr, "\r  %5.1f%% (%.2f s simulated)", 100.0 * done, t);
      reported = true;
    };
  }
  const sim::SceneRunResult r = sim::RunScene(cfg, o);
  if (reported) std::fprintf(stderr, "\r%40s\r", "");
  if (log) log->Commit();

  if (cfg.arm) std::printf("arm controller: %s\n", r.controller.c_str());
  std::printf(
      "scene %s: simulated %.3f s in %.3f s wall, real-time factor %.1fx (%ld steps of %g s)\n",
      cfg.name.c_str(), r.simulated_s, r.wall_s, r.wall_s > 0 ? r.simulated_s / r.wall_s : 0.0,
      r.ticks, r.timestep);
  if (r.max_drift_m) {
    std::printf("flange drift from start pose: max %.3f mm, final %.3f mm\n", 1e3 * *r.max_drift_m,
                1e3 * *r.final_drift_m);
  }
  std::printf("MuJoCo warnings: %d%s%s\n", r.warnings, r.warnings ? " — " : "",
              r.warning_summary.c_str());
  if (r.faults > 0)
    std::printf("controller faults: %ld (first: %s)\n", r.faults, r.first_fault.c_str());
  if (log) std::printf("log: %s\n", a.log.c_str());
  if (!a.video.empty())
    std::printf("video: %s (%ld frames at %g fps, %s camera)\n", a.video.c_str(), r.video_frames,
                a.video_fps, a.video_camera.c_str());
  return 0;
}

}  // namespace

int RunCli(int argc, const char* const* argv) {
  CLI::App app{
      "omniumi: a MuJoCo digital twin and benchmark suite of the OmniUMI handheld "
      "multimodal interface",
      "omniumi"};
  app.set_version_flag("--version", VersionString());
  app.require_subcommand(1);
  app.footer("Run 'omniumi SUBCOMMAND --help' for the options of each subcommand.");

  auto* list = app.add_subcommand(
      "list", "List the scenes, the tasks with their --param keys, and the policies");

  RunArgs ra;
  auto* run = app.add_subcommand(
      "run", "Run a scene headless (--scene, --seconds) or one task episode (--task, --policy)");
  TaskRunArgs ta;
  run->add_option("--scene", ra.scene,
                  "Scene name (see 'omniumi list') or path to a .yaml/.xml (with --seconds)");
  run->add_option("--seconds", ra.seconds, "Simulated duration in seconds (> 0)")
      ->check(CLI::PositiveNumber);
  run->add_option("--task", ta.task, "Run one episode of a task instead (with --policy)");
  run->add_option("--policy", ta.policy, "Policy of the episode (see 'omniumi list')");
  run->add_option("--param", ta.params, "Task parameter override key=value (repeatable)");
  run->add_option("--json", ta.json, "Write the episode's result as JSON (with --task)");
  run->add_flag("--trace", ta.trace, "With --task: one stderr line per control period");
  run->add_option("--seed", ra.seed, "Random seed (hand motion; a task's domain randomisation)")
      ->default_val(0);
  run->add_option("--log", ra.log, "Write a CSV of time, qpos (and flange position) per step");
  run->add_option("--controller", ra.controller,
                  "Arm execution path: joint (joint impedance), hybrid (the paper's virtual-target "
                  "law), cartesian (franka-style), admittance; default: the scene's")
      ->check(CLI::IsMember({"joint", "hybrid", "cartesian", "admittance"}));
  run->add_option("--gains", ra.gains,
                  "Gains file (YAML: virtual_target, hybrid, bilateral sections; e.g. "
                  "best.yaml of 'omniumi tune'; twin: a fitted device, 'omniumi calibrate')");
  run->add_option("--video", ra.video,
                  "Record an episode video (.webm, .mp4 or .avi), rendered offscreen (tasks: "
                  "third-person, 30 fps)");
  run->add_option("--video-camera", ra.video_camera, "Camera of the video: third or fisheye")
      ->check(CLI::IsMember({"third", "fisheye"}))
      ->default_val("third");
  run->add_option("--video-fps", ra.video_fps, "Frame rate of the video (frames of simulated time)")
      ->default_val(30.0)
      ->check(CLI::Range(1.0, 240.0));
  run->add_option("--gl", ra.gl, "OpenGL backend for rendering: osmesa (software) or egl")
      ->default_val("osmesa");
  run->add_option("--quality", ra.quality,
                  "Render preset: fast (no shadows or multisampling) or quality")
      ->default_val("fast");

  RenderArgs rn;
  auto* render = app.add_subcommand(
      "render", "Render one camera image of a scene offscreen (PNG; depth as 16-bit millimetres)");
  render->add_option("--scene", rn.scene, "Scene name (see 'omniumi list') or .yaml/.xml path")
      ->required();
  render->add_option("--camera", rn.camera, "fisheye | depth | tactile | third")
      ->check(CLI::IsMember({"fisheye", "depth", "tactile", "third"}))
      ->default_val("fisheye");
  render->add_option("--out", rn.out, "Output .png (depth also writes NAME.preview.png)")
      ->required();
  render->add_option("--width", rn.width, "Image width (default: the sensor profile's)")
      ->check(CLI::PositiveNumber);
  render->add_option("--height", rn.height, "Image height (with --width)")
      ->check(CLI::PositiveNumber);
  render->add_option("--at", rn.at, "Simulated time before the frame (s)")
      ->default_val(0.5)
      ->check(CLI::NonNegativeNumber);
  render->add_option("--seed", rn.seed, "Random seed (hand motion, depth noise)")->default_val(0);
  render->add_option("--gl", rn.gl, "OpenGL backend: osmesa (software) or egl")
      ->default_val("osmesa");
  render->add_option("--quality", rn.quality, "fast (default) or quality (shadows, 4x MSAA)")
      ->default_val("fast");
  render->add_option("--profile", rn.profile,
                     "Sensor profile YAML (default models/sensors/default.yaml)");

  auto* perf = app.add_subcommand("perf", "Performance measurements");
  perf->require_subcommand(1);
  PerfRenderArgs pr;
  auto* perf_render = perf->add_subcommand(
      "render",
      "Frames per second of the fisheye, depth and tactile images vs a raw MuJoCo render");
  perf_render->add_option("--scene", pr.scene, "Scene with the handheld device's cameras")
      ->default_val("handheld_block");
  perf_render->add_option("--json", pr.json, "Write the results as JSON");
  perf_render->add_option("--frames", pr.frames, "Frames timed per camera (after 5 warm-up)")
      ->default_val(200)
      ->check(CLI::Range(1, 100000));
  perf_render->add_option("--width", pr.width, "Fisheye width (default: the profile's)")
      ->check(CLI::PositiveNumber);
  perf_render->add_option("--height", pr.height, "Fisheye height (with --width)")
      ->check(CLI::PositiveNumber);
  perf_render->add_option("--gl", pr.gl, "osmesa or egl")->default_val("osmesa");
  perf_render->add_option("--quality", pr.quality, "fast or quality")->default_val("fast");
  perf_render->add_option("--profile", pr.profile, "Sensor profile YAML");

  PerfStepArgs ps;
  auto* perf_step = perf->add_subcommand(
      "step",
      "Raw mj_step steps/s vs the twin's (sensors + controllers) per task scene, and episodes/s "
      "of a suite at 1 and 2 threads");
  perf_step->add_option("--json", ps.json, "Write the results as JSON");
  perf_step->add_option("--seconds", ps.seconds, "Simulated seconds stepped per measurement")
      ->default_val(2.0)
      ->check(CLI::Range(0.01, 1000.0));
  perf_step->add_option("--suite", ps.suite, "Suite timed at 1 and 2 threads")->default_val("ci");
  perf_step
      ->add_option("--episodes", ps.episodes, "Episodes per row of that suite (default: its own)")
      ->check(CLI::Range(1, 100000));
  perf_step->add_flag("--no-suite", ps.no_suite, "Only the stepping rates");

  PerfEpisodeArgs pe;
  auto* perf_episode = perf->add_subcommand(
      "episode",
      "Whole reference-policy episodes against their bare physics (the same states through raw "
      "mj_step), with where the wall time goes");
  perf_episode->add_option("--task", pe.task, "One task (default: every task)");
  perf_episode->add_option("--policy", pe.policy, "One reference policy of --task (default: all)");
  perf_episode->add_option("--seed", pe.seed, "Episode seed")->default_val(3);
  perf_episode->add_option("--json", pe.json, "Write the results as JSON");
  perf_episode->add_option("--gl", pe.gl, "osmesa or egl")->default_val("osmesa");
  perf_episode->add_flag("--render-every-frame", pe.every_frame,
                         "Render every camera frame at its tick, read or not (the old way)");
  perf_episode->add_flag("--read-images", pe.read_images,
                         "The policy also reads fisheye and depth every control period, as a "
                         "learned policy with both images does");

  BenchArgs ba;
  auto* bench = app.add_subcommand(
      "bench",
      "Run a benchmark suite (tasks x policies x seeds) on all cores: episodes.jsonl, "
      "summary.json, tables, JUnit XML, a regression gate; MPI under mpirun");
  bench
      ->add_option("--suite", ba.suite,
                   "Suite name (benchmarks/suites/NAME.yaml: paper, ci, ...) or a .yaml file")
      ->required();
  bench->add_option("--episodes", ba.episodes, "Episodes per row (default: the suite's)")
      ->check(CLI::Range(1, 1000000));
  bench->add_option("--threads", ba.threads, "Worker threads (default: one per core)")
      ->check(CLI::Range(1, 1024));
  bench->add_option("--out", ba.out, "Results directory (default results/bench-SUITE-UTCTIME)");
  auto* seed_opt = bench->add_option("--seed", ba.seed, "Suite seed (episode k runs seed+k)");
  bench->add_option("--param", ba.params,
                    "key=value for every row whose task, policy or gains has the key "
                    "(repeatable)");
  bench->add_option("--gains", ba.gains,
                    "Gains file for every episode (best.yaml of 'omniumi tune', fitted.yaml of "
                    "'omniumi calibrate')");
  bench->add_option(
      "--sweep", ba.sweeps,
      "KEY=v1,v2,...: run every row that has KEY (a task or policy --param key, or "
      "gains.SECTION.FIELD; 'omniumi list' shows them) once per value, on the same seeds; "
      "several make a grid. Writes sweep.md and sweep.png (success versus value, Wilson 95 %)");
  bench->add_flag("--no-plot", ba.no_plot, "Write no sweep.png (no matplotlib needed)");
  bench->add_option("--only", ba.only, "Only the rows whose task/policy[label] contains TEXT");
  bench->add_flag("--resume", ba.resume,
                  "Finish the run in --out: skip the episodes episodes.jsonl already has");
  bench->add_option("--baseline", ba.baseline,
                    "Fail (exit 1) when a success rate is significantly below this baseline's");
  bench->add_flag("--update-baseline", ba.update_baseline,
                  "Write this run's success counts to the --baseline file instead");
  bench->add_option("--alpha", ba.alpha, "Level of the gate's one-sided Fisher exact test")
      ->default_val(0.05);
  bench->add_option("--shard", ba.shard,
                    "Run only shard i of n (i/n: episodes whose suite index is i mod n); "
                    "combine with 'omniumi merge'");
  bench->add_option("--gl", ba.gl, "OpenGL backend of the cameras: osmesa or egl")
      ->default_val("osmesa");
  bench
      ->add_option("--videos", ba.videos,
                   "Episode videos for report.html, filmed while the episodes run (no rerun): "
                   "none, failures (the first --videos-per-row failed episodes of each row) or "
                   "all (the first --videos-per-row episodes)")
      ->check(CLI::IsMember({"none", "failures", "all"}))
      ->default_val("failures");
  bench->add_option("--videos-per-row", ba.videos_per_row, "Videos kept per row (0: no cap)")
      ->check(CLI::Range(0, 1000000))
      ->default_val(2);
  bench
      ->add_option("--video-camera", ba.video_cameras,
                   "Cameras of the videos: third (third-person) and/or fisheye (the wrist view)")
      ->check(CLI::IsMember({"third", "fisheye"}))
      ->default_val(std::vector<std::string>{"third"});
  bench->add_option("--video-size", ba.video_size, "Third-person video size WxH")
      ->default_val("320x240");
  bench->add_option("--video-fps", ba.video_fps, "Video frames per second of simulated time")
      ->check(CLI::Range(1.0, 120.0))
      ->default_val(15.0);

  MergeArgs ma;
  auto* merge = app.add_subcommand(
      "merge", "Merge the --out directories of 'bench --shard i/n' runs into one run");
  merge->add_option("dirs", ma.dirs, "Shard result directories")->required();
  merge->add_option("--out", ma.out, "Directory of the merged run")->required();
  merge->add_option("--baseline", ma.baseline, "Gate the merged run against this baseline");
  merge->add_option("--alpha", ma.alpha, "Level of the gate's test")->default_val(0.05);
  merge
      ->add_option("--videos-per-row", ma.videos_per_row,
                   "Failure videos kept per row of the merged run (0: all the shards made)")
      ->check(CLI::Range(0, 1000000))
      ->default_val(3);

  ReportArgs rp;
  auto* report = app.add_subcommand(
      "report",
      "Rebuild report.html of a bench or merge run directory from its episodes.jsonl and "
      "run.json (tables, gate, episode strips, videos, metric plots, sweeps)");
  report->add_option("dir", rp.dir, "The run directory")->required();
  report->add_option("--baseline", rp.baseline,
                     "Gate against this baseline (default: the run's own gate.json, if any)");
  report->add_option("--alpha", rp.alpha, "Level of the gate's test")->default_val(0.05);

  TuneArgs tu;
  auto* tune =
      app.add_subcommand("tune",
                         "Tune controller gains in simulation with NLopt: best.yaml (for --gains), "
                         "convergence.csv/.png, summary.json with held-out seeds");
  tune->add_option("--problem", tu.problem,
                   "Problem name (benchmarks/tune/NAME.yaml; see --list) or a .yaml file");
  tune->add_option("--algorithm", tu.algorithm,
                   "NLopt algorithm: bobyqa, neldermead, sbplx, cobyla, praxis (local), crs2, "
                   "isres, direct (global); default: the problem's");
  tune->add_option("--budget", tu.budget,
                   "Evaluations, the initial point included (default: the "
                   "problem's)")
      ->check(CLI::Range(1, 100000));
  tune->add_option("--threads", tu.threads, "Seeds evaluated in parallel (default: one per core)")
      ->check(CLI::Range(1, 1024));
  tune->add_option("--seed", tu.seed, "Seed of the optimiser (global algorithms)")->default_val(0);
  tune->add_option("--out", tu.out, "Results directory");
  tune->add_option("--device", tu.device,
                   "Tune for this device: a gains file's twin: section (fitted.yaml of 'omniumi "
                   "calibrate'); best.yaml carries it. Default: the nominal twin");
  tune->add_flag("--list", tu.list, "List the problems, evaluators, terms and algorithms");
  tune->add_flag("--no-plot", tu.no_plot, "Skip convergence.png (no matplotlib needed)");

  DemoQualityArgs dq;
  auto* demo = app.add_subcommand(
      "demo-quality",
      "Demonstration quality (paper Sec. 4.2): direct human vs teleoperation without force "
      "feedback vs OmniUMI, DTW/RMSE to the human on grasp force, F_z and tactile, ablations");
  demo->add_option("--seeds", dq.seeds, "Demonstrations per setting (seeds)")
      ->default_val(20)
      ->check(CLI::Range(1, 10000));
  demo->add_option("--seed", dq.seed, "First seed")->default_val(0);
  demo->add_option("--threads", dq.threads, "Demonstrations in parallel (default: one per core)")
      ->check(CLI::Range(1, 1024));
  demo->add_option("--ablation-seeds", dq.ablation_seeds,
                   "Seeds of each ablation (a, visual delay, embodiment)")
      ->default_val(5)
      ->check(CLI::Range(1, 10000));
  demo->add_flag("--no-ablations", dq.no_ablations, "Only the three settings");
  demo->add_flag("--no-plot", dq.no_plot, "Skip the PNG plots");
  demo->add_option("--out", dq.out, "Results directory")->required();

  KinematicsArgs ka;
  auto* kin = app.add_subcommand(
      "kinematics", "Tip pose, geometric Jacobian and gravity torques of a URDF chain");
  kin->add_option("--urdf", ka.urdf, "URDF file (meshes are not needed)")->required();
  kin->add_option("--base", ka.base, "Base link of the chain")->required();
  kin->add_option("--tip", ka.tip, "Tip link of the chain (must be below the base)")->required();
  kin->add_option("--q", ka.q, "Joint values q1,q2,... (rad or m), in chain order")
      ->required()
      ->delimiter(',');
  kin->add_flag("--json", ka.json, "Print JSON instead of text");

  CalibrateFtArgs ca;
  auto* cal = app.add_subcommand(
      "calibrate-ft",
      "Paper Sec. 4.1 in the twin: F/T payload identification over static poses, raw vs "
      "compensated forces");
  cal->add_option("--poses", ca.poses, "Number of static orientations (>= 6)")
      ->default_val(10)
      ->check(CLI::Range(6, 100));
  cal->add_option("--seconds-per-pose", ca.seconds_per_pose, "Recording time at each pose (s)")
      ->default_val(1.0)
      ->check(CLI::PositiveNumber);
  cal->add_option("--seed", ca.seed, "Seed of the sensor's bias and noise")->default_val(0);
  cal->add_option("--profile", ca.profile,
                  "Sensor profile YAML (default models/sensors/default.yaml)");
  cal->add_option("--out", ca.out, "Output directory (summary.json, samples.csv, forces.png)")
      ->required();

  FitTactileArgs fa;
  auto* fit = app.add_subcommand(
      "fit-tactile",
      "Fit the tactile embedding (PCA of marker fields) on data recorded in the twin");
  fit->add_option("--seconds", fa.seconds, "Recording time (s)")
      ->default_val(60.0)
      ->check(CLI::PositiveNumber);
  fit->add_option("--dims", fa.dims, "Embedding size")->default_val(16)->check(CLI::Range(1, 126));
  fit->add_option("--seed", fa.seed, "Seed of the recording")->default_val(0);
  fit->add_option("--out", fa.out, "Output file (e.g. models/sensors/tactile_pca.txt)")->required();

  RecordArgs rec;
  auto* record = app.add_subcommand(
      "record", "Record task episodes as a robomimic-style HDF5 dataset (docs/datasets.md)");
  record->add_option("--task", rec.task, "Task (see 'omniumi list')")->required();
  record->add_option("--policy", rec.policy, "Reference policy name or tcp://HOST:PORT server")
      ->required();
  record->add_option("--episodes", rec.episodes, "Number of episodes (demos)")
      ->default_val(1)
      ->check(CLI::Range(1, 100000));
  record->add_option("--seed", rec.seed, "Seed of the first episode (then +1 each)")
      ->default_val(0);
  record->add_option("--param", rec.params, "Task or policy parameter key=value (repeatable)");
  record->add_option("--gains", rec.gains,
                     "Gains file: controller gains and a fitted device's twin: section "
                     "(omniumi tune / omniumi calibrate)");
  record->add_option("--out", rec.out, "Output .hdf5 file (written whole at the end)")->required();
  record->add_flag("--no-rgb", rec.no_rgb, "Leave the fisheye images out");
  record->add_flag("--no-depth", rec.no_depth, "Leave the depth images out");
  record->add_option("--gl", rec.gl, "OpenGL backend: osmesa or egl")->default_val("osmesa");
  record
      ->add_option("--noise-pos", rec.noise_pos,
                   "DART noise: std. dev. of the executed TCP target's offset per axis (m); the "
                   "dataset keeps the policy's command")
      ->check(CLI::Range(0.0, 0.1));
  record
      ->add_option("--noise-rot", rec.noise_rot,
                   "DART noise: std. dev. of the executed rotation offset per axis (rad)")
      ->check(CLI::Range(0.0, 0.5));
  record
      ->add_option("--noise-width", rec.noise_width,
                   "DART noise: std. dev. of the executed gripper width offset (m)")
      ->check(CLI::Range(0.0, 0.05));
  record
      ->add_option("--noise-tau", rec.noise_tau,
                   "DART noise: correlation time of the offsets (s; Ornstein-Uhlenbeck)")
      ->default_val(0.5)
      ->check(CLI::Range(0.01, 100.0));
  record->add_option("--noise-seed", rec.noise_seed, "DART noise: seed of the noise stream")
      ->default_val(0);
  record
      ->add_option("--depth-downsample", rec.depth_downsample,
                   "Store depth as the mean of the valid pixels of F x F blocks (the resolution "
                   "a model reads: 5 gives 64 x 48)")
      ->default_val(1)
      ->check(CLI::Range(1, 240));

  ReplayArgs rep;
  auto* replay = app.add_subcommand(
      "replay",
      "Play a recorded raw device log through the shared sensor models and the robot's control "
      "stacks (no MuJoCo): compensated wrench and grasp force from the raw readings, and every "
      "joint-torque and gripper-current command, compared bit for bit (exit 1 if any differs)");
  replay->add_option("--log", rep.log, "Dataset .hdf5 (omniumi record, or a hardware log)")
      ->required();
  replay->add_option("--demo", rep.demo, "Demo index")
      ->default_val(0)
      ->check(CLI::NonNegativeNumber);
  replay->add_option("--csv", rep.csv, "Write t, recomputed and recorded wrench per reading");

  std::vector<std::pair<CLI::App*, std::function<int()>>> registered;
  RegisterCalibCommands(&app, &registered);
  RegisterDemoStatsCommand(&app, &registered);

  RequireNumbersInRange(&app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::string msg = e.what();
    if (argc > 1 && argv[1][0] != '-' && app.get_subcommands().empty()) {
      std::string names;
      for (const CLI::App* sc : app.get_subcommands([](CLI::App*) { return true; }))
        names += (names.empty() ? "" : ", ") + sc->get_name();
      msg = std::string("unknown subcommand '") + argv[1] + "' (expected: " + names + ")";
    }
    for (char& c : msg) {
      if (c == '\n') c = ' ';
    }
    std::fprintf(stderr, "omniumi: error: %s (see --help)\n", msg.c_str());
    return 2;
  }

  try {
    sim::InstallMujocoHandlers();
    if (*list) return CmdList();
    if (*run && !ta.task.empty()) {
      if (!ra.scene.empty() || ra.seconds > 0.0)
        throw core::UserError(
            "--task runs its own scene for its own duration: drop --scene/--seconds");
      ta.seed = ra.seed;
      ta.video = ra.video;
      ta.gains = ra.gains;
      ta.gl = ra.gl;
      return CmdRunTask(ta);
    }
    if (*run && (ra.scene.empty() || ra.seconds <= 0.0))
      throw core::UserError("run: give --scene NAME --seconds S, or --task NAME --policy NAME");
    if (*run && (!ta.policy.empty() || !ta.params.empty() || !ta.json.empty()))
      throw core::UserError("--policy, --param and --json go with --task");
    if (*run) return CmdRun(ra);
    if (*kin) return CmdKinematics(ka);
    if (*tune) return CmdTune(tu);
    if (*demo) return CmdDemoQuality(dq);
    if (*cal) return CmdCalibrateFt(ca);
    if (*fit) return CmdFitTactile(fa);
    if (*render) return CmdRender(rn);
    if (*perf_render) return CmdPerfRender(pr);
    if (*perf_step) return CmdPerfStep(ps);
    if (*perf_episode) return CmdPerfEpisode(pe);
    if (*bench) {
      ba.has_seed = seed_opt->count() > 0;
      return CmdBench(ba);
    }
    if (*merge) return CmdMerge(ma);
    if (*report) return CmdReport(rp);
    if (*record) return CmdRecord(rec);
    if (*replay) return CmdReplay(rep);
    for (const auto& [cmd, run_cmd] : registered)
      if (*cmd) return run_cmd();
  } catch (const core::UserError& e) {
    std::fprintf(stderr, "omniumi: error: %s\n", e.what());
    return 2;
  } catch (const sim::MujocoError& e) {
    std::fprintf(stderr, "omniumi: simulation failed: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "omniumi: internal error: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace omniumi::app
