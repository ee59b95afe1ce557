#include "sensors/depth_perception.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace omniumi::sensors {
namespace {

// A camera 0.5 m above a table looking straight down (OpenCV frame: z down = gravity), a
// 6 cm-wide, 20 cm-tall object centred at (0.05, -0.02) on the table.
TEST(DepthPerception, FindsTheTopOfTheObjectStandingOnTheTable) {
  const PinholeIntrinsics in{160, 120, 84.3, 79.5, 59.5};
  std::vector<float> depth(160 * 120);
  for (int r = 0; r < 120; ++r) {
    for (int c = 0; c < 160; ++c) {
      const double x = (c - in.cx) / in.f, y = (r - in.cy) / in.f;
      double z = 0.5;         // table
      const double zt = 0.3;  // object top
      if (std::abs(x * zt - 0.05) < 0.03 && std::abs(y * zt + 0.02) < 0.03) z = zt;
      depth[static_cast<size_t>(r * 160 + c)] = static_cast<float>(z);
    }
  }
  depth[5] = 0.0f;  // an invalid pixel
  depth[6] = 0.1f;  // a finger in the view, nearer than the minimum range
  const auto obj = LocateSupportedObject(depth.data(), in, Eigen::Isometry3d::Identity(),
                                         Eigen::Vector3d::UnitZ(), 0.04, 0.01, 0.2);
  ASSERT_TRUE(obj.found);
  EXPECT_NEAR(obj.support, 0.5, 1e-6);
  EXPECT_NEAR(obj.top, 0.3, 1e-6);
  EXPECT_NEAR(obj.top_center.x(), 0.05, 0.003);
  EXPECT_NEAR(obj.top_center.y(), -0.02, 0.003);
  // Nothing above the table: not found.
  std::vector<float> flat(160 * 120, 0.5f);
  EXPECT_FALSE(LocateSupportedObject(flat.data(), in, Eigen::Isometry3d::Identity(),
                                     Eigen::Vector3d::UnitZ())
                   .found);
}

// A camera 0.4 m above a board tilted 2 deg about x and 1 deg about y (world z up; the camera
// looks down: OpenCV frame x = world x, y = -y, z = -z), with a block on the board in the
// fit window that the outlier pass must drop.
TEST(DepthPerception, FitsATiltedBoardPlane) {
  const PinholeIntrinsics in{160, 120, 84.3, 79.5, 59.5};
  const double deg = 3.14159265358979 / 180.0;
  const Eigen::Vector3d n =
      (Eigen::AngleAxisd(2 * deg, Eigen::Vector3d::UnitX()) *
       Eigen::AngleAxisd(1 * deg, Eigen::Vector3d::UnitY()) * Eigen::Vector3d::UnitZ());
  const Eigen::Vector3d p0(0.0, 0.0, 0.02);  // a point of the board surface
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Vector3d(1, -1, -1).asDiagonal();
  T.translation() = Eigen::Vector3d(0.01, 0.0, 0.42);
  std::vector<float> depth(160 * 120);
  for (int r = 0; r < 120; ++r) {
    for (int c = 0; c < 160; ++c) {
      const Eigen::Vector3d ray =
          T.linear() * Eigen::Vector3d((c - in.cx) / in.f, (r - in.cy) / in.f, 1.0);
      // Ray-plane intersection: depth z_cam with T.translation() + z * ray on the plane.
      double z = (p0 - T.translation()).dot(n) / ray.dot(n);
      const Eigen::Vector3d hit = T.translation() + z * ray;
      if (std::abs(hit.x() - 0.05) < 0.02 && std::abs(hit.y()) < 0.02) z -= 0.03;  // a block
      depth[static_cast<size_t>(r * 160 + c)] = static_cast<float>(z);
    }
  }
  const PlaneFit fit = FitPlane(depth.data(), in, T, {0, 0, -1}, {0.0, 0.0}, {0.12, 0.08});
  ASSERT_TRUE(fit.found);
  EXPECT_LT(std::acos(fit.normal.dot(n)), 0.05 * deg);
  EXPECT_NEAR(fit.HeightAt(0.1, -0.05), p0.z() - (n.x() * 0.1 + n.y() * -0.05) / n.z(), 2e-5);
  EXPECT_LT(fit.rms, 1e-4);
  // Nothing in the window: not found.
  EXPECT_FALSE(FitPlane(depth.data(), in, T, {0, 0, -1}, {2.0, 2.0}, {0.1, 0.1}).found);
}

}  // namespace
}  // namespace omniumi::sensors
