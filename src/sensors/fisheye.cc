#include "sensors/fisheye.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/calib3d.hpp>

namespace omniumi::sensors {
namespace {

double ThetaD(const KannalaBrandt& kb, double theta) {
  const double t2 = theta * theta;
  return theta * (1.0 + t2 * (kb.k[0] + t2 * (kb.k[1] + t2 * (kb.k[2] + t2 * kb.k[3]))));
}

double DThetaD(const KannalaBrandt& kb, double theta) {
  const double t2 = theta * theta;
  return 1.0 +
         t2 * (3.0 * kb.k[0] + t2 * (5.0 * kb.k[1] + t2 * (7.0 * kb.k[2] + t2 * 9.0 * kb.k[3])));
}

struct FaceAxes {
  Eigen::Vector3d fwd, down;
};

// Front, right, left, up, down, back (OpenCV camera frame).
const FaceAxes kFaces[6] = {
    {{0, 0, 1}, {0, 1, 0}},  {{1, 0, 0}, {0, 1, 0}},  {{-1, 0, 0}, {0, 1, 0}},
    {{0, -1, 0}, {0, 0, 1}}, {{0, 1, 0}, {0, 0, -1}}, {{0, 0, -1}, {0, 1, 0}},
};

}  // namespace

KannalaBrandt UmiGoProFisheye() {
  KannalaBrandt kb;
  kb.width = 2704;
  kb.height = 2028;
  kb.fx = kb.fy = 796.85;
  kb.cx = 1354.43;
  kb.cy = 1011.48;
  kb.k = {-0.02196, -0.01896, 0.001694, -0.000168};
  return kb;
}

KannalaBrandt CropAndScale(const KannalaBrandt& native, int width, int height) {
  const double aspect = static_cast<double>(width) / height;
  double crop_w = native.width, crop_h = native.height;
  if (crop_w / crop_h > aspect) {
    crop_w = crop_h * aspect;
  } else {
    crop_h = crop_w / aspect;
  }
  const double x0 = 0.5 * (native.width - crop_w), y0 = 0.5 * (native.height - crop_h);
  const double s = width / crop_w;
  KannalaBrandt out = native;
  out.width = width;
  out.height = height;
  out.fx = native.fx * s;
  out.fy = native.fy * s;
  // Pixel centres sit at integer coordinates: edges at -0.5 scale, centres follow.
  out.cx = (native.cx - x0 + 0.5) * s - 0.5;
  out.cy = (native.cy - y0 + 0.5) * s - 0.5;
  return out;
}

double MaxFieldAngle(const KannalaBrandt& kb) {
  constexpr double kLimit = 3.0;  // rad; beyond 170 degrees nothing is imaged
  constexpr double kStep = 1e-3;
  double theta = 0.0;
  while (theta < kLimit && DThetaD(kb, theta + kStep) > 0.0) theta += kStep;
  // Refine the root of d theta_d / d theta inside [theta, theta + step].
  double lo = theta, hi = std::min(theta + kStep, kLimit);
  if (DThetaD(kb, hi) > 0.0) return hi;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (DThetaD(kb, mid) > 0.0 ? lo : hi) = mid;
  }
  return lo;
}

namespace {
bool UnprojectWithin(const KannalaBrandt& kb, double theta_max, double u, double v,
                     Eigen::Vector3d* ray) {
  const double a = (u - kb.cx) / kb.fx, b = (v - kb.cy) / kb.fy;
  const double theta_d = std::hypot(a, b);
  if (theta_d < 1e-12) {
    *ray = Eigen::Vector3d::UnitZ();
    return true;
  }
  if (theta_d > ThetaD(kb, theta_max)) return false;
  double lo = 0.0, hi = theta_max;  // theta_d is increasing on [0, theta_max]: bisect
  for (int i = 0; i < 64; ++i) {
    const double mid = 0.5 * (lo + hi);
    (ThetaD(kb, mid) < theta_d ? lo : hi) = mid;
  }
  const double theta = 0.5 * (lo + hi);
  const double s = std::sin(theta) / theta_d;
  *ray = Eigen::Vector3d(a * s, b * s, std::cos(theta));
  return true;
}
}  // namespace

bool Unproject(const KannalaBrandt& kb, double u, double v, Eigen::Vector3d* ray) {
  return UnprojectWithin(kb, MaxFieldAngle(kb), u, v, ray);
}

cv::Point2d Project(const KannalaBrandt& kb, const Eigen::Vector3d& p) {
  if (p.z() > 0.0) {
    const std::vector<cv::Point3d> obj{cv::Point3d(p.x(), p.y(), p.z())};
    std::vector<cv::Point2d> img;
    const cv::Matx33d K(kb.fx, 0, kb.cx, 0, kb.fy, kb.cy, 0, 0, 1);
    const cv::Vec4d D(kb.k[0], kb.k[1], kb.k[2], kb.k[3]);
    cv::fisheye::projectPoints(obj, img, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), K, D);
    return img[0];
  }
  // Beyond 90 degrees OpenCV's x/z parametrisation breaks down: the same model, by angle.
  const double rxy = std::hypot(p.x(), p.y());
  const double theta = std::atan2(rxy, p.z());
  const double td = ThetaD(kb, theta);
  const double cx = rxy > 0 ? p.x() / rxy : 0.0, cy = rxy > 0 ? p.y() / rxy : 0.0;
  return {kb.cx + kb.fx * td * cx, kb.cy + kb.fy * td * cy};
}

