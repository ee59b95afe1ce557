#include "sensors/depth_perception.h"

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

}  // namespace
}  // namespace omniumi::sensors
