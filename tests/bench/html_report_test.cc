// report.html from constructed records: the paper tables' numbers, the gate's verdict with its
// counts and p, escaped reasons, episode strips with video links, metric plots, sweeps found
// from the rows and only from numeric one-key differences, deterministic output.
#include "bench/html_report.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "bench/report.h"
#include "bench/suite.h"
#include "core/status.h"

namespace omniumi::bench {
namespace {

using nlohmann::json;

Suite Rows(const std::vector<std::pair<std::string, std::vector<std::string>>>& rows, int n) {
  Suite s;
  s.name = "t";
  s.seed = 5;
  for (const auto& [policy, params] : rows) {
    SuiteRow r;
    r.task = "nested_cup_release";
    r.policy = policy;
    r.params = params;
    if (!params.empty()) r.label = params[0];
    r.episodes = n;
    s.rows.push_back(r);
  }
  return s;
}

std::vector<json> Records(const Suite& s, const std::vector<int>& successes) {
  std::vector<json> out;
  for (const auto& j : AllJobs(s)) {
    const bool ok = j.index < successes[static_cast<std::size_t>(j.row)];
    json r = {{"row", s.rows[static_cast<std::size_t>(j.row)].key()},
              {"index", j.index},
              {"seed", j.seed},
              {"ordinal", j.ordinal},
              {"success", ok},
              {"outcome", ok ? "selective_release" : "both_retained"},
              {"reason", ok ? "" : "both cups <still> held & \"stuck\""},
              {"metrics", {{"pad_force_end_N", 0.1 * (j.index + 1)}, {"inner_released", ok}}},
              {"sim_seconds", 11.5},
              {"wall_seconds", 2.0}};
    if (!ok && j.index == 2)
      r["videos"] = {{"third", "videos/x-seed" + std::to_string(j.seed) + "-third.webm"}};
    out.push_back(r);
  }
  return out;
}

TEST(HtmlReport, HoldsTheTablesGateStripsAndPlots) {
  const Suite s = Rows({{"ref-tactile", {}}, {"ref-no-tactile", {}}}, 5);
  const auto recs = Records(s, {5, 1});
  HtmlReportInput in;
  in.suite = s.ToJson();
  in.summary = Summarize(s, recs);
  in.episodes = recs;
  const json baseline = {
      {"rows",
       {{{"key", "nested_cup_release/ref-tactile"}, {"successes", 5}, {"episodes", 5}},
        {{"key", "nested_cup_release/ref-no-tactile"}, {"successes", 5}, {"episodes", 5}}}}};
  const GateResult gate = CheckBaseline(in.summary, baseline, "base.json", 0.05);
  in.gate = &gate;
  in.baseline = "base.json";
  in.timing = {{"wall_seconds", 12.0}, {"threads", 2}, {"ranks", 1}, {"build", "omniumi 0.1.0"}};
  const std::string html = HtmlReport(in);

  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  // No network: nothing loaded from elsewhere.
  EXPECT_EQ(html.find("http://"), html.find("http://www.w3.org/2000/svg"));
  EXPECT_EQ(html.find("https://"), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  // The tables' numbers as summary.md has them.
  EXPECT_NE(html.find(RateText(5, 5)), std::string::npos);
  EXPECT_NE(html.find(RateText(1, 5)), std::string::npos);
  EXPECT_NE(html.find("data-key=\"nested_cup_release/ref-no-tactile\" data-successes=\"1\" "
                      "data-episodes=\"5\""),
            std::string::npos);
  // The gate: 1/5 against 5/5 is flagged, with its counts.
  ASSERT_FALSE(gate.passed());
  EXPECT_NE(html.find(">FAILED</span>"), std::string::npos);
  EXPECT_NE(html.find("<td>1/5</td><td>5/5</td>"), std::string::npos);
  EXPECT_NE(html.find("<b>regression</b>"), std::string::npos);
  // Reasons are escaped, never markup.
  EXPECT_EQ(html.find("<still>"), std::string::npos);
  EXPECT_NE(html.find("&lt;still&gt; held &amp; &quot;stuck&quot;"), std::string::npos);
  // The strip links the filmed failure to its video, which the page embeds.
  EXPECT_NE(html.find("href=\"#nested-cup-release-ref-no-tactile-seed7\""), std::string::npos);
  EXPECT_NE(html.find("<video controls muted preload=\"metadata\" width=\"480\" "
                      "src=\"videos/x-seed7-third.webm\">"),
            std::string::npos);
  // A plot per table metric (pad force) and per varying metric, and the success chart.
  EXPECT_NE(html.find("data-metric=\"pad_force_end_N\""), std::string::npos);
  EXPECT_NE(html.find("<svg class=\"chart\""), std::string::npos);
  EXPECT_NE(html.find("omniumi 0.1.0"), std::string::npos);
  EXPECT_EQ(html.find("id=\"sweeps\""), std::string::npos);  // no sweep here
  EXPECT_EQ(html, HtmlReport(in));                           // deterministic

  in.gate = nullptr;
  EXPECT_NE(HtmlReport(in).find(">not gated</span>"), std::string::npos);
  EXPECT_EQ(html.find("id=\"gaps\""), std::string::npos);  // the suite asserts none
  // A gap the suite asserts: its counts, interval and verdict.
  in.summary["gaps"] = {{{"better", "a/x"},
                         {"than", "a/y"},
                         {"by", 0.1},
                         {"better_successes", 9},
                         {"better_episodes", 10},
                         {"than_successes", 6},
                         {"than_episodes", 10},
                         {"difference", 0.3},
                         {"ci95", {-0.0641, 0.6005}},
                         {"shown", false}}};
  const std::string gaps = HtmlReport(in);
  EXPECT_NE(gaps.find("<tr><td>a/x (9/10)</td><td>a/y (6/10)</td><td>+30 points [-6, +60]</td>"
                      "<td>&gt; 10</td><td><b>not shown</b></td></tr>"),
            std::string::npos)
      << gaps.substr(gaps.find("id=\"gaps\""), 800);
}

// A labelled row and an unlabelled one of the same policy, swept over the same key (bench
// --sweep labels each made row "LABEL KEY=v" and records the sweep on it), are two curves;
// hand-written rows whose labels differ are still one, whatever their labels say.
TEST(HtmlReport, SweptRowsOfOnePolicyWithDifferentLabelsAreSeparateCurves) {
  Suite s = Rows({{"ref-no-tactile", {"opening_m=0.004"}},
                  {"ref-no-tactile", {"opening_m=0.006"}},
                  {"ref-no-tactile", {"opening_m=0.004"}},
                  {"ref-no-tactile", {"opening_m=0.006"}}},
                 4);
  s.rows[2].label = "wide opening_m=0.004";
  s.rows[3].label = "wide opening_m=0.006";
  // Labels alone: four hand-written rows, 0.004 and 0.006 twice each, are no sweep.
  EXPECT_TRUE(FindSweeps(Summarize(s, Records(s, {1, 4, 2, 3}))).empty());
  for (auto& r : s.rows) r.swept = {"opening_m"};
  s.rows[2].swept_label = s.rows[3].swept_label = "wide";
  // The record survives run.json (merge and resume rebuild the suite from it).
  s = Suite::FromJson(s.ToJson());
  const auto sweeps = FindSweeps(Summarize(s, Records(s, {1, 4, 2, 3})));
  ASSERT_EQ(sweeps.size(), 2u);
  EXPECT_EQ(sweeps[0].policy, "ref-no-tactile");
  EXPECT_EQ(sweeps[1].policy, "ref-no-tactile [wide]");
  EXPECT_EQ(sweeps[0].points[0].successes, 1);
  EXPECT_EQ(sweeps[1].points[1].successes, 3);
  Suite hand =
      Rows({{"ref-tactile", {"drop_delay_s=0.1"}}, {"ref-tactile", {"drop_delay_s=0.3"}}}, 4);
  hand.rows[0].label = "soft";
  hand.rows[1].label = "hard";
  const auto one = FindSweeps(Summarize(hand, Records(hand, {4, 2})));
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].policy, "ref-tactile");
}

TEST(HtmlReport, FindsSweepsOnlyWhereOneNumericParameterVaries) {
  const Suite s = Rows({{"ref-tactile", {"drop_delay_s=0.1"}},
                        {"ref-tactile", {"drop_delay_s=0.3"}},
                        {"ref-tactile", {"drop_delay_s=0.2"}},
                        {"ref-no-tactile", {"drop_delay_s=0.1"}},
                        {"ref-no-tactile", {"drop_delay_s=abc"}}},
                       4);
  const auto recs = Records(s, {4, 2, 3, 1, 0});
  const json summary = Summarize(s, recs);
  const auto sweeps = FindSweeps(summary);
  ASSERT_EQ(sweeps.size(), 1u);  // ref-no-tactile: one value is not a number
  EXPECT_EQ(sweeps[0].policy, "ref-tactile");
  EXPECT_EQ(sweeps[0].key, "drop_delay_s");
  ASSERT_EQ(sweeps[0].points.size(), 3u);
  EXPECT_DOUBLE_EQ(sweeps[0].points[0].value, 0.1);
  EXPECT_DOUBLE_EQ(sweeps[0].points[2].value, 0.3);
  EXPECT_EQ(sweeps[0].points[1].successes, 3);  // 0.2 is the third row: 3/4
  HtmlReportInput in;
  in.suite = s.ToJson();
  in.summary = summary;
  in.episodes = recs;
  const std::string html = HtmlReport(in);
  EXPECT_NE(html.find("id=\"sweeps\""), std::string::npos);
  EXPECT_NE(html.find("data-key=\"drop_delay_s\""), std::string::npos);
  // Two keys varying together are no sweep of either.
  const Suite two = Rows({{"ref-tactile", {"a=1", "b=1"}}, {"ref-tactile", {"a=2", "b=2"}}}, 2);
  EXPECT_TRUE(FindSweeps(Summarize(two, Records(two, {1, 1}))).empty());
}

TEST(HtmlReport, GateRoundTripsThroughItsFile) {
  const Suite s = Rows({{"ref-tactile", {}}, {"ref-no-tactile", {}}}, 5);
  const json summary = Summarize(s, Records(s, {5, 1}));
  const json baseline = {
      {"rows",
       {{{"key", "nested_cup_release/ref-no-tactile"}, {"successes", 5}, {"episodes", 5}}}}};
  const GateResult g = CheckBaseline(summary, baseline, "b.json", 0.05);
  std::string name;
  const GateResult back = GateFromJson(GateToJson(g, "b.json"), &name);
  EXPECT_EQ(name, "b.json");
  ASSERT_EQ(back.compared.size(), 1u);
  EXPECT_EQ(back.regressions.size(), g.regressions.size());
  EXPECT_DOUBLE_EQ(back.compared[0].p, g.compared[0].p);
  EXPECT_EQ(back.notes, g.notes);
  EXPECT_THROW(GateFromJson(json{{"alpha", 0.05}}, &name), core::UserError);
}

}  // namespace
}  // namespace omniumi::bench
