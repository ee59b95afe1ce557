#pragma once
// A serial kinematic chain extracted from a URDF tree between a base link and a tip link, with
// the rigid-body inertia of everything that moves with each joint lumped onto that joint's body.
//
// Conventions (Pinocchio style): the model is constant; algorithms in kinematics.h are free
// functions over (model, data, q, ...). All quantities are in the base link's frame unless
// stated. Joint vector q has dim nq = number of independent (non-fixed, non-mimic) joints on the
// chain, ordered from base to tip.
//
// URDF handling: unknown tags are ignored and meshes are never loaded (urdfdom parses
// geometry by file name only). Fixed joints are folded into their parent body. A mimic joint on
// the chain follows q[master] * multiplier + offset and has no entry of its own in q. Links
// hanging off the chain (a gripper's fingers, tools) are lumped rigidly onto the chain body they
// hang from, at their zero position (mimic joints at their offset), except below an off-chain
// joint that q drives (a mimic joint whose master has an entry in q, or such a master itself:
// the Panda's second finger on the chain to its first): that joint and what hangs below it are a
// MimicBody that moves with q in FK, RNEA and g(q). Joints below a MimicBody, and driven joints
// between the base link and the first chain joint, stay frozen.

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace omniumi::control {

struct SpatialInertia {
  double mass = 0.0;                                  // kg
  Eigen::Vector3d com = Eigen::Vector3d::Zero();      // m, in the body frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // kg m^2 about the com, body axes

  // Adds another inertia given in this body's frame (parallel-axis theorem).
  void Add(const SpatialInertia& other);
  // Expresses the inertia in a parent frame: `T_parent_body` maps body to parent coordinates.
  [[nodiscard]] SpatialInertia Transformed(const Eigen::Isometry3d& T_parent_body) const;
};

enum class JointType { kRevolute, kPrismatic };

struct ChainJoint {
  std::string name;        // URDF joint name
  std::string child_link;  // the body frame this joint moves (URDF child link frame)
  JointType type = JointType::kRevolute;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // previous body -> joint, at q=0
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();           // unit, in the joint frame
  int q_index = 0;                                           // entry of q that drives this joint
  double multiplier = 1.0;  // joint position = multiplier * q[q_index] + offset
  double offset = 0.0;
  double lower = 0.0, upper = 0.0;  // rad or m (master joint's limits for mimic joints)
  double effort = 0.0, velocity = 0.0;
  bool limited = false;
  SpatialInertia body;  // everything rigidly attached to child_link, in its frame
};

// An off-chain body moved by q (see above): it hangs from chain body `parent` through one joint.
struct MimicBody {
  std::string name;        // URDF joint name
  std::string child_link;  // the body frame this joint moves
  int parent = 0;          // index into RobotModel::joints(): the chain body it hangs from
  JointType type = JointType::kRevolute;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // parent body -> joint, at q=0
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();           // unit, in the joint frame
  int q_index = 0;                                           // entry of q that drives it
  double multiplier = 1.0;  // joint position = multiplier * q[q_index] + offset
  double offset = 0.0;
  SpatialInertia body;  // everything rigidly below the joint, in child_link's frame
};

class RobotModel {
 public:
  // Parses `urdf_path` and extracts the chain base_link -> tip_link. Throws core::UserError
  // naming the file and the problem (missing file, XML error, unknown link, tip not below base).
  static RobotModel FromUrdfFile(const std::string& urdf_path, const std::string& base_link,
                                 const std::string& tip_link);
  static RobotModel FromUrdfString(const std::string& xml, const std::string& base_link,
                                   const std::string& tip_link, const std::string& source = "urdf");

  [[nodiscard]] int nq() const { return nq_; }
  [[nodiscard]] int njoints() const { return static_cast<int>(joints_.size()); }
  [[nodiscard]] const std::vector<ChainJoint>& joints() const { return joints_; }
  [[nodiscard]] const ChainJoint& joint(int i) const { return joints_[static_cast<size_t>(i)]; }
  // Off-chain bodies moved by q, in the order of their parent chain bodies.
  [[nodiscard]] const std::vector<MimicBody>& mimic_bodies() const { return mimic_bodies_; }
  // Names of the independent joints, in q order; dim nq.
  [[nodiscard]] const std::vector<std::string>& q_names() const { return q_names_; }
  [[nodiscard]] const std::string& base_link() const { return base_link_; }
  [[nodiscard]] const std::string& tip_link() const { return tip_link_; }
  // Appends a fixed tool frame after the tip link (e.g. the TCP of a gripper on the flange):
  // FK and Jacobians then refer to tip_link * T_tip_tool. Payload inertia is unaffected.
  void AppendToolFrame(const Eigen::Isometry3d& T_tip_tool) {
    tip_offset_ = tip_offset_ * T_tip_tool;
  }
  // Last body frame -> tip frame (fixed; includes an appended tool frame).
  [[nodiscard]] const Eigen::Isometry3d& tip_offset() const { return tip_offset_; }
  // Lower/upper limits per q entry (-inf/inf where unlimited).
  [[nodiscard]] const Eigen::VectorXd& q_lower() const { return q_lower_; }
  [[nodiscard]] const Eigen::VectorXd& q_upper() const { return q_upper_; }
  [[nodiscard]] const Eigen::VectorXd& effort_limit() const { return effort_; }
  // Gravity in the base frame (default -9.81 along base z).
  [[nodiscard]] const Eigen::Vector3d& gravity() const { return gravity_; }
  void set_gravity(const Eigen::Vector3d& g) { gravity_ = g; }
  // Total mass that moves with the chain (its lumped bodies and the mimic bodies).
  [[nodiscard]] double moving_mass() const;

 private:
  std::vector<ChainJoint> joints_;
  std::vector<MimicBody> mimic_bodies_;
  std::vector<std::string> q_names_;
  std::string base_link_, tip_link_;
  Eigen::Isometry3d tip_offset_ = Eigen::Isometry3d::Identity();
  Eigen::VectorXd q_lower_, q_upper_, effort_;
  Eigen::Vector3d gravity_{0.0, 0.0, -9.81};
  int nq_ = 0;
};

}  // namespace omniumi::control
