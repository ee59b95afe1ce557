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
  double max_success = 1.0;  // ... and above this one (a baseline that must not get better)
  // Set by ApplySweeps on the rows it makes: the keys it set and the label the row had before
  // (so that a report tells a sweep's points apart without reading them back from the label).
  std::vector<std::string> swept;
  std::string swept_label;
  // "task/policy" or "task/policy[label]": the row's name in every output file.
  [[nodiscard]] std::string key() const;
  // {"keys": swept, "label": swept_label}: run.json's and summary.json's "sweep" of the row.
  [[nodiscard]] nlohmann::json SweepJson() const;
};

// A gap the suite asserts: row `better` succeeds more often than row `than` by at least `by`,
// at 95 % confidence (the lower end of Newcombe's hybrid Wilson score interval of the
// difference of the two success rates). A run fails when the gap is not shown.
struct SuiteGap {
  std::string better, than;  // row keys
  double by = 0.0;
};

struct Suite {
  std::string name, description, source;  // source: the file it came from
  std::uint64_t seed = 0;
  std::vector<SuiteRow> rows;
  std::vector<SuiteGap> gaps;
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
// A row's `sweep: {KEY: [v1, v2, ...], ...}` expands it as ApplySweeps does.
// core::UserError "<file>: rows[i]: <problem>".
Suite LoadSuite(const std::string& name_or_file);

// Parameter keys of a row: the task's, the policy's, and the controller gains as
// `gains.SECTION.FIELD` (sim/gains.h: gains.virtual_target.k_max, gains.bilateral.kp, ...), which
// override the suite's gains file for that row only.
bool IsGainsKey(const std::string& key);
std::vector<std::string> GainsKeys();
// The gains file text an episode of `row` runs with: the suite's, with the row's gains.* params
// set in it ("" = defaults). core::UserError naming the key for a bad value.
std::string RowGains(const Suite& suite, const SuiteRow& row);
// Whether the row's task, policy or gains have `key`.
bool RowHasKey(const SuiteRow& row, const std::string& key);

// One axis of a sweep: `KEY=v1,v2,...` (--sweep).
struct SweepAxis {
  std::string key;
  std::vector<std::string> values;
};
// core::UserError "--sweep TEXT: ..." for a missing key, no values, an empty or repeated value.
SweepAxis ParseSweep(const std::string& text);
// Every row that has at least one of the axes' keys becomes one row per point of the grid of
// the axes it has (values in the order given, the first axis slowest), each with those
// `key=value` params appended and "key=value ..." added to its label; a row with none of the
// keys stays, once, as it was (a reference line). Values are range-checked on every row. A gap
// is repeated for every pair of its rows whose swept values agree. core::UserError naming the key
// when it belongs to no row, prefixed with `where`.
void ApplySweeps(Suite* suite, const std::vector<SweepAxis>& axes,
                 const std::string& where = "--sweep");
// Names of the suites under the data dir.
std::vector<std::string> ListSuites();

// The seeds a suite under the data dir evaluates: its seed and its largest row's episode count
// (the file parsed and checked as LoadSuite does but for the row checks, which would load each
// checkpoint row's policy; core::UserError for an unreadable or malformed file).
struct SeedRange {
  std::uint64_t first = 0, count = 0;
};
SeedRange SuiteSeeds(const std::string& name);

struct SuiteOverrides {
  int episodes = 0;  // > 0: every row runs this many
  bool has_seed = false;
  std::uint64_t seed = 0;
  std::vector<std::string> params;  // appended to every row whose task or policy has the key
  std::string only;                 // keep rows whose key contains this text ("" = all)
  std::string gains_file;           // controller gains for every episode (sim/gains.h)
  std::vector<std::string> sweeps;  // --sweep KEY=v1,v2,... (applied last)
};
// core::UserError when a --param key belongs to no row or --only matches no row. Gaps whose rows
// --only leaves out are dropped (named in *notes).
void ApplyOverrides(Suite* suite, const SuiteOverrides& o,
                    std::vector<std::string>* notes = nullptr);

struct EpisodeJob {
  int row = 0, index = 0;
  std::uint64_t seed = 0;
  int ordinal = 0;  // position in the whole suite, row-major
};
std::vector<EpisodeJob> AllJobs(const Suite& suite);

}  // namespace omniumi::bench
