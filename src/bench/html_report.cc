#include "bench/html_report.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>
#include <sstream>

#include "bench/stats.h"
#include "tasks/registry.h"

namespace omniumi::bench {

using nlohmann::json;

namespace {

std::string Esc(const std::string& s) { return MarkupEscape(s); }

std::string Num(double v, int precision = 3) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", precision, v);
  return buf;
}

std::string Fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

// An id for HTML from any text: letters and digits kept, the rest '-'.
std::string Id(const std::string& s) {
  std::string o;
  for (char c : s) o += std::isalnum(static_cast<unsigned char>(c)) ? c : '-';
  return o;
}

const char* const kPalette[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd",
                                "#ff7f0e", "#8c564b", "#e377c2", "#17becf"};
std::string Color(std::size_t i) { return kPalette[i % (sizeof kPalette / sizeof kPalette[0])]; }

// Success green; every failure outcome its own warm colour, by name.
std::string OutcomeColor(const std::string& outcome) {
  if (outcome == "success") return "#2e7d32";
  if (outcome == "error") return "#000000";
  if (outcome == "policy_error") return "#6a1b9a";
  if (outcome == "timeout") return "#ef6c00";
  unsigned h = 0;
  for (char c : outcome) h = h * 31u + static_cast<unsigned char>(c);
  const char* const warm[] = {"#c62828", "#ad1457", "#d84315", "#8d6e63", "#f9a825"};
  return warm[h % 5];
}

std::string RowName(const json& r) {
  std::string name = r.at("policy").get<std::string>();
  if (!r.at("label").get<std::string>().empty())
    name += " [" + r.at("label").get<std::string>() + "]";
  return name;
}

// Horizontal bars: success rate with its Wilson interval per row of a task.
std::string SuccessChart(const std::vector<const json*>& rows) {
  const int label_w = 230, plot_w = 360, row_h = 24, top = 8, bottom = 26;
  const int h = top + bottom + row_h * static_cast<int>(rows.size());
  const int w = label_w + plot_w + 20;
  std::ostringstream s;
  s << "<svg class=\"chart\" role=\"img\" width=\"" << w << "\" height=\"" << h
    << "\" viewBox=\"0 0 " << w << ' ' << h << "\" xmlns=\"http://www.w3.org/2000/svg\">";
  for (int t = 0; t <= 100; t += 25) {
    const double x = label_w + plot_w * t / 100.0;
    s << "<line x1=\"" << x << "\" y1=\"" << top << "\" x2=\"" << x << "\" y2=\"" << h - bottom
      << "\" stroke=\"#ddd\"/><text x=\"" << x << "\" y=\"" << h - bottom + 16
      << "\" font-size=\"11\" text-anchor=\"middle\">" << t << " %</text>";
  }
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const json& r = *rows[i];
    const int k = r.at("successes").get<int>(), n = r.at("episodes").get<int>();
    const double rate = n > 0 ? static_cast<double>(k) / n : 0.0;
    const auto ci = Wilson(k, n);
    const double y = top + row_h * static_cast<double>(i);
    s << "<text x=\"" << label_w - 6 << "\" y=\"" << y + 16
      << "\" font-size=\"12\" text-anchor=\"end\">" << Esc(RowName(r)) << "</text>";
    s << "<rect x=\"" << label_w << "\" y=\"" << y + 5 << "\" width=\"" << plot_w * rate
      << "\" height=\"" << row_h - 10 << "\" fill=\"" << Color(i) << "\" opacity=\"0.75\"><title>"
      << Esc(r.at("key").get<std::string>() + ": " + RateText(k, n)) << "</title></rect>";
    if (n > 0) {
      const double x0 = label_w + plot_w * ci.first, x1 = label_w + plot_w * ci.second;
      const double ym = y + row_h / 2.0;
      s << "<line x1=\"" << x0 << "\" y1=\"" << ym << "\" x2=\"" << x1 << "\" y2=\"" << ym
        << "\" stroke=\"#222\" stroke-width=\"1.5\"/><line x1=\"" << x0 << "\" y1=\"" << ym - 5
        << "\" x2=\"" << x0 << "\" y2=\"" << ym + 5 << "\" stroke=\"#222\"/><line x1=\"" << x1
        << "\" y1=\"" << ym - 5 << "\" x2=\"" << x1 << "\" y2=\"" << ym + 5
        << "\" stroke=\"#222\"/>";
    }
  }
  s << "</svg>";
  return s.str();
}

