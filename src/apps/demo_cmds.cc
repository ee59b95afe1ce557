#include "apps/demo_cmds.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "apps/files.h"
#include "core/status.h"
#include "demo/study.h"
#include "sim/scene.h"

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

}  // namespace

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
  o.threads = a.threads > 0 ? a.threads
                            : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  const auto wall0 = std::chrono::steady_clock::now();
  int last = -1;
  const demo::StudyResult r = demo::RunStudy(o, [&](int done, int total) {
    const int pct = 100 * done / total;
    if (pct / 10 == last / 10 && done != total) return;
    last = pct;
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    std::fprintf(stderr, "demo-quality: %d/%d demonstrations [%.0f s]\n", done, total, s);
  });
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

}  // namespace omniumi::app
