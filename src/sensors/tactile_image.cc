#include "sensors/tactile_image.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace omniumi::sensors {

void RenderTactileImage(const ElasticMarkerModel& model, const MarkerField& dm,
                        const MarkerDepth& depth, const TactileImageSpec& spec, cv::Mat* image) {
  image->create(spec.height, spec.width, CV_8UC3);
  const auto& mk = model.markers();
  const double w = model.spec().width, h = model.spec().height;
  // Pad (x, y) -> pixel: y along the image width, x along its height, 10 % border.
  auto to_px = [&](const Eigen::Vector2d& p) {
    const double u = (p.y() / h + 0.5) * 0.8 * spec.width + 0.1 * spec.width;
    const double v = (p.x() / w + 0.5) * 0.8 * spec.height + 0.1 * spec.height;
    return cv::Point2d(u, v);
  };
  // Indentation: the 9 x 7 depth grid (rows = pad y, cols = pad x) resized smoothly.
  cv::Mat grid(kMarkerCols, kMarkerRows, CV_32F);  // image rows = pad x, image cols = pad y
  for (int r = 0; r < kMarkerRows; ++r) {
    for (int c = 0; c < kMarkerCols; ++c) {
      grid.at<float>(c, r) = static_cast<float>(
          std::clamp(depth[r * kMarkerCols + c] / spec.full_scale_depth, 0.0, 1.0));
    }
  }
  cv::Mat shade;
  cv::resize(grid, shade, cv::Size(spec.width, spec.height), 0, 0, cv::INTER_CUBIC);
  for (int y = 0; y < spec.height; ++y) {
    auto* row = image->ptr<cv::Vec3b>(y);
    const float* s = shade.ptr<float>(y);
    for (int x = 0; x < spec.width; ++x) {
      const double k = 1.0 - 0.6 * std::clamp(static_cast<double>(s[x]), 0.0, 1.0);
      row[x] = cv::Vec3b(static_cast<uchar>(200 * k), static_cast<uchar>(215 * k),
                         static_cast<uchar>(225 * k));  // pale gel, darker when pressed
    }
  }
  for (int i = 0; i < kMarkers; ++i) {
    const Eigen::Vector2d rest = mk[static_cast<size_t>(i)];
    const Eigen::Vector2d moved = rest + spec.magnification * dm.segment<2>(2 * i);
    cv::line(*image, to_px(rest), to_px(moved), cv::Scalar(40, 40, 200), 1, cv::LINE_AA);
    cv::circle(*image, to_px(moved), spec.marker_radius, cv::Scalar(20, 20, 20), cv::FILLED,
               cv::LINE_AA);
  }
}

}  // namespace omniumi::sensors
