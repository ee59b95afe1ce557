#include "apps/demo_cmds.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "apps/files.h"
#include "bench/suite.h"
#include "core/parallel.h"
#include "core/status.h"
#include "demo/study.h"
#include "sim/scene.h"
#include "tasks/demo_stats.h"

namespace omniumi::app {

namespace fs = std::filesystem;
using core::UserError;
using nlohmann::json;

namespace {

std::string Markdown(const json& j) {
  std::ostringstream md;
  char buf[256];
  md << "## Demonstration quality: eraser pick-wipe-place (" << j["seeds"].get<int>()
     << " seeds)\n\n";
  md << "Distance to the direct-human demonstration of the same seed (lower is closer):\n\n";
  md << "| setting | DTW grasp force (N) | DTW F_z (N) | DTW tactile (um) | RMSE grasp force (N) "
        "| RMSE F_z (N) | RMSE tactile (um) |\n";
  md << "| --- | --- | --- | --- | --- | --- | --- |\n";
  for (const char* s : {"teleop", "omniumi"}) {
    const auto& d = j["dtw_to_human"][s];
    const auto& r = j["rmse_to_human"][s];
    std::snprintf(buf, sizeof buf, "| %s | %.2f | %.2f | %.0f | %.2f | %.2f | %.0f |\n", s,
                  d["grasp_force"].get<double>(), d["fz"].get<double>(), d["tactile"].get<double>(),
                  r["grasp_force"].get<double>(), r["fz"].get<double>(),
                  r["tactile"].get<double>());
    md << buf;
  }
  md << "\nForce oscillation (RMS about a 0.5 s moving mean) and peaks:\n\n";
  md << "| setting | grasp oscillation (N) | F_z oscillation while wiping (N) | peak grasp force "
        "(N) | peak F_z (N) |\n| --- | --- | --- | --- | --- |\n";
  for (const char* s : {"human", "teleop", "omniumi"}) {
    std::snprintf(buf, sizeof buf, "| %s | %.2f | %.2f | %.1f | %.1f |\n", s,
                  j["oscillation"][s]["grasp_force_N"].get<double>(),
                  j["oscillation"][s]["fz_N"].get<double>(),
                  j["peak"][s]["grasp_force_N"].get<double>(), j["peak"][s]["fz_N"].get<double>());
    md << buf;
  }
  md << "\nSeeds where OmniUMI is closer to the human than teleoperation (DTW): grasp force "
     << j["omniumi_closer_seeds"]["grasp_force"] << ", F_z " << j["omniumi_closer_seeds"]["fz"]
     << ", tactile " << j["omniumi_closer_seeds"]["tactile"] << " of " << j["seeds"] << ".\n";
  if (j.contains("ablations")) {
    md << "\nAblations (" << j["ablation_seeds"] << " seeds; DTW to the human):\n\n";
    md << "| ablation | value | grasp force (N) | F_z (N) | tactile (um) | F_z oscillation (N) |\n";
    md << "| --- | --- | --- | --- | --- | --- |\n";
    for (const auto& [group, rows] : j["ablations"].items()) {
      for (const auto& row : rows) {
        const auto& d = row["dtw_to_human"];
        const std::string v =
            row["value"].is_string() ? row["value"].get<std::string>() : row["value"].dump();
        std::snprintf(buf, sizeof buf, "| %s | %s | %.2f | %.2f | %.0f | %.2f |\n", group.c_str(),
                      v.c_str(), d["grasp_force"].get<double>(), d["fz"].get<double>(),
                      d["tactile"].get<double>(), row["fz_oscillation_N"].get<double>());
        md << buf;
      }
    }
  }
  return md.str();
}

// "NAME: k/n demonstrations [s]" on stderr at every tenth of the way and at the end.
std::function<void(int, int)> TenthsProgress(const char* name,
                                             std::chrono::steady_clock::time_point wall0) {
  auto last = std::make_shared<int>(-1);
  return [name, wall0, last](int done, int total) {
    const int pct = 100 * done / total;
    if (pct / 10 == *last / 10 && done != total) return;
    *last = pct;
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    std::fprintf(stderr, "%s: %d/%d demonstrations [%.0f s]\n", name, done, total, s);
  };
}

struct DemoStatsArgs {
  std::uint64_t seed = 800000;
  int episodes = 20, threads = 0;
  std::string out, check;
};

// Refuses training seeds that a suite under the data dir evaluates.
void RequireTrainingSeeds(std::uint64_t seed, int episodes) {
  if (seed > std::numeric_limits<std::uint64_t>::max() - static_cast<std::uint64_t>(episodes))
    throw UserError("--seed " + std::to_string(seed) + ": the last seed would overflow");
  const std::uint64_t last = seed + static_cast<std::uint64_t>(episodes) - 1;
  for (const std::string& name : bench::ListSuites()) {
    const bench::SeedRange r = bench::SuiteSeeds(name);
    if (r.count == 0 || seed > r.first + r.count - 1 || last < r.first) continue;
    throw UserError("--seed " + std::to_string(seed) + " --episodes " + std::to_string(episodes) +
                    ": seeds " + std::to_string(seed) + ".." + std::to_string(last) +
                    " overlap suite '" + name + "' (it evaluates seeds " + std::to_string(r.first) +
                    ".." + std::to_string(r.first + r.count - 1) +
                    "): demonstration statistics come from seeds no suite evaluates");
  }
}

int CmdDemoStats(const DemoStatsArgs& a) {
  if (!a.out.empty()) RequireParentDirectory("--out", a.out);
  std::optional<tasks::DemoStats> committed;
  if (!a.check.empty()) {
    std::error_code ec;
    if (!fs::is_regular_file(a.check, ec))
      throw UserError("--check " + a.check + ": file not found");
    std::ifstream in(a.check, std::ios::binary);
    committed = tasks::ParseDemoStats(
        std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>()),
        a.check);
  }
  const std::uint64_t seed = committed ? committed->seed : a.seed;
  const int episodes = committed ? committed->episodes : a.episodes;
  RequireTrainingSeeds(seed, episodes);
  const int threads = core::DefaultThreads(a.threads);
  const auto wall0 = std::chrono::steady_clock::now();
  const tasks::DemoStats stats =
      tasks::ComputeDemoStats(seed, episodes, threads, TenthsProgress("demo-stats", wall0));
  std::printf("demonstration statistics, training seeds %llu..%llu (%d episodes per task):\n",
              static_cast<unsigned long long>(seed),
              static_cast<unsigned long long>(seed + static_cast<std::uint64_t>(episodes) - 1),
              episodes);
  int differ = 0;
  for (const auto& s : stats.stats) {
    std::printf("  %-26s %7.3f mm  (range %.3f..%.3f, %d episodes of %s)\n", s.key.c_str(),
                1e3 * s.value, 1e3 * s.lo, 1e3 * s.hi, s.episodes, s.policy.c_str());
    if (committed) {
      // The file's nine digits: value, range and episode count as the command writes them.
      const auto& stat = committed->stats;
      const auto c = std::find_if(stat.begin(), stat.end(),
                                  [&](const tasks::DemoStatistic& x) { return x.key == s.key; });
      const auto off = [](double x, double y) { return std::abs(x - y) > 1e-9; };
      if (c == stat.end() || off(c->value, s.value) || off(c->lo, s.lo) || off(c->hi, s.hi) ||
          c->episodes != s.episodes) {
        if (c == stat.end())
          std::printf("    missing from %s\n", a.check.c_str());
        else
          std::printf("    differs from %s: %.6f mm (range %.6f..%.6f, %d episodes)\n",
                      a.check.c_str(), 1e3 * c->value, 1e3 * c->lo, 1e3 * c->hi, c->episodes);
        ++differ;
      }
    }
  }
  const std::string command = "omniumi demo-stats --seed " + std::to_string(seed) + " --episodes " +
                              std::to_string(episodes) + " --out models/policies/demo_stats.yaml";
  if (!a.out.empty()) {
    WriteFileAtomically("--out", a.out, tasks::FormatDemoStats(stats, command));
    std::printf("written: %s\n", a.out.c_str());
  }
  std::printf("(%.0f s)\n",
              std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count());
  if (committed) {
    if (differ > 0) {
      std::printf("%d statistic(s) differ from %s: remake it with '%s'\n", differ, a.check.c_str(),
                  command.c_str());
      return 1;
    }
    std::printf("every statistic matches %s\n", a.check.c_str());
  }
  return 0;
}

}  // namespace

