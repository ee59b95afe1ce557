#include "apps/bench_cmds.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <memory>
#include <thread>

#include <nlohmann/json.hpp>

#include "apps/files.h"
#include "bench/bench_run.h"
#include "bench/cluster.h"
#include "bench/report.h"
#include "bench/run_dir.h"
#include "bench/runner.h"
#include "bench/suite.h"
#include "core/parallel.h"
#include "core/status.h"
#include "sim/gl_context.h"
#include "sim/scene.h"
#include "sim/step_rate.h"
#include "tasks/registry.h"

namespace omniumi::app {

namespace fs = std::filesystem;
using core::UserError;
using nlohmann::json;

namespace {

using Clock = std::chrono::steady_clock;

std::string UtcStamp() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y%m%dT%H%M%SZ", &tm);
  return buf;
}

std::string Duration(double s) {
  char buf[32];
  if (s >= 3600)
    std::snprintf(buf, sizeof buf, "%dh%02dm", static_cast<int>(s / 3600),
                  static_cast<int>(s / 60) % 60);
  else if (s >= 60)
    std::snprintf(buf, sizeof buf, "%dm%02ds", static_cast<int>(s / 60), static_cast<int>(s) % 60);
  else
    std::snprintf(buf, sizeof buf, "%.0fs", s);
  return buf;
}

// Progress on stderr: a bar with ETA on a terminal, one line per episode otherwise.
class Progress {
 public:
  Progress(int total, int already) : total_(total), done_(already), start_done_(already) {
    tty_ = ::isatty(STDERR_FILENO) == 1;
  }
  void Episode(const json& rec) {
    ++done_;
    if (rec.at("success").get<bool>()) ++ok_;
    const double el = std::chrono::duration<double>(Clock::now() - t0_).count();
    const int ran = done_ - start_done_;
    const double eta = ran > 0 ? el / ran * (total_ - done_) : 0.0;
    if (tty_) {
      const int w = 30, fill = total_ > 0 ? w * done_ / total_ : w;
      std::fprintf(stderr, "\r[%s%s] %d/%d episodes, %d successful, %s elapsed, ETA %s   ",
                   std::string(static_cast<std::size_t>(fill), '#').c_str(),
                   std::string(static_cast<std::size_t>(w - fill), '-').c_str(), done_, total_, ok_,
                   Duration(el).c_str(), Duration(eta).c_str());
      if (done_ == total_) std::fprintf(stderr, "\n");
    } else {
      std::fprintf(stderr, "bench: [%d/%d] %s #%d (seed %llu): %s%s%s, %.1f s (ETA %s)\n", done_,
                   total_, rec.at("row").get<std::string>().c_str(), rec.at("index").get<int>(),
                   static_cast<unsigned long long>(rec.at("seed").get<std::uint64_t>()),
                   rec.at("outcome").get<std::string>().c_str(),
                   rec.at("outcome") == "error" ? ": " : "",
                   rec.at("outcome") == "error" ? rec.at("reason").get<std::string>().c_str() : "",
                   rec.at("wall_seconds").get<double>(), Duration(eta).c_str());
    }
    std::fflush(stderr);
  }

 private:
  int total_, done_, start_done_, ok_ = 0;
  bool tty_ = false;
  Clock::time_point t0_ = Clock::now();
};

// "WxH", both even (H.264) in [16, 4096].
std::pair<int, int> ParseSize(const std::string& flag, const std::string& s) {
  int w = 0, h = 0;
  char extra = 0;
  if (std::sscanf(s.c_str(), "%dx%d%c", &w, &h, &extra) != 2 || w < 16 || h < 16 || w > 4096 ||
      h > 4096 || w % 2 != 0 || h % 2 != 0)
    throw UserError(flag + " " + s + ": expected WxH, e.g. 480x360 (even, 16 to 4096 each)");
  return {w, h};
}

// Prints the tables and the gate's verdict; the exit code.
int Report(const fs::path& dir, const bench::RunOutputs& o, const std::string& baseline,
           bool updated) {
  std::printf("%s", bench::MarkdownTables(o.summary).c_str());
  int code = 0;
  if (o.summary.contains("gaps"))
    for (const auto& g : o.summary.at("gaps"))
      if (g.at("shown").get<bool>()) std::printf("%s: shown\n", bench::GapText(g).c_str());
  for (const auto& f : bench::BoundFailures(o.summary)) {
    std::printf("FAILED: %s\n", f.c_str());
    code = 1;
  }
  if (o.gated) {
    for (const auto& n : o.gate.notes) std::printf("gate: %s\n", n.c_str());
    for (const auto& r : o.gate.regressions)
      std::printf(
          "REGRESSION: %s: %d/%d successes vs the baseline's %d/%d (one-sided Fisher exact "
          "p = %.3g < alpha %.3g)\n",
          r.key.c_str(), r.k, r.n, r.k0, r.n0, r.p, o.gate.alpha);
    std::printf("gate against %s: %s\n", baseline.c_str(), o.gate.passed() ? "passed" : "FAILED");
    if (!o.gate.passed()) code = 1;
  }
  if (updated) std::printf("baseline written: %s\n", baseline.c_str());
  std::printf("results: %s (report.html, episodes.jsonl, summary.json, summary.md, junit.xml)\n",
              dir.c_str());
  return code;
}

}  // namespace

