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
  std::vector<std::string> notes;  // rows without a baseline and the like
  [[nodiscard]] bool passed() const { return regressions.empty(); }
};
// core::UserError for a baseline file that is not one (names the field).
GateResult CheckBaseline(const nlohmann::json& summary, const nlohmann::json& baseline,
                         const std::string& baseline_name, double alpha);
nlohmann::json MakeBaseline(const nlohmann::json& summary, double alpha);

// One testcase per row; failing below the row's min_success or when the gate flags it.
std::string JUnitXml(const nlohmann::json& summary, const GateResult* gate, double wall_seconds);

}  // namespace omniumi::bench
