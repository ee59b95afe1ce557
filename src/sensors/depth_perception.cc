#include "sensors/depth_perception.h"

#include <algorithm>
#include <vector>

namespace omniumi::sensors {

SupportedObject LocateSupportedObject(const float* depth, const PinholeIntrinsics& in,
                                      const Eigen::Isometry3d& T_frame_cam,
                                      const Eigen::Vector3d& down, double min_height, double band,
                                      double min_range) {
  std::vector<Eigen::Vector3d> pts;
  pts.reserve(static_cast<size_t>(in.width * in.height));
  for (int r = 0; r < in.height; ++r) {
    for (int c = 0; c < in.width; ++c) {
      const double z =
          depth[static_cast<size_t>(r) * static_cast<size_t>(in.width) + static_cast<size_t>(c)];
      if (z <= 0.0 || z < min_range) continue;
      const Eigen::Vector3d p_cam((c - in.cx) / in.f * z, (r - in.cy) / in.f * z, z);
      pts.push_back(T_frame_cam * p_cam);
    }
  }
  SupportedObject out;
  if (pts.size() < 100) return out;
  std::vector<double> along(pts.size());
  for (size_t i = 0; i < pts.size(); ++i) along[i] = pts[i].dot(down);
  std::vector<double> sorted = along;
  const auto k = static_cast<std::ptrdiff_t>(0.9 * static_cast<double>(sorted.size()));
  std::nth_element(sorted.begin(), sorted.begin() + k, sorted.end());
  out.support = sorted[static_cast<size_t>(k)];
  double top = out.support;
  for (double a : along)
    if (a < out.support - min_height) top = std::min(top, a);
  if (top >= out.support - min_height) return out;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < pts.size(); ++i) {
    if (along[i] <= top + band) sum += pts[i], ++out.points;
  }
  out.found = out.points >= 5;
  out.top = top;
  out.top_center = sum / std::max(1, out.points);
  return out;
}

}  // namespace omniumi::sensors
