// omniumi kinematics on third-party URDFs agrees with an independent tree-walk FK.
#include <gtest/gtest.h>

#include <map>
#include <nlohmann/json.hpp>

#include "apps/cli_harness.h"
#include "common/urdf_fk.h"

namespace omniumi::app {
namespace {

const std::string kFixtures = std::string(OMNIUMI_SOURCE_DIR) + "/tests/fixtures/urdf/";

using Out = testing::CliResult;

Out Kin(const std::vector<std::string>& extra) {
  std::vector<std::string> args = {"kinematics"};
  args.insert(args.end(), extra.begin(), extra.end());
  return testing::RunCliCaptured(args);
}

struct Case {
  std::string file, base, tip;
  std::vector<std::string> joints;  // the names --q fills, in order
  std::vector<double> q;
};

class KinematicsCli : public ::testing::TestWithParam<Case> {};

TEST_P(KinematicsCli, PoseAndJacobianAgreeWithIndependentFk) {
  const Case& c = GetParam();
  std::string qs;
  for (double v : c.q) qs += (qs.empty() ? "" : ",") + std::to_string(v);
  const Out r = Kin({"--urdf", c.file, "--base", c.base, "--tip", c.tip, "--q", qs, "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["joints"].get<std::vector<std::string>>(), c.joints);
  const auto urdf = urdf::parseURDFFile(c.file);
  auto fk = [&](const std::vector<double>& q) {
    std::map<std::string, double> by_name;
    for (size_t i = 0; i < q.size(); ++i) by_name[c.joints[i]] = std::stod(std::to_string(q[i]));
    return control::testing::IndependentFk(*urdf, c.base, c.tip, by_name);
  };
  const Eigen::Isometry3d T = fk(c.q);
  for (size_t row = 0; row < 4; ++row) {
    for (size_t col = 0; col < 4; ++col) {
      EXPECT_NEAR(j["pose"][row][col].get<double>(),
                  T(static_cast<int>(row), static_cast<int>(col)), 1e-9);
    }
  }
  // Jacobian columns by central differences of the independent FK.
  const double h = 1e-6;
  for (size_t i = 0; i < c.q.size(); ++i) {
    auto qp = c.q, qm = c.q;
    qp[i] += h;
    qm[i] -= h;
    const Eigen::Vector3d v = (fk(qp).translation() - fk(qm).translation()) / (2 * h);
    for (size_t k = 0; k < 3; ++k)
      EXPECT_NEAR(j["jacobian"][k][i].get<double>(), v[static_cast<int>(k)], 1e-6);
  }
  EXPECT_EQ(j["gravity_torques"].size(), c.q.size());
}

INSTANTIATE_TEST_SUITE_P(
    Fixtures, KinematicsCli,
    ::testing::Values(
        Case{kFixtures + "iiwa14_primitive_collision.urdf",
             "base",
             "iiwa_link_ee",
             {"iiwa_joint_1", "iiwa_joint_2", "iiwa_joint_3", "iiwa_joint_4", "iiwa_joint_5",
              "iiwa_joint_6", "iiwa_joint_7"},
             {0.3, -0.5, 0.2, 1.1, -0.4, 0.7, 0.1}},
        // Mimic and prismatic: panda_finger_joint2 mimics panda_finger_joint1 (off this chain).
        Case{kFixtures + "panda.urdf",
             "panda_link0",
             "panda_rightfinger",
             {"panda_joint1", "panda_joint2", "panda_joint3", "panda_joint4", "panda_joint5",
              "panda_joint6", "panda_joint7", "panda_finger_joint1"},
             {0.1, -0.3, 0.2, -2.0, 0.3, 1.8, 0.5, 0.02}},
        Case{
            kFixtures + "panda.urdf",
            "panda_link3",
            "panda_leftfinger",
            {"panda_joint4", "panda_joint5", "panda_joint6", "panda_joint7", "panda_finger_joint1"},
            {-1.5, 0.2, 1.0, -0.4, 0.03}}),
    [](const auto& p) { return p.param.base + "_to_" + p.param.tip; });

TEST(KinematicsCliErrors, WrongNumberOfValuesNamesTheJoints) {
  const Out r = Kin({"--urdf", kFixtures + "panda.urdf", "--base", "panda_link0", "--tip",
                     "panda_hand", "--q", "0,0"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--q: expected 7 values"), std::string::npos) << r.err;
}

TEST(KinematicsCliErrors, UnknownLinkAndMissingFile) {
  EXPECT_EQ(Kin({"--urdf", kFixtures + "panda.urdf", "--base", "panda_link0", "--tip", "nope",
                 "--q", "0"})
                .code,
            2);
  const Out r = Kin({"--urdf", "/no/such.urdf", "--base", "a", "--tip", "b", "--q", "0"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("/no/such.urdf"), std::string::npos);
}

TEST(KinematicsCliErrors, NonNumericQ) {
  EXPECT_EQ(Kin({"--urdf", kFixtures + "panda.urdf", "--base", "panda_link0", "--tip", "panda_hand",
                 "--q", "a,b"})
                .code,
            2);
}

TEST(KinematicsCliText, PrintsPoseJacobianAndGravity) {
  const Out r = Kin({"--urdf", std::string(OMNIUMI_SOURCE_DIR) + "/models/arm/fr3.urdf", "--base",
                     "fr3_link0", "--tip", "fr3_link8", "--q", "0,-0.785,0,-2.356,0,1.571,0.785"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("tip pose"), std::string::npos);
  EXPECT_NE(r.out.find("geometric Jacobian (6x7"), std::string::npos);
  EXPECT_NE(r.out.find("gravity torques"), std::string::npos);
}

}  // namespace
}  // namespace omniumi::app
