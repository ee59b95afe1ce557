#include "tasks/demo_stats.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <mutex>

#include "core/parallel.h"
#include "core/status.h"
#include "sim/scene.h"
#include "sim/yaml_node.h"
#include "tasks/ref_policies.h"
#include "tasks/registry.h"

namespace omniumi::tasks {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kOpenCommand = 0.075;  // m: a command above this is the release (fully open)
constexpr double kLifted = 0.05;        // m above the stall height: the bottle is in the air
constexpr double kPressing = 0.5;       // the pad presses: F/T normal force >= this x |f|
constexpr double kMinForce = 1.0;       // N of predicted force to read a press at

double Median(std::vector<double> v) {
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// What the file and the tools need to know of each statistic (its value aside).
std::vector<DemoStatistic> MakeKeys() {
  return {
      {"bottle_measured_squeeze_m", "bottle_pick_place", "ref-grasp-force",
       "encoder width at the stall less the encoder width in the air (ref-no-grasp-force)"},
      {"bottle_command_squeeze_m", "bottle_pick_place", "ref-grasp-force",
       "encoder width at the stall less the commanded width in the air (ref-demo-command)"},
      {"cup_release_opening_m", "nested_cup_release", "ref-tactile",
       "commanded width when the inner cup dropped less the start command (ref-no-tactile)"},
      {"whiteboard_press_depth_m", "whiteboard_erase", "ref-wrench",
       "TCP below its command on the fitted board while pressing, vertical (ref-no-wrench)"},
  };
}

std::string Num(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.9g", x);
  return buf;
}

}  // namespace

bool GraspStalled(double width, double last_width, double command) {
  return width - command > 0.002 && std::abs(width - last_width) < 0.0002;
}

BottleSqueeze BottleSqueezeOf(const DemoTrace& trace) {
  double stall_width = kNaN, stall_z = 0.0;
  std::vector<double> measured, command;
  for (std::size_t k = 1; k < trace.size(); ++k) {
    const DemoStep& s = trace[k];
    const double z = (s.T_base_start * s.T_start_tcp).translation().z();
    if (std::isnan(stall_width)) {
      if (GraspStalled(s.width, trace[k - 1].width, s.command)) {
        stall_width = s.width;
        stall_z = z;
      }
      continue;
    }
    if (s.action.w_g > kOpenCommand) break;  // the release
    if (z > stall_z + kLifted) {
      measured.push_back(s.width);
      command.push_back(s.action.w_g);
    }
  }
  if (measured.empty()) return {kNaN, kNaN};
  return {stall_width - Median(measured), stall_width - Median(command)};
}

double CupReleaseOpeningOf(const DemoTrace& trace, double drop_time_s) {
  if (trace.empty() || !(drop_time_s >= 0.0)) return kNaN;
  // The command in force when it dropped: the last action sent before then.
  const DemoStep* at = nullptr;
  for (const DemoStep& s : trace)
    if (s.t <= drop_time_s) at = &s;
  if (at == nullptr) return kNaN;
  return at->action.w_g - trace.front().command;
}

double PressDepthOf(const DemoTrace& trace) {
  std::vector<double> depth;
  Eigen::Vector3d tare = Eigen::Vector3d::Zero();
  bool tared = false;
  for (std::size_t k = 0; k < trace.size(); ++k) {
    const DemoStep& s = trace[k];
    const double f = s.action.f.norm();
    if (f == 0.0) {
      if (!tared) tare = s.force;  // in the air before the force comes in (the policy's tare)
      continue;
    }
    tared = true;
    if (f < kMinForce) continue;
    const Eigen::Vector3d n = s.action.f / f;  // the fitted board's normal, start frame
    const double pressing = (s.force - tare).dot(s.T_start_tcp.linear().transpose() * n);
    if (pressing < kPressing * f) continue;
    // Along the normal the lateral tracking lag drops out; vertical, as ref-no-wrench commands.
    const double along = (s.action.d - s.T_start_tcp.translation()).dot(n);
    const double up = (s.T_base_start.linear() * n).z();
    if (up <= 0.0) continue;
    depth.push_back(along / up);
  }
  return Median(depth);
}

double DemoStats::Get(const std::string& key) const {
  for (const auto& s : stats)
    if (s.key == key) return s.value;
  throw core::UserError("demonstration statistics: no '" + key + "'");
}

const std::vector<DemoStatistic>& DemoStatisticKeys() {
  static const std::vector<DemoStatistic> keys = MakeKeys();
  return keys;
}

DemoStats ComputeDemoStats(std::uint64_t seed, int episodes, int threads,
                           const std::function<void(int, int)>& progress) {
  if (episodes < 1) throw core::UserError("--episodes: must be at least 1");
  const std::vector<std::pair<std::string, std::string>> demos = {
      {"bottle_pick_place", "ref-grasp-force"},
      {"nested_cup_release", "ref-tactile"},
      {"whiteboard_erase", "ref-wrench"}};
  const int total = static_cast<int>(demos.size()) * episodes;
  std::vector<DemoTrace> traces(static_cast<std::size_t>(total));
  std::vector<double> drop_time(static_cast<std::size_t>(total), -1.0);
  std::mutex mutex;
  int done = 0;
  core::ParallelFor(total, threads, [&](int i) {
    const auto& [task_name, policy_name] = demos[static_cast<std::size_t>(i / episodes)];
    auto task = MakeTask(task_name);
    auto policy = MakeReferencePolicy(policy_name);
    DemoTrace& trace = traces[static_cast<std::size_t>(i)];
    RunOptions opt;
    opt.on_step = [&](const TaskObservation& o, const Action& a) {
      DemoStep s;
      s.t = o.t;
      s.width = o.gripper_width;
      s.command = o.gripper_command;
      s.grasp_force = o.frame.gripper.grasp_force;
      s.force = o.frame.wrench.head<3>();
      s.T_start_tcp = o.T_start_tcp;
      s.T_base_start = o.T_base_start;
      s.action = a;
      trace.push_back(s);
    };
    const EpisodeResult r =
        task->Run(*policy, seed + static_cast<std::uint64_t>(i % episodes), opt);
    if (const auto it = r.metrics.find("inner_drop_time_s"); it != r.metrics.end())
      drop_time[static_cast<std::size_t>(i)] = it->second;
    if (progress) {
      const std::lock_guard<std::mutex> lock(mutex);
      progress(++done, total);
    }
  });

  DemoStats out;
  out.seed = seed;
  out.episodes = episodes;
  out.stats = DemoStatisticKeys();
  std::vector<std::vector<double>> values(out.stats.size());
  for (int i = 0; i < total; ++i) {
    const DemoTrace& trace = traces[static_cast<std::size_t>(i)];
    switch (i / episodes) {
      case 0: {
        const BottleSqueeze b = BottleSqueezeOf(trace);
        values[0].push_back(b.measured);
        values[1].push_back(b.command);
        break;
      }
      case 1:
        values[2].push_back(CupReleaseOpeningOf(trace, drop_time[static_cast<std::size_t>(i)]));
        break;
      default:
        values[3].push_back(PressDepthOf(trace));
        break;
    }
  }
  for (std::size_t j = 0; j < out.stats.size(); ++j) {
    std::vector<double> v;
    for (double x : values[j])
      if (std::isfinite(x)) v.push_back(x);
    DemoStatistic& s = out.stats[j];
    if (v.empty())
      throw core::UserError("demonstration statistics: no " + s.policy + " episode of seeds " +
                            std::to_string(seed) + ".." +
                            std::to_string(seed + static_cast<std::uint64_t>(episodes) - 1) +
                            " shows " + s.key + " (" + s.doc + ")");
    s.value = Median(v);
    s.lo = *std::min_element(v.begin(), v.end());
    s.hi = *std::max_element(v.begin(), v.end());
    s.episodes = static_cast<int>(v.size());
  }
  return out;
}

std::string FormatDemoStats(const DemoStats& stats, const std::string& command) {
  std::string y;
  y += "# Demonstration statistics: what the modality-free reference policies take from the\n";
  y += "# with-modality reference policy's episodes on training seeds (no suite evaluates them).\n";
  y += "# Their defaults; each is also a --param. Written by (do not edit by hand):\n";
  y += "#   " + command + "\n";
  y +=
      "# A test recomputes it (tests/tasks/demo_stats_test.cc); src/tasks/demo_stats.h says what\n";
  y += "# each statistic measures. value: the median over the episodes; lo/hi: their range.\n";
  y += "seed: " + std::to_string(stats.seed) + "\n";
  y += "episodes: " + std::to_string(stats.episodes) + "\n";
  y += "statistics:\n";
  for (const auto& s : stats.stats) {
    y += "  " + s.key + ":  # " + s.doc + "\n";
    y += "    from: {task: " + s.task + ", policy: " + s.policy +
         ", episodes: " + std::to_string(s.episodes) + "}\n";
    y += "    value: " + Num(s.value) + "\n";
    y += "    lo: " + Num(s.lo) + "\n";
    y += "    hi: " + Num(s.hi) + "\n";
  }
  return y;
}

DemoStats ParseDemoStats(const std::string& text, const std::string& where) {
  sim::YamlNode root(sim::ParseYamlText(text, where), where, "");
  DemoStats out;
  out.seed = static_cast<std::uint64_t>(root.Number("seed", std::nullopt, 0, 1e15));
  out.episodes = static_cast<int>(root.Number("episodes", std::nullopt, 1, 1e6));
  sim::YamlNode all = root.Child("statistics");
  for (DemoStatistic s : DemoStatisticKeys()) {
    sim::YamlNode n = all.Child(s.key);
    sim::YamlNode from = n.Child("from");
    if (from.String("task", std::nullopt) != s.task) from.Fail("task", "expected " + s.task);
    if (from.String("policy", std::nullopt) != s.policy)
      from.Fail("policy", "expected " + s.policy);
    s.episodes = static_cast<int>(from.Number("episodes", std::nullopt, 1, out.episodes));
    from.Finish();
    s.value = n.Number("value", std::nullopt, -0.1, 0.1);
    s.lo = n.Number("lo", std::nullopt, -0.1, 0.1);
    s.hi = n.Number("hi", std::nullopt, -0.1, 0.1);
    if (!(s.lo <= s.value && s.value <= s.hi)) n.Fail("value", "must lie between lo and hi");
    n.Finish();
    out.stats.push_back(s);
  }
  all.Finish();
  root.Finish();
  return out;
}

std::string DemoStatsPath() { return sim::DataDir() + "/models/policies/demo_stats.yaml"; }

const DemoStats& DefaultDemoStats() {
  static const DemoStats stats = [] {
    const std::string path = DemoStatsPath();
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
      throw core::UserError(path +
                            ": file not found (the reference policies' demonstration statistics; "
                            "omniumi demo-stats --out FILE remakes it)");
    std::ifstream in(path, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    return ParseDemoStats(text, path);
  }();
  return stats;
}

}  // namespace omniumi::tasks
