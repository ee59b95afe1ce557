// omniumi protocol and omniumi calibrate from the CLI: the log and the hidden device file, the
// fit's output files loading back through --gains, and one-line exit-2 errors for bad input.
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

std::string TempDir(const std::string& name) {
  const std::string d = ::testing::TempDir() + "/" + name + "_" + std::to_string(::getpid());
  fs::create_directories(d);
  return d;
}

TEST(CalibCli, RecordsLogsFitsThemAndTheFitLoadsBack) {
  const std::string d = TempDir("calib");
  const std::string device = d + "/device.yaml", ft = d + "/ft.hdf5", free = d + "/free.hdf5";
  Result r = Cli({"protocol", "--name", "ft_static", "--random-device", "3", "--device-out", device,
                  "--out", ft});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(ft));
  EXPECT_NE(std::ifstream(device).peek(), EOF);
  r = Cli({"protocol", "--name", "gripper_free", "--device", device, "--out", free});
  ASSERT_EQ(r.code, 0) << r.err;
  // The sensors only (no replay fit): quick.
  const std::string spec = d + "/spec.yaml";
  std::ofstream(spec)
      << "params: {ft.bias_fz_N: {}, ft.noise_force_N: {}, motor_current.noise_A: {}}\n";
  const std::string out = d + "/fit";
  r = Cli({"calibrate", "--logs", ft, "--logs", free, "--heldout", ft, "--params", spec, "--out",
           out, "--no-plot"});
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : {"fitted.yaml", "summary.json", "convergence.csv", "streams_ft_static.csv",
                        "streams_gripper_free.csv"})
    EXPECT_TRUE(fs::exists(fs::path(out) / f)) << f;
  std::ifstream in(fs::path(out) / "summary.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["params"].size(), 3u);
  EXPECT_EQ(j["params"][0]["name"], "ft.bias_fz_N");
  // The fitted device runs a task.
  r = Cli({"run", "--task", "nested_cup_release", "--policy", "ref-tactile", "--seed", "1",
           "--gains", (fs::path(out) / "fitted.yaml").string()});
  EXPECT_EQ(r.code, 0) << r.err;
}

// A fit that does not explain its logs says so, writes its outputs and exits 1.
TEST(CalibCli, AFailedFitCheckIsExitCode1) {
  const std::string d = TempDir("calib_check");
  const std::string device = d + "/device.yaml", free = d + "/free.hdf5";
  std::ofstream(device) << "twin:\n  gripper: {k_tau: 0.15, viscous_Ns_per_m: 3.0}\n";
  Result r = Cli({"protocol", "--name", "gripper_free", "--device", device, "--out", free});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string spec = d + "/spec.yaml";
  std::ofstream(spec) << "params:\n  gripper.k_tau: {lo: 0.1, hi: 0.4, initial: 0.3}\n"
                         "  gripper.viscous_Ns_per_m: {lo: 0.5, hi: 8, initial: 1.0}\n"
                         "budget: 1\nrefine_iterations: 0\n";
  r = Cli({"calibrate", "--logs", free, "--params", spec, "--out", d + "/fit", "--no-plot"});
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.out.find("FIT CHECK FAILED"), std::string::npos) << r.out;
  std::ifstream in(fs::path(d) / "fit" / "summary.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_FALSE(j["fit_check"]["passed"].get<bool>());
  EXPECT_FALSE(j["params"][0]["identifiable"].get<bool>());
  EXPECT_TRUE(fs::exists(fs::path(d) / "fit" / "fitted.yaml"));
}

TEST(CalibCli, BadInputIsOneLineAndExitCode2) {
  const std::string d = TempDir("calib_bad");
  testing::ExpectOneLineUserError(Cli({"protocol", "--name", "press", "--out", d + "/x.hdf5"}),
                                  "unknown protocol 'press'");
  testing::ExpectOneLineUserError(
      Cli({"protocol", "--name", "ft_static", "--random-device", "1", "--out", d + "/x.hdf5"}),
      "--device-out");
  testing::ExpectOneLineUserError(
      Cli({"protocol", "--name", "ft_static", "--out", d + "/nodir/x.hdf5"}), "--out");
  EXPECT_FALSE(fs::exists(d + "/x.hdf5"));
  const std::string spec = d + "/spec.yaml";
  std::ofstream(spec) << "params: {ft.noise_force_N: {}}\n";
  testing::ExpectOneLineUserError(
      Cli({"calibrate", "--logs", d + "/none.hdf5", "--params", spec, "--out", d + "/o"}),
      "none.hdf5");
  std::ofstream(d + "/bad.yaml") << "params: {gripper.k_tau: {lo: 0.3, hi: 0.1}}\n";
  testing::ExpectOneLineUserError(Cli({"calibrate", "--logs", d + "/none.hdf5", "--params",
                                       d + "/bad.yaml", "--out", d + "/o"}),
                                  "must be below hi");
  EXPECT_FALSE(fs::exists(d + "/o/summary.json"));
}

}  // namespace
}  // namespace omniumi::app
