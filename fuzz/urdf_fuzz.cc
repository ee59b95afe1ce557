// Fuzz target: URDF text into the kinematic model, base "base" and tip "tip" (the seed corpus
// names its links so). Anything but a model with finite kinematics at q = 0 or a
// core::UserError is a finding.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <Eigen/Core>

#include "control/kinematics.h"
#include "control/robot_model.h"
#include "core/status.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string xml(reinterpret_cast<const char*>(data), size);
  try {
    const auto model = omniumi::control::RobotModel::FromUrdfString(xml, "base", "tip", "fuzz");
    // A model that loaded must give finite kinematics at q = 0 (every value was checked).
    omniumi::control::KinematicsData kd(model);
    const Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nq());
    omniumi::control::ForwardKinematics(model, kd, q);
    (void)omniumi::control::TipJacobian(model, kd);
    const Eigen::VectorXd& g = omniumi::control::GravityTorques(model, kd, q);
    if (!g.allFinite() || !kd.tip_pose.matrix().allFinite() ||
        !std::isfinite(model.moving_mass())) {
      std::fprintf(stderr, "fuzz_urdf: a loaded model gave non-finite kinematics\n");
      std::abort();
    }
  } catch (const omniumi::core::UserError&) {
  }
  return 0;
}
