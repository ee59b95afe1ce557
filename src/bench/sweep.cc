#include "bench/sweep.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>
#include <vector>

#include "bench/html_report.h"
#include "bench/report.h"
#include "bench/stats.h"

namespace omniumi::bench {

namespace {

std::string Number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

}  // namespace

BestRun BestRunOf(const Sweep& sweep) {
  BestRun best;
  const auto rate = [](const Sweep::Point& p) {
    return p.episodes > 0 ? static_cast<double>(p.successes) / p.episodes : 0.0;
  };
  for (const auto& p : sweep.points) best.rate = std::max(best.rate, rate(p));
  for (std::size_t i = 0; i < sweep.points.size();) {
    if (rate(sweep.points[i]) != best.rate) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j + 1 < sweep.points.size() && rate(sweep.points[j + 1]) == best.rate) ++j;
    if (static_cast<int>(j - i + 1) > best.values) {
      best.values = static_cast<int>(j - i + 1);
      best.lo = sweep.points[i].value;
      best.hi = sweep.points[j].value;
      best.midpoint = 0.5 * (best.lo + best.hi);
    }
    i = j + 1;
  }
  return best;
}

std::string SweepMarkdown(const nlohmann::json& summary) {
  const auto sweeps = FindSweeps(summary);
  // One table per task and key, in the order first found; a column per sweep (policy and the
  // other parameters it holds fixed).
  std::vector<std::pair<std::string, std::string>> order;
  std::map<std::pair<std::string, std::string>, std::vector<const Sweep*>> tables;
  for (const auto& sw : sweeps) {
    const auto k = std::make_pair(sw.task, sw.key);
    if (!tables.count(k)) order.push_back(k);
    tables[k].push_back(&sw);
  }
  std::ostringstream os;
  for (const auto& k : order) {
    const auto& cols = tables[k];
    std::set<double> values;
    for (const auto* sw : cols)
      for (const auto& p : sw->points) values.insert(p.value);
    os << "### " << k.first << ": success versus " << k.second << "\n\n| " << k.second << " |";
    for (const auto* sw : cols) os << ' ' << sw->policy << " |";
    os << "\n| --- |";
    for (std::size_t i = 0; i < cols.size(); ++i) os << " --- |";
    os << '\n';
    for (const double v : values) {
      os << "| " << Number(v) << " |";
      for (const auto* sw : cols) {
        std::string cell = "-";
        for (const auto& p : sw->points)
          if (p.value == v) cell = RateText(p.successes, p.episodes);
        os << ' ' << cell << " |";
      }
      os << '\n';
    }
    os << '\n';
    for (const auto* sw : cols) {
      const BestRun b = BestRunOf(*sw);
      if (b.values == 0) continue;
      os << "Best for " << sw->policy << ": " << Number(100.0 * b.rate) << " % from "
         << Number(b.lo) << " to " << Number(b.hi) << " (" << b.values
         << (b.values == 1 ? " value" : " values") << "); midpoint " << Number(b.midpoint) << ".\n";
    }
    os << '\n';
  }
  return os.str();
}

nlohmann::json SweepJson(const nlohmann::json& summary) {
  nlohmann::json out = {{"format", "omniumi.bench.sweep/1"},
                        {"suite", summary.at("suite")},
                        {"seed", summary.at("seed")},
                        {"sweeps", nlohmann::json::array()}};
  for (const auto& sw : FindSweeps(summary)) {
    nlohmann::json pts = nlohmann::json::array();
    for (const auto& p : sw.points) {
      const auto ci = Wilson(p.successes, p.episodes);
      pts.push_back(
          {{"value", p.value},
           {"row", p.row},
           {"successes", p.successes},
           {"episodes", p.episodes},
           {"success_rate", p.episodes > 0 ? static_cast<double>(p.successes) / p.episodes : 0.0},
           {"ci95", {ci.first, ci.second}}});
    }
    const BestRun b = BestRunOf(sw);
    out["sweeps"].push_back({{"task", sw.task},
                             {"policy", sw.policy},
                             {"key", sw.key},
                             {"points", pts},
                             {"best",
                              {{"lo", b.lo},
                               {"hi", b.hi},
                               {"midpoint", b.midpoint},
                               {"success_rate", b.rate},
                               {"values", b.values}}}});
  }
  return out;
}

}  // namespace omniumi::bench
