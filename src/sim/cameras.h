#pragma once
// The twin's cameras over a Renderer: the wrist fisheye (cube map remapped through the
// Kannala-Brandt model), the pinhole depth camera with its noise model, and a third-person view
// for videos. Each renders only when grabbed; the twin grabs at the camera's rate.

#include <cstdint>
#include <string>

#include <mujoco/mujoco.h>
#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "hal/devices.h"
#include "sensors/depth_camera.h"
#include "sensors/fisheye.h"
#include "sim/renderer.h"
#include "sim/sensor_models.h"

namespace omniumi::sim {

// World pose of a MuJoCo camera as an OpenCV camera frame (x right, y down, z forward).
void OpenCvCameraPose(const mjData* d, int camera_id, Eigen::Matrix3d* R_world_cam,
                      Eigen::Vector3d* p_world);

class SimFisheyeCamera final : public hal::Camera {
 public:
  // camera: a MuJoCo camera (the mount's pose). core::UserError if missing or if the cube-map
  // atlas does not fit the renderer's buffer.
  SimFisheyeCamera(Renderer* renderer, mjData* d, const std::string& camera,
                   const FisheyeProfile& profile, const std::string& model_name);
  [[nodiscard]] int width() const override { return kb_.width; }
  [[nodiscard]] int height() const override { return kb_.height; }
  // rgb: width x height x 3, top-down rows.
  hal::Status Grab(double t, hal::ImageView* rgb) override;
  [[nodiscard]] const sensors::KannalaBrandt& intrinsics() const { return kb_; }
  [[nodiscard]] const sensors::CubeMapRemap& remap() const { return remap_; }

 private:
  Renderer* r_;
  mjData* d_;
  int cam_ = -1;
  sensors::KannalaBrandt kb_;
  sensors::CubeMapRemap remap_;
  cv::Mat map_y_bottom_up_;
  cv::Mat atlas_, out_;
};

class SimDepthCamera final : public hal::DepthCamera {
 public:
  SimDepthCamera(Renderer* renderer, mjData* d, const std::string& camera,
                 const DepthProfile& profile, std::uint64_t seed, std::uint64_t episode,
                 const std::string& model_name);
  [[nodiscard]] int width() const override { return p_.intrinsics.width; }
  [[nodiscard]] int height() const override { return p_.intrinsics.height; }
  // depth: width x height metres along the optical axis, top-down; 0 = invalid. The noise is
  // the next frame's of the stream (frames 0, 1, 2, ... over grabs; SetFrame moves it).
  hal::Status Grab(double t, hal::ImageView* depth) override;
  // The stream index of the next grab's noise (a frame taken at tick n and rendered later).
  void SetFrame(std::uint64_t frame) { frame_ = frame; }
  // Wall time spent in the noise model (s), for the episode's stage timers.
  [[nodiscard]] double noise_seconds() const { return noise_s_; }
  // The ideal image of the last Grab (before noise and range limits).
  [[nodiscard]] const cv::Mat& ideal() const { return ideal_; }
  [[nodiscard]] const DepthProfile& profile() const { return p_; }
  [[nodiscard]] int camera_id() const { return cam_; }

 private:
  Renderer* r_;
  mjData* d_;
  int cam_ = -1;
  DepthProfile p_;
  sensors::DepthNoiseModel noise_;
  cv::Mat raw_, ideal_;
  std::uint64_t frame_ = 0;
  double noise_s_ = 0.0;
};

// A view for videos and figures: the model's camera named "third" if it has one, else MuJoCo's
// free camera framing the whole model.
class ThirdPersonCamera final : public hal::Camera {
 public:
  ThirdPersonCamera(Renderer* renderer, mjData* d, int width, int height);
  [[nodiscard]] int width() const override { return w_; }
  [[nodiscard]] int height() const override { return h_; }
  hal::Status Grab(double t, hal::ImageView* rgb) override;

 private:
  Renderer* r_;
  mjData* d_;
  int cam_ = -1, w_, h_;
  cv::Mat raw_;
};

}  // namespace omniumi::sim
