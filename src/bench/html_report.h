#pragma once
// report.html of a benchmark run: one self-contained page (no network, no scripts from
// elsewhere; plots as inline SVG, videos as files beside it under videos/) with the paper-layout
// tables and their Wilson intervals, the gate's verdict with counts and p, a strip of episodes
// per row (seed, outcome, reason, video), the failure videos, the distribution of each of the
// task's metrics per policy, success-versus-value curves where rows of one policy differ in one
// numeric parameter (a sweep), and the suite, gains and build that produced it.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench/report.h"

namespace omniumi::bench {

struct HtmlReportInput {
  nlohmann::json suite;                  // run.json's "suite" (Suite::ToJson)
  nlohmann::json summary;                // Summarize of the records
  std::vector<nlohmann::json> episodes;  // the records (episodes.jsonl)
  const GateResult* gate = nullptr;      // null: not gated
  std::string baseline;                  // the gate's baseline file
  nlohmann::json timing;                 // timing.json (null when absent)
  std::string note;                      // e.g. "merged from 2 shard directories"
};

// Deterministic in its input (no clock, no random ids).
std::string HtmlReport(const HtmlReportInput& in);

// A numeric sweep: the rows of one task and policy whose parameter lists differ in one key
// only, with a number for it in each. Found from the rows themselves.
struct Sweep {
  std::string task, policy, key;
  struct Point {
    double value = 0.0;
    std::string row;  // row key
    int successes = 0, episodes = 0;
  };
  std::vector<Point> points;  // by value
};
std::vector<Sweep> FindSweeps(const nlohmann::json& summary);

}  // namespace omniumi::bench
