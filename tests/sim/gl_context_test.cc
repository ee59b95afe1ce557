// The EGL backend on its own executable: a GPU driver's threads can outlive the test body, and
// LeakSanitizer's exit-time scan of them crashed on CI, so the sanitizer build runs this file
// without the leak check (tests/CMakeLists.txt). OSMesa is exercised by every other render test.

#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "common/mujoco_test.h"
#include "core/status.h"
#include "hal/types.h"
#include "sim/cameras.h"
#include "sim/model.h"
#include "sim/mujoco_errors.h"
#include "sim/renderer.h"
#include "sim/sensor_models.h"

namespace omniumi::sim {
namespace {

constexpr const char* kScene = R"(
<mujoco><visual><global offwidth="640" offheight="480"/></visual>
  <worldbody>
    <light pos="0 0 1" dir="0 0 -1"/>
    <camera name="cam" pos="0 0 0"/>
    <geom type="box" size="2 2 0.01" pos="0 0 -1.0" euler="0.3 0.2 0" rgba="0.8 0.6 0.2 1"/>
    <geom type="box" size="0.08 0.06 0.05" pos="0.15 -0.1 -0.8" rgba="0.1 0.3 0.9 1"/>
  </worldbody>
</mujoco>)";

// Renders one fisheye frame and returns its per-channel mean and first-channel spread.
std::pair<double, double> GrabStats(mjData* d, Renderer* renderer) {
  FisheyeProfile p;
  SimFisheyeCamera cam(renderer, d, "cam", p, "scene.xml");
  std::vector<unsigned char> rgb(static_cast<size_t>(cam.width() * cam.height() * 3));
  hal::ImageView view{cam.width(), cam.height(), 3, rgb.data(), nullptr};
  EXPECT_TRUE(cam.Grab(0.0, &view).ok());
  cv::Scalar mean, sd;
  cv::meanStdDev(cv::Mat(cam.height(), cam.width(), CV_8UC3, rgb.data()), mean, sd);
  return {mean[0] + mean[1] + mean[2], sd[0]};
}

class GlContextTest : public testing::MujocoTest {};

TEST_F(GlContextTest, EglRendersAndSurvivesTheLastContextGoing) {
  InstallMujocoHandlers();
  const auto m = LoadModelFromString(kScene, "scene.xml");
  auto d = MakeData(m.get());
  mj_forward(m.get(), d.get());
  std::pair<double, double> first;
  {
    Renderer renderer(m.get(), GlBackend::kEgl, RenderSettings{});
    EXPECT_FALSE(renderer.gl_description().empty());
    first = GrabStats(d.get(), &renderer);
    EXPECT_GT(first.first, 30.0);
    EXPECT_GT(first.second, 5.0);
  }
  // The display was terminated with the last context; a new renderer initialises it again and
  // draws the same image.
  Renderer again(m.get(), GlBackend::kEgl, RenderSettings{});
  const auto second = GrabStats(d.get(), &again);
  EXPECT_DOUBLE_EQ(second.first, first.first);
  EXPECT_DOUBLE_EQ(second.second, first.second);
  // Two live contexts: destroying one leaves the other drawing.
  { Renderer extra(m.get(), GlBackend::kEgl, RenderSettings{}); }
  EXPECT_DOUBLE_EQ(GrabStats(d.get(), &again).first, first.first);
  // This process bound EGL; OSMesa is refused rather than silently broken.
  EXPECT_THROW(Renderer(m.get(), GlBackend::kOsmesa, RenderSettings{}), core::UserError);
}

}  // namespace
}  // namespace omniumi::sim
