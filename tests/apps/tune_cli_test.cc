// omniumi tune from the CLI: the output files, identical convergence CSVs for the same seed, the
// best gains loading back through --gains, and one-line exit-2 errors for bad input.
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
using Result = testing::CliResult;

Result Cli(const std::vector<std::string>& args) { return testing::RunCliCaptured(args); }

std::string Slurp(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string TempDir(const std::string& name) {
  return ::testing::TempDir() + "/" + name + "_" + std::to_string(::getpid());
}

TEST(TuneCli, WritesItsFilesAndTheSameSeedGivesTheSameCsv) {
  const std::string a = TempDir("tune_a"), b = TempDir("tune_b");
  for (const auto& dir : {a, b}) {
    const Result r = Cli({"tune", "--problem", "bilateral_gripper", "--algorithm", "crs2",
                          "--budget", "6", "--seed", "7", "--threads", "2", "--out", dir});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("tune:   6/6"), std::string::npos) << r.err;  // progress per evaluation
  }
  const std::string csv = Slurp(fs::path(a) / "convergence.csv");
  EXPECT_EQ(csv, Slurp(fs::path(b) / "convergence.csv"));
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 7);  // header + 6 evaluations
  EXPECT_EQ(csv.rfind("evaluation,kp,kd,a,b_l,objective,best_objective", 0), 0u) << csv;
  const auto j = nlohmann::json::parse(Slurp(fs::path(a) / "summary.json"));
  for (const char* k :
       {"problem", "objective_initial", "objective_best", "heldout_initial", "heldout_best"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j["problem"], "bilateral_gripper");
  EXPECT_LE(j["objective_best"].get<double>(), j["objective_initial"].get<double>());
  EXPECT_GT(fs::file_size(fs::path(a) / "convergence.png"), 10000u);
  // A different optimiser seed takes another path (CRS2 is randomised).
  const std::string c = TempDir("tune_c");
  ASSERT_EQ(Cli({"tune", "--problem", "bilateral_gripper", "--algorithm", "crs2", "--budget", "6",
                 "--seed", "8", "--no-plot", "--out", c})
                .code,
            0);
  EXPECT_NE(Slurp(fs::path(c) / "convergence.csv"), csv);
  // best.yaml is a gains file: it loads where gains load.
  const std::string best = (fs::path(a) / "best.yaml").string();
  EXPECT_NE(Slurp(best).find("bilateral:"), std::string::npos);
  const Result run =
      Cli({"run", "--scene", "handheld_block", "--seconds", "0.05", "--gains", best});
  EXPECT_EQ(run.code, 0) << run.err;
  for (const auto& dir : {a, b, c}) fs::remove_all(dir);
}

TEST(TuneCli, GainsChangeWhatATaskEpisodeDoes) {
  const std::string dir = TempDir("gains_run");
  fs::create_directories(dir);
  const std::string soft = dir + "/soft.yaml";
  std::ofstream(soft) << "virtual_target: {k_min: 150, k_max: 300}\nhybrid: {damping_ratio: 0.5}\n";
  std::vector<nlohmann::json> results;
  for (const std::string& gains : {std::string(), soft}) {
    std::vector<std::string> args = {"run",      "--task",          "bottle_pick_place",
                                     "--policy", "ref-grasp-force", "--seed",
                                     "1",        "--json",          dir + "/r.json"};
    if (!gains.empty()) args.insert(args.end(), {"--gains", gains});
    const Result r = Cli(args);
    ASSERT_EQ(r.code, 0) << r.err;
    results.push_back(nlohmann::json::parse(Slurp(dir + "/r.json")));
  }
  EXPECT_FALSE(results[0].contains("gains"));
  EXPECT_EQ(results[1]["gains"], soft);
  EXPECT_NE(results[0]["metrics"].dump(), results[1]["metrics"].dump());
  fs::remove_all(dir);
}

// --device: the gains are tuned on a fitted device (a twin: section), which best.yaml carries;
// a file without one is refused.
TEST(TuneCli, TunesForAFittedDevice) {
  const std::string dir = TempDir("tune_device");
  fs::create_directories(dir);
  const std::string device = dir + "/device.yaml";
  std::ofstream(device) << "twin:\n  gripper: {k_tau: 0.3, coulomb_N: 0.2}\n";
  std::vector<double> objective;
  for (const bool with : {false, true}) {
    std::vector<std::string> args = {
        "tune", "--problem", "bilateral_gripper",       "--budget", "1", "--no-plot", "--threads",
        "2",    "--out",     dir + (with ? "/d" : "/n")};
    if (with) args.insert(args.end(), {"--device", device});
    const Result r = Cli(args);
    ASSERT_EQ(r.code, 0) << r.err;
    const auto j = nlohmann::json::parse(Slurp(dir + (with ? "/d" : "/n") + "/summary.json"));
    objective.push_back(j["objective_initial"].get<double>());
    const std::string best = Slurp(dir + (with ? "/d" : "/n") + "/best.yaml");
    EXPECT_EQ(best.find("twin:") != std::string::npos, with) << best;
    if (with) {
      EXPECT_NE(best.find("k_tau: 0.3"), std::string::npos) << best;
    }
  }
  EXPECT_NE(objective[0], objective[1]);  // the same gains score differently on this device
  const std::string plain = dir + "/plain.yaml";
  std::ofstream(plain) << "bilateral: {kp: 0.5}\n";
  testing::ExpectOneLineUserError(
      Cli({"tune", "--problem", "bilateral_gripper", "--device", plain, "--out", dir + "/x"}),
      "no twin: section");
  testing::ExpectOneLineUserError(Cli({"tune", "--problem", "bilateral_gripper", "--device",
                                       dir + "/missing.yaml", "--out", dir + "/x"}),
                                  "missing.yaml");
  fs::remove_all(dir);
}

TEST(TuneCli, BadInputIsAOneLineError) {
  const std::string out = TempDir("tune_bad");
  testing::ExpectOneLineUserError(Cli({"tune", "--out", out}), "--problem");
  testing::ExpectOneLineUserError(Cli({"tune", "--problem", "juggling", "--out", out}), "juggling");
  testing::ExpectOneLineUserError(
      Cli({"tune", "--problem", "bilateral_gripper", "--algorithm", "newton", "--out", out}),
      "newton");
  testing::ExpectOneLineUserError(Cli({"tune", "--problem", "bilateral_gripper"}), "--out");
  testing::ExpectOneLineUserError(
      Cli({"tune", "--problem", "bilateral_gripper", "--budget", "0", "--out", out}), "--budget");
  EXPECT_FALSE(fs::exists(out));  // nothing written for a run that never started
  const std::string bad = TempDir("bad_gains") + ".yaml";
  std::ofstream(bad) << "hybrid: {joint_stiffness: [1, 2]}\n";
  testing::ExpectOneLineUserError(Cli({"run", "--scene", "arm_home", "--controller", "hybrid",
                                       "--seconds", "0.01", "--gains", bad}),
                                  "joint_stiffness");
  std::ofstream(bad) << "virtual_target: {k_mx: 3}\n";
  testing::ExpectOneLineUserError(Cli({"bench", "--suite", "ci", "--gains", bad, "--out", out}),
                                  "k_mx");
  fs::remove(bad);
  const Result list = Cli({"tune", "--list"});
  EXPECT_EQ(list.code, 0);
  for (const char* s :
       {"whiteboard_schedule", "bilateral_gripper", "joint_impedance", "bobyqa", "reflection"})
    EXPECT_NE(list.out.find(s), std::string::npos) << s;
}

}  // namespace
}  // namespace omniumi::app
