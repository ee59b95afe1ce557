#include "sensors/tactile.h"

#include <gtest/gtest.h>

#include <fstream>

#include "core/rng.h"

namespace omniumi::sensors {
namespace {

TEST(ElasticMarkerModel, GridIs9By7Centred) {
  ElasticMarkerModel m({});
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (const auto& p : m.markers()) sum += p;
  EXPECT_LT(sum.norm(), 1e-15);
  EXPECT_EQ(static_cast<int>(m.markers().size()), 63);
  EXPECT_EQ(kMarkerDims, 126);
}

TEST(ElasticMarkerModel, PureNormalLoadSpreadsMarkersOutwardWithZeroNetTranslation) {
  ElasticMarkerModel m({});
  PadLoad load;
  load.force << 0, 0, -5.0;  // 5 N pressing into the gel at its centre
  MarkerField dm;
  MarkerDepth depth;
  m.Compute(&load, 1, &dm, &depth);
  Eigen::Vector2d net = Eigen::Vector2d::Zero();
  for (int i = 0; i < kMarkers; ++i) {
    const Eigen::Vector2d u = dm.segment<2>(2 * i);
    net += u;
    const Eigen::Vector2d r = m.markers()[static_cast<size_t>(i)];
    if (r.norm() > 1e-9) {
      EXPECT_GT(u.dot(r), 0.0) << "marker " << i << " not pushed outward";
    }
    EXPECT_GT(depth[i], 0.0);
  }
  EXPECT_LT(net.norm(), 1e-12 * dm.norm() + 1e-18);
  EXPECT_GT(dm.norm(), 1e-5);  // sub-millimetre marker motion for a 5 N press
  EXPECT_LT(dm.norm(), 1e-2);
}

TEST(ElasticMarkerModel, PureShearMovesMarkersAlongTheShear) {
  ElasticMarkerModel m({});
  PadLoad load;
  load.force << 2.0, -1.0, 0.0;
  MarkerField dm;
  m.Compute(&load, 1, &dm);
  Eigen::Vector2d net = Eigen::Vector2d::Zero();
  const Eigen::Vector2d q(2.0, -1.0);
  for (int i = 0; i < kMarkers; ++i) {
    EXPECT_GT(dm.segment<2>(2 * i).dot(q), 0.0);
    net += dm.segment<2>(2 * i);
  }
  EXPECT_GT(net.normalized().dot(q.normalized()), 0.99);
}

TEST(ElasticMarkerModel, LinearInTheLoad) {
  ElasticMarkerModel m({});
  PadLoad a, b;
  a.position << 0.002, -0.004;
  a.force << 0.3, 0.1, -2.0;
  b.position << -0.003, 0.005;
  b.force << -0.2, 0.4, -1.0;
  PadLoad both[2] = {a, b};
  MarkerField da, db, dab;
  m.Compute(&a, 1, &da);
  m.Compute(&b, 1, &db);
  m.Compute(both, 2, &dab);
  EXPECT_LT((dab - da - db).norm(), 1e-15);
}

TEST(TactileSummarizer, ShearSpreadAndSlip) {
  ElasticMarkerModel m({});
  TactileSummarizer s(m, {});
  PadLoad press;
  press.force << 0, 0, -5;
  MarkerField dm;
  m.Compute(&press, 1, &dm);
  auto a = s.Update(0.0, dm);
  a = s.Update(0.033, dm);
  EXPECT_GT(a.spread, 0.0);
  EXPECT_LT(a.shear.norm(), 1e-12);
  EXPECT_FALSE(a.slip);
  PadLoad shear = press;
  shear.force.x() = 3.0;
  MarkerField dm2;
  m.Compute(&shear, 1, &dm2);
  const auto b = s.Update(0.066, dm2);
  EXPECT_GT(b.shear.x(), 0.0);
  EXPECT_TRUE(b.slip);  // fast change of the field while loaded
}

TEST(TactilePca, RecoversALowRankFieldAndRoundTripsThroughAFile) {
  // Fields generated from 16 latent factors plus small noise: 16 components must explain them.
  core::Rng rng(4);
  const int n = 400;
  Eigen::MatrixXd W(16, kMarkerDims);
  for (Eigen::Index i = 0; i < W.size(); ++i) W.data()[i] = rng.Normal(0, 1e-4);
  MarkerField offset;
  for (int i = 0; i < kMarkerDims; ++i) offset[i] = rng.Normal(0, 1e-4);
  Eigen::MatrixXd X(n, kMarkerDims);
  for (int i = 0; i < n; ++i) {
    Eigen::Matrix<double, 1, 16> z;
    for (int k = 0; k < 16; ++k) z[k] = rng.Normal(0, 1.0 / (1 + k));
    X.row(i) = z * W + offset.transpose();
    for (int j = 0; j < kMarkerDims; ++j) X(i, j) += rng.Normal(0, 1e-8);
  }
  const TactilePca pca = TactilePca::Fit(X, 16);
  double err = 0, tot = 0;
  Eigen::VectorXd z(16);
  for (int i = 0; i < n; ++i) {
    const MarkerField dm = X.row(i).transpose();
    pca.Encode(dm, &z);
    err += (pca.Decode(z) - dm).squaredNorm();
    tot += (dm - offset).squaredNorm();
  }
  EXPECT_LT(err / tot, 1e-4);  // 16 components explain the field
  const std::string path = ::testing::TempDir() + "/pca_test.txt";
  pca.Save(path);
  const TactilePca back = TactilePca::Load(path);
  Eigen::VectorXd z2(16);
  const MarkerField dm0 = X.row(0).transpose();
  pca.Encode(dm0, &z);
  back.Encode(dm0, &z2);
  EXPECT_LT((z - z2).norm(), 1e-12 * z.norm());
  std::ofstream(path) << "not a pca file\n";
  EXPECT_THROW(TactilePca::Load(path), core::UserError);
  EXPECT_THROW(TactilePca::Fit(X, 0), core::UserError);
  EXPECT_THROW(TactilePca::Fit(X.leftCols(10), 3), core::UserError);
}

}  // namespace
}  // namespace omniumi::sensors