struct Dot {
  double v;
  bool ok;
  std::string tip;
};

// One lane per row: each episode's value of a metric as a dot (green success, red failure), the
// mean as a tick.
std::string StripPlot(const std::string& metric, const std::vector<std::string>& lanes,
                      const std::vector<std::vector<Dot>>& dots) {
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& lane : dots)
    for (const auto& d : lane) lo = std::min(lo, d.v), hi = std::max(hi, d.v);
  if (!(hi >= lo)) return "";
  if (hi - lo < 1e-12 * std::max(1.0, std::abs(hi))) lo -= 0.5, hi += 0.5;
  const double pad = 0.04 * (hi - lo);
  lo -= pad;
  hi += pad;
  const int label_w = 230, plot_w = 360, lane_h = 22, top = 22, bottom = 26;
  const int h = top + bottom + lane_h * static_cast<int>(lanes.size());
  const int w = label_w + plot_w + 40;
  const auto X = [&](double v) { return label_w + plot_w * (v - lo) / (hi - lo); };
  std::ostringstream s;
  s << "<svg class=\"chart metric\" role=\"img\" data-metric=\"" << Esc(metric) << "\" width=\""
    << w << "\" height=\"" << h << "\" viewBox=\"0 0 " << w << ' ' << h
    << "\" xmlns=\"http://www.w3.org/2000/svg\"><text x=\"" << label_w << "\" y=\"14\" "
    << "font-size=\"12\" font-weight=\"bold\">" << Esc(metric) << "</text>";
  for (int t = 0; t <= 4; ++t) {
    const double v = lo + (hi - lo) * t / 4.0;
    const double x = X(v);
    s << "<line x1=\"" << x << "\" y1=\"" << top << "\" x2=\"" << x << "\" y2=\"" << h - bottom
      << "\" stroke=\"#eee\"/><text x=\"" << x << "\" y=\"" << h - bottom + 16
      << "\" font-size=\"11\" text-anchor=\"middle\">" << Num(v) << "</text>";
  }
  for (std::size_t i = 0; i < lanes.size(); ++i) {
    const double y = top + lane_h * (static_cast<double>(i) + 0.5);
    s << "<text x=\"" << label_w - 6 << "\" y=\"" << y + 4
      << "\" font-size=\"12\" text-anchor=\"end\">" << Esc(lanes[i]) << "</text>";
    double sum = 0.0;
    for (std::size_t k = 0; k < dots[i].size(); ++k) {
      const Dot& d = dots[i][k];
      sum += d.v;
      // Spread within the lane so that equal values stay visible.
      const double jitter = (static_cast<double>(k % 5) - 2.0) * 2.2;
      s << "<circle cx=\"" << X(d.v) << "\" cy=\"" << y + jitter << "\" r=\"3.5\" fill=\""
        << (d.ok ? "#2e7d32" : "#c62828") << "\" fill-opacity=\"0.7\"><title>" << Esc(d.tip)
        << "</title></circle>";
    }
    if (!dots[i].empty()) {
      const double mx = X(sum / static_cast<double>(dots[i].size()));
      s << "<line x1=\"" << mx << "\" y1=\"" << y - 9 << "\" x2=\"" << mx << "\" y2=\"" << y + 9
        << "\" stroke=\"#111\" stroke-width=\"2\"/>";
    }
  }
  s << "</svg>";
  return s.str();
}

