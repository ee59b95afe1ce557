#include "bench/suite.h"

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <type_traits>

#include <yaml-cpp/yaml.h>

#include "core/status.h"
#include "policy/remote_policy.h"
#include "sim/gains.h"
#include "sim/scene.h"
#include "sim/yaml_node.h"
#include "tasks/ref_policies.h"
#include "tasks/registry.h"

namespace omniumi::bench {

namespace fs = std::filesystem;
using core::UserError;

std::string SuiteRow::key() const {
  return task + "/" + policy + (label.empty() ? "" : "[" + label + "]");
}

nlohmann::json Suite::ToJson() const {
  nlohmann::json rows_j = nlohmann::json::array();
  for (const auto& r : rows) {
    rows_j.push_back({{"task", r.task},
                      {"policy", r.policy},
                      {"label", r.label},
                      {"params", r.params},
                      {"episodes", r.episodes},
                      {"min_success", r.min_success}});
  }
  nlohmann::json j = {{"name", name}, {"seed", seed}, {"rows", rows_j}};
  if (!gains.empty()) j["gains"] = gains;
  return j;
}

Suite Suite::FromJson(const nlohmann::json& j) {
  Suite s;
  s.name = j.at("name").get<std::string>();
  s.seed = j.at("seed").get<std::uint64_t>();
  for (const auto& r : j.at("rows")) {
    SuiteRow row;
    row.task = r.at("task").get<std::string>();
    row.policy = r.at("policy").get<std::string>();
    row.label = r.at("label").get<std::string>();
    row.params = r.at("params").get<std::vector<std::string>>();
    row.episodes = r.at("episodes").get<int>();
    row.min_success = r.at("min_success").get<double>();
    s.rows.push_back(row);
  }
  if (j.contains("gains")) s.gains = j.at("gains").get<std::string>();
  return s;
}

int Suite::total_episodes() const {
  int n = 0;
  for (const auto& r : rows) n += r.episodes;
  return n;
}

namespace {

// The most episodes a row, and a suite in all, may ask for: far above any study, and small
// enough that the job list and every count stay well inside an int.
constexpr int kMaxEpisodes = 10'000'000;

fs::path SuiteDir() { return fs::path(sim::DataDir()) / "benchmarks" / "suites"; }

// Checks that the row's names and parameters make an episode (the same calls a run makes).
void CheckRow(const SuiteRow& row) {
  auto task = tasks::MakeTask(row.task);
  auto policy = policy::MakePolicy(row.policy, row.task);
  for (const auto& kv : row.params) tasks::ApplyParam(*task, *policy, kv);
}

template <typename T>
T Scalar(const YAML::Node& n, const std::string& what) {
  try {
    if constexpr (std::is_same_v<T, std::string>) {
      if (n.IsScalar()) return sim::Utf8Scalar(n, what);
    }
    return n.as<T>();
  } catch (const YAML::Exception&) {
    throw UserError(what + ": '" + core::PrintableText(YAML::Dump(n)) + "' is not a valid value");
  }
}

}  // namespace

std::vector<std::string> ListSuites() {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(SuiteDir(), ec)) {
    if (e.path().extension() == ".yaml") names.push_back(e.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

Suite LoadSuite(const std::string& name_or_file) {
  fs::path path = name_or_file;
  const bool is_file = name_or_file.find('/') != std::string::npos || path.extension() == ".yaml" ||
                       path.extension() == ".yml";
  if (!is_file) path = SuiteDir() / (name_or_file + ".yaml");
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    if (is_file) throw UserError("--suite " + name_or_file + ": file not found");
    std::string known;
    for (const auto& n : ListSuites()) known += (known.empty() ? "" : ", ") + n;
    throw UserError("--suite " + name_or_file + ": no such suite (known: " + known + ")");
  }
  const std::string where = path.string();
  const YAML::Node root = sim::ParseYamlFile(where);
  if (!root.IsMap()) throw UserError(where + ": expected a mapping with name, seed and rows");
  static const std::set<std::string> kTop = {"name", "description", "seed", "episodes", "rows"};
  for (const auto& kv : root) {
    const auto k = sim::KeyText(kv.first, where);
    if (!kTop.count(k))
      throw UserError(where + ": unknown key '" + k + "' (known: name, description, seed, " +
                      "episodes, rows)");
  }
  Suite s;
  s.source = where;
  // A name from the file's own name: escaped where it is not UTF-8 (run.json carries it).
  s.name = root["name"] ? Scalar<std::string>(root["name"], where + ": name")
                        : core::PrintableText(path.stem().string());
  if (root["description"])
    s.description = Scalar<std::string>(root["description"], where + ": description");
  if (root["seed"]) s.seed = Scalar<std::uint64_t>(root["seed"], where + ": seed");
  const int default_episodes =
      root["episodes"] ? Scalar<int>(root["episodes"], where + ": episodes") : 0;
  const YAML::Node rows = root["rows"];
  if (!rows || !rows.IsSequence() || rows.size() == 0)
    throw UserError(where + ": rows: expected a non-empty list of {task, policy or policies}");
  static const std::set<std::string> kRow = {"task",   "policy",   "policies",   "label",
                                             "params", "episodes", "min_success"};
  std::set<std::string> keys;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::string at = where + ": rows[" + std::to_string(i) + "]";
    const YAML::Node r = rows[i];
    if (!r.IsMap()) throw UserError(at + ": expected a mapping");
    for (const auto& kv : r) {
      const auto k = sim::KeyText(kv.first, at);
      if (!kRow.count(k))
        throw UserError(at + ": unknown key '" + k +
                        "' (known: task, policy, policies, label, params, episodes, " +
                        "min_success)");
    }
    if (!r["task"]) throw UserError(at + ": task is missing");
    std::vector<std::string> policies;
    if (r["policy"]) policies.push_back(Scalar<std::string>(r["policy"], at + ": policy"));
    if (r["policies"]) {
      if (!r["policies"].IsSequence()) throw UserError(at + ": policies: expected a list");
      for (const auto& p : r["policies"]) policies.push_back(Scalar<std::string>(p, at));
    }
    if (policies.empty()) throw UserError(at + ": give policy or policies");
    SuiteRow base;
    base.task = Scalar<std::string>(r["task"], at + ": task");
    if (r["label"]) base.label = Scalar<std::string>(r["label"], at + ": label");
    if (r["params"]) {
      if (!r["params"].IsMap()) throw UserError(at + ": params: expected a mapping key: value");
      for (const auto& kv : r["params"])
        base.params.push_back(sim::KeyText(kv.first, at + ": params") + "=" +
                              Scalar<std::string>(kv.second, at + ": params"));
    }
    base.episodes =
        r["episodes"] ? Scalar<int>(r["episodes"], at + ": episodes") : default_episodes;
    if (base.episodes <= 0 || base.episodes > kMaxEpisodes)
      throw UserError(at + ": episodes must be in [1, " + std::to_string(kMaxEpisodes) +
                      "] (per row or at the top level)");
    if (r["min_success"]) {
      base.min_success = Scalar<double>(r["min_success"], at + ": min_success");
      if (!(base.min_success >= 0.0 && base.min_success <= 1.0))
        throw UserError(at + ": min_success must be in [0, 1]");
    }
    for (const auto& p : policies) {
      if (s.total_episodes() > kMaxEpisodes - base.episodes)
        throw UserError(at + ": the suite has more than " + std::to_string(kMaxEpisodes) +
                        " episodes in all");
      SuiteRow row = base;
      row.policy = p;
      try {
        CheckRow(row);
      } catch (const UserError& e) {
        throw UserError(at + ": " + e.what());
      }
      if (!keys.insert(row.key()).second)
        throw UserError(at + ": row " + row.key() + " appears twice (give one a label)");
      s.rows.push_back(row);
    }
  }
  return s;
}

void ApplyOverrides(Suite* suite, const SuiteOverrides& o) {
  if (!o.only.empty()) {
    std::vector<SuiteRow> kept;
    for (const auto& r : suite->rows)
      if (r.key().find(o.only) != std::string::npos) kept.push_back(r);
    if (kept.empty()) throw UserError("--only " + o.only + ": matches no row of " + suite->name);
    suite->rows = kept;
  }
  if (o.episodes > 0) {
    if (static_cast<std::int64_t>(o.episodes) * static_cast<std::int64_t>(suite->rows.size()) >
        kMaxEpisodes)
      throw UserError("--episodes " + std::to_string(o.episodes) + ": " +
                      std::to_string(suite->rows.size()) + " rows would make more than " +
                      std::to_string(kMaxEpisodes) + " episodes");
    for (auto& r : suite->rows) r.episodes = o.episodes;
  }
  if (o.has_seed) suite->seed = o.seed;
  if (!o.gains_file.empty()) {
    (void)sim::LoadGains(o.gains_file);  // checked here, once
    std::ifstream in(o.gains_file);
    std::ostringstream text;
    text << in.rdbuf();
    suite->gains = text.str();
  }
  for (const auto& kv : o.params) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0)
      throw UserError("--param " + kv + ": expected key=value");
    const std::string key = kv.substr(0, eq);
    bool used = false;
    for (auto& r : suite->rows) {
      auto task = tasks::MakeTask(r.task);
      auto policy = policy::MakePolicy(r.policy, r.task);
      if (!task->params().Has(key) && !policy->params().Has(key)) continue;
      for (const auto& p : r.params) tasks::ApplyParam(*task, *policy, p);
      tasks::ApplyParam(*task, *policy, kv);  // range check
      r.params.push_back(kv);
      used = true;
    }
    if (!used) throw UserError("--param " + key + ": no task or policy of the suite has this key");
  }
}

std::vector<EpisodeJob> AllJobs(const Suite& suite) {
  std::vector<EpisodeJob> jobs;
  int ordinal = 0;
  for (int r = 0; r < static_cast<int>(suite.rows.size()); ++r) {
    for (int k = 0; k < suite.rows[static_cast<std::size_t>(r)].episodes; ++k) {
      jobs.push_back({r, k, suite.seed + static_cast<std::uint64_t>(k), ordinal++});
    }
  }
  return jobs;
}

}  // namespace omniumi::bench