#include "sensors/tactile_image.h"

namespace omniumi::sensors {
namespace {

TEST(TactileImage, ShowsMarkersAndDarkensWherePressed) {
  ElasticMarkerModel m({});
  PadLoad load;
  load.position << 0.0, 0.006;
  load.force << 0, 0, -8.0;
  MarkerField dm;
  MarkerDepth depth;
  m.Compute(&load, 1, &dm, &depth);
  cv::Mat img;
  RenderTactileImage(m, dm, depth, {}, &img);
  ASSERT_EQ(img.rows, 240);
  ASSERT_EQ(img.cols, 320);
  ASSERT_EQ(img.type(), CV_8UC3);
  // Not blank: dark marker pixels exist, and the pressed side is darker than the far side.
  int dark = 0;
  for (int y = 0; y < img.rows; ++y) {
    for (int x = 0; x < img.cols; ++x) dark += img.at<cv::Vec3b>(y, x)[0] < 60;
  }
  EXPECT_GT(dark, 63 * 20);
  const cv::Scalar near = cv::mean(img(cv::Rect(250, 100, 20, 40)));  // pad y = +6 mm side
  const cv::Scalar far = cv::mean(img(cv::Rect(40, 100, 20, 40)));
  EXPECT_LT(near[1], far[1]);
  MarkerField zero = MarkerField::Zero();
  MarkerDepth none = MarkerDepth::Zero();
  cv::Mat rest;
  RenderTactileImage(m, zero, none, {}, &rest);
  EXPECT_GT(cv::norm(img, rest, cv::NORM_L1), 0.0);
}

}  // namespace
}  // namespace omniumi::sensors