// Success rate against the swept value with the Wilson band.
std::string SweepPlot(const Sweep& sw) {
  const int w = 520, h = 260, l = 50, r = 20, t = 24, b = 40;
  double lo = sw.points.front().value, hi = sw.points.back().value;
  if (hi <= lo) hi = lo + 1.0;
  const auto X = [&](double v) { return l + (w - l - r) * (v - lo) / (hi - lo); };
  const auto Y = [&](double p) { return t + (h - t - b) * (1.0 - p); };
  std::ostringstream s;
  s << "<svg class=\"chart sweep\" role=\"img\" data-key=\"" << Esc(sw.key) << "\" width=\"" << w
    << "\" height=\"" << h << "\" viewBox=\"0 0 " << w << ' ' << h
    << "\" xmlns=\"http://www.w3.org/2000/svg\"><text x=\"" << l << "\" y=\"15\" font-size=\"12\" "
    << "font-weight=\"bold\">" << Esc(sw.task + " / " + sw.policy + ": success vs " + sw.key)
    << "</text>";
  for (int k = 0; k <= 4; ++k) {
    const double y = Y(k / 4.0);
    s << "<line x1=\"" << l << "\" y1=\"" << y << "\" x2=\"" << w - r << "\" y2=\"" << y
      << "\" stroke=\"#eee\"/><text x=\"" << l - 6 << "\" y=\"" << y + 4
      << "\" font-size=\"11\" text-anchor=\"end\">" << 25 * k << " %</text>";
  }
  std::string band_top, band_bottom, line;
  for (const auto& p : sw.points) {
    const auto ci = Wilson(p.successes, p.episodes);
    band_top += Num(X(p.value), 6) + "," + Num(Y(ci.second), 6) + " ";
    line += Num(X(p.value), 6) + "," +
            Num(Y(p.episodes > 0 ? static_cast<double>(p.successes) / p.episodes : 0.0), 6) + " ";
  }
  for (auto it = sw.points.rbegin(); it != sw.points.rend(); ++it)
    band_bottom +=
        Num(X(it->value), 6) + "," + Num(Y(Wilson(it->successes, it->episodes).first), 6) + " ";
  s << "<polygon points=\"" << band_top << band_bottom << "\" fill=\"#1f77b4\" opacity=\"0.2\"/>"
    << "<polyline points=\"" << line << "\" fill=\"none\" stroke=\"#1f77b4\" stroke-width=\"2\"/>";
  for (const auto& p : sw.points) {
    const double rate = p.episodes > 0 ? static_cast<double>(p.successes) / p.episodes : 0.0;
    s << "<circle cx=\"" << X(p.value) << "\" cy=\"" << Y(rate) << "\" r=\"4\" fill=\"#1f77b4\">"
      << "<title>"
      << Esc(sw.key + " = " + Num(p.value, 6) + ": " + RateText(p.successes, p.episodes))
      << "</title></circle><text x=\"" << X(p.value) << "\" y=\"" << h - b + 16
      << "\" font-size=\"11\" text-anchor=\"middle\">" << Num(p.value, 4) << "</text>";
  }
  s << "<text x=\"" << (l + w - r) / 2 << "\" y=\"" << h - 6
    << "\" font-size=\"12\" text-anchor=\"middle\">" << Esc(sw.key) << "</text></svg>";
  return s.str();
}

