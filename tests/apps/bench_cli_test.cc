// omniumi bench / merge: the summary is the same whatever the thread count and however the
// suite is sharded; the regression gate fails a degraded policy and passes the reference one;
// bad input is a one-line exit-2 error that leaves existing results alone.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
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
  for (const auto& d : {one, two, s0, s1, m}) fs::remove_all(d);
}

TEST(BenchCli, TheGateFailsADegradedPolicyAndPassesTheReference) {
  const std::string baseline = std::string(OMNIUMI_SOURCE_DIR) + "/benchmarks/baselines/ci.json";
  const fs::path ok = Dir("gate_ok"), bad = Dir("gate_bad");
  CliResult r = Cli({"bench", "--suite", "ci", "--only", "bottle_pick_place/ref-grasp-force",
                     "--episodes", "4", "--baseline", baseline, "--out", ok.string()});
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("gate against"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("passed"), std::string::npos) << r.out;
  // A quarter of the grasp-force target (2.5 N, under the ~4 N slip limit): the bottle slips.
  // (Half, 5 N, slips in about half the episodes: 2/4 vs 6/6 is p = 0.13, not significant.)
  r = Cli({"bench", "--suite", "ci", "--only", "bottle_pick_place/ref-grasp-force", "--episodes",
           "4", "--param", "grasp_force_N=2.5", "--baseline", baseline, "--out", bad.string()});
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("REGRESSION: bottle_pick_place/ref-grasp-force"), std::string::npos)
      << r.out;
  EXPECT_NE(Slurp(bad / "junit.xml").find("significantly below the baseline"), std::string::npos);
  fs::remove_all(ok);
  fs::remove_all(bad);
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

}  // namespace
}  // namespace omniumi::app
