// The CLI's contract with users: every bad input gives one line naming the file or flag and the
// problem, exit code 2, no crash and no partial output file.
#include "apps/cli.h"
#include "apps/cli_harness.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace omniumi::app {
namespace {

namespace fs = std::filesystem;
const std::string kRoot = OMNIUMI_SOURCE_DIR;

using Result = testing::CliResult;
using testing::RunCliCaptured;

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) / ("cli_" + std::to_string(::getpid()));
    fs::create_directories(dir_ / "scenes");
    fs::copy(kRoot + "/models", dir_ / "models", fs::copy_options::recursive);
    fs::copy(kRoot + "/scenes", dir_ / "scenes", fs::copy_options::recursive);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string File(const std::string& rel, const std::string& text) {
    const auto p = dir_ / rel;
    std::ofstream(p) << text;
    return p.string();
  }
  // One line on stderr, exit code 2, mentioning `needle`, and nothing written to log.csv.
  void ExpectUserError(const Result& r, const std::string& needle) {
    testing::ExpectOneLineUserError(r, needle);
    for (const auto& e : fs::directory_iterator(dir_)) {
      EXPECT_EQ(e.path().filename().string().rfind("log.csv", 0), std::string::npos)
          << "left " << e.path();
    }
  }
  std::string Log() const { return (dir_ / "log.csv").string(); }
  fs::path dir_;
};

TEST_F(Cli, HelpOnEverySubcommand) {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"--help"}, {"run", "--help"}, {"list", "--help"}}) {
    const Result r = RunCliCaptured(args);
    EXPECT_EQ(r.code, 0);
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << r.out;
  }
}

TEST_F(Cli, VersionIncludesMujoco) {
  const Result r = RunCliCaptured({"--version"});
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("MuJoCo 2.2"), std::string::npos) << r.out;
}

TEST_F(Cli, ListShowsScenes) {
  const Result r = RunCliCaptured({"list"});
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("arm_home"), std::string::npos);
  EXPECT_NE(r.out.find("handheld_free"), std::string::npos);
}

TEST_F(Cli, RunWritesTheLogAtomicallyAndReportsRealTimeFactor) {
  const Result r =
      RunCliCaptured({"run", "--scene", "handheld_free", "--seconds", "0.2", "--log", Log()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("real-time factor"), std::string::npos);
  std::ifstream in(Log());
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("time,qpos0", 0), 0u);
  int rows = 0;
  for (std::string line; std::getline(in, line);) ++rows;
  EXPECT_EQ(rows, 201);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator{}),
            3);  // log + models + scenes
}

TEST_F(Cli, UnknownSceneName) {
  ExpectUserError(RunCliCaptured({"run", "--scene", "nope", "--seconds", "1", "--log", Log()}),
                  "unknown scene 'nope'");
}

TEST_F(Cli, MissingMjcfFile) {
  ExpectUserError(RunCliCaptured({"run", "--scene", (dir_ / "missing.xml").string(), "--seconds",
                                  "1", "--log", Log()}),
                  "missing.xml: model file not found");
}

TEST_F(Cli, MalformedMjcf) {
  const auto p = File("scenes/broken.xml", "<mujoco><worldbody><body></worldbody>");
  ExpectUserError(RunCliCaptured({"run", "--scene", p, "--seconds", "1", "--log", Log()}),
                  "broken.xml: ");
}

TEST_F(Cli, MjcfThatDoesNotCompile) {
  const auto p = File("scenes/bad.xml",
                      "<mujoco><worldbody><geom type='sphere' size='-1'/></worldbody></mujoco>");
  ExpectUserError(RunCliCaptured({"run", "--scene", p, "--seconds", "1", "--log", Log()}),
                  "bad.xml: ");
}

TEST_F(Cli, MissingUrdf) {
  std::ifstream in(dir_ / "scenes/arm_home.yaml");
  std::string y((std::istreambuf_iterator<char>(in)), {});
  y.replace(y.find("fr3.urdf"), 8, "gone.urdf");
  ExpectUserError(RunCliCaptured({"run", "--scene", File("scenes/v.yaml", y), "--seconds", "1",
                                  "--log", Log()}),
                  "arm.urdf: file not found");
}