const char* const kStyle = R"(
body{font-family:system-ui,-apple-system,"Segoe UI",Roboto,sans-serif;margin:24px auto;max-width:1180px;color:#222;padding:0 16px}
h1{font-size:22px;margin-bottom:4px}h2{font-size:18px;border-bottom:1px solid #ccc;padding-bottom:4px;margin-top:32px}
h3{font-size:15px;margin:18px 0 6px}
table{border-collapse:collapse;margin:8px 0;font-size:13px}th,td{border:1px solid #ccc;padding:4px 8px;text-align:left;vertical-align:top}
th{background:#f3f3f3}.meta{color:#555;font-size:13px}
.verdict{display:inline-block;padding:4px 10px;border-radius:4px;font-weight:bold;color:#fff}
.passed{background:#2e7d32}.failed{background:#c62828}.ungated{background:#777}
.strip{display:flex;flex-wrap:wrap;gap:3px;margin:4px 0 10px}
.ep{display:inline-block;min-width:26px;height:22px;line-height:22px;font-size:11px;text-align:center;color:#fff;border-radius:3px;text-decoration:none}
.ep.video{outline:2px solid #111;outline-offset:1px}
.videos{display:flex;flex-wrap:wrap;gap:14px}.videos figure{margin:0}.videos figcaption{font-size:12px;max-width:480px}
.charts{display:flex;flex-wrap:wrap;gap:8px}svg.chart{background:#fff;border:1px solid #eee}
pre{background:#f7f7f7;padding:8px;overflow:auto;font-size:12px}
.legend span{display:inline-block;margin-right:12px;font-size:12px}.legend i{display:inline-block;width:10px;height:10px;margin-right:4px;border-radius:2px}
)";

}  // namespace

namespace {

// The label a row had before a sweep over `key` made it (its "sweep" entry, set by
// ApplySweeps); "" for rows no such sweep made (hand-written rows of one policy differ in their
// labels and still make one curve).
std::string SweptRowBaseLabel(const json& row, const std::string& key) {
  if (!row.contains("sweep")) return "";
  const json& sw = row.at("sweep");
  for (const auto& k : sw.at("keys"))
    if (k.get<std::string>() == key) return sw.at("label").get<std::string>();
  return "";
}

}  // namespace

std::vector<Sweep> FindSweeps(const json& summary) {
  struct RowParams {
    const json* row;
    std::map<std::string, std::string> params;
  };
  std::map<std::pair<std::string, std::string>, std::vector<RowParams>> groups;
  std::vector<std::pair<std::string, std::string>> order;
  for (const auto& r : summary.at("rows")) {
    RowParams rp{&r, {}};
    for (const auto& kv : r.at("params")) {
      const std::string a = kv.get<std::string>();
      const auto eq = a.find('=');
      if (eq != std::string::npos) rp.params[a.substr(0, eq)] = a.substr(eq + 1);
    }
    const auto g =
        std::make_pair(r.at("task").get<std::string>(), r.at("policy").get<std::string>());
    if (!groups.count(g)) order.push_back(g);
    groups[g].push_back(std::move(rp));
  }
  std::vector<Sweep> out;
  for (const auto& g : order) {
    const auto& rows = groups[g];
    std::set<std::string> keys;
    for (const auto& rp : rows)
      for (const auto& [k, _] : rp.params) keys.insert(k);
    for (const auto& key : keys) {
      // Rows holding `key`, clustered by all their other parameters and, for the rows a sweep
      // over `key` made, by the label the swept row had: two labelled rows of one policy swept
      // over the same key are two curves.
      using Cluster = std::pair<std::map<std::string, std::string>, std::string>;
      std::map<Cluster, std::vector<const RowParams*>> clusters;
      for (const auto& rp : rows) {
        if (!rp.params.count(key)) continue;
        auto rest = rp.params;
        rest.erase(key);
        clusters[{rest, SweptRowBaseLabel(*rp.row, key)}].push_back(&rp);
      }
      for (const auto& [cluster, members] : clusters) {
        const auto& [rest, base] = cluster;
        Sweep sw;
        sw.task = g.first;
        sw.policy = base.empty() ? g.second : g.second + " [" + base + "]";
        sw.key = key;
        std::set<double> seen;
        bool numeric = true;
        for (const auto* rp : members) {
          const std::string& text = rp->params.at(key);
          char* end = nullptr;
          const double v = std::strtod(text.c_str(), &end);
          if (end == text.c_str() || *end != '\0' || !std::isfinite(v) || seen.count(v)) {
            numeric = false;
            break;
          }
          seen.insert(v);
          sw.points.push_back({v, rp->row->at("key").get<std::string>(),
                               rp->row->at("successes").get<int>(),
                               rp->row->at("episodes").get<int>()});
        }
        if (!numeric || sw.points.size() < 2) continue;
        for (const auto& [k, v] : rest) sw.policy += " " + k + "=" + v;
        std::sort(sw.points.begin(), sw.points.end(),
                  [](const Sweep::Point& a, const Sweep::Point& b) { return a.value < b.value; });
        out.push_back(std::move(sw));
      }
    }
  }
  return out;
}

std::string HtmlReport(const HtmlReportInput& in) {
  const json& summary = in.summary;
  std::ostringstream o;
  const std::string suite_name = summary.at("suite").get<std::string>();
  o << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
    << "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">"
    << "<title>omniumi bench: " << Esc(suite_name) << "</title><style>" << kStyle
    << "</style></head><body>\n";
  o << "<h1>omniumi bench: suite <code>" << Esc(suite_name) << "</code></h1>\n";
  const int done = summary.at("episodes").get<int>(), planned = summary.at("planned").get<int>();
  o << "<p class=\"meta\" id=\"meta\">seed " << summary.at("seed").get<std::uint64_t>()
    << " &middot; " << done << " of " << planned << " episodes"
    << (summary.at("complete").get<bool>() ? "" : " (<b>incomplete run</b>)");
  if (in.timing.is_object()) {
    if (in.timing.contains("wall_seconds"))
      o << " &middot; " << Fixed(in.timing.at("wall_seconds").get<double>(), 0) << " s wall";
    if (in.timing.contains("threads"))
      o << " on " << in.timing.at("threads").get<int>() << " thread(s) x "
        << in.timing.value("ranks", 1) << " rank(s)";
    if (in.timing.contains("build"))
      o << " &middot; built by <code id=\"build\">" << Esc(in.timing.at("build").get<std::string>())
        << "</code>";
  }
  if (!in.note.empty()) o << " &middot; " << Esc(in.note);
  o << "</p>\n";

  // The gate.
  o << "<h2 id=\"gate\">Regression gate</h2>\n";
  if (in.gate == nullptr) {
    o << "<p><span class=\"verdict ungated\" id=\"verdict\">not gated</span> (run without "
         "<code>--baseline</code>)</p>\n";
  } else {
    const bool ok = in.gate->passed();
    o << "<p><span class=\"verdict " << (ok ? "passed" : "failed") << "\" id=\"verdict\">"
      << (ok ? "passed" : "FAILED") << "</span> against <code>" << Esc(in.baseline)
      << "</code>: one-sided Fisher exact test per row, a row regresses when p &lt; alpha = "
      << Num(in.gate->alpha) << "; " << in.gate->regressions.size() << " of "
      << in.gate->compared.size() << " rows flagged.</p>\n";
    o << "<table id=\"gate-table\"><tr><th>row</th><th>this run</th><th>baseline</th><th>p</th>"
         "<th>verdict</th></tr>\n";
    for (const auto& r : in.gate->compared) {
      const bool bad = r.p < in.gate->alpha;
      o << "<tr data-key=\"" << Esc(r.key) << "\"><td>" << Esc(r.key) << "</td><td>" << r.k << "/"
        << r.n << "</td><td>" << r.k0 << "/" << r.n0 << "</td><td>" << Num(r.p) << "</td><td>"
        << (bad ? "<b>regression</b>" : "ok") << "</td></tr>\n";
    }
    o << "</table>\n";
    for (const auto& n : in.gate->notes) o << "<p class=\"meta\">" << Esc(n) << "</p>\n";
  }
  if (summary.contains("gaps")) {
    o << "<h3 id=\"gaps\">Gaps the suite asserts</h3>\n<p class=\"meta\">Row A must succeed more "
         "often than row B: the lower end of the 95 % interval of the difference (Newcombe's "
         "hybrid score) above the stated margin.</p>\n<table id=\"gaps-table\"><tr><th>better"
         "</th><th>than</th><th>difference, 95 %</th><th>needs</th><th>verdict</th></tr>\n";
    for (const auto& g : summary.at("gaps")) {
      const bool shown = g.at("shown").get<bool>();
      char buf[96];
      std::snprintf(buf, sizeof buf, "%+.0f points [%+.0f, %+.0f]",
                    100.0 * g.at("difference").get<double>(), 100.0 * g.at("ci95")[0].get<double>(),
                    100.0 * g.at("ci95")[1].get<double>());
      o << "<tr><td>" << Esc(g.at("better").get<std::string>()) << " ("
        << g.at("better_successes").get<int>() << "/" << g.at("better_episodes").get<int>()
        << ")</td><td>" << Esc(g.at("than").get<std::string>()) << " ("
        << g.at("than_successes").get<int>() << "/" << g.at("than_episodes").get<int>()
        << ")</td><td>" << buf << "</td><td>&gt; " << Num(100.0 * g.at("by").get<double>())
        << "</td><td>" << (shown ? "shown" : "<b>not shown</b>") << "</td></tr>\n";
    }
    o << "</table>\n";
  }

  // Records by row, in index order.
  std::map<std::string, std::vector<const json*>> by_row;
  for (const auto& e : in.episodes) by_row[e.at("row").get<std::string>()].push_back(&e);
  for (auto& [_, v] : by_row)
    std::sort(v.begin(), v.end(), [](const json* a, const json* b) {
      return a->at("index").get<int>() < b->at("index").get<int>();
    });
  std::map<std::string, std::vector<const json*>> rows_of_task;
  for (const auto& r : summary.at("rows"))
    rows_of_task[r.at("task").get<std::string>()].push_back(&r);

  o << "<h2 id=\"tables\">Tables (paper layout)</h2>\n<p class=\"meta\">Success and outcome rates "
       "with Wilson 95 % intervals; metric columns are means over the row's episodes.</p>\n";
  for (const auto& t : PaperTables(summary)) {
    o << "<h3>" << Esc(t.task) << "</h3>\n<table class=\"paper\" data-task=\"" << Esc(t.task)
      << "\"><tr>";
    for (const auto& h : t.headers) o << "<th>" << Esc(h) << "</th>";
    o << "</tr>\n";
    for (const auto& r : t.rows) {
      o << "<tr data-key=\"" << Esc(r.key) << "\" data-successes=\"" << r.successes
        << "\" data-episodes=\"" << r.episodes << "\">";
      for (std::size_t c = 0; c < r.cells.size(); ++c)
        o << "<td" << (c == 1 ? " class=\"success\"" : "") << ">" << Esc(r.cells[c]) << "</td>";
      o << "</tr>\n";
    }
    o << "</table>\n" << SuccessChart(rows_of_task[t.task]) << "\n";
  }

  // Episode strips and videos.
  o << "<h2 id=\"episodes\">Episodes</h2>\n<p class=\"legend\">";
  // Successful outcomes green (a task names its own, e.g. selective_release), failures by name.
  std::map<std::string, bool> outcomes;
  for (const auto& e : in.episodes)
    outcomes[e.at("outcome").get<std::string>()] |= e.at("success").get<bool>();
  const auto color = [&](const std::string& oc) {
    return outcomes[oc] ? OutcomeColor("success") : OutcomeColor(oc);
  };
  for (const auto& [oc, ok] : outcomes)
    o << "<span><i style=\"background:" << color(oc) << "\"></i>" << Esc(oc) << "</span>";
  o << "<span>outlined: has a video</span></p>\n";
  std::vector<const json*> with_video;
  for (const auto& r : summary.at("rows")) {
    const std::string key = r.at("key").get<std::string>();
    o << "<h3>" << Esc(key) << "</h3>\n<div class=\"strip\" data-key=\"" << Esc(key) << "\">";
    std::vector<const json*> failed;
    for (const json* e : by_row[key]) {
      const std::string oc = e->at("outcome").get<std::string>();
      const std::string tip = "seed " + std::to_string(e->at("seed").get<std::uint64_t>()) + ": " +
                              oc +
                              (e->at("reason").get<std::string>().empty()
                                   ? ""
                                   : " (" + e->at("reason").get<std::string>() + ")");
      const bool has_video = e->contains("videos") && !e->at("videos").empty();
      const std::string id = Id(key) + "-seed" + std::to_string(e->at("seed").get<std::uint64_t>());
      o << "<a class=\"ep" << (has_video ? " video" : "") << "\" data-outcome=\"" << Esc(oc)
        << "\" style=\"background:" << color(oc) << "\" title=\"" << Esc(tip) << "\""
        << (has_video ? " href=\"#" + id + "\"" : "") << ">" << e->at("seed").get<std::uint64_t>()
        << "</a>";
      if (!e->at("success").get<bool>()) failed.push_back(e);
      if (has_video) with_video.push_back(e);
    }
    o << "</div>\n";
    if (!failed.empty()) {
      o << "<table class=\"failures\"><tr><th>seed</th><th>outcome</th><th>reason</th>"
           "<th>video</th></tr>\n";
      for (const json* e : failed) {
        o << "<tr><td>" << e->at("seed").get<std::uint64_t>() << "</td><td>"
          << Esc(e->at("outcome").get<std::string>()) << "</td><td>"
          << Esc(e->at("reason").get<std::string>()) << "</td><td>";
        if (e->contains("videos"))
          for (const auto& [camera, rel] : e->at("videos").items())
            o << "<a href=\"" << Esc(rel.get<std::string>()) << "\">" << Esc(camera) << "</a> ";
        if (e->contains("video_error"))
          o << "<span class=\"meta\">" << Esc(e->at("video_error").get<std::string>()) << "</span>";
        o << "</td></tr>\n";
      }
      o << "</table>\n";
    }
  }
  o << "<h2 id=\"videos\">Videos</h2>\n";
  if (with_video.empty()) {
    o << "<p class=\"meta\">No videos in this run (<code>--videos none</code>, or no episode "
         "qualified).</p>\n";
  } else {
    o << "<div class=\"videos\">\n";
    for (const json* e : with_video) {
      const std::string key = e->at("row").get<std::string>();
      const std::string id = Id(key) + "-seed" + std::to_string(e->at("seed").get<std::uint64_t>());
      bool first = true;
      for (const auto& [camera, rel] : e->at("videos").items()) {
        o << "<figure" << (first ? " id=\"" + id + "\"" : "") << "><video controls muted "
          << "preload=\"metadata\" width=\"480\" src=\"" << Esc(rel.get<std::string>())
          << "\"></video><figcaption><b>" << Esc(key) << "</b> seed "
          << e->at("seed").get<std::uint64_t>() << " (" << Esc(camera)
          << "): " << Esc(e->at("outcome").get<std::string>())
          << (e->at("reason").get<std::string>().empty()
                  ? ""
                  : " &mdash; " + Esc(e->at("reason").get<std::string>()))
          << "</figcaption></figure>\n";
        first = false;
      }
    }
    o << "</div>\n";
  }

  // Metric distributions per task.
  o << "<h2 id=\"metrics\">Metric distributions</h2>\n<p class=\"meta\">One dot per episode "
       "(green: success, red: failure), the bar is the row's mean; hover for the seed.</p>\n";
  for (const auto& [task, rows] : rows_of_task) {
    std::vector<std::string> metrics;
    for (const auto& c : tasks::MakeTask(task)->table_columns()) metrics.push_back(c.metric);
    // Then every other metric that varies between the task's episodes.
    std::map<std::string, std::set<double>> values;
    for (const json* r : rows)
      for (const json* e : by_row[r->at("key").get<std::string>()])
        for (const auto& [k, v] : e->at("metrics").items())
          if (v.is_number()) values[k].insert(v.get<double>());
    for (const auto& [k, vs] : values)
      if (vs.size() > 1 && std::find(metrics.begin(), metrics.end(), k) == metrics.end())
        metrics.push_back(k);
    o << "<h3>" << Esc(task) << "</h3>\n<div class=\"charts\">\n";
    for (const auto& m : metrics) {
      std::vector<std::string> lanes;
      std::vector<std::vector<Dot>> dots;
      for (const json* r : rows) {
        lanes.push_back(RowName(*r));
        dots.emplace_back();
        for (const json* e : by_row[r->at("key").get<std::string>()]) {
          const auto& mv = e->at("metrics");
          if (!mv.contains(m) || !mv.at(m).is_number()) continue;
          const double v = mv.at(m).get<double>();
          dots.back().push_back(
              {v, e->at("success").get<bool>(),
               "seed " + std::to_string(e->at("seed").get<std::uint64_t>()) + ": " + Num(v, 6)});
        }
      }
      o << StripPlot(m, lanes, dots) << "\n";
    }
    o << "</div>\n";
  }

  const auto sweeps = FindSweeps(summary);
  if (!sweeps.empty()) {
    o << "<h2 id=\"sweeps\">Sweeps</h2>\n<p class=\"meta\">Rows of one policy that differ in one "
         "numeric parameter: success against its value, with the Wilson 95 % band.</p>\n"
         "<div class=\"charts\">\n";
    for (const auto& sw : sweeps) o << SweepPlot(sw) << "\n";
    o << "</div>\n";
  }

  // What produced it.
  o << "<h2 id=\"suite\">Suite</h2>\n<table id=\"suite-rows\"><tr><th>row</th><th>episodes</th>"
       "<th>parameters</th><th>min success</th></tr>\n";
  for (const auto& r : in.suite.at("rows")) {
    std::string key = r.at("task").get<std::string>() + "/" + r.at("policy").get<std::string>();
    // Appended piece by piece: GCC 12 at -O3 misreads `"[" + std::string` as an overlapping copy
    // (-Wrestrict), which -Werror makes a Release build failure.
    if (!r.at("label").get<std::string>().empty()) {
      key += '[';
      key += r.at("label").get<std::string>();
      key += ']';
    }
    std::string params;
    for (const auto& p : r.at("params")) {
      if (!params.empty()) params += ' ';
      params += p.get<std::string>();
    }
    o << "<tr><td>" << Esc(key) << "</td><td>" << r.at("episodes").get<int>() << "</td><td><code>"
      << Esc(params) << "</code></td><td>" << Num(100.0 * r.at("min_success").get<double>())
      << " %</td></tr>\n";
  }
  o << "</table>\n<p class=\"meta\">Episode k of every row runs seed "
    << in.suite.at("seed").get<std::uint64_t>() << " + k (common random numbers across "
    << "policies).</p>\n";
  if (in.suite.contains("gains"))
    o << "<h3>Gains (<code>--gains</code>)</h3>\n<pre id=\"gains\">"
      << Esc(in.suite.at("gains").get<std::string>()) << "</pre>\n";
  else
    o << "<p class=\"meta\" id=\"gains\">Gains: the controllers' defaults (no "
         "<code>--gains</code>).</p>\n";
  o << "<details><summary>run.json</summary><pre>" << Esc(in.suite.dump(2))
    << "</pre></details>\n</body></html>\n";
  return o.str();
}

}  // namespace omniumi::bench
