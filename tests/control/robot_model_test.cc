#include "control/robot_model.h"

#include <sys/stat.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>

#include "common/urdf_fk.h"
#include "common/user_error.h"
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

// A q drawn uniformly within the joint limits ([-3, 3] where a side is unbounded), also given
// by joint name for the independent URDF walks.
Eigen::VectorXd RandomQ(const RobotModel& model, core::Rng& rng,
                        std::map<std::string, double>& by_name) {
  Eigen::VectorXd q(model.nq());
  by_name.clear();
  for (int i = 0; i < model.nq(); ++i) {
    const double lo = std::isfinite(model.q_lower()[i]) ? model.q_lower()[i] : -3.0;
    const double hi = std::isfinite(model.q_upper()[i]) ? model.q_upper()[i] : 3.0;
    q[i] = rng.Uniform(lo, hi);
    by_name[model.q_names()[static_cast<size_t>(i)]] = q[i];
  }
  return q;
}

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
    std::map<std::string, double> by_name;
    const Eigen::VectorXd q = RandomQ(model, rng, by_name);
    ForwardKinematics(model, data, q);
    const Eigen::Isometry3d expected = testing::IndependentFk(*urdf, c.base, c.tip, by_name);
    EXPECT_LT((data.tip_pose.matrix() - expected.matrix()).cwiseAbs().maxCoeff(), 1e-12);
  }
}

// g(q) of the model against the gradient of the potential energy of every link below the base,
// each placed by the independent tree walk (mimic joints following their master wherever they
// are, on the chain or off it). Returns the largest error over `trials` random q.
double GravityErrorAgainstIndependentPotential(const RobotModel& model,
                                               const urdf::ModelInterface& urdf, int trials) {
  KinematicsData data(model);
  core::Rng rng(12);
  double worst = 0.0;
  for (int trial = 0; trial < trials; ++trial) {
    std::map<std::string, double> by_name;
    const Eigen::VectorXd q = RandomQ(model, rng, by_name);
    const Eigen::VectorXd g = GravityTorques(model, data, q);
    const double h = 1e-6;
    for (int i = 0; i < model.nq(); ++i) {
      auto plus = by_name, minus = by_name;
      plus[model.q_names()[static_cast<size_t>(i)]] += h;
      minus[model.q_names()[static_cast<size_t>(i)]] -= h;
      const double dv =
          (testing::IndependentPotential(urdf, model.base_link(), plus, model.gravity()) -
           testing::IndependentPotential(urdf, model.base_link(), minus, model.gravity())) /
          (2 * h);
      worst = std::max(worst, std::abs(g[i] - dv) / (1.0 + std::abs(dv)));
    }
  }
  return worst;
}