TEST_F(Cli, MalformedUrdf) {
  File("models/arm/fr3.urdf", "<robot name='x'><link name='fr3_link0'></robot>");
  ExpectUserError(RunCliCaptured({"run", "--scene", (dir_ / "scenes/arm_home.yaml").string(),
                                  "--seconds", "1", "--log", Log()}),
                  "fr3.urdf: invalid URDF");
}

TEST_F(Cli, MissingYaml) {
  ExpectUserError(RunCliCaptured({"run", "--scene", (dir_ / "scenes/none.yaml").string(),
                                  "--seconds", "1", "--log", Log()}),
                  "none.yaml: file not found");
}

TEST_F(Cli, MalformedYaml) {
  const auto p = File("scenes/m.yaml", "mjcf: arm_home.xml\narm: {urdf: [\n");
  ExpectUserError(RunCliCaptured({"run", "--scene", p, "--seconds", "1", "--log", Log()}),
                  "m.yaml: invalid YAML");
}

TEST_F(Cli, YamlWithUnknownKey) {
  const auto p = File("scenes/k.yaml", "mjcf: arm_home.xml\nkeyframe: home\nspeed: 3\n");
  ExpectUserError(RunCliCaptured({"run", "--scene", p, "--seconds", "1", "--log", Log()}),
                  "k.yaml: speed: unknown key");
}

TEST_F(Cli, NegativeDuration) {
  ExpectUserError(RunCliCaptured({"run", "--scene", "arm_home", "--seconds", "-1", "--log", Log()}),
                  "--seconds");
}

TEST_F(Cli, NonNumericDuration) {
  ExpectUserError(
      RunCliCaptured({"run", "--scene", "arm_home", "--seconds", "five", "--log", Log()}),
      "--seconds");
}

TEST_F(Cli, NumericFlagsRejectNanInfinityAndOverflow) {
  using Args = std::vector<std::string>;
  const std::vector<std::pair<Args, std::string>> cases = {
      {{"run", "--scene", "arm_home", "--seconds", "nan"}, "'nan' is not a finite number"},
      {{"run", "--scene", "arm_home", "--seconds", "inf"}, "'inf' is not a finite number"},
      {{"run", "--scene", "arm_home", "--seconds", "1", "--seed", "99999999999999999999"},
       "out of range"},
      {{"run", "--scene", "arm_home", "--seconds", "1", "--seed", ""}, "empty value"},
      {{"run", "--scene", "arm_home", "--seconds", "1", "--seed", "-3"}, "negative"},
      {{"bench", "--suite", "ci", "--alpha", "nan"}, "--alpha"},
      {{"bench", "--suite", "ci", "--episodes", "9999999999"}, "--episodes"},
      {{"bench", "--suite", "ci", "--shard", "1/99999999999"}, "--shard"},
      {{"bench", "--suite", "ci", "--shard", "1/"}, "--shard"},
      {{"merge", "--alpha", "inf", "--out", (dir_ / "m").string(), (dir_ / "a").string()},
       "--alpha"},
      {{"merge", "--alpha", "2", "--out", (dir_ / "m").string(), (dir_ / "a").string()},
       "--alpha must be in (0, 0.5)"},
      {{"perf", "episode", "--seed", "1e999"}, "--seed"},
  };
  for (const auto& [args, needle] : cases) {
    SCOPED_TRACE(::testing::PrintToString(args));
    ExpectUserError(RunCliCaptured(args), needle);
  }
  EXPECT_FALSE(fs::exists(dir_ / "m"));
}

TEST_F(Cli, MissingRequiredFlag) {
  ExpectUserError(RunCliCaptured({"run", "--scene", "arm_home"}), "--seconds");
}

TEST_F(Cli, UnknownSubcommand) { ExpectUserError(RunCliCaptured({"fly"}), "fly"); }

TEST_F(Cli, LogInMissingDirectory) {
  ExpectUserError(RunCliCaptured({"run", "--scene", "arm_home", "--seconds", "1", "--log",
                                  (dir_ / "no/dir/log.csv").string()}),
                  "--log: directory");
}

}  // namespace
}  // namespace omniumi::app

