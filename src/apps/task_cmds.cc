#include "apps/task_cmds.h"

#include <cstdio>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "apps/files.h"
#include "core/status.h"
#include "policy/episode_setup.h"
#include "policy/remote_policy.h"
#include "sim/gains.h"
#include "tasks/episode_perf.h"
#include "tasks/ref_policies.h"
#include "tasks/registry.h"

namespace omniumi::app {

using core::UserError;

std::string DescribeTasks() {
  std::ostringstream os;
  os << "tasks (--task NAME; --param key=value):\n";
  for (const auto& t : tasks::ListTasks()) {
    char line[256];
    std::snprintf(line, sizeof line, "  %-20s %s\n", t.name.c_str(), t.doc.c_str());
    os << line;
    const auto task = tasks::MakeTask(t.name);
    for (const auto& p : task->params().docs()) {
      std::snprintf(line, sizeof line, "      %-24s %-8g %s\n", p.key.c_str(), p.value,
                    p.doc.c_str());
      os << line;
    }
  }
  os << "policies (--policy NAME, or --policy tcp://HOST:PORT for a policy server: "
        "docs/policy_protocol.md):\n";
  for (const auto& p : tasks::ReferencePolicies()) {
    char line[256];
    std::snprintf(line, sizeof line, "  %-20s %-18s %s\n", p.name.c_str(), p.task.c_str(),
                  p.doc.c_str());
    os << line;
    const auto policy = tasks::MakeReferencePolicy(p.name);
    for (const auto& d : policy->params().docs()) {
      std::snprintf(line, sizeof line, "      %-24s %-8g %s\n", d.key.c_str(), d.value,
                    d.doc.c_str());
      os << line;
    }
  }
  {
    char line[256];
    std::snprintf(line, sizeof line, "  %-20s %-18s %s\n", "tcp://HOST:PORT", "any",
                  "a policy server (docs/policy_spec.md, scripts/policy_server.py)");
    os << line;
    std::snprintf(
        line, sizeof line, "  %-20s %-18s %s\n", "DIR", "its own",
        "a checkpoint of scripts/learn train: the twin serves it itself (docs/learning.md)");
    os << line;
    const policy::RemotePolicy remote("tcp://127.0.0.1:5555", "");
    for (const auto& d : remote.params().docs()) {
      std::snprintf(line, sizeof line, "      %-24s %-8g %s\n", d.key.c_str(), d.value,
                    d.doc.c_str());
      os << line;
    }
  }
  return os.str();
}

int CmdRunTask(const TaskRunArgs& a) {
  if (a.policy.empty()) throw UserError("--task needs --policy (see 'omniumi list')");
  if (!a.json.empty()) RequireParentDirectory("--json", a.json);
  auto [task, policy] = policy::MakeTaskAndPolicy(a.task, a.policy, a.params);
  tasks::RunOptions opt;
  opt.gl = sim::ParseGlBackend(a.gl);
  opt.video = a.video;
  opt.trace = a.trace;
  std::optional<sim::Gains> gains;
  if (!a.gains.empty()) {
    gains = sim::LoadGains(a.gains);
    opt.gains = &*gains;
  }
  const tasks::EpisodeResult r = task->Run(*policy, a.seed, opt);

  std::printf("task %s, policy %s, seed %llu: %s (%s): %s\n", r.task.c_str(), r.policy.c_str(),
              static_cast<unsigned long long>(r.seed), r.success ? "SUCCESS" : "FAILURE",
              r.outcome.c_str(), r.reason.c_str());
  for (const auto& [k, v] : r.metrics) std::printf("  %-22s %.6g\n", k.c_str(), v);
  std::printf("  simulated %.2f s in %.2f s wall\n", r.sim_seconds, r.wall_seconds);
  if (!a.json.empty()) {
    nlohmann::json j;
    j["task"] = r.task;
    j["policy"] = r.policy;
    j["seed"] = r.seed;
    j["success"] = r.success;
    j["outcome"] = r.outcome;
    j["reason"] = r.reason;
    j["metrics"] = r.metrics;
    j["sim_seconds"] = r.sim_seconds;
    j["wall_seconds"] = r.wall_seconds;
    nlohmann::json params;
    for (const auto& p : task->params().docs()) params[p.key] = p.value;
    j["params"] = params;
    nlohmann::json policy_params = nlohmann::json::object();
    for (const auto& p : policy->params().docs()) policy_params[p.key] = p.value;
    j["policy_params"] = policy_params;
    if (gains) j["gains"] = a.gains;
    WriteFileAtomically("--json", a.json, j.dump(2) + "\n");
  }
  return 0;
}

int CmdPerfEpisode(const PerfEpisodeArgs& a) {
  if (!a.json.empty()) RequireParentDirectory("--json", a.json);
  std::vector<std::pair<std::string, std::string>> runs;  // task, policy
  if (!a.task.empty()) tasks::MakeTask(a.task);           // an unknown task names the known ones
  if (!a.policy.empty()) {
    if (a.task.empty()) throw UserError("--policy needs --task");
    tasks::RequirePolicyOfTask(a.policy, a.task);
    runs.emplace_back(a.task, a.policy);
  } else {
    for (const auto& p : tasks::ReferencePolicies())
      if (a.task.empty() || p.task == a.task) runs.emplace_back(p.task, p.name);
  }
  tasks::RunOptions opt;
  opt.gl = sim::ParseGlBackend(a.gl);
  opt.render_every_frame = a.every_frame;
  opt.plain_rendering = a.plain_rendering;
  static const char* kStages[] = {"physics", "sensing", "control", "rendering", "image_noise",
                                  "monitor", "policy",  "setup",   "video",     "other"};
  std::printf("%-18s %-20s %6s %7s %7s %6s |", "task", "policy", "sim s", "wall s", "bare s",
              "ratio");
  for (const char* st : kStages) std::printf(" %7.7s", st);
  std::printf(" | frames\n");
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& [task_name, policy_name] : runs) {
    std::fprintf(stderr, "perf episode: %s, %s, seed %llu...\n", task_name.c_str(),
                 policy_name.c_str(), static_cast<unsigned long long>(a.seed));
    auto task = tasks::MakeTask(task_name);
    auto policy = tasks::MakeReferencePolicy(policy_name);
    const tasks::EpisodePerf p =
        tasks::MeasureEpisode(*task, *policy, a.seed, opt, a.read_images, a.warm);
    const tasks::EpisodeStages& s = p.stages;
    const std::map<std::string, double> by = {{"physics", s.physics},
                                              {"sensing", s.sensing},
                                              {"control", s.control},
                                              {"rendering", s.rendering},
                                              {"image_noise", s.image_noise},
                                              {"monitor", s.monitor},
                                              {"policy", s.policy},
                                              {"setup", s.setup},
                                              {"video", s.video},
                                              {"other", s.other}};
    std::printf("%-18s %-20s %6.1f %7.2f %7.2f %5.2fx |", task_name.c_str(), policy_name.c_str(),
                p.result.sim_seconds, s.wall, p.bare_physics_s, p.ratio());
    for (const char* st : kStages) std::printf(" %6.1f%%", 100.0 * by.at(st) / s.wall);
    std::printf(" | %ld/%ld\n", s.frames_rendered, s.frames_taken);
    nlohmann::json stages = nlohmann::json::object();
    for (const auto& [k, v] : by) stages[k] = v;
    rows.push_back({{"task", task_name},
                    {"policy", policy_name},
                    {"seed", a.seed},
                    {"success", p.result.success},
                    {"sim_seconds", p.result.sim_seconds},
                    {"wall_seconds", s.wall},
                    {"ticks", p.ticks},
                    {"bare_physics_seconds", p.bare_physics_s},
                    {"ratio", p.ratio()},
                    {"stage_seconds", stages},
                    {"frames_taken", s.frames_taken},
                    {"frames_rendered", s.frames_rendered}});
  }
  std::printf(
      "ratio = wall / bare physics (the episode's recorded states through raw mj_step); "
      "stages in %% of wall; frames rendered/taken\n");
  if (!a.json.empty()) {
    const nlohmann::json out = {{"build", VersionString()},
                                {"render_every_frame", a.every_frame},
                                {"read_images", a.read_images},
                                {"plain_rendering", a.plain_rendering},
                                {"warm", a.warm},
                                {"gl", a.gl},
                                {"episodes", rows}};
    WriteFileAtomically("--json", a.json, out.dump(2) + "\n");
  }
  return 0;
}