TEST_P(FixtureChains, GravityTorquesMatchTheIndependentPotentialOfEveryLink) {
  const ChainCase& c = GetParam();
  const RobotModel model = RobotModel::FromUrdfFile(c.file, c.base, c.tip);
  const auto urdf = urdf::parseURDFFile(c.file);
  ASSERT_TRUE(urdf);
  EXPECT_LT(GravityErrorAgainstIndependentPotential(model, *urdf, 20), 1e-6);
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

TEST(RobotModel, OffChainMimicFingersFollowTheirMaster) {
  // Chain to the left finger: the right finger (finger_joint2) hangs off the hand and mimics the
  // on-chain finger_joint1; chain to the right finger: the left finger is the off-chain master.
  for (const auto& [tip, mimic, other_link] :
       {std::tuple{"panda_leftfinger", "panda_finger_joint2", "panda_rightfinger"},
        std::tuple{"panda_rightfinger", "panda_finger_joint1", "panda_leftfinger"}}) {
    const RobotModel model = RobotModel::FromUrdfFile(kFixtures + "panda.urdf", "panda_link0", tip);
    ASSERT_EQ(model.mimic_bodies().size(), 1u) << tip;
    const MimicBody& b = model.mimic_bodies()[0];
    EXPECT_EQ(b.name, mimic);
    EXPECT_EQ(b.child_link, other_link);
    EXPECT_EQ(b.parent, 6);  // the hand is folded onto link 7's body
    EXPECT_NEAR(b.body.mass, 0.1, 1e-12);
    // link7 + link8 + hand on the last arm body; each finger on its own.
    EXPECT_NEAR(model.joint(6).body.mass, 0.2 + 0.81, 1e-12);
    EXPECT_NEAR(model.moving_mass(), 2.7 + 2.73 + 2.04 + 2.08 + 3 + 1.3 + 1.21, 1e-12);
    const auto urdf = urdf::parseURDFFile(kFixtures + "panda.urdf");
    KinematicsData data(model);
    Eigen::VectorXd q = Eigen::VectorXd::Constant(8, 0.3);
    q[7] = 0.035;  // the finger opening
    ForwardKinematics(model, data, q);
    std::map<std::string, double> by_name;
    for (int i = 0; i < 8; ++i) by_name[model.q_names()[static_cast<size_t>(i)]] = q[i];
    const Eigen::Isometry3d expected =
        testing::IndependentFk(*urdf, "panda_link0", other_link, by_name);
    EXPECT_LT((data.mimic_pose[0].matrix() - expected.matrix()).cwiseAbs().maxCoeff(), 1e-12);
  }
  // A chain that ends above the fingers drives neither: both stay lumped at zero.
  EXPECT_TRUE(RobotModel::FromUrdfFile(kFixtures + "panda.urdf", "panda_link0", "panda_hand")
                  .mimic_bodies()
                  .empty());
}

TEST(RobotModel, GeneratedChainWithOffChainRevoluteAndPrismaticMimics) {
  // base -j0-> l1 -j1-> tip, off l1 a revolute arm (j2 = -1.5 j0 + 0.2) with a heavy,
  // off-axis body below a fixed joint, and off tip a slider (j3 = 0.05 j1, prismatic): each mimic
  // body carries torque to its master through both its weight on its parent and its own joint
  // (times the multiplier).
  const std::string xml = R"(<robot name="g">
    <link name="base"/>
    <link name="l1"><inertial><origin xyz="0.1 0 0.05"/><mass value="1.2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.015"/></inertial></link>
    <link name="tip"><inertial><origin xyz="0 0.05 0"/><mass value="0.4"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial></link>
    <link name="arm"><inertial><origin xyz="0.2 0.01 0"/><mass value="0.7"/><inertia ixx="0.002" ixy="0.0005" ixz="0" iyy="0.004" iyz="0" izz="0.003"/></inertial></link>
    <link name="weight"><inertial><origin xyz="0 0 -0.03"/><mass value="0.5"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial></link>
    <joint name="j0" type="revolute"><parent link="base"/><child link="l1"/><origin xyz="0 0 0.3" rpy="0.2 0 0"/><axis xyz="0 1 0"/>
      <limit lower="-2" upper="2" effort="50" velocity="1"/></joint>
    <joint name="j1" type="revolute"><parent link="l1"/><child link="tip"/><origin xyz="0.3 0 0"/><axis xyz="1 0 1"/>
      <limit lower="-2" upper="2" effort="50" velocity="1"/></joint>
    <joint name="j2" type="revolute"><parent link="l1"/><child link="arm"/><origin xyz="0.1 0.1 0" rpy="0 0.3 0"/><axis xyz="0 0 1"/>
      <limit lower="-3" upper="3" effort="50" velocity="1"/><mimic joint="j0" multiplier="-1.5" offset="0.2"/></joint>
    <joint name="w" type="fixed"><parent link="arm"/><child link="weight"/><origin xyz="0.25 0 0"/></joint>
    <link name="slider"><inertial><origin xyz="0.02 0 0.01"/><mass value="0.3"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.001"/></inertial></link>
    <joint name="j3" type="prismatic"><parent link="tip"/><child link="slider"/><origin xyz="0 0.1 0" rpy="0.4 0 0.1"/><axis xyz="1 1 0"/>
      <limit lower="-1" upper="1" effort="50" velocity="1"/><mimic joint="j1" multiplier="0.05"/></joint>
  </robot>)";
  const RobotModel model = RobotModel::FromUrdfString(xml, "base", "tip");
  ASSERT_EQ(model.nq(), 2);
  ASSERT_EQ(model.mimic_bodies().size(), 2u);
  EXPECT_NEAR(model.mimic_bodies()[0].body.mass, 1.2, 1e-12);
  EXPECT_EQ(model.mimic_bodies()[1].parent, 1);
  EXPECT_EQ(model.mimic_bodies()[1].type, JointType::kPrismatic);
  const auto urdf = urdf::parseURDF(xml);
  ASSERT_TRUE(urdf);
  EXPECT_LT(GravityErrorAgainstIndependentPotential(model, *urdf, 30), 1e-6);
  // Its inertia enters M(q) and the Coriolis terms consistently: M symmetric, and
  // qd' C(q, qd) qd = d/dt (1/2 qd' M qd) along qd (the power balance).
  KinematicsData data(model);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(2);
  RobotModel m0 = model;
  m0.set_gravity(Eigen::Vector3d::Zero());
  auto mass_matrix = [&](const Eigen::VectorXd& q) {
    Eigen::MatrixXd M(2, 2);
    for (int i = 0; i < 2; ++i) M.col(i) = Rnea(m0, data, q, zero, Eigen::VectorXd::Unit(2, i));
    return M;
  };
  const Eigen::Vector2d q(0.8, -0.4), qd(0.7, -1.1);
  const Eigen::MatrixXd M = mass_matrix(q);
  EXPECT_LT((M - M.transpose()).cwiseAbs().maxCoeff(), 1e-12);
  const double c_power = qd.dot(Rnea(m0, data, q, qd, zero));
  const double h = 1e-6;
  const double mdot_power =
      (0.5 * qd.dot(mass_matrix(q + h * qd) * qd) - 0.5 * qd.dot(mass_matrix(q - h * qd) * qd)) /
      (2 * h);
  EXPECT_NEAR(c_power, mdot_power, 1e-6 * (1.0 + std::abs(mdot_power)));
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
  // ctest runs each test in its own process, side by side: the file is named after the test and
  // the process so that two tests never write the same path.
  std::string Write(const std::string& text) {
    const std::string path = ::testing::TempDir() + "/bad_" +
                             ::testing::UnitTest::GetInstance()->current_test_info()->name() + "_" +
                             std::to_string(::getpid()) + "_" + std::to_string(counter_++) +
                             ".urdf";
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

using omniumi::test_util::ErrorOf;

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
  // The depth is counted on TinyXML's own tokens (found by the fuzzer: a quote in a "<?...>" or a
  // "<!...>" hid the nesting behind it; end tags at the top level, which TinyXML skips, would
  // make the count go negative).
  std::string end_tags;
  for (int i = 0; i < 200; ++i) end_tags += "</a>";
  for (const std::string& head :
       {std::string("<?axis xyz='0 0>"), std::string("<!DOCTYPE \"a>"), end_tags}) {
    std::string hidden = head + "<robot name='x'><link name='a'/>";
    for (int i = 0; i < 100; ++i) hidden += "<x>";
    for (int i = 0; i < 100; ++i) hidden += "</x>";
    hidden += "</robot>";
    EXPECT_NE(ErrorOf([&] {
                (void)RobotModel::FromUrdfString(hidden, "a", "a");
              }).find("elements nested 101 deep"),
              std::string::npos)
        << head.substr(0, 20);
  }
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
