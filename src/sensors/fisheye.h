#pragma once
// Fisheye camera model: Kannala-Brandt (OpenCV's cv::fisheye model), the one the real images are
// calibrated and undistorted with, and the cube-map remap that lets a pinhole renderer produce
// an image honouring it over the whole field of view.
//
// Frames follow OpenCV: x right, y down, z along the optical axis. A ray at angle theta from the
// axis lands at radius r = f * theta_d, theta_d = theta (1 + k1 theta^2 + k2 theta^4 + k3 theta^6 +
// k4 theta^8), from the principal point.

#include <array>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core.hpp>

namespace omniumi::sensors {

struct KannalaBrandt {
  int width = 0, height = 0;  // image size the intrinsics refer to (px)
  double fx = 0.0, fy = 0.0;  // px
  double cx = 0.0, cy = 0.0;  // px, pixel centres at integer coordinates (OpenCV)
  std::array<double, 4> k{};  // k1..k4
};

// The UMI GoPro calibration (2704 x 2028), see README "Cameras".
KannalaBrandt UmiGoProFisheye();

// The intrinsics of the image made by centre-cropping `native` to the aspect of width x height
// (largest such crop) and resizing it to width x height, as UMI does for its 224 x 224 input.
KannalaBrandt CropAndScale(const KannalaBrandt& native, int width, int height);

// Largest angle from the axis (rad) up to which theta_d(theta) increases: the model's usable
// field. Rays beyond it are not imaged (black in rendered images).
double MaxFieldAngle(const KannalaBrandt& kb);

// Pixel -> unit ray in the camera frame. False where the pixel lies outside the image circle
// (no theta <= MaxFieldAngle maps to it).
bool Unproject(const KannalaBrandt& kb, double u, double v, Eigen::Vector3d* ray);
// Camera-frame point (z may be <= 0 for points beyond 90 degrees) -> pixel
// (cv::fisheye::projectPoints).
cv::Point2d Project(const KannalaBrandt& kb, const Eigen::Vector3d& p_cam);

// One pinhole view of the cube map: its orientation in the camera frame, the window of the
// tangent plane it covers (u = x/z, v = y/z in the face frame) and its pixel rectangle in the
// atlas (top-down rows). Pixels per unit tangent are the same on both axes.
struct CubeFace {
  Eigen::Matrix3d R_cam_face = Eigen::Matrix3d::Identity();
  double u0 = -1.0, u1 = 1.0, v0 = -1.0, v1 = 1.0;
  int x = 0, y = 0, w = 0, h = 0;
};

struct CubeMapRemap {
  std::vector<CubeFace> faces;  // only the faces (and parts of faces) the image uses
  int atlas_width = 0, atlas_height = 0;
  cv::Mat map_x, map_y;  // CV_32F, output size: atlas coordinates (top-down) for cv::remap
  cv::Mat valid;         // CV_8U, 255 inside the image circle
};

// Builds the remap for `kb` with cube faces of face_px pixels across 90 degrees, packing the used
// face windows into an atlas no wider than max_width. The atlas height is reported; the caller
// checks it against its buffer.
CubeMapRemap BuildCubeMapRemap(const KannalaBrandt& kb, int face_px, int max_width);

// Face size matching the image's pixel density on the optical axis (2 f px across 90 degrees).
int MatchedFacePixels(const KannalaBrandt& kb, double scale = 1.0);

}  // namespace omniumi::sensors
