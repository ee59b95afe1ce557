// The arm is described once in URDF (models/arm/fr3.urdf) with an MJCF counterpart
// (models/arm/fr3.xml): their kinematics and inertials must be identical, and the URDF's lumped
// tool payload must match the MJCF F/T sensor + gripper. Also cross-checks our URDF dynamics
// (Jacobian, C + g) against MuJoCo's on the deployed scene.
#include <gtest/gtest.h>

#include <urdf_parser/urdf_parser.h>

#include "common/mujoco_test.h"
#include "control/kinematics.h"
#include "control/robot_model.h"
#include "core/rng.h"
#include "sim/model.h"
#include "sim/mujoco_hal.h"
#include "sim/scene.h"

namespace omniumi::sim {
namespace {

const std::string kUrdf = std::string(OMNIUMI_SOURCE_DIR) + "/models/arm/fr3.urdf";
const std::string kScene = std::string(OMNIUMI_SOURCE_DIR) + "/scenes/arm_home.xml";

class ArmModel : public testing::MujocoTest {
 protected:
  ArmModel()
      : m_(LoadModel(kScene)),
        d_(MakeData(m_.get())),
        robot_(control::RobotModel::FromUrdfFile(kUrdf, "fr3_link0", "fr3_link8")),
        kin_(robot_) {
    for (int i = 1; i <= 7; ++i) {
      const int j = RequireId(m_.get(), mjOBJ_JOINT, "fr3_joint" + std::to_string(i), "scene");
      qadr_.push_back(m_->jnt_qposadr[j]);
      vadr_.push_back(m_->jnt_dofadr[j]);
    }
  }
  Eigen::VectorXd RandomQ(core::Rng& rng) const {
    Eigen::VectorXd q(7);
    for (int i = 0; i < 7; ++i) q[i] = rng.Uniform(robot_.q_lower()[i], robot_.q_upper()[i]);
    return q;
  }
  Eigen::Isometry3d Body(const std::string& name) const {
    return BodyPose(d_.get(), RequireId(m_.get(), mjOBJ_BODY, name, "scene"));
  }
  ModelPtr m_;
  DataPtr d_;
  control::RobotModel robot_;
  control::KinematicsData kin_;
  std::vector<int> qadr_, vadr_;
};

TEST_F(ArmModel, JointNamesLimitsAndOrderMatch) {
  ASSERT_EQ(robot_.nq(), 7);
  for (int i = 0; i < 7; ++i) {
    const int j =
        RequireId(m_.get(), mjOBJ_JOINT, robot_.q_names()[static_cast<size_t>(i)], "scene");
    EXPECT_EQ(m_->jnt_qposadr[j], qadr_[static_cast<size_t>(i)]);
    EXPECT_DOUBLE_EQ(m_->jnt_range[2 * j], robot_.q_lower()[i]);
    EXPECT_DOUBLE_EQ(m_->jnt_range[2 * j + 1], robot_.q_upper()[i]);
  }
}

TEST_F(ArmModel, ForwardKinematicsOfEveryLinkIdenticalAt100Configurations) {
  core::Rng rng(2024);
  double worst = 0.0;
  const Eigen::Isometry3d base = [&] {
    mj_kinematics(m_.get(), d_.get());
    return Body("fr3_link0");
  }();
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::VectorXd q = RandomQ(rng);
    for (int i = 0; i < 7; ++i) d_->qpos[qadr_[static_cast<size_t>(i)]] = q[i];
    mj_kinematics(m_.get(), d_.get());
    control::ForwardKinematics(robot_, kin_, q);
    for (int k = 1; k <= 8; ++k) {
      const Eigen::Isometry3d mj = base.inverse() * Body("fr3_link" + std::to_string(k));
      const Eigen::Isometry3d ours =
          k <= 7 ? kin_.body_pose[static_cast<size_t>(k - 1)] : kin_.tip_pose;
      worst = std::max(worst, (mj.matrix() - ours.matrix()).cwiseAbs().maxCoeff());
    }
  }
  EXPECT_LT(worst, 1e-9);
}

TEST_F(ArmModel, MassesCentresAndInertiasEqual) {
  const auto urdf = urdf::parseURDFFile(kUrdf);
  ASSERT_TRUE(urdf);
  for (int k = 0; k <= 7; ++k) {
    const std::string name = "fr3_link" + std::to_string(k);
    const auto link = urdf->getLink(name);
    ASSERT_TRUE(link && link->inertial) << name;
    const auto& in = *link->inertial;
    const int b = RequireId(m_.get(), mjOBJ_BODY, name, "scene");
    EXPECT_NEAR(m_->body_mass[b], in.mass, 1e-12) << name;
    const Eigen::Vector3d com(m_->body_ipos + 3 * b);
    EXPECT_LT(
        (com - Eigen::Vector3d(in.origin.position.x, in.origin.position.y, in.origin.position.z))
            .norm(),
        1e-12)
        << name;
    Eigen::Quaterniond iq(m_->body_iquat[4 * b], m_->body_iquat[4 * b + 1],
                          m_->body_iquat[4 * b + 2], m_->body_iquat[4 * b + 3]);
    const Eigen::Matrix3d R = iq.toRotationMatrix();
    const Eigen::Matrix3d I_mj =
        R * Eigen::Vector3d(m_->body_inertia + 3 * b).asDiagonal() * R.transpose();
    Eigen::Matrix3d I_urdf;
    I_urdf << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    EXPECT_LT((I_mj - I_urdf).cwiseAbs().maxCoeff(), 1e-12) << name;
  }
  const int flange = RequireId(m_.get(), mjOBJ_BODY, "fr3_link8", "scene");
  EXPECT_EQ(m_->body_mass[flange], 0.0);
}

TEST_F(ArmModel, UrdfToolPayloadMatchesTheMjcfSensorAndGripper) {
  mj_kinematics(m_.get(), d_.get());
  const int root = RequireId(m_.get(), mjOBJ_BODY, "ft_mount", "scene");
  double mass = 0.0;
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (int b = 0; b < m_->nbody; ++b) {
    int a = b;
    while (a > 0 && a != root) a = m_->body_parentid[a];
    if (a != root) continue;
    mass += m_->body_mass[b];
    c += m_->body_mass[b] * Eigen::Vector3d(d_->xipos + 3 * b);
  }
  c /= mass;
  const Eigen::Isometry3d flange = Body("fr3_link8");
  const auto urdf = urdf::parseURDFFile(kUrdf);
  const auto& tool = *urdf->getLink("fr3_tool")->inertial;
  EXPECT_NEAR(tool.mass, mass, 1e-9);
  const Eigen::Vector3d com_flange = flange.inverse() * c;
  EXPECT_LT((com_flange - Eigen::Vector3d(tool.origin.position.x, tool.origin.position.y,
                                          tool.origin.position.z))
                .norm(),
            1e-6);
}

TEST_F(ArmModel, JacobianAndBiasForcesAgreeWithMujoco) {
  core::Rng rng(7);
  const int flange_site = RequireId(m_.get(), mjOBJ_SITE, "flange", "scene");
  std::vector<mjtNum> jacp(static_cast<size_t>(3 * m_->nv)), jacr(static_cast<size_t>(3 * m_->nv));
  double worst_jac = 0.0, worst_bias = 0.0;
  for (int trial = 0; trial < 50; ++trial) {
    mj_resetData(m_.get(), d_.get());
    const Eigen::VectorXd q = RandomQ(rng);
    Eigen::VectorXd qd(7);
    for (int i = 0; i < 7; ++i) {
      qd[i] = rng.Uniform(-1.5, 1.5);
      d_->qpos[qadr_[static_cast<size_t>(i)]] = q[i];
      d_->qvel[vadr_[static_cast<size_t>(i)]] = qd[i];
    }
    mj_forward(m_.get(), d_.get());
    mj_jacSite(m_.get(), d_.get(), jacp.data(), jacr.data(), flange_site);
    control::ForwardKinematics(robot_, kin_, q);
    const auto& J = control::TipJacobian(robot_, kin_);
    const Eigen::Matrix<double, 6, Eigen::Dynamic> Jp = J;
    const Eigen::VectorXd bias = control::Rnea(robot_, kin_, q, qd, Eigen::VectorXd::Zero(7));
    for (int i = 0; i < 7; ++i) {
      const int v = vadr_[static_cast<size_t>(i)];
      for (int r = 0; r < 3; ++r) {
        worst_jac =
            std::max(worst_jac, std::abs(jacp[static_cast<size_t>(r * m_->nv + v)] - Jp(r, i)));
        worst_jac =
            std::max(worst_jac, std::abs(jacr[static_cast<size_t>(r * m_->nv + v)] - Jp(3 + r, i)));
      }
      worst_bias = std::max(worst_bias, std::abs(d_->qfrc_bias[v] - bias[i]));
    }
  }
  EXPECT_LT(worst_jac, 1e-6);
  EXPECT_LT(worst_bias, 1e-6);
}

}  // namespace
}  // namespace omniumi::sim
