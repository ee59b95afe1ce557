#include "apps/data_cmds.h"

#include <memory>
#include <optional>

#include <cstdio>
#include <sstream>

#include "apps/files.h"
#include "core/status.h"
#include "data/control_log_io.h"
#include "data/dataset.h"
#include "runtime/replay.h"
#include "sim/gains.h"

namespace omniumi::app {

int CmdRecord(const RecordArgs& a) {
  data::RecordRequest r;
  r.task = a.task;
  r.policy = a.policy;
  r.out = a.out;
  r.params = a.params;
  std::optional<sim::Gains> gains;
  if (!a.gains.empty()) {
    gains = sim::LoadGains(a.gains);
    r.gains = &*gains;
    r.gains_file = a.gains;
  }
  r.seed = a.seed;
  r.episodes = a.episodes;
  r.rgb = !a.no_rgb;
  r.depth = !a.no_depth;
  r.gl = sim::ParseGlBackend(a.gl);
  r.noise.pos_sigma_m = a.noise_pos;
  r.noise.rot_sigma_rad = a.noise_rot;
  r.noise.width_sigma_m = a.noise_width;
  r.noise.tau_s = a.noise_tau;
  r.noise.seed = a.noise_seed;
  r.depth_downsample = a.depth_downsample;
  const data::RecordSummary s =
      data::Record(r, [&](int e, const tasks::EpisodeResult& res, std::int64_t steps) {
        std::fprintf(stderr, "record: episode %d/%d seed %llu: %s (%s), %lld steps, %.1f s wall\n",
                     e + 1, a.episodes, static_cast<unsigned long long>(res.seed),
                     res.success ? "success" : "failure", res.outcome.c_str(),
                     static_cast<long long>(steps), res.wall_seconds);
      });
  std::printf("%s: %d demos (%d successful), %lld samples, %.1f MB\n", a.out.c_str(), s.episodes,
              s.successes, static_cast<long long>(s.samples), static_cast<double>(s.bytes) / 1e6);
  return 0;
}

int CmdReplay(const ReplayArgs& a) {
  if (!a.csv.empty()) RequireParentDirectory("--csv", a.csv);
  const data::ReplayLog log = data::LoadReplayLog(a.log, a.demo);
  const data::ReplayResult r = data::Replay(log);
  std::printf(
      "replay %s demo %d: %zu F/T readings -> compensated wrench (max |diff| to the recording "
      "%.3g), %zu gripper readings -> grasp force (max |diff| %.3g)\n",
      a.log.c_str(), a.demo, r.wrench_ee.size(), r.max_wrench_diff, r.grasp_force.size(),
      r.max_grasp_diff);
  if (!a.csv.empty()) {
    std::ostringstream os;
    os << "t,fx,fy,fz,tx,ty,tz,rec_fx,rec_fy,rec_fz,rec_tx,rec_ty,rec_tz\n";
    os.precision(10);
    // Replay skips nothing for a twin log: rows pair one to one with the recording.
    for (std::size_t i = 0; i < r.wrench_ee.size() && i < log.wrench_ee.size(); ++i) {
      os << r.ft_stamp[i];
      for (int j = 0; j < 6; ++j) os << ',' << r.wrench_ee[i][j];
      for (int j = 0; j < 6; ++j) os << ',' << log.wrench_ee[i][j];
      os << '\n';
    }
    WriteFileAtomically("--csv", a.csv, os.str());
    std::printf("wrote %s\n", a.csv.c_str());
  }
  // The control stacks, replayed with no plant: the recorded commands must come out bit for bit.
  if (!data::HasControlLog(a.log, a.demo)) {
    std::printf("no control log in demo %d (recorded before omniumi kept one)\n", a.demo);
    return 0;
  }
  const data::ControlRecording rec = data::LoadControlLog(a.log, a.demo);
  const runtime::ControlReplayResult c = runtime::ReplayControl(rec.log, rec.spec);
  std::printf(
      "control replay: %ld ticks, %zu actions -> joint torques %ld/%ld bit-identical (max |diff| "
      "%.3g N m), gripper currents %ld/%ld (max |diff| %.3g A)\n",
      c.ticks, rec.log.commands.size(), c.arm_commands - c.arm_mismatches, c.arm_commands,
      c.max_arm_diff, c.gripper_commands - c.gripper_mismatches, c.gripper_commands,
      c.max_gripper_diff);
  if (c.arm_mismatches + c.gripper_mismatches > 0) {
    std::fprintf(stderr, "replay: the commands differ from the recording from tick %ld on\n",
                 c.first_mismatch_tick);
    return 1;
  }
  return 0;
}

void RegisterRecordCommand(CLI::App* app, Commands* commands) {
  auto rec = std::make_shared<RecordArgs>();
  auto* record = app->add_subcommand(
      "record", "Record task episodes as a robomimic-style HDF5 dataset (docs/datasets.md)");
  record->add_option("--task", rec->task, "Task (see 'omniumi list')")->required();
  record->add_option("--policy", rec->policy, "Reference policy name or tcp://HOST:PORT server")
      ->required();
  record->add_option("--episodes", rec->episodes, "Number of episodes (demos)")
      ->default_val(1)
      ->check(CLI::Range(1, 100000));
  record->add_option("--seed", rec->seed, "Seed of the first episode (then +1 each)")
      ->default_val(0);
  record->add_option("--param", rec->params, "Task or policy parameter key=value (repeatable)");
  record->add_option("--gains", rec->gains,
                     "Gains file: controller gains and a fitted device's twin: section "
                     "(omniumi tune / omniumi calibrate)");
  record->add_option("--out", rec->out, "Output .hdf5 file (written whole at the end)")->required();
  record->add_flag("--no-rgb", rec->no_rgb, "Leave the fisheye images out");
  record->add_flag("--no-depth", rec->no_depth, "Leave the depth images out");
  record->add_option("--gl", rec->gl, "OpenGL backend: osmesa or egl")->default_val("osmesa");
  record
      ->add_option("--noise-pos", rec->noise_pos,
                   "DART noise: std. dev. of the executed TCP target's offset per axis (m); the "
                   "dataset keeps the policy's command")
      ->check(CLI::Range(0.0, 0.1));
  record
      ->add_option("--noise-rot", rec->noise_rot,
                   "DART noise: std. dev. of the executed rotation offset per axis (rad)")
      ->check(CLI::Range(0.0, 0.5));
  record
      ->add_option("--noise-width", rec->noise_width,
                   "DART noise: std. dev. of the executed gripper width offset (m)")
      ->check(CLI::Range(0.0, 0.05));
  record
      ->add_option("--noise-tau", rec->noise_tau,
                   "DART noise: correlation time of the offsets (s; Ornstein-Uhlenbeck)")
      ->default_val(0.5)
      ->check(CLI::Range(0.01, 100.0));
  record->add_option("--noise-seed", rec->noise_seed, "DART noise: seed of the noise stream")
      ->default_val(0);
  record
      ->add_option("--depth-downsample", rec->depth_downsample,
                   "Store depth as the mean of the valid pixels of F x F blocks (the resolution "
                   "a model reads: 5 gives 64 x 48)")
      ->default_val(1)
      ->check(CLI::Range(1, 240));
  commands->emplace_back(record, [rec] { return CmdRecord(*rec); });
}

void RegisterReplayCommand(CLI::App* app, Commands* commands) {
  auto rep = std::make_shared<ReplayArgs>();
  auto* replay = app->add_subcommand(
      "replay",
      "Play a recorded raw device log through the shared sensor models and the robot's control "
      "stacks (no MuJoCo): compensated wrench and grasp force from the raw readings, and every "
      "joint-torque and gripper-current command, compared bit for bit (exit 1 if any differs)");
  replay->add_option("--log", rep->log, "Dataset .hdf5 (omniumi record, or a hardware log)")
      ->required();
  replay->add_option("--demo", rep->demo, "Demo index")
      ->default_val(0)
      ->check(CLI::NonNegativeNumber);
  replay->add_option("--csv", rep->csv, "Write t, recomputed and recorded wrench per reading");
  commands->emplace_back(replay, [rep] { return CmdReplay(*rep); });
}

}  // namespace omniumi::app
