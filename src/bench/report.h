#pragma once
// What a benchmark run writes from its episode records: summary.json (one row per
// task x policy: success rate, Wilson 95 % interval, outcome counts, metric means), the tables in
// the paper's layout (Markdown), JUnit XML, and the regression gate against a baseline.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench/suite.h"

namespace omniumi::bench {

// Deterministic in the records (sorted by row and index first; duplicates must be gone).
nlohmann::json Summarize(const Suite& suite, std::vector<nlohmann::json> episodes);

// The paper-layout table of one task: policy, success, each outcome's rate, the task's metric
// columns, as text cells (rates "83 % [44, 97] (5/6)" with their Wilson 95 % interval).
struct TaskTable {
  std::string task;
  std::vector<std::string> headers;
  struct Row {
    std::string key, name;  // row key; policy [label]
    int successes = 0, episodes = 0;
    std::vector<std::string> cells;  // one per header
  };
  std::vector<Row> rows;
};
std::vector<TaskTable> PaperTables(const nlohmann::json& summary);
// "83 % [44, 97] (5/6)"; "-" for n = 0.
std::string RateText(int k, int n);

// What fails a run besides the gate: rows below min_success or above max_success, and the
// suite's gaps that the run does not show; one line each.
std::vector<std::string> BoundFailures(const nlohmann::json& summary);
// "gap A (k/n) over B (k/n): +40 points, 95 % [+5, +70], needs the lower end above +10".
std::string GapText(const nlohmann::json& gap);

// One table per task: policy, success, each outcome's rate, the task's metric columns.
std::string MarkdownTables(const nlohmann::json& summary);

// The gate: a row regresses when a one-sided Fisher exact test says its success rate is below
// the baseline's at level alpha (p < alpha).
struct Regression {
  std::string key;
  int k = 0, n = 0, k0 = 0, n0 = 0;
  double p = 1.0;
};
struct GateResult {
  double alpha = 0.05;
  std::vector<Regression> regressions;
  std::vector<Regression> compared;  // every row with a baseline row, flagged or not
  std::vector<std::string> notes;    // rows without a baseline and the like
  [[nodiscard]] bool passed() const { return regressions.empty(); }
};
// core::UserError for a baseline file that is not one (names the field).
GateResult CheckBaseline(const nlohmann::json& summary, const nlohmann::json& baseline,
                         const std::string& baseline_name, double alpha);
nlohmann::json MakeBaseline(const nlohmann::json& summary, double alpha);
// gate.json of a run: the baseline's name, alpha, the verdict and every compared row; and back.
nlohmann::json GateToJson(const GateResult& gate, const std::string& baseline_name);
GateResult GateFromJson(const nlohmann::json& j, std::string* baseline_name);

// Text for XML and HTML content and double-quoted attributes: & < > " escaped.
std::string MarkupEscape(const std::string& s);

// One testcase per row; failing below the row's min_success or when the gate flags it.
std::string JUnitXml(const nlohmann::json& summary, const GateResult* gate, double wall_seconds);

}  // namespace omniumi::bench
