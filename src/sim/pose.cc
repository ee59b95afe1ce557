#include "sim/pose.h"

namespace omniumi::sim {

namespace {

Eigen::Isometry3d Pose(const mjtNum* xpos, const mjtNum* xmat) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Map<const Eigen::Vector3d>(xpos);
  T.linear() = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(xmat);
  return T;
}

}  // namespace

Eigen::Isometry3d SitePose(const mjData* d, int site) {
  return Pose(d->site_xpos + 3 * site, d->site_xmat + 9 * site);
}

Eigen::Isometry3d BodyPose(const mjData* d, int body) {
  return Pose(d->xpos + 3 * body, d->xmat + 9 * body);
}

Eigen::Isometry3d GeomPose(const mjData* d, int geom) {
  return Pose(d->geom_xpos + 3 * geom, d->geom_xmat + 9 * geom);
}

}  // namespace omniumi::sim
