#include "control/robot_model.h"

#include <sys/stat.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>

#include "common/urdf_fk.h"
#include "control/kinematics.h"
#include "core/rng.h"
#include "core/status.h"

namespace omniumi::control {
namespace {

const std::string kFixtures = std::string(OMNIUMI_FIXTURES_DIR) + "/urdf/";
const std::string kArmUrdf = std::string(OMNIUMI_SOURCE_DIR) + "/models/arm/fr3.urdf";

struct ChainCase {
  std::string file, base, tip;
  int nq;
};

class FixtureChains : public ::testing::TestWithParam<ChainCase> {};

TEST_P(FixtureChains, ForwardKinematicsMatchesIndependentTreeWalk) {
  const ChainCase& c = GetParam();
  const RobotModel model = RobotModel::FromUrdfFile(c.file, c.base, c.tip);
  ASSERT_EQ(model.nq(), c.nq);
  const auto urdf = urdf::parseURDFFile(c.file);
  ASSERT_TRUE(urdf);
  KinematicsData data(model);
  core::Rng rng(11);
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::VectorXd q(model.nq());
    std::map<std::string, double> by_name;
    for (int i = 0; i < model.nq(); ++i) {
      const double lo = std::isfinite(model.q_lower()[i]) ? model.q_lower()[i] : -3.0;
      const double hi = std::isfinite(model.q_upper()[i]) ? model.q_upper()[i] : 3.0;
      q[i] = rng.Uniform(lo, hi);
      by_name[model.q_names()[static_cast<size_t>(i)]] = q[i];
    }
    ForwardKinematics(model, data, q);
    const Eigen::Isometry3d expected = testing::IndependentFk(*urdf, c.base, c.tip, by_name);
    EXPECT_LT((data.tip_pose.matrix() - expected.matrix()).cwiseAbs().maxCoeff(), 1e-12);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Urdf, FixtureChains,
    ::testing::Values(
        ChainCase{kFixtures + "iiwa14_primitive_collision.urdf", "base", "iiwa_link_ee", 7},
        ChainCase{kFixtures + "iiwa14_primitive_collision.urdf", "iiwa_link_2", "iiwa_link_5", 3},
        ChainCase{kFixtures + "panda.urdf", "panda_link0", "panda_hand", 7},
        ChainCase{kFixtures + "panda.urdf", "panda_link0", "panda_leftfinger", 8},
        // finger_joint2 mimics finger_joint1, which is off this chain: q is the master's value.
        ChainCase{kFixtures + "panda.urdf", "panda_link0", "panda_rightfinger", 8},
        ChainCase{kArmUrdf, "fr3_link0", "fr3_link8", 7}),
    [](const auto& p) { return p.param.base + "_to_" + p.param.tip; });

TEST(RobotModel, PandaFlangeAtZeroIsTheHandComputedPoint) {
  const RobotModel model =
      RobotModel::FromUrdfFile(kFixtures + "panda.urdf", "panda_link0", "panda_link8");
  KinematicsData data(model);
  ForwardKinematics(model, data, Eigen::VectorXd::Zero(7));
  // z: 0.333 + 0.316 + 0.384 - 0.107 (link7 z points down at q = 0); x: 0.0825 - 0.0825 + 0.088.
  EXPECT_LT((data.tip_pose.translation() - Eigen::Vector3d(0.088, 0, 0.926)).norm(), 1e-9);
  // Flange z points down, x forward (the file rounds pi/2 to 1.57079632679, hence 1e-9).
  EXPECT_LT((data.tip_pose.linear() - Eigen::Matrix3d(Eigen::Vector3d(1, -1, -1).asDiagonal()))
                .cwiseAbs()
                .maxCoeff(),
            1e-9);
}

TEST(RobotModel, MimicJointOnTheChainFollowsItsMaster) {
  const std::string xml = R"(<robot name="m">
    <link name="a"/><link name="b"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
    <link name="c"/>
    <joint name="j1" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
      <limit lower="-1" upper="1" effort="5" velocity="1"/></joint>
    <joint name="j2" type="revolute"><parent link="b"/><child link="c"/><origin xyz="1 0 0"/><axis xyz="0 0 1"/>
      <limit lower="-2" upper="2" effort="5" velocity="1"/><mimic joint="j1" multiplier="2" offset="0.1"/></joint>
  </robot>)";
  const RobotModel model = RobotModel::FromUrdfString(xml, "a", "c");
  ASSERT_EQ(model.nq(), 1);
  ASSERT_EQ(model.njoints(), 2);
  KinematicsData data(model);
  Eigen::VectorXd q(1);
  q << 0.3;
  ForwardKinematics(model, data, q);
  EXPECT_NEAR(data.joint_position[1], 0.7, 1e-15);
  const Eigen::Matrix3d R = data.tip_pose.linear();
  EXPECT_NEAR(std::atan2(R(1, 0), R(0, 0)), 0.3 + 0.7, 1e-12);
  // The Jacobian column of the master collects both joints: rotation rate 1 + 2.
  TipJacobian(model, data);
  EXPECT_NEAR(data.jacobian(5, 0), 3.0, 1e-12);
}

TEST(RobotModel, FixedJointsAndBranchesAreLumped) {
  const RobotModel model =
      RobotModel::FromUrdfFile(kFixtures + "panda.urdf", "panda_link0", "panda_link7");
  // link7 (0.2 kg) + link8 (0) + hand (0.81) + both fingers (0.1 + 0.1) on the last body.
  EXPECT_NEAR(model.joint(6).body.mass, 1.21, 1e-12);
  EXPECT_NEAR(model.moving_mass(), 2.7 + 2.73 + 2.04 + 2.08 + 3 + 1.3 + 1.21, 1e-12);
}

TEST(RobotModel, ArmPayloadIsOnTheFlange) {
  const RobotModel model = RobotModel::FromUrdfFile(kArmUrdf, "fr3_link0", "fr3_link8");
  EXPECT_NEAR(model.joint(6).body.mass, 0.735522 + 0.692, 1e-9);
}

class BadUrdf : public ::testing::Test {
 protected:
  std::string Write(const std::string& text) {
    const std::string path = ::testing::TempDir() + "/bad_" + std::to_string(counter_++) + ".urdf";
    std::ofstream(path) << text;
    return path;
  }
  int counter_ = 0;
};

TEST_F(BadUrdf, MissingFileNamesTheFile) {
  try {
    (void)RobotModel::FromUrdfFile("/nonexistent/arm.urdf", "a", "b");
    FAIL();
  } catch (const core::UserError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/arm.urdf"), std::string::npos);
  }
}

TEST_F(BadUrdf, MalformedXmlIsOneLineNamingTheFile) {
  const std::string path = Write("<robot name='x'><link name='a'></robot>");
  try {
    (void)RobotModel::FromUrdfFile(path, "a", "a");
    FAIL();
  } catch (const core::UserError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind(path, 0), 0u) << msg;
    EXPECT_NE(msg.find("invalid URDF"), std::string::npos);
  }
}