int MatchedFacePixels(const KannalaBrandt& kb, double scale) {
  return std::max(8, static_cast<int>(std::lround(2.0 * std::max(kb.fx, kb.fy) * scale)));
}

CubeMapRemap BuildCubeMapRemap(const KannalaBrandt& kb, int face_px, int max_width) {
  const int W = kb.width, H = kb.height;
  const double n = face_px;
  std::vector<Eigen::Matrix3d> R(6);
  for (int f = 0; f < 6; ++f) {
    const Eigen::Vector3d right = kFaces[f].down.cross(kFaces[f].fwd);
    R[static_cast<size_t>(f)].col(0) = right;
    R[static_cast<size_t>(f)].col(1) = kFaces[f].down;
    R[static_cast<size_t>(f)].col(2) = kFaces[f].fwd;
  }
  // Pass 1: the face and tangent coordinates of every output pixel, and each face's window.
  cv::Mat face_of(H, W, CV_8S, cv::Scalar(-1));
  cv::Mat uv(H, W, CV_64FC2, cv::Scalar(0, 0));
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double theta_max = MaxFieldAngle(kb);
  std::array<double, 6> umin, umax, vmin, vmax;
  umin.fill(kInf), vmin.fill(kInf), umax.fill(-kInf), vmax.fill(-kInf);
  for (int r = 0; r < H; ++r) {
    for (int c = 0; c < W; ++c) {
      Eigen::Vector3d ray;
      if (!UnprojectWithin(kb, theta_max, c, r, &ray)) continue;
      int best = 0;
      double best_dot = -kInf;
      for (int f = 0; f < 6; ++f) {
        const double d = ray.dot(kFaces[f].fwd);
        if (d > best_dot) best_dot = d, best = f;
      }
      const Eigen::Vector3d q = R[static_cast<size_t>(best)].transpose() * ray;
      const double u = q.x() / q.z(), v = q.y() / q.z();
      face_of.at<signed char>(r, c) = static_cast<signed char>(best);
      uv.at<cv::Vec2d>(r, c) = cv::Vec2d(u, v);
      const auto b = static_cast<size_t>(best);
      umin[b] = std::min(umin[b], u), umax[b] = std::max(umax[b], u);
      vmin[b] = std::min(vmin[b], v), vmax[b] = std::max(vmax[b], v);
    }
  }
  // Pass 2: pixel windows on the face grid (2 px margin for bilinear sampling), shelf-packed.
  CubeMapRemap out;
  std::array<int, 6> index;
  index.fill(-1);
  constexpr int kMargin = 2;
  int x = 0, y = 0, shelf = 0;
  for (int f = 0; f < 6; ++f) {
    const auto b = static_cast<size_t>(f);
    if (umin[b] > umax[b]) continue;
    const int i0 = static_cast<int>(std::floor((umin[b] + 1.0) * 0.5 * n)) - kMargin;
    const int i1 = static_cast<int>(std::ceil((umax[b] + 1.0) * 0.5 * n)) + kMargin;
    const int j0 = static_cast<int>(std::floor((vmin[b] + 1.0) * 0.5 * n)) - kMargin;
    const int j1 = static_cast<int>(std::ceil((vmax[b] + 1.0) * 0.5 * n)) + kMargin;
    CubeFace face;
    face.R_cam_face = R[b];
    face.u0 = 2.0 * i0 / n - 1.0, face.u1 = 2.0 * i1 / n - 1.0;
    face.v0 = 2.0 * j0 / n - 1.0, face.v1 = 2.0 * j1 / n - 1.0;
    face.w = i1 - i0, face.h = j1 - j0;
    if (x > 0 && x + face.w > max_width) x = 0, y += shelf, shelf = 0;
    face.x = x, face.y = y;
    x += face.w;
    shelf = std::max(shelf, face.h);
    out.atlas_width = std::max(out.atlas_width, x);
    index[b] = static_cast<int>(out.faces.size());
    out.faces.push_back(face);
  }
  out.atlas_height = y + shelf;
  // Pass 3: the remap into the atlas.
  out.map_x = cv::Mat(H, W, CV_32F, cv::Scalar(-10.0f));  // outside: reads the border (0)
  out.map_y = cv::Mat(H, W, CV_32F, cv::Scalar(-10.0f));
  out.valid = cv::Mat(H, W, CV_8U, cv::Scalar(0));
  for (int r = 0; r < H; ++r) {
    for (int c = 0; c < W; ++c) {
      const int f = face_of.at<signed char>(r, c);
      if (f < 0) continue;
      const CubeFace& face = out.faces[static_cast<size_t>(index[static_cast<size_t>(f)])];
      const cv::Vec2d q = uv.at<cv::Vec2d>(r, c);
      out.map_x.at<float>(r, c) = static_cast<float>(face.x + (q[0] - face.u0) * 0.5 * n - 0.5);
      out.map_y.at<float>(r, c) = static_cast<float>(face.y + (q[1] - face.v0) * 0.5 * n - 0.5);
      out.valid.at<unsigned char>(r, c) = 255;
    }
  }
  return out;
}

}  // namespace omniumi::sensors
