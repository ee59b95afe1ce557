#pragma once
// Rotation and rigid-transform helpers: SO(3)/SE(3) exp/log maps, the 6-D rotation
// representation used in policy actions, and pose errors. All functions are allocation-free.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace omniumi::core {

using Vector6d = Eigen::Matrix<double, 6, 1>;

// Skew-symmetric matrix [v]x so that [v]x * w == v.cross(w).
Eigen::Matrix3d Skew(const Eigen::Vector3d& v);

// Rodrigues: rotation vector (axis * angle, rad) -> rotation matrix.
Eigen::Matrix3d ExpSO3(const Eigen::Vector3d& omega);
// Inverse of ExpSO3; angle in [0, pi].
Eigen::Vector3d LogSO3(const Eigen::Matrix3d& R);

// 6-D rotation representation (Zhou et al. 2019): the first two columns of R stacked
// [r00 r10 r20 r01 r11 r21]. FromRot6d re-orthonormalises with Gram-Schmidt.
Vector6d ToRot6d(const Eigen::Matrix3d& R);
Eigen::Matrix3d FromRot6d(const Vector6d& r6);

// Pose error xi = [position error; rotation error] of `actual` with respect to `target`, both in
// the same frame: linear part p_target - p_actual, angular part Log(R_target * R_actual^T), so
// that moving `actual` along xi reduces the error.
Vector6d PoseError(const Eigen::Isometry3d& target, const Eigen::Isometry3d& actual);

}  // namespace omniumi::core