int CmdBench(const BenchArgs& a) {
  auto cluster = bench::JoinCluster();
  const bool root = cluster->rank() == 0;
  if (a.update_baseline && a.baseline.empty())
    throw UserError("--update-baseline needs --baseline FILE (the file to write)");
  if (!(a.alpha > 0.0 && a.alpha < 0.5)) throw UserError("--alpha must be in (0, 0.5)");
  bench::Suite suite = bench::LoadSuite(a.suite);
  bench::SuiteOverrides ov;
  ov.episodes = a.episodes;
  ov.has_seed = a.has_seed;
  ov.seed = a.seed;
  ov.params = a.params;
  ov.only = a.only;
  ov.gains_file = a.gains;
  ov.sweeps = a.sweeps;
  std::vector<std::string> notes;
  bench::ApplyOverrides(&suite, ov, &notes);
  if (root)
    for (const auto& n : notes) std::fprintf(stderr, "bench: %s\n", n.c_str());
  bench::BenchRunSpec spec;
  spec.shard = a.shard;
  spec.gl = sim::ParseGlBackend(a.gl);
  spec.videos.mode = a.videos;
  spec.videos.per_row = a.videos_per_row;
  spec.videos.cameras = a.video_cameras;
  std::tie(spec.videos.width, spec.videos.height) = ParseSize("--video-size", a.video_size);
  spec.videos.fps = a.video_fps;
  spec.threads = core::DefaultThreads(a.threads);
  spec.dir = a.out.empty() ? fs::path("results") / ("bench-" + suite.name + "-" + UtcStamp())
                           : fs::path(a.out);
  spec.resume = a.resume;
  spec.outputs.baseline = a.baseline;
  spec.outputs.update_baseline = a.update_baseline;
  spec.outputs.alpha = a.alpha;
  spec.build = VersionString();
  const fs::path& dir = spec.dir;
  std::unique_ptr<Progress> progress;
  bench::BenchRunEvents events;
  events.note = [](const std::string& n) { std::fprintf(stderr, "bench: %s\n", n.c_str()); };
  events.start = [&](int episodes, int done_before) {
    progress = std::make_unique<Progress>(episodes, done_before);
    std::fprintf(
        stderr, "bench: suite %s, %d episodes (%d done before) on %d thread%s x %d rank%s -> %s\n",
        suite.name.c_str(), episodes, done_before, spec.threads, spec.threads == 1 ? "" : "s",
        cluster->size(), cluster->size() == 1 ? "" : "s", dir.c_str());
  };
  events.episode = [&](const json& rec) { progress->Episode(rec); };
  const bench::BenchRunResult r = bench::RunBench(suite, spec, cluster.get(), events);
  if (!r.root) return cluster->AgreeExitCode(0);
  const int code = Report(dir, r.outputs, a.baseline, a.update_baseline);
  if (fs::exists(dir / "sweep.json") && !a.no_plot) {
    if (RunPlotScript("plot_sweep.py", dir.string()) == 0)
      std::printf("sweep: %s/sweep.md, sweep.png\n", dir.c_str());
  } else if (fs::exists(dir / "sweep.json")) {
    std::printf("sweep: %s/sweep.md\n", dir.c_str());
  }
  std::printf("%d episodes in %s (%.2f episodes/s, %.1f s simulated per wall second)\n", r.ran,
              Duration(r.timing.at("wall_seconds").get<double>()).c_str(),
              r.timing.at("episodes_per_s").get<double>(),
              r.timing.at("sim_seconds_per_wall_second").get<double>());
  int kept = 0;
  for (const auto& rec : r.records)
    if (rec.contains("videos")) kept += static_cast<int>(rec.at("videos").size());
  if (a.videos != "none")
    std::printf("videos: %d in %s/videos (--videos %s, %d per row)\n", kept, dir.c_str(),
                a.videos.c_str(), a.videos_per_row);
  return cluster->AgreeExitCode(code);
}

