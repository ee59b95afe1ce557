#include "sim/scene_config.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include <unistd.h>

#include "common/mujoco_test.h"
#include "core/status.h"
#include "sim/scene.h"
#include "sim/twin.h"

namespace omniumi::sim {
namespace {

namespace fs = std::filesystem;
const std::string kScenes = std::string(OMNIUMI_SOURCE_DIR) + "/scenes/";

// Writes a variant of scenes/arm_home.yaml into the scenes folder's temp copy (relative paths
// keep resolving) and returns the error message of loading it.
class BadSceneConfig : public testing::MujocoTest {
 protected:
  void SetUp() override {
    MujocoTest::SetUp();
    dir_ = fs::path(::testing::TempDir()) / ("scene_cfg_" + std::to_string(::getpid()));
    fs::create_directories(dir_ / "scenes");
    fs::create_directories(dir_ / "models");
    fs::copy(std::string(OMNIUMI_SOURCE_DIR) + "/models", dir_ / "models",
             fs::copy_options::recursive | fs::copy_options::overwrite_existing);
    fs::copy(kScenes, dir_ / "scenes",
             fs::copy_options::recursive | fs::copy_options::overwrite_existing);
    std::ifstream in(kScenes + "arm_home.yaml");
    base_.assign(std::istreambuf_iterator<char>(in), {});
  }
  void TearDown() override {
    fs::remove_all(dir_);
    MujocoTest::TearDown();
  }
  std::string ErrorOf(const std::string& yaml) {
    const std::string path = (dir_ / "scenes" / "variant.yaml").string();
    std::ofstream(path) << yaml;
    try {
      const SceneConfig c = LoadSceneConfig(path);
      Twin twin(c, Twin::Options::WithSeed(0));
    } catch (const core::UserError& e) {
      return e.what();
    }
    return "";
  }
  std::string Replace(const std::string& from, const std::string& to) const {
    const size_t at = base_.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    std::string s = base_;
    return s.replace(at, from.size(), to);
  }
  fs::path dir_;
  std::string base_;
};

TEST_F(BadSceneConfig, TheUnmodifiedCopyLoads) { EXPECT_EQ(ErrorOf(base_), ""); }

TEST_F(BadSceneConfig, UnknownKeyIsNamed) {
  const auto msg = ErrorOf(
      Replace("  rate_hz: 1000\n  flange_site", "  rate_hz: 1000\n  stifness: 3\n  flange_site"));
  EXPECT_NE(msg.find("variant.yaml: arm.stifness: unknown key"), std::string::npos) << msg;
}

TEST_F(BadSceneConfig, ComplexKeyIsNamed) {
  const auto msg = ErrorOf(Replace("  rate_hz: 1000\n  flange_site",
                                   "  rate_hz: 1000\n  ? [a, b]\n  : 3\n  flange_site"));
  EXPECT_NE(msg.find("variant.yaml: arm: a key that is a list or a mapping"), std::string::npos)
      << msg;
}

TEST_F(BadSceneConfig, MissingFieldIsNamed) {
  const auto msg = ErrorOf(Replace("  base_link: fr3_link0\n", ""));
  EXPECT_NE(msg.find("arm.base_link: missing required field"), std::string::npos) << msg;
}

TEST_F(BadSceneConfig, WrongLengthIsNamed) {
  const auto msg =
      ErrorOf(Replace("stiffness: [600, 600, 600, 600, 250, 150, 50]", "stiffness: [600, 600]"));
  EXPECT_NE(msg.find("arm.stiffness: expected 7 numbers, got 2"), std::string::npos) << msg;
}

TEST_F(BadSceneConfig, NegativeAndNonNumericValuesAreNamed) {
  EXPECT_NE(
      ErrorOf(Replace("damping: [50,", "damping: [-50,")).find("arm.damping: entry 0 must be >= 0"),
      std::string::npos);
  EXPECT_NE(ErrorOf(Replace("kp: 0.5", "kp: fast")).find("gripper.kp: expected a finite number"),
            std::string::npos);
}

TEST_F(BadSceneConfig, MalformedYamlGivesTheLine) {
  const auto msg = ErrorOf("mjcf: arm_home.xml\narm: [unclosed\n");
  EXPECT_NE(msg.find("invalid YAML"), std::string::npos) << msg;
  EXPECT_NE(msg.find("line"), std::string::npos) << msg;
}

TEST_F(BadSceneConfig, MissingFilesAreNamed) {
  EXPECT_NE(
      ErrorOf(Replace("mjcf: arm_home.xml", "mjcf: nothere.xml")).find("mjcf: file not found"),
      std::string::npos);
  EXPECT_NE(ErrorOf(Replace("urdf: ../models/arm/fr3.urdf", "urdf: ../models/arm/none.urdf"))
                .find("arm.urdf: file not found"),
            std::string::npos);
}

TEST_F(BadSceneConfig, NamesThatAreNotInTheModelAreNamed) {
  EXPECT_NE(ErrorOf(Replace("tip_link: fr3_link8", "tip_link: fr3_hand"))
                .find("no link named 'fr3_hand'"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Replace("fr3_motor7]", "fr3_motor9]")).find("no actuator named 'fr3_motor9'"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Replace("keyframe: home", "keyframe: away")).find("no keyframe named 'away'"),
            std::string::npos);
}

TEST_F(BadSceneConfig, GripperTransmissionMustMatchTheMjcf) {
  std::ofstream(dir_ / "models/gripper/gripper.yaml")
      << "k_tau: 0.2\nr_g: 0.02\nwidth_open: 0.076\nmax_current: 2.5\n";
  const auto msg = ErrorOf(base_);
  EXPECT_NE(msg.find("does not match the MJCF motor gear"), std::string::npos) << msg;
}

class SceneLookup : public testing::MujocoTest {};

TEST_F(SceneLookup, UnknownNameListsTheAvailableScenes) {
  try {
    (void)ResolveScene("arm_hmoe");
    FAIL();
  } catch (const core::UserError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("unknown scene 'arm_hmoe' (available: arm_home, "), std::string::npos)
        << msg;
    EXPECT_NE(msg.find("handheld_free"), std::string::npos) << msg;
  }
}

}  // namespace
}  // namespace omniumi::sim

namespace omniumi::sim {
namespace {

class BilateralConfig : public testing::MujocoTest {};

TEST_F(BilateralConfig, LoadsTheShippedFileAndRejectsTypos) {
  const std::string path = std::string(OMNIUMI_SOURCE_DIR) + "/models/gripper/bilateral.yaml";
  const auto spec = LoadBilateralSpec(path);
  EXPECT_DOUBLE_EQ(spec.a, 5.0);
  EXPECT_DOUBLE_EQ(spec.b, 10.0);
  const std::string bad = ::testing::TempDir() + "/bilateral_bad.yaml";
  std::ifstream in(path);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  std::ofstream(bad) << text << "kpp: 3\n";
  try {
    (void)LoadBilateralSpec(bad);
    FAIL();
  } catch (const core::UserError& e) {
    EXPECT_NE(std::string(e.what()).find("kpp: unknown key"), std::string::npos) << e.what();
  }
  std::ofstream(bad) << "kp: 0.5\n";
  EXPECT_THROW((void)LoadBilateralSpec(bad), core::UserError);  // missing fields
}

}  // namespace
}  // namespace omniumi::sim
