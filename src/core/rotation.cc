#include "core/rotation.h"

#include <cmath>

namespace omniumi::core {

Eigen::Matrix3d Skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

Eigen::Matrix3d ExpSO3(const Eigen::Vector3d& omega) {
  const double theta = omega.norm();
  if (theta < 1e-12) return Eigen::Matrix3d::Identity() + Skew(omega);
  return Eigen::AngleAxisd(theta, omega / theta).toRotationMatrix();
}

Eigen::Vector3d LogSO3(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.axis() * aa.angle();
}

Vector6d ToRot6d(const Eigen::Matrix3d& R) {
  Vector6d r;
  r << R.col(0), R.col(1);
  return r;
}

Eigen::Matrix3d FromRot6d(const Vector6d& r6) {
  const Eigen::Vector3d a = r6.head<3>();
  const Eigen::Vector3d b = r6.tail<3>();
  const Eigen::Vector3d x = a.normalized();
  const Eigen::Vector3d y = (b - x.dot(b) * x).normalized();
  Eigen::Matrix3d R;
  R << x, y, x.cross(y);
  return R;
}

Vector6d PoseError(const Eigen::Isometry3d& target, const Eigen::Isometry3d& actual) {
  Vector6d xi;
  xi.head<3>() = target.translation() - actual.translation();
  xi.tail<3>() = LogSO3(target.linear() * actual.linear().transpose());
  return xi;
}

}  // namespace omniumi::core