int CmdReport(const ReportArgs& a) {
  const fs::path dir = a.dir;
  const json info = bench::ReadJsonFile(dir / "run.json", "report " + a.dir);
  if (!info.is_object() || !info.contains("suite") || !info.at("suite").is_object())
    throw UserError("report " + a.dir + ": run.json has no suite (is it a bench run directory?)");
  bench::Suite suite;
  try {
    suite = bench::Suite::FromJson(info.at("suite"));
  } catch (const json::exception& e) {
    throw UserError("report " + a.dir + ": run.json: " + e.what());
  }
  std::size_t dropped = 0;
  const std::vector<json> recs =
      bench::Dedupe(bench::ReadEpisodes(dir / "episodes.jsonl", false, &dropped), a.dir);
  if (dropped > 0)
    std::fprintf(stderr,
                 "report: %s/episodes.jsonl: skipping an unfinished last line (%zu bytes)\n",
                 a.dir.c_str(), dropped);
  for (const auto& r : recs)
    if (!r.contains("index") || !r.contains("seed") || !r.contains("reason"))
      throw UserError("report " + a.dir + ": episodes.jsonl has a record without index/seed");
  const json summary = bench::Summarize(suite, recs);
  bench::GateResult gate;
  std::string baseline;
  bool gated = false;
  if (!a.baseline.empty()) {
    if (!(a.alpha > 0.0 && a.alpha < 0.5)) throw UserError("--alpha must be in (0, 0.5)");
    gate = bench::CheckBaseline(summary, bench::ReadJsonFile(a.baseline, "--baseline"), a.baseline,
                                a.alpha);
    baseline = a.baseline;
    gated = true;
  } else if (std::error_code ec; fs::exists(dir / "gate.json", ec)) {
    gate = bench::GateFromJson(bench::ReadJsonFile(dir / "gate.json", "report"), &baseline);
    gated = true;
  }
  bench::WriteHtmlReport(dir, info.at("suite"), summary, recs, gated ? &gate : nullptr, baseline,
                         "");
  int videos = 0;
  for (const auto& r : recs)
    if (r.contains("videos")) videos += static_cast<int>(r.at("videos").size());
  std::printf("report: %s (%zu episodes, %d videos%s)\n", (dir / "report.html").c_str(),
              recs.size(), videos,
              gated ? (gate.passed() ? ", gate passed" : ", gate FAILED") : "");
  return 0;
}

int CmdMerge(const MergeArgs& a) {
  // Before anything is read or written (a bad --alpha used to fail after the outputs).
  if (!(a.alpha > 0.0 && a.alpha < 0.5)) throw UserError("--alpha must be in (0, 0.5)");
  const fs::path dir = a.out;
  const bench::MergedRun m = bench::MergeRunDirs(a.dirs, dir, a.videos_per_row);
  for (const auto& n : m.notes) std::fprintf(stderr, "merge: %s\n", n.c_str());
  bench::OutputOptions opt;
  opt.baseline = a.baseline;
  opt.alpha = a.alpha;
  opt.wall_seconds = m.wall_seconds;
  opt.note = "merged from " + std::to_string(a.dirs.size()) + " directories";
  const bench::RunOutputs o = bench::WriteRunOutputs(dir, m.suite, m.records, opt);
  if (m.videos_copied > 0)
    std::printf("merge: %d videos copied into %s/videos\n", m.videos_copied, dir.c_str());
  if (fs::exists(dir / "sweep.json") && RunPlotScript("plot_sweep.py", dir.string()) == 0)
    std::printf("sweep: %s/sweep.md, sweep.png\n", dir.c_str());
  std::printf("merged %zu episodes from %zu directories\n", m.records.size(), a.dirs.size());
  return Report(dir, o, a.baseline, false);
}

