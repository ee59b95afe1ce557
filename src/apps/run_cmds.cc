#include "apps/run_cmds.h"

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <system_error>

#include "apps/files.h"
#include "apps/task_cmds.h"
#include "bench/suite.h"
#include "core/atomic_file.h"
#include "core/status.h"
#include "sim/gains.h"
#include "sim/scene.h"
#include "sim/scene_run.h"

namespace omniumi::app {
namespace {

namespace fs = std::filesystem;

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

void RegisterListCommand(CLI::App* app, Commands* commands) {
  auto* list = app->add_subcommand(
      "list", "List the scenes, the tasks with their --param keys, and the policies");
  commands->emplace_back(list, [] { return CmdList(); });
}

void RegisterRunCommand(CLI::App* app, Commands* commands) {
  auto ra = std::make_shared<RunArgs>();
  auto ta = std::make_shared<TaskRunArgs>();
  auto* run = app->add_subcommand(
      "run", "Run a scene headless (--scene, --seconds) or one task episode (--task, --policy)");
  run->add_option("--scene", ra->scene,
                  "Scene name (see 'omniumi list') or path to a .yaml/.xml (with --seconds)");
  run->add_option("--seconds", ra->seconds, "Simulated duration in seconds (> 0)")
      ->check(CLI::PositiveNumber);
  run->add_option("--task", ta->task, "Run one episode of a task instead (with --policy)");
  run->add_option("--policy", ta->policy, "Policy of the episode (see 'omniumi list')");
  run->add_option("--param", ta->params, "Task parameter override key=value (repeatable)");
  run->add_option("--json", ta->json, "Write the episode's result as JSON (with --task)");
  run->add_flag("--trace", ta->trace, "With --task: one stderr line per control period");
  run->add_option("--seed", ra->seed, "Random seed (hand motion; a task's domain randomisation)")
      ->default_val(0);
  run->add_option("--log", ra->log, "Write a CSV of time, qpos (and flange position) per step");
  run->add_option("--controller", ra->controller,
                  "Arm execution path: joint (joint impedance), hybrid (the paper's virtual-target "
                  "law), cartesian (franka-style), admittance; default: the scene's")
      ->check(CLI::IsMember({"joint", "hybrid", "cartesian", "admittance"}));
  run->add_option("--gains", ra->gains,
                  "Gains file (YAML: virtual_target, hybrid, bilateral sections; e.g. "
                  "best.yaml of 'omniumi tune'; twin: a fitted device, 'omniumi calibrate')");
  run->add_option("--video", ra->video,
                  "Record an episode video (.webm, .mp4 or .avi), rendered offscreen (tasks: "
                  "third-person, 30 fps)");
  run->add_option("--video-camera", ra->video_camera, "Camera of the video: third or fisheye")
      ->check(CLI::IsMember({"third", "fisheye"}))
      ->default_val("third");
  run->add_option("--video-fps", ra->video_fps,
                  "Frame rate of the video (frames of simulated time)")
      ->default_val(30.0)
      ->check(CLI::Range(1.0, 240.0));
  run->add_option("--gl", ra->gl, "OpenGL backend for rendering: osmesa (software) or egl")
      ->default_val("osmesa");
  run->add_option("--quality", ra->quality,
                  "Render preset: fast (no shadows or multisampling) or quality")
      ->default_val("fast");
  commands->emplace_back(run, [ra, ta] {
    if (!ta->task.empty()) {
      if (!ra->scene.empty() || ra->seconds > 0.0)
        throw core::UserError(
            "--task runs its own scene for its own duration: drop --scene/--seconds");
      TaskRunArgs t = *ta;
      t.seed = ra->seed;
      t.video = ra->video;
      t.gains = ra->gains;
      t.gl = ra->gl;
      return CmdRunTask(t);
    }
    if (ra->scene.empty() || ra->seconds <= 0.0)
      throw core::UserError("run: give --scene NAME --seconds S, or --task NAME --policy NAME");
    if (!ta->policy.empty() || !ta->params.empty() || !ta->json.empty())
      throw core::UserError("--policy, --param and --json go with --task");
    return CmdRun(*ra);
  });
}

}  // namespace omniumi::app
