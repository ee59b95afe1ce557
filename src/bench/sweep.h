#pragma once
// What a sweep run writes beside summary.json: sweep.md (one success-versus-value table per task
// and swept key, a column per policy, rates with their Wilson 95 % interval) and sweep.json (the
// same points with counts and intervals, which scripts/plot_sweep.py draws into sweep.png). The
// sweeps are found from the rows themselves (FindSweeps), so a hand-written suite of rows that
// differ in one numeric parameter gets them as well as `bench --sweep`.

#include <string>

#include <nlohmann/json.hpp>

namespace omniumi::bench {

// "" when the summary holds no sweep.
std::string SweepMarkdown(const nlohmann::json& summary);
// {"format": "omniumi.bench.sweep/1", "sweeps": [...]}; "sweeps" empty when there is none.
nlohmann::json SweepJson(const nlohmann::json& summary);

}  // namespace omniumi::bench