void RegisterPerfEpisodeCommand(CLI::App* app, Commands* commands) {
  auto pe = std::make_shared<PerfEpisodeArgs>();
  auto* perf_episode = app->add_subcommand(
      "episode",
      "Whole reference-policy episodes against their bare physics (the same states through raw "
      "mj_step), with where the wall time goes");
  perf_episode->add_option("--task", pe->task, "One task (default: every task)");
  perf_episode->add_option("--policy", pe->policy, "One reference policy of --task (default: all)");
  perf_episode->add_option("--seed", pe->seed, "Episode seed")->default_val(3);
  perf_episode->add_option("--json", pe->json, "Write the results as JSON");
  perf_episode->add_option("--gl", pe->gl, "osmesa or egl")->default_val("osmesa");
  perf_episode->add_flag("--render-every-frame", pe->every_frame,
                         "Render every camera frame at its tick, read or not (the old way)");
  perf_episode->add_flag("--read-images", pe->read_images,
                         "The policy also reads fisheye and depth every control period, as a "
                         "learned policy with both images does");
  perf_episode->add_flag("--plain-rendering", pe->plain_rendering,
                         "Draw every geom in every camera view, lit: the same pixels without the "
                         "lean render path, to compare");
  perf_episode->add_flag("--warm", pe->warm,
                         "Time the episode as a benchmark worker runs it: after the recording run, "
                         "sharing its renderer (default: first in the process, as a lone run)");
  commands->emplace_back(perf_episode, [pe] { return CmdPerfEpisode(*pe); });
}

}  // namespace omniumi::app
