// Summaries from constructed episode records: independent of record order, rates with Wilson
// intervals, metric means; the gate flags a significant drop and only that; JUnit failures.
#include "bench/report.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "bench/suite.h"
#include "core/status.h"

namespace omniumi::bench {
namespace {

using nlohmann::json;

Suite TwoRows(int episodes) {
  Suite s;
  s.name = "t";
  s.seed = 3;
  for (const char* p : {"ref-tactile", "ref-no-tactile"}) {
    SuiteRow r;
    r.task = "nested_cup_release";
    r.policy = p;
    r.episodes = episodes;
    r.min_success = 0.5;
    s.rows.push_back(r);
  }
  return s;
}

// Row 0 succeeds `k0` times, row 1 `k1` times.
std::vector<json> Records(const Suite& s, int k0, int k1) {
  std::vector<json> out;
  for (const auto& j : AllJobs(s)) {
    const bool ok = j.index < (j.row == 0 ? k0 : k1);
    out.push_back({{"row", s.rows[static_cast<std::size_t>(j.row)].key()},
                   {"index", j.index},
                   {"seed", j.seed},
                   {"ordinal", j.ordinal},
                   {"success", ok},
                   {"outcome", ok ? "selective_release" : "both_retained"},
                   {"reason", ""},
                   {"metrics", {{"pad_force_end_N", 0.1 * (j.index + 1)}, {"x", nullptr}}},
                   {"sim_seconds", 11.5},
                   {"wall_seconds", 2.0 + j.ordinal}});
  }
  return out;
}

TEST(Summary, IndependentOfRecordOrder) {
  const Suite s = TwoRows(6);
  auto recs = Records(s, 6, 1);
  const json a = Summarize(s, recs);
  std::mt19937 g(1);
  std::shuffle(recs.begin(), recs.end(), g);
  for (auto& r : recs) r["wall_seconds"] = 99.0;  // timing never reaches the summary
  EXPECT_EQ(a.dump(), Summarize(s, recs).dump());
  const auto& row0 = a["rows"][0];
  EXPECT_EQ(row0["successes"], 6);
  EXPECT_EQ(row0["episodes"], 6);
  EXPECT_DOUBLE_EQ(row0["success_rate"].get<double>(), 1.0);
  EXPECT_NEAR(row0["ci95"][0].get<double>(), 0.6097, 1e-4);
  EXPECT_NEAR(row0["metrics"]["pad_force_end_N"].get<double>(), 0.35, 1e-12);
  EXPECT_FALSE(row0["metrics"].contains("x"));  // null (non-finite) values are left out
  EXPECT_EQ(a["rows"][1]["outcomes"]["both_retained"], 5);
  EXPECT_TRUE(a["complete"].get<bool>());
  EXPECT_FALSE(Summarize(s, {recs.begin(), recs.begin() + 5})["complete"].get<bool>());
  const std::string md = MarkdownTables(a);
  EXPECT_NE(md.find("| ref-tactile | 100 % [61, 100] (6/6) |"), std::string::npos) << md;
}

TEST(Gate, FlagsOnlySignificantDrops) {
  const Suite s = TwoRows(6);
  const json base = MakeBaseline(Summarize(s, Records(s, 6, 1)), 0.05);
  // Same rates: passes. One fewer success (5/6 vs 6/6): not significant, passes.
  EXPECT_TRUE(CheckBaseline(Summarize(s, Records(s, 6, 1)), base, "b", 0.05).passed());
  EXPECT_TRUE(CheckBaseline(Summarize(s, Records(s, 5, 1)), base, "b", 0.05).passed());
  // 1/6 vs 6/6: p = C(7,1) C(5,5) / C(12,6) = 7/924.
  const GateResult g = CheckBaseline(Summarize(s, Records(s, 1, 1)), base, "b", 0.05);
  ASSERT_EQ(g.regressions.size(), 1u);
  EXPECT_EQ(g.regressions[0].key, "nested_cup_release/ref-tactile");
  EXPECT_NEAR(g.regressions[0].p, 7.0 / 924.0, 1e-12);
  // A better rate never fails; a row the baseline lacks is a note.
  EXPECT_TRUE(CheckBaseline(Summarize(s, Records(s, 6, 6)), base, "b", 0.05).passed());
  json partial = base;
  partial["rows"].erase(1);
  const GateResult n = CheckBaseline(Summarize(s, Records(s, 6, 1)), partial, "b", 0.05);
  EXPECT_TRUE(n.passed());
  EXPECT_EQ(n.notes.size(), 1u);
  // Not a baseline: a user error naming the file.
  EXPECT_THROW(CheckBaseline(Summarize(s, Records(s, 6, 1)), json::array(), "b", 0.05),
               core::UserError);
  json bad = base;
  bad["rows"][0]["successes"] = 9;
  EXPECT_THROW(CheckBaseline(Summarize(s, Records(s, 6, 1)), bad, "b", 0.05), core::UserError);

  const std::string xml = JUnitXml(Summarize(s, Records(s, 1, 1)), &g, 10.0);
  EXPECT_NE(xml.find("tests=\"2\" failures=\"2\""), std::string::npos) << xml;  // both < 0.5
  EXPECT_NE(xml.find("significantly below the baseline"), std::string::npos) << xml;
  EXPECT_NE(xml.find("below the threshold 50 %"), std::string::npos) << xml;
}

TEST(Gap, FailsTheRunWhenTheSuiteCannotShowIt) {
  Suite s = TwoRows(10);
  s.rows[0].min_success = 0.0;
  s.rows[1].min_success = 0.0;
  s.gaps = {{"nested_cup_release/ref-tactile", "nested_cup_release/ref-no-tactile", 0.1}};
  // Untouched summaries of suites without gaps or ceilings carry neither.
  const json plain = Summarize(TwoRows(10), Records(TwoRows(10), 9, 3));
  EXPECT_FALSE(plain.contains("gaps"));
  EXPECT_FALSE(plain["rows"][0].contains("max_success"));
  // 9/10 over 3/10: Newcombe's [+17, +81] points, above +10: shown.
  const json wide = Summarize(s, Records(s, 9, 3));
  ASSERT_EQ(wide["gaps"].size(), 1u);
  EXPECT_TRUE(wide["gaps"][0]["shown"].get<bool>());
  EXPECT_NEAR(wide["gaps"][0]["ci95"][0].get<double>(), 0.1705, 5e-5);
  EXPECT_NEAR(wide["gaps"][0]["difference"].get<double>(), 0.6, 1e-12);
  EXPECT_TRUE(BoundFailures(wide).empty());
  // 9/10 over 6/10: +30 points, but the interval reaches below +10: the gap fails the run.
  const json narrow = Summarize(s, Records(s, 9, 6));
  EXPECT_FALSE(narrow["gaps"][0]["shown"].get<bool>());
  const auto f = BoundFailures(narrow);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_NE(f[0].find("gap nested_cup_release/ref-tactile (9/10) over "
                      "nested_cup_release/ref-no-tactile (6/10): +30 points"),
            std::string::npos)
      << f[0];
  const std::string xml = JUnitXml(narrow, nullptr, 1.0);
  EXPECT_NE(xml.find("tests=\"3\" failures=\"1\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("classname=\"omniumi.gaps\""), std::string::npos) << xml;
  // A baseline that must not get better: above its ceiling fails, at it passes.
  s.gaps.clear();
  s.rows[1].max_success = 0.3;
  EXPECT_TRUE(BoundFailures(Summarize(s, Records(s, 9, 3))).empty());
  const auto above = BoundFailures(Summarize(s, Records(s, 9, 4)));
  ASSERT_EQ(above.size(), 1u);
  EXPECT_NE(above[0].find("above its max_success 30 %"), std::string::npos) << above[0];
  EXPECT_NE(JUnitXml(Summarize(s, Records(s, 9, 4)), nullptr, 1.0).find("above the ceiling"),
            std::string::npos);
}

}  // namespace
}  // namespace omniumi::bench
