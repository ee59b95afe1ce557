#pragma once
// Benchmark suites: tasks x policies x parameter overrides x episodes, from
// benchmarks/suites/NAME.yaml or a file (README "Benchmark runner" has the format).
//
// Episode k of a row runs with seed `suite seed + k`: every row sees the same randomisations
// (common random numbers across policies), and an episode's result depends on nothing but the
// suite, the row and k, whatever the thread, rank, shard or completion order.

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace omniumi::bench {

struct SuiteRow {
  std::string task, policy;
  std::string label;                // names a row with overrides ("" = none)
  std::vector<std::string> params;  // key=value, task's keys first, else the policy's
  int episodes = 0;
  double min_success = 0.0;  // JUnit fails the row below this success rate
  // "task/policy" or "task/policy[label]": the row's name in every output file.
  [[nodiscard]] std::string key() const;
};

struct Suite {
  std::string name, description, source;  // source: the file it came from
  std::uint64_t seed = 0;
  std::vector<SuiteRow> rows;
  std::string gains;  // gains file text every episode runs with (--gains; "" = defaults)
  // What decides the episodes' results (name, seed, rows): run.json keeps it, --resume and
  // merge compare it.
  [[nodiscard]] nlohmann::json ToJson() const;
  // The inverse of ToJson (run.json of a finished run; no checks beyond the JSON's types).
  static Suite FromJson(const nlohmann::json& j);
  [[nodiscard]] int total_episodes() const;
};

// NAME (benchmarks/suites/NAME.yaml under the data dir) or a path to a .yaml file. Checks every
// row: task and policy names, the policy belongs to the task, parameter keys and ranges.
// core::UserError "<file>: rows[i]: <problem>".
Suite LoadSuite(const std::string& name_or_file);
// Names of the suites under the data dir.
std::vector<std::string> ListSuites();

struct SuiteOverrides {
  int episodes = 0;  // > 0: every row runs this many
  bool has_seed = false;
  std::uint64_t seed = 0;
  std::vector<std::string> params;  // appended to every row whose task or policy has the key
  std::string only;                 // keep rows whose key contains this text ("" = all)
  std::string gains_file;           // controller gains for every episode (sim/gains.h)
};
// core::UserError when a --param key belongs to no row or --only matches no row.
void ApplyOverrides(Suite* suite, const SuiteOverrides& o);

struct EpisodeJob {
  int row = 0, index = 0;
  std::uint64_t seed = 0;
  int ordinal = 0;  // position in the whole suite, row-major
};
std::vector<EpisodeJob> AllJobs(const Suite& suite);

}  // namespace omniumi::bench