void RegisterDemoStatsCommand(CLI::App* app, Commands* commands) {
  auto da = std::make_shared<DemoStatsArgs>();
  auto* cmd = app->add_subcommand(
      "demo-stats",
      "The numbers the modality-free reference policies take from demonstrations (squeeze, "
      "release opening, press depth), measured on episodes of the with-modality reference "
      "policies on training seeds no suite evaluates; --out writes the file the policies load "
      "(models/policies/demo_stats.yaml), --check recomputes a file (exit 1 when it differs)");
  cmd->add_option("--seed", da->seed, "First training seed (every task)")->default_val(800000);
  cmd->add_option("--episodes", da->episodes, "Demonstrations per task")
      ->default_val(20)
      ->check(CLI::Range(1, 10000));
  cmd->add_option("--threads", da->threads, "Episodes in parallel (default: one per core)")
      ->check(CLI::Range(1, 1024));
  cmd->add_option("--out", da->out, "Write the statistics file (YAML) here");
  cmd->add_option("--check", da->check,
                  "Recompute this statistics file on its own seeds; exit 1 when a value differs")
      ->excludes(cmd->get_option("--seed"))
      ->excludes(cmd->get_option("--episodes"));
  commands->emplace_back(cmd, [da] { return CmdDemoStats(*da); });
}

