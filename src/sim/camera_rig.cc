#include "sim/camera_rig.h"

#include <chrono>

namespace omniumi::sim {

namespace {
using Clock = std::chrono::steady_clock;
double Since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}
}  // namespace

CameraRig::CameraRig(const mjModel* m, mjData* d, Loop* loop, const Spec& spec,
                     const std::string& model_name)
    : m_(m),
      live_(d),
      eager_(spec.render_every_frame),
      pool_(spec.renderers),
      fisheye_drops_(spec.fisheye_profile.faults, spec.seed, spec.episode, "fisheye"),
      depth_drops_(spec.depth_profile.faults, spec.seed, spec.episode, "depth") {
  renderer_ = pool_ != nullptr ? pool_->Take(m, spec.backend, spec.settings)
                               : std::make_unique<Renderer>(m, spec.backend, spec.settings);
  if (!eager_) scratch_ = MakeData(m);
  mjData* draw_from = eager_ ? d : scratch_.get();
  if (spec.fisheye) {
    fisheye_ = std::make_unique<SimFisheyeCamera>(renderer_.get(), draw_from, spec.fisheye_camera,
                                                  spec.fisheye_profile, model_name);
    fisheye_frame_.width = fisheye_->width();
    fisheye_frame_.height = fisheye_->height();
    fisheye_frame_.rgb_.resize(static_cast<size_t>(fisheye_->width() * fisheye_->height() * 3));
    fisheye_frame_.develop_ = [this] { DevelopFisheye(); };
    loop->Add("camera.fisheye", Stage::kRead, spec.fisheye_profile.rate_hz,
              [this](double t, double) {
                if (!fisheye_drops_.Drop(t)) Take(t, &fisheye_frame_, &fisheye_state_, &fisheye_t_);
                return core::Status::Ok();
              });
  }
  if (spec.depth) {
    depth_ =
        std::make_unique<SimDepthCamera>(renderer_.get(), draw_from, spec.depth_camera,
                                         spec.depth_profile, spec.seed, spec.episode, model_name);
    depth_frame_.width = depth_->width();
    depth_frame_.height = depth_->height();
    depth_frame_.depth_.resize(static_cast<size_t>(depth_->width() * depth_->height()));
    depth_frame_.develop_ = [this] { DevelopDepth(); };
    loop->Add("camera.depth", Stage::kRead, spec.depth_profile.rate_hz, [this](double t, double) {
      if (!depth_drops_.Drop(t)) Take(t, &depth_frame_, &depth_state_, &depth_t_);
      return core::Status::Ok();
    });
  }
}

void CameraRig::Take(double t, CameraFrame* frame, RenderState* state, double* taken_at) {
  const auto t0 = Clock::now();
  *taken_at = t;
  if (!eager_) state->Capture(m_, live_);
  frame->stamp = t, ++frame->count, ++taken_;
  frame->pending_ = true;
  take_s_ += Since(t0);
  if (eager_) frame->Develop();
}

CameraRig::~CameraRig() {
  fisheye_.reset();
  depth_.reset();
  if (pool_ != nullptr) pool_->Give(std::move(renderer_));
}

void CameraRig::DevelopFisheye() {
  const auto t0 = Clock::now();
  if (!eager_) fisheye_state_.Apply(m_, scratch_.get());
  hal::ImageView v{fisheye_frame_.width, fisheye_frame_.height, 3, fisheye_frame_.rgb_.data(),
                   nullptr};
  // Grab fails only for a view of the wrong size, which the rig never makes.
  (void)fisheye_->Grab(fisheye_t_, &v);
  ++rendered_;
  render_s_ += Since(t0);
}

void CameraRig::DevelopDepth() {
  const auto t0 = Clock::now();
  const double noise0 = depth_->noise_seconds();
  if (!eager_) depth_state_.Apply(m_, scratch_.get());
  hal::ImageView v{depth_frame_.width, depth_frame_.height, 1, nullptr, depth_frame_.depth_.data()};
  depth_->SetFrame(static_cast<std::uint64_t>(depth_frame_.count - 1));
  (void)depth_->Grab(depth_t_, &v);
  ++rendered_;
  render_s_ += Since(t0) - (depth_->noise_seconds() - noise0);
}

void CameraRig::UploadTexture(int texid, const unsigned char* rgb) {
  fisheye_frame_.Develop();  // a frame taken with the old textures
  renderer_->UploadTexture(texid, rgb);
}

CameraRig::Timing CameraRig::timing() const {
  Timing t;
  t.render_s = render_s_;
  t.noise_s = depth_ ? depth_->noise_seconds() : 0.0;
  t.take_s = take_s_;
  t.taken = taken_;
  t.rendered = rendered_;
  return t;
}

}  // namespace omniumi::sim
