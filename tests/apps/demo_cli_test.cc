// omniumi demo-quality and demo-stats from the CLI: their files and plots, and one-line errors.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "apps/cli_harness.h"

namespace omniumi::app {
namespace {

namespace fs = std::filesystem;

TEST(DemoQualityCli, WritesTheSummaryTableAndNonEmptyPlots) {
  const std::string out = ::testing::TempDir() + "/dq_" + std::to_string(::getpid());
  const auto r = testing::RunCliCaptured(
      {"demo-quality", "--seeds", "1", "--ablation-seeds", "1", "--threads", "2", "--out", out});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("| omniumi |"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("demonstrations"), std::string::npos);  // progress
  std::ifstream in(fs::path(out) / "summary.json");
  const auto j = nlohmann::json::parse(in);
  for (const char* s : {"teleop", "omniumi"})
    for (const char* c : {"grasp_force", "fz", "tactile"}) {
      EXPECT_TRUE(j["dtw_to_human"][s][c].is_number()) << s << c;
      EXPECT_TRUE(j["rmse_to_human"][s][c].is_number()) << s << c;
    }
  for (const char* g : {"a", "visual_delay_s", "embodiment"})
    EXPECT_TRUE(j["ablations"].contains(g)) << g;
  for (const char* f : {"signals.png", "distances.png", "ablations.png"})
    EXPECT_GT(fs::file_size(fs::path(out) / f), 10000u) << f;
  for (const char* f : {"summary.md", "per_seed.csv", "traces.csv"})
    EXPECT_GT(fs::file_size(fs::path(out) / f), 100u) << f;
  fs::remove_all(out);
}

TEST(DemoQualityCli, BadFlagsAreOneLineErrors) {
  testing::ExpectOneLineUserError(testing::RunCliCaptured({"demo-quality", "--seeds", "1"}),
                                  "--out");
  testing::ExpectOneLineUserError(
      testing::RunCliCaptured({"demo-quality", "--seeds", "0", "--out", "/tmp/x"}), "--seeds");
  testing::ExpectOneLineUserError(
      testing::RunCliCaptured({"demo-quality", "--out", "/proc/no/such/dir"}), "--out");
}

// demo-stats refuses seeds a suite evaluates (the paper suite's 0..49 here), names the file it
// cannot check, and writes a file that --check then accepts: one episode per task, on training
// seeds.
TEST(DemoStatsCli, RefusesEvaluationSeedsAndChecksWhatItWrote) {
  const auto overlap = testing::RunCliCaptured({"demo-stats", "--seed", "40", "--episodes", "3"});
  testing::ExpectOneLineUserError(overlap, "overlap suite 'paper'");
  testing::ExpectOneLineUserError(
      testing::RunCliCaptured({"demo-stats", "--check", "/no/such/stats.yaml"}), "--check");
  testing::ExpectOneLineUserError(
      testing::RunCliCaptured({"demo-stats", "--seed", "800000", "--check", "x.yaml"}), "--seed");

  const std::string out = ::testing::TempDir() + "/ds_" + std::to_string(::getpid()) + ".yaml";
  const auto r = testing::RunCliCaptured(
      {"demo-stats", "--seed", "800100", "--episodes", "1", "--threads", "2", "--out", out});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("cup_release_opening_m"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("3/3 demonstrations"), std::string::npos) << r.err;  // progress
  const auto same = testing::RunCliCaptured({"demo-stats", "--check", out, "--threads", "1"});
  EXPECT_EQ(same.code, 0) << same.out << same.err;
  EXPECT_NE(same.out.find("every statistic matches"), std::string::npos) << same.out;

  // A value changed by hand is found (exit 1, naming the remaking command).
  std::string text;
  {
    std::ifstream in(out);
    std::stringstream ss;
    ss << in.rdbuf();
    text = ss.str();
  }
  const std::string key = "whiteboard_press_depth_m:";
  const auto at = text.find("value: ", text.find(key));
  ASSERT_NE(at, std::string::npos);
  text.replace(at, text.find('\n', at) - at, "value: 0.002");
  const auto hi = text.find("hi: ", at);
  text.replace(hi, text.find('\n', hi) - hi, "hi: 0.003");
  std::ofstream(out) << text;
  const auto edited = testing::RunCliCaptured({"demo-stats", "--check", out});
  EXPECT_EQ(edited.code, 1) << edited.out << edited.err;
  EXPECT_NE(edited.out.find("1 statistic(s) differ"), std::string::npos) << edited.out;
  EXPECT_NE(edited.out.find("omniumi demo-stats --seed 800100 --episodes 1"), std::string::npos);
  fs::remove(out);
}

}  // namespace
}  // namespace omniumi::app
