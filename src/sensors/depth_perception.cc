#include "sensors/depth_perception.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Eigenvalues>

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

namespace {

// Plane through `pts` (those with keep[i]) by the smallest eigenvector of their scatter.
bool Fit(const std::vector<Eigen::Vector3d>& pts, const std::vector<char>& keep,
         const Eigen::Vector3d& down, PlaneFit* out) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  int n = 0;
  for (size_t i = 0; i < pts.size(); ++i)
    if (keep[i]) mean += pts[i], ++n;
  if (n < 100) return false;
  mean /= n;
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (size_t i = 0; i < pts.size(); ++i)
    if (keep[i]) scatter += (pts[i] - mean) * (pts[i] - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(scatter);
  Eigen::Vector3d normal = eig.eigenvectors().col(0);
  if (normal.dot(down) > 0.0) normal = -normal;
  out->point = mean;
  out->normal = normal.normalized();
  out->points = n;
  out->rms = std::sqrt(std::max(0.0, eig.eigenvalues()(0)) / n);
  return true;
}

}  // namespace

PlaneFit FitPlane(const float* depth, const PinholeIntrinsics& in,
                  const Eigen::Isometry3d& T_frame_cam, const Eigen::Vector3d& down,
                  const Eigen::Vector2d& center, const Eigen::Vector2d& half_extent, double outlier,
                  double min_range) {
  std::vector<Eigen::Vector3d> pts;
  for (int r = 0; r < in.height; ++r) {
    for (int c = 0; c < in.width; ++c) {
      const double z =
          depth[static_cast<size_t>(r) * static_cast<size_t>(in.width) + static_cast<size_t>(c)];
      if (z <= 0.0 || z < min_range) continue;
      const Eigen::Vector3d p =
          T_frame_cam * Eigen::Vector3d((c - in.cx) / in.f * z, (r - in.cy) / in.f * z, z);
      if (std::abs(p.x() - center.x()) <= half_extent.x() &&
          std::abs(p.y() - center.y()) <= half_extent.y())
        pts.push_back(p);
    }
  }
  PlaneFit out;
  std::vector<char> keep(pts.size(), 1);
  if (!Fit(pts, keep, down, &out)) return out;
  for (size_t i = 0; i < pts.size(); ++i)
    keep[i] = std::abs((pts[i] - out.point).dot(out.normal)) <= outlier ? 1 : 0;
  out.found = Fit(pts, keep, down, &out);
  return out;
}

}  // namespace omniumi::sensors
