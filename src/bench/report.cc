#include "bench/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include "bench/stats.h"
#include "core/status.h"
#include "tasks/registry.h"

namespace omniumi::bench {

using core::UserError;

nlohmann::json Summarize(const Suite& suite, std::vector<nlohmann::json> episodes) {
  std::map<std::string, std::vector<const nlohmann::json*>> by_row;
  std::sort(episodes.begin(), episodes.end(), [](const nlohmann::json& a, const nlohmann::json& b) {
    return a.at("ordinal").get<int>() < b.at("ordinal").get<int>();
  });
  for (const auto& e : episodes) by_row[e.at("row").get<std::string>()].push_back(&e);
  nlohmann::json rows = nlohmann::json::array();
  int done = 0;
  for (const auto& row : suite.rows) {
    const auto& eps = by_row[row.key()];
    int k = 0;
    double sim = 0.0;
    std::map<std::string, int> outcomes;
    std::map<std::string, std::pair<double, int>> sums;
    for (const auto* e : eps) {
      if (e->at("success").get<bool>()) ++k;
      ++outcomes[e->at("outcome").get<std::string>()];
      sim += e->at("sim_seconds").get<double>();
      for (const auto& [name, v] : e->at("metrics").items()) {
        if (!v.is_number()) continue;
        auto& s = sums[name];
        s.first += v.get<double>();
        ++s.second;
      }
    }
    const int n = static_cast<int>(eps.size());
    done += n;
    nlohmann::json metrics = nlohmann::json::object(), counts = nlohmann::json::object();
    for (const auto& [name, s] : sums) {
      metrics[name] = s.first / s.second;
      counts[name] = s.second;
    }
    const auto ci = Wilson(k, n);
    rows.push_back({{"key", row.key()},
                    {"task", row.task},
                    {"policy", row.policy},
                    {"label", row.label},
                    {"params", row.params},
                    {"episodes", n},
                    {"planned", row.episodes},
                    {"successes", k},
                    {"success_rate", n > 0 ? static_cast<double>(k) / n : 0.0},
                    {"ci95", {ci.first, ci.second}},
                    {"min_success", row.min_success},
                    {"outcomes", outcomes},
                    {"metrics", metrics},
                    {"metric_episodes", counts},
                    {"sim_seconds", sim}});
    // Only where set: summaries of suites without it stay byte for byte as they were.
    if (row.max_success < 1.0) rows.back()["max_success"] = row.max_success;
    if (!row.swept.empty()) rows.back()["sweep"] = row.SweepJson();
  }
  nlohmann::json out = {{"format", "omniumi.bench.summary/1"},
                        {"suite", suite.name},
                        {"seed", suite.seed},
                        {"episodes", done},
                        {"planned", suite.total_episodes()},
                        {"complete", done == suite.total_episodes()},
                        {"rows", rows}};
  if (!suite.gaps.empty()) {
    nlohmann::json gaps = nlohmann::json::array();
    for (const auto& g : suite.gaps) {
      const auto count = [&](const std::string& key) {
        int k = 0;
        for (const auto* e : by_row[key])
          if (e->at("success").get<bool>()) ++k;
        return std::make_pair(k, static_cast<int>(by_row[key].size()));
      };
      const auto [k1, n1] = count(g.better);
      const auto [k0, n0] = count(g.than);
      const auto ci = NewcombeDifference(k1, n1, k0, n0);
      gaps.push_back(
          {{"better", g.better},
           {"than", g.than},
           {"by", g.by},
           {"better_successes", k1},
           {"better_episodes", n1},
           {"than_successes", k0},
           {"than_episodes", n0},
           {"difference",
            n1 > 0 && n0 > 0 ? static_cast<double>(k1) / n1 - static_cast<double>(k0) / n0 : 0.0},
           {"ci95", {ci.first, ci.second}},
           {"shown", n1 > 0 && n0 > 0 && ci.first > g.by}});
    }
    out["gaps"] = gaps;
  }
  return out;
}

std::vector<std::string> BoundFailures(const nlohmann::json& summary) {
  std::vector<std::string> out;
  char buf[512];
  for (const auto& r : summary.at("rows")) {
    const double rate = r.at("success_rate").get<double>();
    const int k = r.at("successes").get<int>(), n = r.at("episodes").get<int>();
    const std::string key = r.at("key").get<std::string>();
    if (rate < r.at("min_success").get<double>()) {
      std::snprintf(buf, sizeof buf, "%s: success %d/%d (%.0f %%) below its min_success %.0f %%",
                    key.c_str(), k, n, 100.0 * rate, 100.0 * r.at("min_success").get<double>());
      out.emplace_back(buf);
    }
    if (r.contains("max_success") && rate > r.at("max_success").get<double>()) {
      std::snprintf(buf, sizeof buf, "%s: success %d/%d (%.0f %%) above its max_success %.0f %%",
                    key.c_str(), k, n, 100.0 * rate, 100.0 * r.at("max_success").get<double>());
      out.emplace_back(buf);
    }
  }
  if (summary.contains("gaps"))
    for (const auto& g : summary.at("gaps")) {
      if (g.at("shown").get<bool>()) continue;
      out.push_back(GapText(g) + ": not shown");
    }
  return out;
}

std::string GapText(const nlohmann::json& g) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "gap %s (%d/%d) over %s (%d/%d): %+.0f points, 95 %% [%+.0f, %+.0f], needs the "
                "lower end above %+.0f",
                g.at("better").get<std::string>().c_str(), g.at("better_successes").get<int>(),
                g.at("better_episodes").get<int>(), g.at("than").get<std::string>().c_str(),
                g.at("than_successes").get<int>(), g.at("than_episodes").get<int>(),
                100.0 * g.at("difference").get<double>(), 100.0 * g.at("ci95")[0].get<double>(),
                100.0 * g.at("ci95")[1].get<double>(), 100.0 * g.at("by").get<double>());
  return buf;
}

