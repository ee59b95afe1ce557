// Headless camera checks: the fisheye image honours the Kannala-Brandt model over the whole field
// (spheres at known directions land where cv::fisheye::projectPoints puts them), depth matches
// mj_ray, and bad backends or sizes fail with a clear error.

#include <cmath>
#include <cstdlib>
#include <memory>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/mujoco_test.h"
#include "core/status.h"
#include "sensors/fisheye.h"
#include "sim/camera_rig.h"
#include "sim/cameras.h"
#include "sim/loop.h"
#include "sim/model.h"
#include "sim/mujoco_errors.h"
#include "sim/renderer.h"
#include "sim/scene.h"
#include "sim/sensor_models.h"
#include "sim/twin.h"

namespace omniumi::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

struct Marker {
  double theta, phi;  // direction in the OpenCV camera frame (rad)
  int r, g, b;
};

// Directions up to 80 degrees off the axis, each sphere its own colour.
std::vector<Marker> Markers() {
  std::vector<Marker> m;
  const int palette[][3] = {{255, 0, 0},    {0, 255, 0},   {0, 0, 255},   {255, 255, 0},
                            {255, 0, 255},  {0, 255, 255}, {255, 128, 0}, {128, 0, 255},
                            {0, 128, 255},  {255, 0, 128}, {128, 255, 0}, {0, 255, 128},
                            {255, 255, 255}};
  const double dirs[][2] = {{0, 0},    {20, 0},   {40, 90},  {60, 180}, {70, 270},
                            {80, 0},   {80, 90},  {80, 180}, {80, 270}, {50, 45},
                            {65, 135}, {75, 225}, {80, 315}};
  for (int i = 0; i < 13; ++i)
    m.push_back(
        {dirs[i][0] * kDeg, dirs[i][1] * kDeg, palette[i][0], palette[i][1], palette[i][2]});
  return m;
}

Eigen::Vector3d CvDirection(const Marker& k) {
  return {std::sin(k.theta) * std::cos(k.phi), std::sin(k.theta) * std::sin(k.phi),
          std::cos(k.theta)};
}

// The camera sits at the origin with MuJoCo's default orientation (looking along world -z, y up):
// OpenCV frame = (x, -y, -z) of the world.
std::string SphereScene(double radius) {
  std::ostringstream xml;
  const auto markers = Markers();
  xml << "<mujoco><visual><global offwidth='1280' offheight='1024'/></visual><asset>";
  for (size_t i = 0; i < markers.size(); ++i) {
    const auto& k = markers[i];
    xml << "<material name='m" << i << "' rgba='" << k.r / 255.0 << " " << k.g / 255.0 << " "
        << k.b / 255.0 << " 1' emission='1' specular='0'/>";
  }
  xml << "</asset><worldbody><camera name='cam' pos='0 0 0'/>";
  for (size_t i = 0; i < markers.size(); ++i) {
    const Eigen::Vector3d d = CvDirection(markers[i]);
    xml << "<geom type='sphere' size='" << radius << "' pos='" << d.x() << " " << -d.y() << " "
        << -d.z() << "' material='m" << i << "' contype='0' conaffinity='0'/>";
  }
  xml << "</worldbody></mujoco>";
  return xml.str();
}

class FisheyeCamera : public testing::MujocoTest {};

TEST_F(FisheyeCamera, SpheresLandWhereOpenCvProjectsThem) {
  InstallMujocoHandlers();
  const auto m = LoadModelFromString(SphereScene(0.015), "spheres.xml");
  auto d = MakeData(m.get());
  mj_forward(m.get(), d.get());
  Renderer renderer(m.get(), GlBackend::kOsmesa, RenderSettings{});
  FisheyeProfile profile;
  profile.width = profile.height = 448;
  SimFisheyeCamera cam(&renderer, d.get(), "cam", profile, "spheres.xml");
  const int W = cam.width(), H = cam.height();
  std::vector<unsigned char> rgb(static_cast<size_t>(W * H * 3));
  hal::ImageView view{W, H, 3, rgb.data(), nullptr};
  ASSERT_TRUE(cam.Grab(0.0, &view).ok());
  if (const char* dump = std::getenv("OMNIUMI_DUMP_DIR")) {
    cv::Mat bgr;
    cv::cvtColor(cv::Mat(H, W, CV_8UC3, rgb.data()), bgr, cv::COLOR_RGB2BGR);
    cv::imwrite(std::string(dump) + "/spheres_fisheye.png", bgr);
  }

  const auto markers = Markers();
  std::vector<double> sx(markers.size()), sy(markers.size()), n(markers.size());
  for (int r = 0; r < H; ++r) {
    for (int c = 0; c < W; ++c) {
      const unsigned char* p = &rgb[static_cast<size_t>((r * W + c) * 3)];
      for (size_t i = 0; i < markers.size(); ++i) {
        const int e = std::abs(p[0] - markers[i].r) + std::abs(p[1] - markers[i].g) +
                      std::abs(p[2] - markers[i].b);
        if (e < 40) sx[i] += c, sy[i] += r, n[i] += 1;
      }
    }
  }
  for (size_t i = 0; i < markers.size(); ++i) {
    SCOPED_TRACE("marker at theta " + std::to_string(markers[i].theta / kDeg) + " deg, phi " +
                 std::to_string(markers[i].phi / kDeg) + " deg");
    ASSERT_GT(n[i], 5) << "sphere not visible";
    const cv::Point2d want = sensors::Project(cam.intrinsics(), CvDirection(markers[i]));
    EXPECT_NEAR(sx[i] / n[i], want.x, 2.0);
    EXPECT_NEAR(sy[i] / n[i], want.y, 2.0);
  }
}

