#pragma once
// The action interface every policy (reference or learned) uses: OmniUMI's 13-D action
// [dx, dy, dz, r_6D, f_x, f_y, f_z, w_g], in chunks. All vectors are in the episode-start TCP
// frame (UMI's relative convention): the TCP target is T_base_start * (R(r_6D), d), the predicted
// external force f on the tool drives the virtual target (control/virtual_target.h), w_g is the
// commanded gripper width.

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/rotation.h"

namespace omniumi::tasks {

constexpr int kActionDim = 13;

struct Action {
  // The paper's names; as frames: d = p_start_target (m), r6d = R_start_target (6-D), f the
  // predicted external force on the tool in the start frame (N).
  Eigen::Vector3d d = Eigen::Vector3d::Zero();
  core::Vector6d r6d = (core::Vector6d() << 1, 0, 0, 0, 1, 0).finished();
  Eigen::Vector3d f = Eigen::Vector3d::Zero();
  double w_g = 0.076;  // m

  [[nodiscard]] std::array<double, kActionDim> ToArray() const;
  static Action FromArray(const double* a);
};

using ActionChunk = std::vector<Action>;

// "" when the action can be executed; otherwise what is wrong (non-finite value, |d| > 1.5 m,
// degenerate rotation, |f| > 100 N, width outside [0, 0.1] m).
std::string CheckAction(const Action& a);

}  // namespace omniumi::tasks