std::string RateText(int k, int n) {
  if (n == 0) return "-";
  const auto ci = Wilson(k, n);
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.0f %% [%.0f, %.0f] (%d/%d)", 100.0 * k / n, 100.0 * ci.first,
                100.0 * ci.second, k, n);
  return buf;
}

namespace {
std::string Rate(int k, int n) { return RateText(k, n); }
}  // namespace

std::vector<TaskTable> PaperTables(const nlohmann::json& summary) {
  std::vector<TaskTable> out;
  std::vector<std::string> order;
  std::map<std::string, std::vector<const nlohmann::json*>> by_task;
  for (const auto& r : summary.at("rows")) {
    const auto t = r.at("task").get<std::string>();
    if (!by_task.count(t)) order.push_back(t);
    by_task[t].push_back(&r);
  }
  for (const auto& t : order) {
    const auto& rows = by_task[t];
    std::set<std::string> outcome_names;
    for (const auto* r : rows)
      for (const auto& [o, _] : r->at("outcomes").items()) outcome_names.insert(o);
    const auto columns = tasks::MakeTask(t)->table_columns();
    TaskTable table;
    table.task = t;
    table.headers = {"policy", "success"};
    for (const auto& o : outcome_names) table.headers.push_back(o);
    for (const auto& c : columns) table.headers.push_back(c.header);
    for (const auto* r : rows) {
      TaskTable::Row row;
      row.key = r->at("key").get<std::string>();
      const int n = r->at("episodes").get<int>();
      row.name = r->at("policy").get<std::string>();
      if (!r->at("label").get<std::string>().empty())
        row.name += " [" + r->at("label").get<std::string>() + "]";
      row.successes = r->at("successes").get<int>();
      row.episodes = n;
      row.cells = {row.name, Rate(row.successes, n)};
      for (const auto& o : outcome_names)
        row.cells.push_back(Rate(r->at("outcomes").value(o, 0), n));
      for (const auto& c : columns) {
        const auto& m = r->at("metrics");
        if (!m.contains(c.metric)) {
          row.cells.emplace_back("-");
          continue;
        }
        const double mean = m.at(c.metric).get<double>();
        if (c.rate) {
          const int cnt = r->at("metric_episodes").at(c.metric).get<int>();
          row.cells.push_back(Rate(static_cast<int>(std::lround(mean * cnt)), cnt));
        } else {
          char buf[64];
          std::snprintf(buf, sizeof buf, "%.*f", c.precision, mean * c.scale);
          row.cells.emplace_back(buf);
        }
      }
      table.rows.push_back(std::move(row));
    }
    out.push_back(std::move(table));
  }
  return out;
}