// A wall tilted about two axes ~1 m in front of the camera and a rotated block before it (flat
// faces: MuJoCo draws spheres as facets, whose depth differs from mj_ray's exact sphere).
constexpr const char* kDepthScene = R"(
<mujoco><option timestep="0.001"/><visual><global offwidth="1280" offheight="1024"/></visual>
  <worldbody>
    <light pos="0 0 1" dir="0 0 -1"/>
    <camera name="cam" pos="0 0 0"/>
    <geom name="wall" type="box" size="2 2 0.01" pos="0 0 -1.0" euler="0.3 0.2 0"/>
    <geom name="block" type="box" size="0.08 0.06 0.05" pos="0.15 -0.1 -0.8" euler="0.4 -0.5 0.3"/>
  </worldbody>
</mujoco>)";

// The depth scene, its data after mj_forward and an OSMesa renderer over it.
struct DepthRig {
  DepthRig()
      : m(Load()),
        d(MakeData(m.get())),
        renderer((mj_forward(m.get(), d.get()), m.get()), GlBackend::kOsmesa, RenderSettings{}) {}
  static ModelPtr Load() {
    InstallMujocoHandlers();
    return LoadModelFromString(kDepthScene, "depth.xml");
  }
  ModelPtr m;
  DataPtr d;
  Renderer renderer;
};

class DepthCameraTest : public testing::MujocoTest {};

TEST_F(DepthCameraTest, MatchesMjRayWithinOneCentimetreAtOneMetre) {
  DepthRig rig;
  const ModelPtr& m = rig.m;
  const DataPtr& d = rig.d;
  Renderer& renderer = rig.renderer;
  DepthProfile p;
  p.intrinsics = {320, 240, 168.6, 159.5, 119.5};
  p.noise.enabled = false;
  SimDepthCamera cam(&renderer, d.get(), "cam", p, 0, 0, "depth.xml");
  std::vector<float> z(320 * 240);
  hal::ImageView view{320, 240, 1, nullptr, z.data()};
  ASSERT_TRUE(cam.Grab(0.0, &view).ok());
  Eigen::Matrix3d R;
  Eigen::Vector3d pos;
  OpenCvCameraPose(d.get(), 0, &R, &pos);
  int checked = 0, on_ball = 0;
  double worst = 0.0;
  for (int r = 2; r < 240; r += 7) {
    for (int c = 2; c < 320; c += 7) {
      const Eigen::Vector3d ray_cam((c - 159.5) / 168.6, (r - 119.5) / 168.6, 1.0);
      const Eigen::Vector3d dir = (R * ray_cam).normalized();
      int geom = -1;
      const mjtNum dist = mj_ray(m.get(), d.get(), pos.data(), dir.data(), nullptr, 1, -1, &geom);
      if (geom < 0) continue;
      const double want = dist / ray_cam.norm();  // along the optical axis
      const double got = z[static_cast<size_t>(r * 320 + c)];
      // Skip silhouette pixels, where a pixel's area straddles two surfaces.
      const Eigen::Vector3d ray_next((c + 1 - 159.5) / 168.6, (r - 119.5) / 168.6, 1.0);
      int g2 = -1;
      mj_ray(m.get(), d.get(), pos.data(), (R * ray_next).normalized().data(), nullptr, 1, -1, &g2);
      if (g2 != geom) continue;
      worst = std::max(worst, std::abs(got - want));
      EXPECT_NEAR(got, want, 0.01) << "pixel (" << c << ", " << r << ")";
      ++checked;
      if (geom == 1) ++on_ball;
    }
  }
  EXPECT_GT(checked, 1000);
  EXPECT_GT(on_ball, 5);
  EXPECT_EQ(cam.ideal().at<float>(0, 0), z[0]);  // noise off: the ideal image passes through
  std::printf("depth vs mj_ray: %d pixels, worst error %.2f mm\n", checked, 1e3 * worst);
}

