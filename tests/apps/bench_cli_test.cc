// omniumi bench / merge: the summary is the same whatever the thread count and however the
// suite is sharded; the regression gate fails a degraded policy and passes the reference one;
// bad input is a one-line exit-2 error that leaves existing results alone.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "apps/cli_harness.h"

namespace omniumi::app {
namespace {

namespace fs = std::filesystem;
using testing::CliResult;

CliResult Cli(const std::vector<std::string>& args) { return testing::RunCliCaptured(args); }

std::string Slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const std::string kSmall =
    std::string(OMNIUMI_SOURCE_DIR) + "/tests/fixtures/suites/cups_small.yaml";

// seed * 10 + row (0: ref-tactile) -> the record's videos object, for the records with videos;
// each file must exist and be an MP4 (its "ftyp" box).
std::map<std::uint64_t, nlohmann::json> Videos(const fs::path& dir) {
  std::map<std::uint64_t, nlohmann::json> out;
  std::ifstream in(dir / "episodes.jsonl");
  std::string line;
  while (std::getline(in, line)) {
    const auto r = nlohmann::json::parse(line);
    if (!r.contains("videos")) continue;
    for (const auto& [camera, rel] : r["videos"].items()) {
      const fs::path f = dir / rel.get<std::string>();
      std::ifstream v(f, std::ios::binary);
      char head[8] = {0, 0, 0, 0, 0, 0, 0, 0};
      v.read(head, 8);
      EXPECT_EQ(std::string(head + 4, 4), "ftyp") << f << " is not an MP4 video";
    }
    out[r["seed"].get<std::uint64_t>() * 10 +
        (r["row"] == "nested_cup_release/ref-tactile" ? 0 : 1)] = r["videos"];
  }
  return out;
}

fs::path Dir(const std::string& name) {
  const fs::path d =
      fs::path(::testing::TempDir()) / ("bench_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  return d;
}

TEST(BenchCli, SummaryIsTheSameForAnyThreadCountAndSharding) {
  const fs::path one = Dir("t1"), two = Dir("t2"), s0 = Dir("s0"), s1 = Dir("s1"), m = Dir("m");
  CliResult r = Cli({"bench", "--suite", kSmall, "--threads", "1", "--out", one.string()});
  ASSERT_EQ(r.code, 0) << r.err << r.out;
  r = Cli({"bench", "--suite", kSmall, "--threads", "2", "--out", two.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string summary = Slurp(one / "summary.json");
  ASSERT_FALSE(summary.empty());
  EXPECT_EQ(summary, Slurp(two / "summary.json"));
  const auto j = nlohmann::json::parse(summary);
  EXPECT_EQ(j["episodes"], 4);
  EXPECT_TRUE(j["complete"].get<bool>());
  // The modality makes the difference here as in the paper.
  EXPECT_EQ(j["rows"][0]["key"], "nested_cup_release/ref-tactile");
  EXPECT_GT(j["rows"][0]["success_rate"].get<double>(), j["rows"][1]["success_rate"].get<double>());
  EXPECT_NE(r.out.find("### nested_cup_release"), std::string::npos) << r.out;
  EXPECT_NE(Slurp(two / "junit.xml").find("<testsuite name=\"omniumi.bench.cups_small\""),
            std::string::npos);

  // Shards 0/2 and 1/2, merged: the whole run.
  r = Cli({"bench", "--suite", kSmall, "--shard", "0/2", "--out", s0.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  r = Cli({"bench", "--suite", kSmall, "--shard", "1/2", "--out", s1.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_FALSE(nlohmann::json::parse(Slurp(s0 / "summary.json"))["complete"].get<bool>());
  // One shard alone cannot be merged into a whole run.
  const CliResult half = Cli({"merge", s0.string(), "--out", Dir("half").string()});
  testing::ExpectOneLineUserError(half, "missing");
  r = Cli({"merge", s0.string(), s1.string(), "--out", m.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(summary, Slurp(m / "summary.json"));
  // The failures' videos (the default --videos failures): the same ones whatever the threads
  // or shards, and only failures.
  const auto videos = Videos(one);
  EXPECT_FALSE(videos.empty()) << "ref-no-tactile fails here, so some episode has a video";
  EXPECT_EQ(videos, Videos(two));
  EXPECT_EQ(videos, Videos(m));
  for (const auto& row : j["rows"]) {
    const int failures = row["episodes"].get<int>() - row["successes"].get<int>();
    int filmed = 0;
    for (const auto& [k, v] : videos)
      filmed += (k % 10 == 0) == (row["key"] == "nested_cup_release/ref-tactile");
    EXPECT_EQ(filmed, std::min(failures, 2)) << row["key"];
  }
  EXPECT_TRUE(fs::exists(m / "report.html"));
  for (const auto& d : {one, two, s0, s1, m}) fs::remove_all(d);
}

TEST(BenchCli, TheGateFailsADegradedPolicyAndPassesTheReference) {
  const std::string baseline = std::string(OMNIUMI_SOURCE_DIR) + "/benchmarks/baselines/ci.json";
  const fs::path ok = Dir("gate_ok"), bad = Dir("gate_bad");
  CliResult r =
      Cli({"bench", "--suite", "ci", "--only", "bottle_pick_place/ref-grasp-force", "--episodes",
           "4", "--baseline", baseline, "--videos", "none", "--out", ok.string()});
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("gate against"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("passed"), std::string::npos) << r.out;
  // A quarter of the grasp-force target (2.5 N, under the ~4 N slip limit): the bottle slips.
  // (Half, 5 N, slips in about half the episodes: 2/4 vs 6/6 is p = 0.13, not significant.)
  r = Cli({"bench", "--suite", "ci", "--only", "bottle_pick_place/ref-grasp-force", "--episodes",
           "4", "--param", "grasp_force_N=2.5", "--baseline", baseline, "--videos", "none", "--out",
           bad.string()});
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("REGRESSION: bottle_pick_place/ref-grasp-force"), std::string::npos)
      << r.out;
  EXPECT_NE(Slurp(bad / "junit.xml").find("significantly below the baseline"), std::string::npos);
  // gate.json and the report carry the verdict with the counts.
  const auto gate = nlohmann::json::parse(Slurp(bad / "gate.json"));
  EXPECT_FALSE(gate["passed"].get<bool>());
  ASSERT_EQ(gate["rows"].size(), 1u);
  EXPECT_TRUE(gate["rows"][0]["regression"].get<bool>());
  EXPECT_EQ(gate["rows"][0]["baseline_episodes"], 6);
  EXPECT_NE(Slurp(bad / "report.html").find(">FAILED</span>"), std::string::npos);
  EXPECT_NE(Slurp(ok / "report.html").find(">passed</span>"), std::string::npos);
  fs::remove_all(ok);
  fs::remove_all(bad);
}

TEST(BenchCli, VideosAreCappedOptionalAndInTheReport) {
  const fs::path capped = Dir("v_capped"), none = Dir("v_none"), all = Dir("v_all");
  CliResult r = Cli({"bench", "--suite", kSmall, "--videos-per-row", "1", "--threads", "2", "--out",
                     capped.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(Slurp(capped / "summary.json"));
  const auto videos = Videos(capped);
  // One per row that failed at all: its first failure.
  std::ifstream in(capped / "episodes.jsonl");
  std::map<std::string, int> first_failure;
  std::string line;
  while (std::getline(in, line)) {
    const auto e = nlohmann::json::parse(line);
    if (e["success"].get<bool>()) {
      EXPECT_FALSE(e.contains("videos")) << "a successful episode kept a video";
      continue;
    }
    const std::string row = e["row"];
    if (!first_failure.count(row) || e["index"].get<int>() < first_failure[row])
      first_failure[row] = e["index"].get<int>();
  }
  EXPECT_EQ(videos.size(), first_failure.size());
  const std::string html = Slurp(capped / "report.html");
  for (const auto& [k, v] : videos) {
    const std::string rel = v["third"];
    EXPECT_NE(html.find("src=\"" + rel + "\""), std::string::npos) << rel;
  }
  EXPECT_NE(r.out.find("report.html"), std::string::npos);
  // omniumi report rebuilds the same page from the directory.
  fs::remove(capped / "report.html");
  r = Cli({"report", capped.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(Slurp(capped / "report.html"), html);

  r = Cli({"bench", "--suite", kSmall, "--videos", "none", "--out", none.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(Videos(none).empty());
  EXPECT_FALSE(fs::exists(none / "videos"));
  EXPECT_NE(Slurp(none / "report.html").find("No videos in this run"), std::string::npos);
  EXPECT_EQ(Slurp(none / "summary.json"), Slurp(capped / "summary.json"));

  r = Cli({"bench", "--suite", kSmall, "--videos", "all", "--videos-per-row", "1", "--only",
           "ref-tactile", "--out", all.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto every = Videos(all);
  ASSERT_EQ(every.size(), 1u);  // index 0 (seed 7) of the one row
  EXPECT_EQ(every.begin()->first, 70u);

  testing::ExpectOneLineUserError(
      Cli({"bench", "--suite", kSmall, "--video-size", "10x", "--out", Dir("bad").string()}),
      "--video-size");
  testing::ExpectOneLineUserError(Cli({"report", Dir("missing").string()}), "run.json");
  for (const auto& d : {capped, none, all}) fs::remove_all(d);
}

TEST(BenchCli, BadInputIsAOneLineErrorAndKeepsResults) {
  testing::ExpectOneLineUserError(Cli({"bench", "--suite", "nope"}), "nope");
  testing::ExpectOneLineUserError(Cli({"bench", "--suite", kSmall, "--shard", "2/2"}), "--shard");
  testing::ExpectOneLineUserError(Cli({"bench", "--suite", kSmall, "--param", "wobble=1"}),
                                  "wobble");
  testing::ExpectOneLineUserError(Cli({"bench", "--suite", kSmall, "--update-baseline"}),
                                  "--baseline");
  const fs::path d = Dir("keep");
  fs::create_directories(d);
  std::ofstream(d / "episodes.jsonl") << "{\"precious\": 1}\n";
  testing::ExpectOneLineUserError(Cli({"bench", "--suite", kSmall, "--out", d.string()}),
                                  "--resume");
  EXPECT_EQ(Slurp(d / "episodes.jsonl"), "{\"precious\": 1}\n");
  const fs::path b = Dir("baseline");
  fs::create_directories(b);
  std::ofstream(b / "base.json") << "[1, 2]";
  testing::ExpectOneLineUserError(
      Cli({"bench", "--suite", kSmall, "--episodes", "1", "--only", "ref-tactile", "--baseline",
           (b / "base.json").string(), "--out", (b / "out").string()}),
      "not a baseline");
  fs::remove_all(d);
  fs::remove_all(b);
}

TEST(BenchCli, SweepsAreTheSameForAnyThreadCountResumeAndNameABadKey) {
  const fs::path one = Dir("sw1"), two = Dir("sw2");
  const std::vector<std::string> sweep = {
      "bench",    "--suite", kSmall, "--episodes", "1", "--sweep", "drop_distance_m=0.04,0.06",
      "--videos", "none"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = sweep;
    args.insert(args.end(), extra.begin(), extra.end());
    return Cli(args);
  };
  CliResult r = with({"--threads", "1", "--out", one.string()});
  ASSERT_EQ(r.code, 0) << r.err << r.out;
  r = with({"--threads", "2", "--out", two.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("sweep: " + two.string() + "/sweep.md, sweep.png"), std::string::npos)
      << r.out;
  for (const char* f : {"summary.json", "sweep.md", "sweep.json", "sweep.png"}) {
    const std::string a = Slurp(one / f);
    EXPECT_FALSE(a.empty()) << f;
    EXPECT_EQ(a, Slurp(two / f)) << f << " differs between 1 and 2 threads";
  }
  const auto sw = nlohmann::json::parse(Slurp(one / "sweep.json"));
  ASSERT_EQ(sw["sweeps"].size(), 2u);  // one per policy
  EXPECT_EQ(sw["sweeps"][0]["key"], "drop_distance_m");
  EXPECT_EQ(sw["sweeps"][0]["points"].size(), 2u);
  const std::string md = Slurp(one / "sweep.md");
  EXPECT_NE(md.find("| drop_distance_m | ref-tactile | ref-no-tactile opening_m=0.003 |"),
            std::string::npos)
      << md;
  // Resume: the run with its last record cut finishes to the same files; another sweep in the
  // same directory is refused.
  const std::string log = Slurp(one / "episodes.jsonl");
  const auto cut = log.rfind('\n', log.size() - 2);
  std::ofstream(one / "episodes.jsonl", std::ios::trunc) << log.substr(0, cut + 1);
  r = with({"--threads", "2", "--out", one.string(), "--resume"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("4 episodes (3 done before)"), std::string::npos) << r.err;
  for (const char* f : {"summary.json", "sweep.md", "sweep.json", "sweep.png"})
    EXPECT_EQ(Slurp(one / f), Slurp(two / f)) << f << " differs after --resume";
  testing::ExpectOneLineUserError(
      Cli({"bench", "--suite", kSmall, "--episodes", "1", "--sweep", "drop_distance_m=0.04,0.07",
           "--out", one.string(), "--resume"}),
      "another suite");
  // A bad key or value: exit 2 naming it, nothing written.
  const fs::path none = Dir("sw_bad");
  testing::ExpectOneLineUserError(
      Cli({"bench", "--suite", kSmall, "--sweep", "wobble=1,2", "--out", none.string()}),
      "--sweep wobble");
  testing::ExpectOneLineUserError(Cli({"bench", "--suite", kSmall, "--sweep",
                                       "drop_distance_m=0.05,-1", "--out", none.string()}),
                                  "drop_distance_m");
  EXPECT_FALSE(fs::exists(none));
  fs::remove_all(one);
  fs::remove_all(two);
}

}  // namespace
}  // namespace omniumi::app