std::string MarkdownTables(const nlohmann::json& summary) {
  std::ostringstream os;
  for (const auto& t : PaperTables(summary)) {
    os << "### " << t.task << "\n\n|";
    for (const auto& h : t.headers) os << ' ' << h << " |";
    os << "\n|";
    for (std::size_t i = 0; i < t.headers.size(); ++i) os << " --- |";
    os << '\n';
    for (const auto& r : t.rows) {
      os << '|';
      for (const auto& c : r.cells) os << ' ' << c << " |";
      os << '\n';
    }
    os << '\n';
  }
  return os.str();
}

GateResult CheckBaseline(const nlohmann::json& summary, const nlohmann::json& baseline,
                         const std::string& baseline_name, double alpha) {
  GateResult g;
  g.alpha = alpha;
  if (!baseline.is_object() || !baseline.contains("rows") || !baseline.at("rows").is_array())
    throw UserError(baseline_name + ": not a baseline (expected an object with a rows list; " +
                    "write one with --update-baseline)");
  std::map<std::string, std::pair<int, int>> base;
  for (std::size_t i = 0; i < baseline.at("rows").size(); ++i) {
    const auto& r = baseline.at("rows")[i];
    const std::string at = baseline_name + ": rows[" + std::to_string(i) + "]";
    if (!r.is_object() || !r.contains("key") || !r.at("key").is_string() ||
        !r.contains("successes") || !r.at("successes").is_number_integer() ||
        !r.contains("episodes") || !r.at("episodes").is_number_integer())
      throw UserError(at + ": expected key (string), successes and episodes (integers)");
    const int k0 = r.at("successes").get<int>(), n0 = r.at("episodes").get<int>();
    if (n0 < 0 || k0 < 0 || k0 > n0) throw UserError(at + ": successes must be in [0, episodes]");
    base[r.at("key").get<std::string>()] = {k0, n0};
  }
  for (const auto& r : summary.at("rows")) {
    const auto key = r.at("key").get<std::string>();
    const auto it = base.find(key);
    if (it == base.end()) {
      g.notes.push_back(key + ": no baseline row (not gated)");
      continue;
    }
    Regression x;
    x.key = key;
    x.k = r.at("successes").get<int>();
    x.n = r.at("episodes").get<int>();
    x.k0 = it->second.first;
    x.n0 = it->second.second;
    x.p = FisherLowerP(x.k, x.n, x.k0, x.n0);
    g.compared.push_back(x);
    if (x.p < alpha) g.regressions.push_back(x);
  }
  return g;
}

nlohmann::json MakeBaseline(const nlohmann::json& summary, double alpha) {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& r : summary.at("rows")) {
    rows.push_back({{"key", r.at("key")},
                    {"episodes", r.at("episodes")},
                    {"successes", r.at("successes")},
                    {"success_rate", r.at("success_rate")}});
  }
  return {{"format", "omniumi.bench.baseline/1"},
          {"suite", summary.at("suite")},
          {"seed", summary.at("seed")},
          {"test", "one-sided Fisher exact test per row: fails when p < alpha"},
          {"alpha", alpha},
          {"rows", rows}};
}

nlohmann::json GateToJson(const GateResult& gate, const std::string& baseline_name) {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& r : gate.compared)
    rows.push_back({{"key", r.key},
                    {"successes", r.k},
                    {"episodes", r.n},
                    {"baseline_successes", r.k0},
                    {"baseline_episodes", r.n0},
                    {"p", r.p},
                    {"regression", r.p < gate.alpha}});
  return {{"format", "omniumi.bench.gate/1"},
          {"baseline", baseline_name},
          {"test", "one-sided Fisher exact test per row: fails when p < alpha"},
          {"alpha", gate.alpha},
          {"passed", gate.passed()},
          {"notes", gate.notes},
          {"rows", rows}};
}

GateResult GateFromJson(const nlohmann::json& j, std::string* baseline_name) {
  GateResult g;
  try {
    g.alpha = j.at("alpha").get<double>();
    if (baseline_name) *baseline_name = j.at("baseline").get<std::string>();
    g.notes = j.at("notes").get<std::vector<std::string>>();
    for (const auto& r : j.at("rows")) {
      Regression x;
      x.key = r.at("key").get<std::string>();
      x.k = r.at("successes").get<int>();
      x.n = r.at("episodes").get<int>();
      x.k0 = r.at("baseline_successes").get<int>();
      x.n0 = r.at("baseline_episodes").get<int>();
      x.p = r.at("p").get<double>();
      g.compared.push_back(x);
      if (x.p < g.alpha) g.regressions.push_back(x);
    }
  } catch (const nlohmann::json::exception& e) {
    throw UserError(std::string("gate.json: not a gate record (") + e.what() + ")");
  }
  return g;
}

