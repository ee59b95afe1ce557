#pragma once
// What a sweep run writes beside summary.json: sweep.md (one success-versus-value table per task
// and swept key, a column per policy, rates with their Wilson 95 % interval) and sweep.json (the
// same points with counts and intervals, which scripts/plot_sweep.py draws into sweep.png). The
// sweeps are found from the rows themselves (FindSweeps), so a hand-written suite of rows that
// differ in one numeric parameter gets them as well as `bench --sweep`.

#include <string>

#include <nlohmann/json.hpp>

namespace omniumi::bench {

struct Sweep;

// Where a sweep reaches its best success rate: the longest run of neighbouring values (in value
// order) all at that rate (the first such run on a tie), and its midpoint. This is how a
// modality-free policy's constant is chosen on training seeds (README "Each modality-free
// policy's one constant"); sweep.md and sweep.json carry it for every sweep.
struct BestRun {
  double lo = 0.0, hi = 0.0, midpoint = 0.0;
  double rate = 0.0;  // the best success rate
  int values = 0;     // how many swept values the run holds
};
BestRun BestRunOf(const Sweep& sweep);

// "" when the summary holds no sweep.
std::string SweepMarkdown(const nlohmann::json& summary);
// {"format": "omniumi.bench.sweep/1", "sweeps": [...]}; "sweeps" empty when there is none.
nlohmann::json SweepJson(const nlohmann::json& summary);

}  // namespace omniumi::bench
