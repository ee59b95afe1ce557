// omniumi run --task: the JSON contract, and one-line exit-2 errors for bad names and params.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "apps/cli_harness.h"

namespace omniumi::app {
namespace {

namespace fs = std::filesystem;

using Result = testing::CliResult;

Result Cli(const std::vector<std::string>& args) { return testing::RunCliCaptured(args); }

void ExpectUserError(const Result& r, const std::string& needle) {
  testing::ExpectOneLineUserError(r, needle);
}

TEST(TaskCli, WritesTheEpisodeJson) {
  const std::string out = ::testing::TempDir() + "/episode_" + std::to_string(::getpid()) + ".json";
  const Result r = Cli({"run", "--task", "bottle_pick_place", "--policy", "ref-grasp-force",
                        "--seed", "2", "--param", "mass_spread=0", "--json", out});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("SUCCESS (placed)"), std::string::npos) << r.out;
  std::ifstream in(out);
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["task"], "bottle_pick_place");
  EXPECT_EQ(j["policy"], "ref-grasp-force");
  EXPECT_EQ(j["seed"], 2);
  EXPECT_EQ(j["success"], true);
  EXPECT_EQ(j["outcome"], "placed");
  EXPECT_TRUE(j["reason"].is_string());
  for (const char* k : {"slip_m", "in_tray", "mean_pad_force_N", "bottle_mass_kg"})
    EXPECT_TRUE(j["metrics"].contains(k)) << k;
  EXPECT_DOUBLE_EQ(j["metrics"]["bottle_mass_kg"].get<double>(), 0.57);  // spread 0
  fs::remove(out);
}

// perf episode: the JSON contract; frames rendered only when read unless asked for every frame;
// warm and on the plain render path, the same episode.
TEST(TaskCli, PerfEpisodeTimesStagesAgainstTheBarePhysics) {
  const std::string out = ::testing::TempDir() + "/perf_" + std::to_string(::getpid()) + ".json";
  for (const bool every : {false, true}) {
    std::vector<std::string> args = {
        "perf",   "episode", "--task", "bottle_pick_place", "--policy", "ref-no-grasp-force",
        "--json", out};
    if (every) args.emplace_back("--render-every-frame");
    const Result r = Cli(args);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("ratio = wall / bare physics"), std::string::npos) << r.out;
    std::ifstream in(out);
    const auto j = nlohmann::json::parse(in);
    ASSERT_EQ(j["episodes"].size(), 1u);
    const auto& e = j["episodes"][0];
    EXPECT_EQ(e["policy"], "ref-no-grasp-force");
    EXPECT_EQ(j["render_every_frame"], every);
    const double sim = e["sim_seconds"], wall = e["wall_seconds"];
    EXPECT_NEAR(e["ticks"].get<double>(), 1000.0 * (sim + 0.5), 2.0);  // settling included
    EXPECT_GT(e["bare_physics_seconds"].get<double>(), 0.0);
    double sum = 0.0;
    for (const char* k : {"physics", "sensing", "control", "rendering", "image_noise", "monitor",
                          "policy", "setup", "video"}) {
      EXPECT_GE(e["stage_seconds"][k].get<double>(), 0.0) << k;
      sum += e["stage_seconds"][k].get<double>();
    }
    EXPECT_GT(e["stage_seconds"]["physics"].get<double>(), 0.0);
    EXPECT_LE(sum, wall * 1.001);
    EXPECT_NEAR(sum + e["stage_seconds"]["other"].get<double>(), wall, 1e-6);
    const long taken = e["frames_taken"], rendered = e["frames_rendered"];
    EXPECT_NEAR(static_cast<double>(taken), 30.0 * (sim + 0.5), 3.0);  // the depth camera, 30 Hz
    if (every) {
      EXPECT_EQ(rendered, taken);
    } else {
      EXPECT_GE(rendered, 1);  // the policy locates the bottle in one depth frame
      EXPECT_LT(rendered, 5);
    }
  }
  const auto episode = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = {
        "perf",   "episode", "--task", "bottle_pick_place", "--policy", "ref-no-grasp-force",
        "--json", out};
    args.insert(args.end(), extra.begin(), extra.end());
    const Result r = Cli(args);
    EXPECT_EQ(r.code, 0) << r.err;
    std::ifstream in(out);
    return nlohmann::json::parse(in);
  };
  const auto cold = episode({});
  const auto warm = episode({"--warm", "--plain-rendering"});
  EXPECT_EQ(cold["warm"], false);
  EXPECT_EQ(cold["plain_rendering"], false);
  EXPECT_EQ(warm["warm"], true);
  EXPECT_EQ(warm["plain_rendering"], true);
  for (const char* k : {"success", "sim_seconds", "ticks", "frames_taken", "frames_rendered"})
    EXPECT_EQ(warm["episodes"][0][k], cold["episodes"][0][k]) << k;
  fs::remove(out);
  ExpectUserError(Cli({"perf", "episode", "--policy", "ref-grasp-force"}), "--task");
  ExpectUserError(Cli({"perf", "episode", "--task", "juggle"}), "juggle");
  ExpectUserError(
      Cli({"perf", "episode", "--task", "whiteboard_erase", "--policy", "ref-grasp-force"}),
      "ref-grasp-force");
}

TEST(TaskCli, BadNamesAndParamsAreOneLineErrors) {
  ExpectUserError(Cli({"run", "--task", "juggle", "--policy", "ref-grasp-force"}), "juggle");
  ExpectUserError(Cli({"run", "--task", "bottle_pick_place", "--policy", "ref-x"}), "ref-x");
  ExpectUserError(Cli({"run", "--task", "bottle_pick_place"}), "--policy");
  ExpectUserError(Cli({"run", "--task", "bottle_pick_place", "--policy", "ref-grasp-force",
                       "--param", "wobble=1"}),
                  "wobble");
  ExpectUserError(Cli({"run", "--task", "bottle_pick_place", "--policy", "ref-grasp-force",
                       "--param", "mass_kg=lots"}),
                  "mass_kg");
  // Policy parameters: a known key out of range, and an unknown key lists both kinds.
  ExpectUserError(Cli({"run", "--task", "bottle_pick_place", "--policy", "ref-grasp-force",
                       "--param", "grasp_force_N=500"}),
                  "grasp_force_N");
  ExpectUserError(Cli({"run", "--task", "bottle_pick_place", "--policy", "ref-grasp-force",
                       "--param", "wobble=1"}),
                  "policy ref-grasp-force has: grasp_force_N");
  ExpectUserError(Cli({"run", "--task", "bottle_pick_place", "--policy", "ref-grasp-force",
                       "--scene", "arm_home"}),
                  "--scene");
  ExpectUserError(
      Cli({"run", "--policy", "ref-grasp-force", "--scene", "arm_home", "--seconds", "1"}),
      "--task");
  ExpectUserError(Cli({"run"}), "--task");
}

TEST(TaskCli, ListShowsTasksPoliciesAndParameterKeys) {
  const Result r = Cli({"list"});
  ASSERT_EQ(r.code, 0);
  for (const char* s : {"bottle_pick_place", "ref-grasp-force", "ref-no-grasp-force",
                        "slip_threshold_m", "friction_min"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s;
}

}  // namespace
}  // namespace omniumi::app