TEST_F(DepthCameraTest, NoiseGrowsWithDistanceAndIsSeeded) {
  DepthRig rig;
  const DataPtr& d = rig.d;
  Renderer& renderer = rig.renderer;
  DepthProfile p;
  p.intrinsics = {160, 120, 84.3, 79.5, 59.5};
  const auto grab = [&](std::uint64_t seed) {
    SimDepthCamera cam(&renderer, d.get(), "cam", p, seed, 0, "depth.xml");
    std::vector<float> z(160 * 120);
    hal::ImageView view{160, 120, 1, nullptr, z.data()};
    EXPECT_TRUE(cam.Grab(0.0, &view).ok());
    double err2 = 0;
    int n = 0;
    for (size_t i = 0; i < z.size(); ++i) {
      const float ideal = cam.ideal().ptr<float>()[i];
      if (z[i] > 0 && ideal > 0) err2 += (z[i] - ideal) * (z[i] - ideal), ++n;
    }
    return std::make_pair(z, std::sqrt(err2 / n));
  };
  const auto [a, rms_a] = grab(1);
  const auto [b, rms_b] = grab(1);
  const auto [c, rms_c] = grab(2);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  // ~0.0036 m * d^2 at d ~ 0.8-1.3 m.
  EXPECT_GT(rms_a, 0.002);
  EXPECT_LT(rms_a, 0.008);
}

class RendererTest : public testing::MujocoTest {};