TEST_F(BadUrdf, UnknownLinkAndWrongDirection) {
  const std::string path = Write(
      "<robot name='x'><link name='a'/><link name='b'/>"
      "<joint name='j' type='revolute'><parent link='a'/><child link='b'/>"
      "<limit lower='-1' upper='1' effort='1' velocity='1'/></joint></robot>");
  EXPECT_THROW((void)RobotModel::FromUrdfFile(path, "a", "nope"), core::UserError);
  try {
    (void)RobotModel::FromUrdfFile(path, "b", "a");
    FAIL();
  } catch (const core::UserError& e) {
    EXPECT_NE(std::string(e.what()).find("not below"), std::string::npos);
  }
}

// The message of the UserError `f` throws ("" if it throws none).
template <typename F>
std::string ErrorOf(F f) {
  try {
    f();
  } catch (const core::UserError& e) {
    return e.what();
  }
  return "";
}

std::string OneLink(const std::string& inertial) {
  return "<robot name='x'><link name='a'/><link name='b'><inertial>" + inertial +
         "</inertial></link><joint name='j' type='revolute'><parent link='a'/><child link='b'/>"
         "<axis xyz='0 1 0'/><limit lower='-1' upper='1' effort='1' velocity='1'/></joint>"
         "</robot>";
}

TEST_F(BadUrdf, MassesAndInertiasAreCheckedWhereTheyAreRead) {
  const std::string inertia = "<inertia ixx='0.01' ixy='0' ixz='0' iyy='0.01' iyz='0' izz='0.01'/>";
  const auto at = [&](const std::string& mass, const std::string& in = "") {
    return "<origin xyz='0.1 0 0'/><mass value='" + mass + "'/>" + (in.empty() ? inertia : in);
  };
  const RobotModel ok = RobotModel::FromUrdfString(OneLink(at("1")), "a", "b");
  EXPECT_NEAR(ok.moving_mass(), 1.0, 1e-12);
  // urdfdom drops what it cannot parse (the link lost its mass and g(q) changed); now an error.
  for (const std::string m : {"abc", "nan", "1e400", "inf"})
    EXPECT_NE(ErrorOf([&] {
                (void)RobotModel::FromUrdfString(OneLink(at(m)), "a", "b");
              }).find("mass [" + m + "] is not a float"),
              std::string::npos)
        << m;
  EXPECT_NE(ErrorOf([&] {
              (void)RobotModel::FromUrdfString(OneLink(at("-1")), "a", "b");
            }).find("link 'b': mass -1 (expected a finite value >= 0)"),
            std::string::npos);
  const std::string bad_inertia =
      "<inertia ixx='-0.01' ixy='0' ixz='0' iyy='0.01' iyz='0' izz='0.01'/>";
  EXPECT_NE(ErrorOf([&] {
              (void)RobotModel::FromUrdfString(OneLink(at("1", bad_inertia)), "a", "b");
            }).find("negative principal inertia"),
            std::string::npos);
}

