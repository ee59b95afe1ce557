#include "demo/study.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>
#include <sstream>
#include <thread>

#include "core/parallel.h"
#include "demo/signal_distance.h"

namespace omniumi::demo {

using nlohmann::json;

const std::vector<double>& Channel(const DemoTrace& t, const std::string& name) {
  if (name == "grasp_force") return t.grasp_force;
  if (name == "fz") return t.fz;
  return t.tactile;
}

namespace {

// 100 Hz -> 20 Hz means (what DTW and RMSE compare).
std::vector<double> Downsample(const std::vector<double>& x) {
  std::vector<double> out;
  for (std::size_t i = 0; i + 5 <= x.size(); i += 5) {
    double s = 0.0;
    for (std::size_t k = 0; k < 5; ++k) s += x[i + k];
    out.push_back(s / 5.0);
  }
  return out;
}

struct Job {
  OperatorModel op;
  DemoOptions options;
  std::uint64_t seed;
  std::string group, label;  // "main" or the ablation; the value swept (JSON text)
};

struct Scores {
  std::map<std::string, double> dtw, rmse;
  double grasp_osc = 0.0, fz_osc = 0.0, fz_peak = 0.0, grasp_peak = 0.0;
};

Scores Compare(const DemoTrace& t, const DemoTrace& human) {
  Scores s;
  for (const auto& c : Channels()) {
    const auto a = Downsample(Channel(t, c)), b = Downsample(Channel(human, c));
    s.dtw[c] = Dtw(a, b, 40);  // 2 s band
    s.rmse[c] = Rmse(a, b);
  }
  s.grasp_osc = Oscillation(t.grasp_force, 50, t.hold_from, t.hold_to);
  s.fz_osc = Oscillation(t.fz, 50, t.wipe_from, t.wipe_to);
  for (std::size_t i = t.hold_from; i < t.hold_to && i < t.grasp_force.size(); ++i)
    s.grasp_peak = std::max(s.grasp_peak, t.grasp_force[i]);
  for (std::size_t i = t.wipe_from - 200; i < t.wipe_to && i < t.fz.size(); ++i)
    s.fz_peak = std::max(s.fz_peak, t.fz[i]);
  return s;
}

json Mean(const std::vector<Scores>& v, const std::string& what) {
  json j = json::object();
  for (const auto& c : Channels()) {
    double sum = 0.0;
    for (const auto& s : v) sum += (what == "dtw" ? s.dtw : s.rmse).at(c);
    j[c] = sum / static_cast<double>(std::max<std::size_t>(1, v.size()));
  }
  return j;
}

double MeanOf(const std::vector<Scores>& v, double Scores::*field) {
  double sum = 0.0;
  for (const auto& s : v) sum += s.*field;
  return sum / static_cast<double>(std::max<std::size_t>(1, v.size()));
}

}  // namespace

StudyResult RunStudy(const StudyOptions& o, const std::function<void(int, int)>& progress) {
  std::vector<Job> jobs;
  const auto seed_of = [&](int k) { return o.first_seed + static_cast<std::uint64_t>(k); };
  for (int k = 0; k < o.seeds; ++k)
    for (const auto& op : {DirectHuman(), Teleoperator(), OmniumiOperator()})
      jobs.push_back({op, {}, seed_of(k), "main", op.name});
  const int na = std::min(o.ablation_seeds, o.seeds);
  if (o.ablations) {
    for (int k = 0; k < na; ++k) {
      for (double a : {1.25, 2.5, 5.0, 10.0, 20.0}) {
        DemoOptions d;
        d.a = d.a_operator = a;  // the operator has learned the device's scale
        jobs.push_back({OmniumiOperator(), d, seed_of(k), "a", json(a).dump()});
      }
      for (double delay : {0.05, 0.15, 0.25, 0.4}) {
        OperatorModel t = Teleoperator();
        t.visual_delay_s = delay;
        jobs.push_back({t, {}, seed_of(k), "visual_delay_s", json(delay).dump()});
      }
      OperatorModel remote = OmniumiOperator();
      remote.name = "omniumi_remote";
      remote.remote = true;
      remote.wrench = WrenchFeel::kVisual;
      OperatorModel handheld = Teleoperator();
      handheld.name = "teleop_handheld";
      handheld.remote = false;
      handheld.wrench = WrenchFeel::kHandheld;
      for (const auto& op : {OmniumiOperator(), remote, Teleoperator(), handheld})
        jobs.push_back({op, {}, seed_of(k), "embodiment", json(op.name).dump()});
    }
  }
  std::vector<DemoTrace> traces(jobs.size());
  // Progress from whichever worker finishes a demonstration, one at a time; a demonstration
  // that throws stops the study once all have joined (core::ParallelFor rethrows it).
  std::mutex mu;
  int done = 0;
  core::ParallelFor(static_cast<int>(jobs.size()), o.threads, [&](int j) {
    const auto i = static_cast<std::size_t>(j);
    traces[i] = RunDemonstration(jobs[i].op, jobs[i].seed, jobs[i].options);
    const std::lock_guard<std::mutex> lock(mu);
    ++done;
    if (progress) progress(done, static_cast<int>(jobs.size()));
  });

  // The human reference of each seed.
  std::map<std::uint64_t, const DemoTrace*> human;
  for (std::size_t i = 0; i < jobs.size(); ++i)
    if (jobs[i].group == "main" && jobs[i].op.name == "human") human[jobs[i].seed] = &traces[i];

  StudyResult r;
  std::map<std::string, std::vector<Scores>> main;
  // Ablation rows in the order they were swept.
  std::map<std::string, std::vector<std::pair<std::string, std::vector<Scores>>>> abl;
  std::ostringstream csv;
  csv.precision(8);
  csv << "group,setting,seed";
  for (const char* w : {"dtw", "rmse"})
    for (const auto& c : Channels()) csv << ',' << w << '_' << c;
  csv << ",grasp_oscillation_N,fz_oscillation_N,grasp_peak_N,fz_peak_N,eraser_lifted,"
         "mujoco_warnings\n";
  int total_warnings = 0;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    const Scores s = Compare(traces[i], *human.at(jobs[i].seed));
    total_warnings += traces[i].mujoco_warnings;
    if (jobs[i].group == "main")
      main[jobs[i].label].push_back(s);
    else {
      auto& rows = abl[jobs[i].group];
      auto it = std::find_if(rows.begin(), rows.end(),
                             [&](const auto& row) { return row.first == jobs[i].label; });
      if (it == rows.end()) it = rows.insert(rows.end(), {jobs[i].label, {}});
      it->second.push_back(s);
    }
    const json v = jobs[i].group == "main" ? json(jobs[i].label) : json::parse(jobs[i].label);
    const std::string value = v.is_string() ? v.get<std::string>() : v.dump();
    csv << jobs[i].group << ',' << (jobs[i].group == "main" ? value : jobs[i].group + "=" + value)
        << ',' << jobs[i].seed;
    for (const auto* m : {&s.dtw, &s.rmse})
      for (const auto& c : Channels()) csv << ',' << m->at(c);
    csv << ',' << s.grasp_osc << ',' << s.fz_osc << ',' << s.grasp_peak << ',' << s.fz_peak << ','
        << (traces[i].eraser_lifted ? 1 : 0) << ',' << traces[i].mujoco_warnings << '\n';
    if (jobs[i].group == "main" && jobs[i].seed == o.first_seed) r.example.push_back(traces[i]);
  }
  r.per_seed_csv = csv.str();