namespace omniumi::app {
namespace {

TEST(CliController, SelectsTheExecutionPathPerRun) {
  const Result r = RunCliCaptured(
      {"run", "--scene", "arm_home", "--seconds", "0.5", "--controller", "cartesian"});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("arm controller: cartesian"), std::string::npos) << r.out;
  const Result bad =
      RunCliCaptured({"run", "--scene", "arm_home", "--seconds", "0.5", "--controller", "force"});
  EXPECT_EQ(bad.code, 2);
  const Result no_arm = RunCliCaptured(
      {"run", "--scene", "handheld_free", "--seconds", "0.5", "--controller", "hybrid"});
  EXPECT_EQ(no_arm.code, 2);
  EXPECT_NE(no_arm.err.find("has no arm"), std::string::npos);
}

}  // namespace
}  // namespace omniumi::app

namespace omniumi::app {
namespace {

TEST(CliCalibrateFt, WritesSummaryCsvAndPlot) {
  const fs::path out = fs::path(::testing::TempDir()) / ("calib_" + std::to_string(::getpid()));
  const Result r = RunCliCaptured(
      {"calibrate-ft", "--poses", "6", "--seconds-per-pose", "0.3", "--out", out.string()});
  ASSERT_EQ(r.code, 0) << r.err << r.out;
  EXPECT_NE(r.out.find("payload mass: true 0.6460 kg"), std::string::npos) << r.out;
  std::ifstream js(out / "summary.json");
  const std::string summary((std::istreambuf_iterator<char>(js)), {});
  for (const char* key : {"raw_spread_N", "compensated_spread_N", "mass_true_kg",
                          "mass_identified_kg", "com_true_m", "com_identified_m"}) {
    EXPECT_NE(summary.find(std::string("\"") + key + "\""), std::string::npos) << key;
  }
  EXPECT_GT(fs::file_size(out / "samples.csv"), 1000u);
  ASSERT_TRUE(fs::exists(out / "forces.png"));
  EXPECT_GT(fs::file_size(out / "forces.png"), 10000u);  // a real plot, not an empty file
  fs::remove_all(out);
}

TEST(CliCalibrateFt, BadFlagsAreUserErrors) {
  EXPECT_EQ(RunCliCaptured({"calibrate-ft", "--poses", "3", "--out", "/tmp/x"}).code, 2);
  EXPECT_EQ(RunCliCaptured({"calibrate-ft", "--seconds-per-pose", "-1", "--out", "/tmp/x"}).code,
            2);
  EXPECT_EQ(RunCliCaptured({"calibrate-ft"}).code, 2);
  EXPECT_EQ(RunCliCaptured({"calibrate-ft", "--out", "/proc/nope/dir"}).code, 2);
}

}  // namespace
}  // namespace omniumi::app

namespace omniumi::app {
namespace {

TEST(CliFitTactile, WritesALoadableEncoder) {
  const std::string out = ::testing::TempDir() + "/pca_cli_" + std::to_string(::getpid()) + ".txt";
  const Result r = RunCliCaptured({"fit-tactile", "--seconds", "4", "--dims", "8", "--out", out});
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream in(out);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "omniumi-tactile-pca 1 126 8");
  EXPECT_EQ(RunCliCaptured({"fit-tactile", "--dims", "0", "--out", out}).code, 2);
  EXPECT_EQ(RunCliCaptured({"fit-tactile", "--out", "/no/such/dir/p.txt"}).code, 2);
  fs::remove(out);
  // A directory for --out is refused before the recording, in one line, leaving nothing behind
  // (it was "internal error: cannot rename", exit 1, with DIR/.tmp.PID left).
  const fs::path dir = fs::path(::testing::TempDir()) / ("pca_dir_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  for (const std::string& arg : {dir.string(), dir.string() + "/", dir.string() + "/sub/"}) {
    testing::ExpectOneLineUserError(RunCliCaptured({"fit-tactile", "--out", arg}), "--out");
    EXPECT_TRUE(fs::is_empty(dir)) << arg;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace omniumi::app