std::string MarkupEscape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&':
        o += "&amp;";
        break;
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '"':
        o += "&quot;";
        break;
      default:
        o += c;
    }
  }
  return o;
}

std::string JUnitXml(const nlohmann::json& summary, const GateResult* gate, double wall_seconds) {
  std::map<std::string, const Regression*> flagged;
  if (gate)
    for (const auto& r : gate->regressions) flagged[r.key] = &r;
  std::ostringstream cases;
  int failures = 0, tests = 0;
  for (const auto& r : summary.at("rows")) {
    ++tests;
    const auto key = r.at("key").get<std::string>();
    const double rate = r.at("success_rate").get<double>();
    const double min = r.at("min_success").get<double>();
    const int k = r.at("successes").get<int>(), n = r.at("episodes").get<int>();
    // (Appended piecewise: GCC 12 -O3 warns falsely (-Wrestrict) on "[" + label + "]".)
    std::string name = r.at("policy").get<std::string>();
    if (const auto label = r.at("label").get<std::string>(); !label.empty())
      name.append("[").append(label).append("]");
    cases << "    <testcase classname=\"omniumi." << MarkupEscape(r.at("task").get<std::string>())
          << "\" name=\"" << MarkupEscape(name) << "\">\n";
    std::vector<std::string> why;
    char buf[256];
    if (rate < min) {
      std::snprintf(buf, sizeof buf, "success %d/%d (%.0f %%) below the threshold %.0f %%", k, n,
                    100.0 * rate, 100.0 * min);
      why.push_back(buf);
    }
    if (r.contains("max_success") && rate > r.at("max_success").get<double>()) {
      std::snprintf(buf, sizeof buf, "success %d/%d (%.0f %%) above the ceiling %.0f %%", k, n,
                    100.0 * rate, 100.0 * r.at("max_success").get<double>());
      why.push_back(buf);
    }
    if (const auto it = flagged.find(key); it != flagged.end()) {
      const auto& g = *it->second;
      std::snprintf(buf, sizeof buf,
                    "success %d/%d significantly below the baseline's %d/%d (one-sided Fisher "
                    "p = %.3g < %.3g)",
                    g.k, g.n, g.k0, g.n0, g.p, gate->alpha);
      why.push_back(buf);
    }
    if (!why.empty()) {
      ++failures;
      std::string msg;
      for (const auto& w : why) msg += (msg.empty() ? "" : "; ") + w;
      cases << "      <failure message=\"" << MarkupEscape(msg) << "\"/>\n";
    }
    cases << "      <system-out>" << MarkupEscape(Rate(k, n)) << "</system-out>\n";
    cases << "    </testcase>\n";
  }
  if (summary.contains("gaps"))
    for (const auto& g : summary.at("gaps")) {
      ++tests;
      cases << "    <testcase classname=\"omniumi.gaps\" name=\""
            << MarkupEscape(g.at("better").get<std::string>() + " > " +
                            g.at("than").get<std::string>())
            << "\">\n";
      if (!g.at("shown").get<bool>()) {
        ++failures;
        cases << "      <failure message=\"" << MarkupEscape(GapText(g) + ": not shown")
              << "\"/>\n";
      }
      cases << "      <system-out>" << MarkupEscape(GapText(g)) << "</system-out>\n";
      cases << "    </testcase>\n";
    }
  std::ostringstream os;
  const auto suite = MarkupEscape(summary.at("suite").get<std::string>());
  os << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"omniumi bench\" tests=\""
     << tests << "\" failures=\"" << failures << "\" time=\"" << wall_seconds << "\">\n"
     << "  <testsuite name=\"omniumi.bench." << suite << "\" tests=\"" << tests << "\" failures=\""
     << failures << "\" errors=\"0\" time=\"" << wall_seconds << "\">\n"
     << cases.str() << "  </testsuite>\n</testsuites>\n";
  return os.str();
}

}  // namespace omniumi::bench