  json& j = r.summary;
  j["task"] = "eraser pick-wipe-place, handheld whiteboard scene (whiteboard_erase_handheld)";
  j["seeds"] = o.seeds;
  j["first_seed"] = o.first_seed;
  j["reference"] = "human";
  j["signals"] = {{"grasp_force", "N, internal grasp force from motor current"},
                  {"fz", "N, compensated F/T normal force (pressing > 0)"},
                  {"tactile", "um, mean ||dm||_2 of the two pads"}};
  j["distance"] =
      "DTW (mean |difference| along the best alignment, 2 s band) and RMSE of 20 Hz "
      "signals against the same seed's direct-human demonstration";
  for (const char* s : {"teleop", "omniumi"}) {
    j["dtw_to_human"][s] = Mean(main[s], "dtw");
    j["rmse_to_human"][s] = Mean(main[s], "rmse");
  }
  for (const char* s : {"human", "teleop", "omniumi"}) {
    j["oscillation"][s] = {{"grasp_force_N", MeanOf(main[s], &Scores::grasp_osc)},
                           {"fz_N", MeanOf(main[s], &Scores::fz_osc)}};
    j["peak"][s] = {{"grasp_force_N", MeanOf(main[s], &Scores::grasp_peak)},
                    {"fz_N", MeanOf(main[s], &Scores::fz_peak)}};
  }
  // Seeds where OmniUMI is closer to the human than teleoperation, per channel.
  for (const auto& c : Channels()) {
    int closer = 0;
    for (std::size_t k = 0; k < main["omniumi"].size(); ++k)
      closer += main["omniumi"][k].dtw.at(c) < main["teleop"][k].dtw.at(c) ? 1 : 0;
    j["omniumi_closer_seeds"][c] = closer;
  }
  if (o.ablations) {
    j["ablation_seeds"] = na;
    for (const auto& [group, rows] : abl) {
      json arr = json::array();
      for (const auto& [label, scores] : rows)
        arr.push_back({{"value", json::parse(label)},
                       {"dtw_to_human", Mean(scores, "dtw")},
                       {"fz_oscillation_N", MeanOf(scores, &Scores::fz_osc)},
                       {"grasp_peak_N", MeanOf(scores, &Scores::grasp_peak)}});
      j["ablations"][group] = arr;
    }
  }
  j["mujoco_warnings"] = total_warnings;
  return r;
}

}  // namespace omniumi::demo
