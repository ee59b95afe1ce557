#pragma once
// Helpers for control tests: an independent URDF forward kinematics walking urdfdom's tree link by
// link (no chain extraction, no folding), to cross-check RobotModel + ForwardKinematics.

#include <map>
#include <string>
#include <vector>

#include <urdf_parser/urdf_parser.h>
#include <Eigen/Geometry>

namespace omniumi::control::testing {

inline Eigen::Isometry3d PoseOf(const urdf::Pose& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  double r, pi, y;
  p.rotation.getRPY(r, pi, y);
  T.linear() = (Eigen::AngleAxisd(y, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(pi, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(r, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  T.translation() << p.position.x, p.position.y, p.position.z;
  return T;
}

// Pose of `link` relative to `base` with joint positions by name (missing names = 0; mimic
// joints follow their master).
inline Eigen::Isometry3d IndependentFk(const urdf::ModelInterface& model, const std::string& base,
                                       const std::string& link,
                                       const std::map<std::string, double>& q) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (auto l = model.getLink(link); l->name != base;
       l = model.getLink(l->parent_joint->parent_link_name)) {
    const auto& j = *l->parent_joint;
    double x = 0.0;
    if (j.mimic) {
      const auto it = q.find(j.mimic->joint_name);
      x = (it == q.end() ? 0.0 : it->second) * j.mimic->multiplier + j.mimic->offset;
    } else if (const auto it = q.find(j.name); it != q.end()) {
      x = it->second;
    }
    Eigen::Isometry3d M = Eigen::Isometry3d::Identity();
    const Eigen::Vector3d axis(j.axis.x, j.axis.y, j.axis.z);
    if (j.type == urdf::Joint::REVOLUTE || j.type == urdf::Joint::CONTINUOUS) {
      M.linear() = Eigen::AngleAxisd(x, axis.normalized()).toRotationMatrix();
    } else if (j.type == urdf::Joint::PRISMATIC) {
      M.translation() = x * axis.normalized();
    }
    T = PoseOf(j.parent_to_joint_origin_transform) * M * T;
  }
  return T;
}

// Potential energy -sum m g . c of every link below `base`, each placed by IndependentFk (so
// every joint moves as `q` says, mimic joints with their master, wherever they are in the tree).
inline double IndependentPotential(const urdf::ModelInterface& model, const std::string& base,
                                   const std::map<std::string, double>& q,
                                   const Eigen::Vector3d& gravity) {
  double v = 0.0;
  std::vector<urdf::LinkConstSharedPtr> todo{model.getLink(base)};
  while (!todo.empty()) {
    const auto link = todo.back();
    todo.pop_back();
    for (const auto& child : link->child_links) todo.push_back(child);
    if (!link->inertial || link->name == base) continue;
    const auto& p = link->inertial->origin.position;
    const Eigen::Vector3d com =
        IndependentFk(model, base, link->name, q) * Eigen::Vector3d(p.x, p.y, p.z);
    v -= link->inertial->mass * gravity.dot(com);
  }
  return v;
}

}  // namespace omniumi::control::testing
