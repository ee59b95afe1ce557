#pragma once
// Perception from a depth image, hardware-shared: the object standing on the support surface
// (table) under a wrist camera, as a policy's vision pipeline finds it. Not a real-time path.

#include <Eigen/Geometry>

#include "sensors/depth_camera.h"

namespace omniumi::sensors {

struct SupportedObject {
  bool found = false;
  Eigen::Vector3d top_center = Eigen::Vector3d::Zero();  // centroid of the object's top band
  double support = 0.0;  // the support plane's coordinate along `down` (m)
  double top = 0.0;      // the object's highest point along `down` (m; < support)
  int points = 0;
};

// depth: row-major metres (0 = invalid) of a camera with intrinsics `in` at pose T_frame_cam in
// the result's frame, `down` a unit vector of gravity in that frame. The support plane is the
// 90th percentile of the points along `down`; object points stand more than min_height above
// it; the top band is the points within `band` of the highest one.
SupportedObject LocateSupportedObject(const float* depth, const PinholeIntrinsics& in,
                                      const Eigen::Isometry3d& T_frame_cam,
                                      const Eigen::Vector3d& down, double min_height = 0.04,
                                      double band = 0.01, double min_range = 0.0);

struct PlaneFit {
  bool found = false;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();    // centroid of the inliers
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // unit, pointing against `down`
  double rms = 0.0;                                   // m, inlier distance to the plane
  int points = 0;
  // Height of the plane along -down above (x, y) of the frame, for a plane facing up (z).
  [[nodiscard]] double HeightAt(double x, double y) const {
    return point.z() - (normal.x() * (x - point.x()) + normal.y() * (y - point.y())) / normal.z();
  }
};

// Least-squares plane through the points whose frame x, y lie within `half_extent` of `center`
// (a surface the policy expects there, e.g. a board in the workcell), refitted once without
// the points farther than `outlier` from the first fit. Fewer than 100 points: not found.
PlaneFit FitPlane(const float* depth, const PinholeIntrinsics& in,
                  const Eigen::Isometry3d& T_frame_cam, const Eigen::Vector3d& down,
                  const Eigen::Vector2d& center, const Eigen::Vector2d& half_extent,
                  double outlier = 0.003, double min_range = 0.0);

}  // namespace omniumi::sensors