int CmdPerfStep(const PerfStepArgs& a) {
  if (!a.json.empty()) RequireParentDirectory("--json", a.json);
  json scenes = json::array();
  bool ok = true;
  std::printf("%-22s %14s %14s %9s\n", "scene", "raw steps/s", "twin steps/s", "overhead");
  for (const auto& t : tasks::ListTasks()) {
    const std::string name = tasks::MakeTask(t.name)->scene_name();
    const sim::SceneConfig cfg = sim::ResolveScene(name);
    // Interleaved, best of three each: the machine's load shifts between measurements.
    double raw = 0.0, tw = 0.0;
    for (int rep = 0; rep < 3; ++rep) {
      const sim::StepRates sr = sim::MeasureStepRates(cfg, a.seconds);
      raw = std::max(raw, sr.raw);
      tw = std::max(tw, sr.twin);
    }
    const double ratio = raw / tw;
    ok = ok && ratio <= 1.5;
    std::printf("%-22s %14.0f %14.0f %8.2fx\n", name.c_str(), raw, tw, ratio);
    scenes.push_back({{"scene", name},
                      {"raw_steps_per_s", raw},
                      {"twin_steps_per_s", tw},
                      {"overhead_ratio", ratio}});
  }
  json out = {{"scenes", scenes}};
  if (!a.no_suite) {
    bench::Suite suite = bench::LoadSuite(a.suite);
    bench::SuiteOverrides ov;
    ov.episodes = a.episodes;
    bench::ApplyOverrides(&suite, ov);
    const auto jobs = bench::LongestFirst(suite, bench::AllJobs(suite));
    json eps = json::object(), simrate = json::object();
    for (int threads : {1, 2}) {
      std::fprintf(stderr, "perf step: suite %s, %zu episodes on %d thread%s...\n",
                   suite.name.c_str(), jobs.size(), threads, threads == 1 ? "" : "s");
      double sim_s = 0.0;
      const auto t0 = Clock::now();
      bench::RunJobs(suite, jobs, threads, sim::GlBackend::kOsmesa,
                     [&](json rec) { sim_s += rec.at("sim_seconds").get<double>(); });
      const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
      eps[std::to_string(threads)] = static_cast<double>(jobs.size()) / wall;
      simrate[std::to_string(threads)] = sim_s / wall;
      std::printf("suite %s at %d thread%s: %.3f episodes/s, %.1f s simulated per wall second\n",
                  suite.name.c_str(), threads, threads == 1 ? "" : "s",
                  eps[std::to_string(threads)].get<double>(), sim_s / wall);
    }
    const double scaling = eps["2"].get<double>() / eps["1"].get<double>();
    std::printf("thread scaling (2 vs 1): %.2fx\n", scaling);
    out["suite"] = suite.name;
    out["episodes"] = jobs.size();
    out["episodes_per_s"] = eps;
    out["sim_seconds_per_wall_second"] = simrate;
    out["thread_scaling"] = scaling;
    out["hardware_threads"] = std::thread::hardware_concurrency();
  }
  if (!a.json.empty()) WriteFileAtomically("--json", a.json, out.dump(2) + "\n");
  std::printf("twin overhead %s 1.5x raw stepping on every task scene\n", ok ? "within" : "ABOVE");
  return 0;
}

void RegisterPerfStepCommand(CLI::App* app, Commands* commands) {
  auto ps = std::make_shared<PerfStepArgs>();
  auto* perf_step = app->add_subcommand(
      "step",
      "Raw mj_step steps/s vs the twin's (sensors + controllers) per task scene, and episodes/s "
      "of a suite at 1 and 2 threads");
  perf_step->add_option("--json", ps->json, "Write the results as JSON");
  perf_step->add_option("--seconds", ps->seconds, "Simulated seconds stepped per measurement")
      ->default_val(2.0)
      ->check(CLI::Range(0.01, 1000.0));
  perf_step->add_option("--suite", ps->suite, "Suite timed at 1 and 2 threads")->default_val("ci");
  perf_step
      ->add_option("--episodes", ps->episodes, "Episodes per row of that suite (default: its own)")
      ->check(CLI::Range(1, 100000));
  perf_step->add_flag("--no-suite", ps->no_suite, "Only the stepping rates");
  commands->emplace_back(perf_step, [ps] { return CmdPerfStep(*ps); });
}

