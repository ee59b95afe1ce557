#include "apps/task_cmds.h"

#include <cstdio>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "apps/files.h"
#include "core/status.h"
#include "policy/remote_policy.h"
#include "sim/gains.h"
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
  auto task = tasks::MakeTask(a.task);
  auto policy = policy::MakePolicy(a.policy, a.task);
  for (const auto& kv : a.params) tasks::ApplyParam(*task, *policy, kv);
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

}  // namespace omniumi::app
