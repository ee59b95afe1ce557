#include "sim/camera_rig.h"

namespace omniumi::sim {

CameraRig::CameraRig(const mjModel* m, mjData* d, Loop* loop, const Spec& spec,
                     const std::string& model_name) {
  renderer_ = std::make_unique<Renderer>(m, spec.backend, spec.settings);
  if (spec.fisheye) {
    fisheye_ = std::make_unique<SimFisheyeCamera>(renderer_.get(), d, spec.fisheye_camera,
                                                  spec.fisheye_profile, model_name);
    fisheye_frame_.width = fisheye_->width();
    fisheye_frame_.height = fisheye_->height();
    fisheye_frame_.rgb.resize(static_cast<size_t>(fisheye_->width() * fisheye_->height() * 3));
    loop->Add("camera.fisheye", Stage::kRead, spec.fisheye_profile.rate_hz,
              [this](double t, double) {
                hal::ImageView v{fisheye_frame_.width, fisheye_frame_.height, 3,
                                 fisheye_frame_.rgb.data(), nullptr};
                const core::Status st = fisheye_->Grab(t, &v);
                if (st.ok()) fisheye_frame_.stamp = t, ++fisheye_frame_.count;
                return st;
              });
  }
  if (spec.depth) {
    depth_ =
        std::make_unique<SimDepthCamera>(renderer_.get(), d, spec.depth_camera, spec.depth_profile,
                                         spec.seed, spec.episode, model_name);
    depth_frame_.width = depth_->width();
    depth_frame_.height = depth_->height();
    depth_frame_.depth.resize(static_cast<size_t>(depth_->width() * depth_->height()));
    loop->Add("camera.depth", Stage::kRead, spec.depth_profile.rate_hz, [this](double t, double) {
      hal::ImageView v{depth_frame_.width, depth_frame_.height, 1, nullptr,
                       depth_frame_.depth.data()};
      const core::Status st = depth_->Grab(t, &v);
      if (st.ok()) depth_frame_.stamp = t, ++depth_frame_.count;
      return st;
    });
  }
}

}  // namespace omniumi::sim
