#include "sim/cameras.h"

#include <chrono>
#include <cstring>

#include <opencv2/imgproc.hpp>

#include "core/status.h"
#include "sim/model.h"

namespace omniumi::sim {

using core::Status;
using core::StatusCode;
using core::UserError;

namespace {
constexpr double kZNear = 0.005;  // m: the gripper's fingers are ~0.1 m from the wrist cameras
constexpr double kZFar = 50.0;

bool SizeMatches(const hal::ImageView* v, int w, int h) {
  return v != nullptr && v->width == w && v->height == h;
}
}  // namespace

void OpenCvCameraPose(const mjData* d, int camera_id, Eigen::Matrix3d* R_world_cam,
                      Eigen::Vector3d* p_world) {
  const mjtNum* xm = d->cam_xmat + 9 * camera_id;
  Eigen::Matrix3d R_mj;
  R_mj << xm[0], xm[1], xm[2], xm[3], xm[4], xm[5], xm[6], xm[7], xm[8];
  // MuJoCo cameras look along their -z with y up; OpenCV's along +z with y down.
  *R_world_cam = R_mj * Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal();
  *p_world = Eigen::Map<const Eigen::Vector3d>(d->cam_xpos + 3 * camera_id);
}

SimFisheyeCamera::SimFisheyeCamera(Renderer* renderer, mjData* d, const std::string& camera,
                                   const FisheyeProfile& profile, const std::string& model_name)
    : r_(renderer), d_(d) {
  cam_ = RequireId(renderer->model(), mjOBJ_CAMERA, camera, model_name);
  kb_ = sensors::CropAndScale(profile.native, profile.width, profile.height);
  const int face = sensors::MatchedFacePixels(kb_, profile.face_scale);
  remap_ = sensors::BuildCubeMapRemap(kb_, face, renderer->buffer_width());
  renderer->CheckFits(remap_.atlas_width, remap_.atlas_height,
                      "fisheye " + std::to_string(kb_.width) + " x " + std::to_string(kb_.height) +
                          " (its cube-map atlas of " + std::to_string(remap_.faces.size()) +
                          " faces at " + std::to_string(face) + " px)");
  // The renderer reads rows bottom-up: fold the flip into the map.
  map_y_bottom_up_ = static_cast<float>(remap_.atlas_height - 1) - remap_.map_y;
  map_y_bottom_up_.setTo(-10.0f, remap_.valid == 0);
  atlas_.create(remap_.atlas_height, remap_.atlas_width, CV_8UC3);
  out_.create(kb_.height, kb_.width, CV_8UC3);
}

Status SimFisheyeCamera::Grab(double, hal::ImageView* rgb) {
  if (!SizeMatches(rgb, kb_.width, kb_.height) || rgb->rgb == nullptr)
    return {StatusCode::kInvalidArgument, "fisheye: image view of the wrong size"};
  Eigen::Matrix3d R;
  Eigen::Vector3d p;
  OpenCvCameraPose(d_, cam_, &R, &p);
  r_->UpdateScene(d_, /*headlight=*/false);
  for (const auto& f : remap_.faces) {
    PinholeView v;
    v.R_world_cam = R * f.R_cam_face;
    v.p_world = p;
    v.u0 = f.u0, v.u1 = f.u1, v.v0 = f.v0, v.v1 = f.v1;
    v.znear = kZNear, v.zfar = kZFar;
    v.x = f.x, v.y = f.y, v.w = f.w, v.h = f.h;
    r_->Draw(v, remap_.atlas_height);
  }
  r_->Read(remap_.atlas_width, remap_.atlas_height, atlas_.data, nullptr);
  cv::Mat out(kb_.height, kb_.width, CV_8UC3, rgb->rgb);
  cv::remap(atlas_, out, remap_.map_x, map_y_bottom_up_, cv::INTER_LINEAR, cv::BORDER_CONSTANT,
            cv::Scalar(0, 0, 0));
  return Status::Ok();
}

SimDepthCamera::SimDepthCamera(Renderer* renderer, mjData* d, const std::string& camera,
                               const DepthProfile& profile, std::uint64_t seed,
                               std::uint64_t episode, const std::string& model_name)
    : r_(renderer), d_(d), p_(profile), noise_(profile.noise, seed, episode) {
  cam_ = RequireId(renderer->model(), mjOBJ_CAMERA, camera, model_name);
  const auto& in = p_.intrinsics;
  renderer->CheckFits(in.width, in.height, "depth camera");
  raw_.create(in.height, in.width, CV_32F);
  ideal_.create(in.height, in.width, CV_32F);
}

Status SimDepthCamera::Grab(double, hal::ImageView* depth) {
  const auto& in = p_.intrinsics;
  if (!SizeMatches(depth, in.width, in.height) || depth->depth == nullptr)
    return {StatusCode::kInvalidArgument, "depth camera: image view of the wrong size"};
  PinholeView v;
  OpenCvCameraPose(d_, cam_, &v.R_world_cam, &v.p_world);
  v.u0 = (-0.5 - in.cx) / in.f, v.u1 = (in.width - 0.5 - in.cx) / in.f;
  v.v0 = (-0.5 - in.cy) / in.f, v.v1 = (in.height - 0.5 - in.cy) / in.f;
  v.znear = kZNear, v.zfar = kZFar;
  v.w = in.width, v.h = in.height;
  r_->UpdateScene(d_, /*headlight=*/true);
  r_->DrawDepth(v, in.height);
  r_->Read(in.width, in.height, nullptr, raw_.ptr<float>());
  for (int r = 0; r < in.height; ++r) {
    const float* src = raw_.ptr<float>(in.height - 1 - r);
    float* dst = ideal_.ptr<float>(r);
    for (int c = 0; c < in.width; ++c) dst[c] = LinearDepth(src[c], kZNear, kZFar);
  }
  const auto t0 = std::chrono::steady_clock::now();
  noise_.Apply(ideal_.ptr<float>(), depth->depth, in.width, in.height, frame_++);
  noise_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return Status::Ok();
}

ThirdPersonCamera::ThirdPersonCamera(Renderer* renderer, mjData* d, int width, int height)
    : r_(renderer), d_(d), w_(width), h_(height) {
  cam_ = mj_name2id(renderer->model(), mjOBJ_CAMERA, "third");
  renderer->CheckFits(width, height, "third-person camera");
  raw_.create(height, width, CV_8UC3);
}

Status ThirdPersonCamera::Grab(double, hal::ImageView* rgb) {
  if (!SizeMatches(rgb, w_, h_) || rgb->rgb == nullptr)
    return {StatusCode::kInvalidArgument, "third-person camera: image view of the wrong size"};
  r_->DrawMujocoCamera(d_, cam_, w_, h_);
  r_->Read(w_, h_, raw_.data, nullptr);
  cv::Mat out(h_, w_, CV_8UC3, rgb->rgb);
  cv::flip(raw_, out, 0);
  return Status::Ok();
}

}  // namespace omniumi::sim
