// omniumi demo-quality from the CLI: its files and plots, and one-line errors.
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

}  // namespace
}  // namespace omniumi::app