TEST_F(RendererTest, UnavailableBackendIsAClearError) {
  ::setenv("OMNIUMI_EGL_LIBRARY", "/nonexistent/libEGL.so.1", 1);
  const auto m = LoadModelFromString(kDepthScene, "depth.xml");
  try {
    Renderer renderer(m.get(), GlBackend::kEgl, RenderSettings{});
    FAIL() << "expected core::UserError";
  } catch (const core::UserError& e) {
    EXPECT_NE(std::string(e.what()).find("--gl egl unavailable"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ParseGlBackend("vulkan"), core::UserError);
}

TEST_F(RendererTest, SizesAboveTheOffscreenBufferAreClearErrors) {
  const auto m = LoadModelFromString(kDepthScene, "depth.xml");
  auto d = MakeData(m.get());
  mj_forward(m.get(), d.get());
  Renderer renderer(m.get(), GlBackend::kOsmesa, RenderSettings{});
  FisheyeProfile f;
  f.width = f.height = 1500;
  try {
    SimFisheyeCamera cam(&renderer, d.get(), "cam", f, "depth.xml");
    FAIL() << "expected core::UserError";
  } catch (const core::UserError& e) {
    EXPECT_NE(std::string(e.what()).find("exceeds the offscreen buffer 1280 x 1024"),
              std::string::npos)
        << e.what();
  }
  DepthProfile p;
  p.intrinsics = {1400, 800, 700, 699.5, 399.5};
  EXPECT_THROW(SimDepthCamera(&renderer, d.get(), "cam", p, 0, 0, "depth.xml"), core::UserError);
  EXPECT_THROW(SimFisheyeCamera(&renderer, d.get(), "no_such_camera", FisheyeProfile{}, "x"),
               core::UserError);
}

class CameraRigTest : public testing::MujocoTest {};

TEST_F(CameraRigTest, RendersAtTheCameraRatesNotPerPhysicsStep) {
  const auto m = LoadModelFromString(kDepthScene, "depth.xml");
  auto d = MakeData(m.get());
  Loop loop(m.get(), d.get());
  CameraRig::Spec spec;
  spec.fisheye_camera = spec.depth_camera = "cam";
  spec.fisheye_profile.rate_hz = 30;
  spec.depth_profile.rate_hz = 15;
  spec.depth_profile.intrinsics = {160, 120, 84.3, 79.5, 59.5};
  CameraRig rig(m.get(), d.get(), &loop, spec, "depth.xml");
  loop.Run(1.0);
  EXPECT_EQ(loop.ticks(), 1000);
  EXPECT_EQ(rig.fisheye().count, 30);
  EXPECT_EQ(rig.depth().count, 15);
  EXPECT_NEAR(rig.fisheye().stamp, 29.0 / 30.0, 1e-3);
}

// A scene's twin set moving (every joint at +-speed or still, by index) with both cameras on it.
struct MovingRig {
  std::unique_ptr<Twin> twin;
  std::unique_ptr<CameraRig> rig;
};
MovingRig MakeMovingRig(const SceneConfig& cfg, double speed, CameraRig::Spec spec) {
  MovingRig s;
  s.twin = std::make_unique<Twin>(cfg, Twin::Options::WithSeed(3));
  mjData* d = s.twin->data();
  for (int i = 0; i < s.twin->model()->nv; ++i) d->qvel[i] = speed * ((i % 3) - 1.0);
  const SensorProfile profile = LoadSensorProfile(DefaultSensorProfilePath());
  spec.fisheye_profile = profile.fisheye;
  spec.depth_profile = profile.depth;
  s.rig = std::make_unique<CameraRig>(s.twin->model(), d, &s.twin->loop(), spec, cfg.mjcf_path);
  return s;
}

// Frames rendered when read equal frames rendered at their ticks, bit for bit, on both cameras:
// the whiteboard scene moving, its ink texture repainted while frames are pending, pixels read
// at a few ticks only.
TEST_F(CameraRigTest, FramesRenderedWhenReadEqualThoseRenderedAtTheirTicks) {
  const SceneConfig cfg = ResolveScene("whiteboard_erase");
  using Side = MovingRig;
  const auto make = [&](bool eager) {
    CameraRig::Spec spec;
    spec.seed = 3;
    spec.render_every_frame = eager;
    return MakeMovingRig(cfg, 0.3, spec);
  };
  Side eager = make(true), lazy = make(false);
  const int tex = mj_name2id(eager.twin->model(), mjOBJ_TEXTURE, "ink");
  ASSERT_GE(tex, 0);
  const mjModel* m = eager.twin->model();
  std::vector<unsigned char> ink(
      static_cast<std::size_t>(3 * m->tex_width[tex] * m->tex_height[tex]));
  int compared = 0;
  std::vector<float> first;
  const auto step = [&](Side& side, long tick) {
    // Repaint at tick 120 + 200 k (fisheye frames are pending then), read at 95 + 170 k.
    if (tick % 200 == 120) {
      for (std::size_t i = 0; i < ink.size(); ++i)
        ink[i] = static_cast<unsigned char>((i / 3 + 40 * static_cast<std::size_t>(tick)) % 251);
      side.rig->UploadTexture(tex, ink.data());
    }
  };
  long tick = 0;
  const auto run = [&](long ticks) {
    for (long i = 0; i < ticks; ++i, ++tick) {
      eager.twin->Run(0.001);
      lazy.twin->Run(0.001);
      step(eager, tick);
      step(lazy, tick);
      if (tick % 170 != 95) continue;
      ASSERT_EQ(lazy.rig->fisheye().count, eager.rig->fisheye().count);
      ASSERT_EQ(lazy.rig->depth().stamp, eager.rig->depth().stamp);
      EXPECT_TRUE(lazy.rig->fisheye().pending());
      EXPECT_EQ(lazy.rig->fisheye().rgb(), eager.rig->fisheye().rgb()) << "tick " << tick;
      EXPECT_EQ(lazy.rig->depth().depth(), eager.rig->depth().depth()) << "tick " << tick;
      if (compared == 0) first = lazy.rig->depth().depth();
      ++compared;
    }
  };
  run(1200);
  EXPECT_EQ(compared, 7);
  const CameraRig::Timing te = eager.rig->timing(), tl = lazy.rig->timing();
  EXPECT_EQ(tl.taken, te.taken);
  EXPECT_EQ(te.rendered, te.taken);
  // 7 reads of each camera, plus the fisheye frames pending at the 6 repaints.
  EXPECT_LE(tl.rendered, 2 * 7 + 6);
  EXPECT_GT(te.taken, 50);
  EXPECT_NE(lazy.rig->depth().depth(), first) << "the scene should move";
}

// A renderer kept from another episode of the scene (its own randomisation, the ink painted)
// draws what a new one does: the pool is invisible in the pixels.
class RendererPoolTest : public testing::MujocoTest {};

TEST_F(RendererPoolTest, AKeptRendererDrawsWhatANewOneDoes) {
  const SceneConfig cfg = ResolveScene("whiteboard_erase");
  const SensorProfile profile = LoadSensorProfile(DefaultSensorProfilePath());
  Twin first(cfg, Twin::Options::WithSeed(1)), second(cfg, Twin::Options::WithSeed(2));
  // Randomise the second as a task does: lights, colours, sizes of primitive geoms.
  mjModel* m2 = second.mutable_model();
  for (int i = 0; i < m2->nlight; ++i) m2->light_diffuse[3 * i] *= 0.7f;
  for (int g = 0; g < m2->ngeom; ++g) {
    m2->geom_rgba[4 * g + 1] *= 0.8f;
    if (m2->geom_type[g] == mjGEOM_BOX) m2->geom_size[3 * g] *= 1.1;
  }
  mj_forward(m2, second.data());
  const int tex = mj_name2id(m2, mjOBJ_TEXTURE, "ink");
  ASSERT_GE(tex, 0);
  RendererPool pool;
  const auto grab = [&](Twin& twin, RendererPool* p, bool paint) {
    Loop loop(twin.model(), twin.data());
    CameraRig::Spec spec;
    spec.fisheye_profile = profile.fisheye;
    spec.depth_profile = profile.depth;
    spec.renderers = p;
    CameraRig rig(twin.model(), twin.data(), &loop, spec, cfg.mjcf_path);
    if (paint) {
      std::vector<unsigned char> ink(
          static_cast<std::size_t>(3 * m2->tex_width[tex] * m2->tex_height[tex]), 20);
      rig.UploadTexture(tex, ink.data());
    }
    loop.Tick();
    return std::make_pair(rig.fisheye().rgb(), rig.depth().depth());
  };
  grab(first, &pool, true);  // leaves a renderer with the first model and black ink
  EXPECT_EQ(pool.made(), 1);
  const auto kept = grab(second, &pool, false);
  EXPECT_EQ(pool.reused(), 1);
  const auto fresh = grab(second, nullptr, false);
  EXPECT_EQ(kept.first, fresh.first);
  EXPECT_EQ(kept.second, fresh.second);
  const auto other = grab(first, nullptr, false);
  EXPECT_NE(other.first, fresh.first) << "the randomisation should show";
}

// The lean settings (culling, opaque planes last, unlit depth) leave every pixel of both cameras
// as the plain path draws it, on each task scene with the arm and the objects moving, while
// leaving geoms out of views; multisampled too.
void ExpectLeanDrawsThePlainPixels(const std::string& scene, int multisamples) {
  const SceneConfig cfg = ResolveScene(scene);
  const auto make = [&](bool lean) {
    CameraRig::Spec spec;
    spec.settings.lean = lean;
    spec.settings.multisamples = multisamples;
    spec.render_every_frame = true;
    return MakeMovingRig(cfg, 0.6, spec);
  };
  MovingRig plain = make(false), lean = make(true);
  long fisheye_seen = 0, depth_seen = 0;
  for (int tick = 0; tick < 1500; ++tick) {
    plain.twin->Run(0.001);
    lean.twin->Run(0.001);
    ASSERT_EQ(lean.rig->fisheye().count, plain.rig->fisheye().count);
    ASSERT_EQ(lean.rig->depth().count, plain.rig->depth().count);
    if (lean.rig->fisheye().count > fisheye_seen) {
      fisheye_seen = lean.rig->fisheye().count;
      ASSERT_EQ(lean.rig->fisheye().rgb(), plain.rig->fisheye().rgb())
          << scene << ": fisheye frame " << fisheye_seen;
    }
    if (lean.rig->depth().count > depth_seen) {
      depth_seen = lean.rig->depth().count;
      ASSERT_EQ(lean.rig->depth().depth(), plain.rig->depth().depth())
          << scene << ": depth frame " << depth_seen;
    }
  }
  EXPECT_GE(fisheye_seen, 40);
  EXPECT_GE(depth_seen, 40);
  EXPECT_EQ(plain.rig->renderer().geoms_skipped(), 0);
  EXPECT_GT(lean.rig->renderer().geoms_skipped(), 0) << "the views should leave geoms out";
  EXPECT_LT(lean.rig->renderer().geoms_drawn(), plain.rig->renderer().geoms_drawn());
}

class LeanRenderingTest : public testing::MujocoTest,
                          public ::testing::WithParamInterface<const char*> {};

TEST_P(LeanRenderingTest, DrawsThePlainPixelsWithFewerGeoms) {
  ExpectLeanDrawsThePlainPixels(GetParam(), 0);
}

class LeanRenderingMultisampledTest : public testing::MujocoTest {};

TEST_F(LeanRenderingMultisampledTest, DrawsThePlainPixels) {
  ExpectLeanDrawsThePlainPixels("bottle_pick_place", 4);
}

INSTANTIATE_TEST_SUITE_P(TaskScenes, LeanRenderingTest,
                         ::testing::Values("bottle_pick_place", "whiteboard_erase",
                                           "nested_cup_release", "handheld_block",
                                           "whiteboard_erase_handheld"));

}  // namespace
}  // namespace omniumi::sim
