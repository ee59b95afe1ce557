#include "sensors/fisheye.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>

namespace omniumi::sensors {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(Fisheye, CropAndScaleMapsTheSameRaysToTheSamePlaces) {
  const KannalaBrandt native = UmiGoProFisheye();
  const KannalaBrandt out = CropAndScale(native, 224, 224);
  EXPECT_EQ(out.width, 224);
  EXPECT_NEAR(out.fx, 796.85 * 224.0 / 2028.0, 1e-9);
  // A ray lands at the native pixel p and at (p - crop origin) scaled in the output.
  const Eigen::Vector3d ray = Eigen::Vector3d(0.3, -0.2, 0.9).normalized();
  const cv::Point2d pn = Project(native, ray), po = Project(out, ray);
  const double s = 224.0 / 2028.0, x0 = 0.5 * (2704 - 2028);
  EXPECT_NEAR(po.x, (pn.x - x0 + 0.5) * s - 0.5, 1e-9);
  EXPECT_NEAR(po.y, (pn.y + 0.5) * s - 0.5, 1e-9);
}

TEST(Fisheye, UnprojectInvertsOpenCvProjectPoints) {
  const KannalaBrandt kb = CropAndScale(UmiGoProFisheye(), 448, 448);
  const cv::Matx33d K(kb.fx, 0, kb.cx, 0, kb.fy, kb.cy, 0, 0, 1);
  const cv::Vec4d D(kb.k[0], kb.k[1], kb.k[2], kb.k[3]);
  for (double theta = 0.0; theta <= 85.0; theta += 5.0) {
    for (double phi = 0.0; phi < 360.0; phi += 30.0) {
      const Eigen::Vector3d ray(std::sin(theta * kDeg) * std::cos(phi * kDeg),
                                std::sin(theta * kDeg) * std::sin(phi * kDeg),
                                std::cos(theta * kDeg));
      std::vector<cv::Point3d> obj{{ray.x(), ray.y(), ray.z()}};
      std::vector<cv::Point2d> img;
      cv::fisheye::projectPoints(obj, img, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), K, D);
      const cv::Point2d mine = Project(kb, ray);
      EXPECT_NEAR(mine.x, img[0].x, 1e-9);
      EXPECT_NEAR(mine.y, img[0].y, 1e-9);
      Eigen::Vector3d back;
      ASSERT_TRUE(Unproject(kb, img[0].x, img[0].y, &back)) << theta << " " << phi;
      EXPECT_LT((back - ray).norm(), 1e-9) << theta << " " << phi;
    }
  }
}

TEST(Fisheye, BeyondNinetyDegreesTheModelContinuesByAngle) {
  const KannalaBrandt kb = CropAndScale(UmiGoProFisheye(), 224, 224);
  const double theta_max = MaxFieldAngle(kb);
  // The GoPro polynomial stops increasing near 104 degrees.
  EXPECT_GT(theta_max, 100.0 * kDeg);
  EXPECT_LT(theta_max, 110.0 * kDeg);
  const Eigen::Vector3d ray(std::sin(100 * kDeg), 0.0, std::cos(100 * kDeg));
  const cv::Point2d px = Project(kb, ray);
  Eigen::Vector3d back;
  ASSERT_TRUE(Unproject(kb, px.x, px.y, &back));
  EXPECT_LT((back - ray).norm(), 1e-9);
  // The image corners lie outside the image circle.
  EXPECT_FALSE(Unproject(kb, 0.0, 0.0, &back));
}

TEST(Fisheye, CubeMapRemapStaysInsideItsFaces) {
  const KannalaBrandt kb = CropAndScale(UmiGoProFisheye(), 224, 224);
  const int face = MatchedFacePixels(kb);
  EXPECT_EQ(face, static_cast<int>(std::lround(2 * kb.fx)));
  const CubeMapRemap r = BuildCubeMapRemap(kb, face, 1280);
  EXPECT_EQ(r.faces.size(), 5u);  // no back face within 104 degrees
  EXPECT_LE(r.atlas_width, 1280);
  int valid = 0;
  for (int y = 0; y < 224; ++y) {
    for (int x = 0; x < 224; ++x) {
      if (!r.valid.at<unsigned char>(y, x)) continue;
      ++valid;
      const double mx = r.map_x.at<float>(y, x), my = r.map_y.at<float>(y, x);
      bool inside = false;  // with the 1 px bilinear footprint
      for (const auto& f : r.faces)
        inside |= mx >= f.x && mx + 1 < f.x + f.w && my >= f.y && my + 1 < f.y + f.h;
      EXPECT_TRUE(inside) << x << "," << y;
    }
  }
  // The circle of radius f * theta_d(theta_max) clipped by the square image.
  EXPECT_GT(valid, 224 * 224 * 8 / 10);
  EXPECT_LT(valid, 224 * 224);
  // Every face window has the same pixels per unit tangent on both axes.
  for (const auto& f : r.faces) {
    EXPECT_NEAR(f.w / (f.u1 - f.u0), face / 2.0, 1e-9);
    EXPECT_NEAR(f.h / (f.v1 - f.v0), face / 2.0, 1e-9);
  }
  // A narrow lens uses the front face only.
  KannalaBrandt narrow = kb;
  narrow.k = {0, 0, 0, 0};
  narrow.fx = narrow.fy = 400;
  EXPECT_EQ(BuildCubeMapRemap(narrow, MatchedFacePixels(narrow), 1280).faces.size(), 1u);
}

}  // namespace
}  // namespace omniumi::sensors