int CmdDemoQuality(const DemoQualityArgs& a) {
  if (a.out.empty()) throw UserError("--out DIR is required");
  std::error_code ec;
  fs::create_directories(a.out, ec);
  if (ec || !fs::is_directory(a.out)) throw UserError("--out: cannot create directory " + a.out);
  demo::StudyOptions o;
  o.seeds = a.seeds;
  o.first_seed = a.seed;
  o.ablations = !a.no_ablations;
  o.ablation_seeds = a.ablation_seeds;
  o.threads = core::DefaultThreads(a.threads);
  const auto wall0 = std::chrono::steady_clock::now();
  const demo::StudyResult r = demo::RunStudy(o, TenthsProgress("demo-quality", wall0));
  json j = r.summary;
  j["wall_seconds"] =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  j["threads"] = o.threads;
  // The first seed's three demonstrations, for the signal plots.
  std::ostringstream csv;
  csv.precision(7);
  csv << "t";
  for (const auto& t : r.example)
    for (const auto& c : demo::Channels()) csv << ',' << t.setting << '_' << c;
  csv << '\n';
  const std::size_t n = r.example.empty() ? 0 : r.example.front().fz.size();
  for (std::size_t i = 0; i < n; ++i) {
    csv << 0.01 * static_cast<double>(i);
    for (const auto& t : r.example)
      for (const auto& c : demo::Channels()) {
        const auto& v = demo::Channel(t, c);
        csv << ',' << (i < v.size() ? v[i] : 0.0);
      }
    csv << '\n';
  }
  const fs::path dir(a.out);
  const std::string md = Markdown(j);
  WriteFileAtomically("--out", dir / "summary.json", j.dump(2) + "\n");
  WriteFileAtomically("--out", dir / "summary.md", md);
  WriteFileAtomically("--out", dir / "per_seed.csv", r.per_seed_csv);
  WriteFileAtomically("--out", dir / "traces.csv", csv.str());
  std::printf("%s", md.c_str());
  int plot_rc = 0;
  if (!a.no_plot) plot_rc = RunPlotScript("plot_demo_quality.py", a.out);
  std::printf("\nresults: %s/summary.json, summary.md, per_seed.csv, traces.csv%s (%.0f s)\n",
              a.out.c_str(),
              a.no_plot || plot_rc != 0 ? "" : ", signals.png, distances.png, ablations.png",
              j["wall_seconds"].get<double>());
  return plot_rc == 0 ? 0 : 1;
}

void RegisterDemoQualityCommand(CLI::App* app, Commands* commands) {
  auto dq = std::make_shared<DemoQualityArgs>();
  auto* demo = app->add_subcommand(
      "demo-quality",
      "Demonstration quality (paper Sec. 4.2): direct human vs teleoperation without force "
      "feedback vs OmniUMI, DTW/RMSE to the human on grasp force, F_z and tactile, ablations");
  demo->add_option("--seeds", dq->seeds, "Demonstrations per setting (seeds)")
      ->default_val(20)
      ->check(CLI::Range(1, 10000));
  demo->add_option("--seed", dq->seed, "First seed")->default_val(0);
  demo->add_option("--threads", dq->threads, "Demonstrations in parallel (default: one per core)")
      ->check(CLI::Range(1, 1024));
  demo->add_option("--ablation-seeds", dq->ablation_seeds,
                   "Seeds of each ablation (a, visual delay, embodiment)")
      ->default_val(5)
      ->check(CLI::Range(1, 10000));
  demo->add_flag("--no-ablations", dq->no_ablations, "Only the three settings");
  demo->add_flag("--no-plot", dq->no_plot, "Skip the PNG plots");
  demo->add_option("--out", dq->out, "Results directory")->required();
  commands->emplace_back(demo, [dq] { return CmdDemoQuality(*dq); });
}

}  // namespace omniumi::app