TEST_F(BadUrdf, WhatIsNotARegularFileIsRefusedBeforeItIsRead) {
  const std::string fifo = ::testing::TempDir() + "/urdf_fifo_" + std::to_string(::getpid());
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);  // opening it would block until a writer came
  EXPECT_NE(
      ErrorOf([&] { (void)RobotModel::FromUrdfFile(fifo, "a", "b"); }).find("not a regular file"),
      std::string::npos);
  std::remove(fifo.c_str());
  EXPECT_NE(ErrorOf([&] {
              (void)RobotModel::FromUrdfFile("/dev/zero", "a", "b");
            }).find("not a regular file"),
            std::string::npos);
  EXPECT_NE(ErrorOf([&] {
              (void)RobotModel::FromUrdfFile(::testing::TempDir(), "a", "b");
            }).find("not a regular file"),
            std::string::npos);
}

TEST_F(BadUrdf, DeepNestingLongChainsAndLoopsEndWithAnswers) {
  // 10^5 nested elements: TinyXML took minutes; refused by depth.
  std::string deep = "<robot name='x'><link name='a'/>";
  for (int i = 0; i < 100000; ++i) deep += "<x>";
  for (int i = 0; i < 100000; ++i) deep += "</x>";
  deep += "</robot>";
  EXPECT_NE(ErrorOf([&] {
              (void)RobotModel::FromUrdfString(deep, "a", "a");
            }).find("elements nested 100001 deep (at most 64)"),
            std::string::npos);
  // A chain of 20 000 links hanging below the chain's only joint: lumped without recursion
  // (the recursive walk overflowed the stack).
  std::string chain = "<robot name='x'><link name='base'/>";
  std::string parent = "base";
  for (int i = 0; i < 20000; ++i) {
    const std::string link = "l" + std::to_string(i);
    chain +=
        "<link name='" + link +
        "'><inertial><mass value='0.001'/><inertia ixx='1e-6' ixy='0' ixz='0' iyy='1e-6' "
        "iyz='0' izz='1e-6'/></inertial></link><joint name='j" +
        std::to_string(i) + "' type='" + (i == 0 ? "revolute" : "fixed") + "'><parent link='" +
        parent + "'/><child link='" + link + "'/><origin xyz='0.0001 0 0'/>" +
        (i == 0 ? "<axis xyz='0 1 0'/><limit lower='-1' upper='1' effort='1' velocity='1'/>" : "") +
        "</joint>";
    parent = link;
  }
  chain += "</robot>";
  const RobotModel long_chain = RobotModel::FromUrdfString(chain, "base", "l0");
  EXPECT_NEAR(long_chain.moving_mass(), 20.0, 1e-9);
  // A joint loop above the tip (b -> a -> b ...) never reaches the base.
  const std::string loop =
      "<robot name='x'><link name='base'/><link name='a'/><link name='b'/>"
      "<joint name='j0' type='revolute'><parent link='base'/><child link='a'/><axis xyz='0 0 1'/>"
      "<limit lower='-1' upper='1' effort='1' velocity='1'/></joint>"
      "<joint name='j1' type='revolute'><parent link='a'/><child link='b'/><axis xyz='0 0 1'/>"
      "<limit lower='-1' upper='1' effort='1' velocity='1'/></joint>"
      "<joint name='j2' type='revolute'><parent link='b'/><child link='a'/><axis xyz='0 0 1'/>"
      "<limit lower='-1' upper='1' effort='1' velocity='1'/></joint></robot>";
  EXPECT_NE(
      ErrorOf([&] { (void)RobotModel::FromUrdfString(loop, "base", "b"); }).find("kinematic loop"),
      std::string::npos);
}

TEST_F(BadUrdf, JointLoopsAreRefusedEvenWhereUrdfdomFindsNoRoot) {
  // a <-> b: every link has a parent, so urdfdom finds no root, drops its model and (without
  // the check before it) leaks the loop; a joint from a link to itself is the shortest loop.
  const std::string joint_attrs =
      "type='revolute'><axis xyz='0 0 1'/><limit lower='-1' upper='1' effort='1' velocity='1'/>";
  const std::string no_root = "<robot name='x'><link name='a'/><link name='b'/><joint name='j0' " +
                              joint_attrs + "<parent link='a'/><child link='b'/></joint>" +
                              "<joint name='j1' " + joint_attrs +
                              "<parent link='b'/><child link='a'/></joint></robot>";
  EXPECT_EQ(ErrorOf([&] { (void)RobotModel::FromUrdfString(no_root, "a", "b", "loop.urdf"); }),
            "loop.urdf: invalid URDF: joint 'j1' closes a kinematic loop (link 'a' is its own "
            "ancestor)");
  const std::string self = "<robot name='x'><link name='base'/><link name='a'/><joint name='j0' " +
                           joint_attrs + "<parent link='a'/><child link='a'/></joint></robot>";
  EXPECT_NE(ErrorOf([&] {
              (void)RobotModel::FromUrdfString(self, "base", "a");
            }).find("joint 'j0' closes a kinematic loop (link 'a'"),
            std::string::npos);
}

}  // namespace
}  // namespace omniumi::control