void RegisterBenchCommand(CLI::App* app, Commands* commands) {
  auto ba = std::make_shared<BenchArgs>();
  auto* bench = app->add_subcommand(
      "bench",
      "Run a benchmark suite (tasks x policies x seeds) on all cores: episodes.jsonl, "
      "summary.json, tables, JUnit XML, a regression gate; MPI under mpirun");
  bench
      ->add_option("--suite", ba->suite,
                   "Suite name (benchmarks/suites/NAME.yaml: paper, ci, ...) or a .yaml file")
      ->required();
  bench->add_option("--episodes", ba->episodes, "Episodes per row (default: the suite's)")
      ->check(CLI::Range(1, 1000000));
  bench->add_option("--threads", ba->threads, "Worker threads (default: one per core)")
      ->check(CLI::Range(1, 1024));
  bench->add_option("--out", ba->out, "Results directory (default results/bench-SUITE-UTCTIME)");
  auto* seed_opt = bench->add_option("--seed", ba->seed, "Suite seed (episode k runs seed+k)");
  bench->add_option("--param", ba->params,
                    "key=value for every row whose task, policy or gains has the key "
                    "(repeatable)");
  bench->add_option("--gains", ba->gains,
                    "Gains file for every episode (best.yaml of 'omniumi tune', fitted.yaml of "
                    "'omniumi calibrate')");
  bench->add_option(
      "--sweep", ba->sweeps,
      "KEY=v1,v2,...: run every row that has KEY (a task or policy --param key, or "
      "gains.SECTION.FIELD; 'omniumi list' shows them) once per value, on the same seeds; "
      "several make a grid. Writes sweep.md and sweep.png (success versus value, Wilson 95 %)");
  bench->add_flag("--no-plot", ba->no_plot, "Write no sweep.png (no matplotlib needed)");
  bench->add_option("--only", ba->only, "Only the rows whose task/policy[label] contains TEXT");
  bench->add_flag("--resume", ba->resume,
                  "Finish the run in --out: skip the episodes episodes.jsonl already has");
  bench->add_option("--baseline", ba->baseline,
                    "Fail (exit 1) when a success rate is significantly below this baseline's");
  bench->add_flag("--update-baseline", ba->update_baseline,
                  "Write this run's success counts to the --baseline file instead");
  bench->add_option("--alpha", ba->alpha, "Level of the gate's one-sided Fisher exact test")
      ->default_val(0.05);
  bench->add_option("--shard", ba->shard,
                    "Run only shard i of n (i/n: episodes whose suite index is i mod n); "
                    "combine with 'omniumi merge'");
  bench->add_option("--gl", ba->gl, "OpenGL backend of the cameras: osmesa or egl")
      ->default_val("osmesa");
  bench
      ->add_option("--videos", ba->videos,
                   "Episode videos for report.html, filmed while the episodes run (no rerun): "
                   "none, failures (the first --videos-per-row failed episodes of each row) or "
                   "all (the first --videos-per-row episodes)")
      ->check(CLI::IsMember({"none", "failures", "all"}))
      ->default_val("failures");
  bench->add_option("--videos-per-row", ba->videos_per_row, "Videos kept per row (0: no cap)")
      ->check(CLI::Range(0, 1000000))
      ->default_val(2);
  bench
      ->add_option("--video-camera", ba->video_cameras,
                   "Cameras of the videos: third (third-person) and/or fisheye (the wrist view)")
      ->check(CLI::IsMember({"third", "fisheye"}))
      ->default_val(std::vector<std::string>{"third"});
  bench->add_option("--video-size", ba->video_size, "Third-person video size WxH")
      ->default_val("320x240");
  bench->add_option("--video-fps", ba->video_fps, "Video frames per second of simulated time")
      ->check(CLI::Range(1.0, 120.0))
      ->default_val(15.0);
  commands->emplace_back(bench, [ba, seed_opt] {
    ba->has_seed = seed_opt->count() > 0;
    return CmdBench(*ba);
  });
}

void RegisterMergeCommand(CLI::App* app, Commands* commands) {
  auto ma = std::make_shared<MergeArgs>();
  auto* merge = app->add_subcommand(
      "merge", "Merge the --out directories of 'bench --shard i/n' runs into one run");
  merge->add_option("dirs", ma->dirs, "Shard result directories")->required();
  merge->add_option("--out", ma->out, "Directory of the merged run")->required();
  merge->add_option("--baseline", ma->baseline, "Gate the merged run against this baseline");
  merge->add_option("--alpha", ma->alpha, "Level of the gate's test")->default_val(0.05);
  merge
      ->add_option("--videos-per-row", ma->videos_per_row,
                   "Failure videos kept per row of the merged run (0: all the shards made)")
      ->check(CLI::Range(0, 1000000))
      ->default_val(3);
  commands->emplace_back(merge, [ma] { return CmdMerge(*ma); });
}

void RegisterReportCommand(CLI::App* app, Commands* commands) {
  auto rp = std::make_shared<ReportArgs>();
  auto* report = app->add_subcommand(
      "report",
      "Rebuild report.html of a bench or merge run directory from its episodes.jsonl and "
      "run.json (tables, gate, episode strips, videos, metric plots, sweeps)");
  report->add_option("dir", rp->dir, "The run directory")->required();
  report->add_option("--baseline", rp->baseline,
                     "Gate against this baseline (default: the run's own gate.json, if any)");
  report->add_option("--alpha", rp->alpha, "Level of the gate's test")->default_val(0.05);
  commands->emplace_back(report, [rp] { return CmdReport(*rp); });
}

}  // namespace omniumi::app
