// A film rendered after the run gives the same pixels as the cameras grabbed live at the same
// ticks: third-person and fisheye, with a task texture repainted while it runs. Writing a film
// as a video: film_video_test.cc.

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/mujoco_test.h"
#include "core/status.h"
#include "sim/cameras.h"
#include "sim/film.h"
#include "sim/model.h"
#include "sim/renderer.h"
#include "sim/scene.h"
#include "sim/sensor_models.h"
#include "sim/twin.h"

namespace omniumi::sim {
namespace {

// A texture pattern that changes with k: stripes of two colours.
std::vector<unsigned char> Pattern(const mjModel* m, int tex, int k) {
  const int w = m->tex_width[tex], h = m->tex_height[tex];
  std::vector<unsigned char> rgb(static_cast<std::size_t>(3 * w * h));
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) {
      const bool on = ((c + 7 * k) / 9 + r / 11) % 2 == 0;
      unsigned char* px = &rgb[static_cast<std::size_t>(3 * (r * w + c))];
      px[0] = on ? 200 : 247;
      px[1] = on ? static_cast<unsigned char>(30 + 20 * k) : 247;
      px[2] = on ? 35 : 247;
    }
  return rgb;
}

struct Live {
  std::vector<std::vector<unsigned char>> frames;
  int w = 0, h = 0;
};

// Runs the whiteboard scene for `seconds` with the bodies set moving, grabbing `camera` live at
// 30 Hz into `live` and filming the same ticks; the board's ink texture is repainted every 5th
// frame into both.
void RunBoth(const std::string& camera, double seconds, Live* live, Film** film_out,
             std::unique_ptr<Twin>* twin_out, std::unique_ptr<Film>* film_hold) {
  const SceneConfig cfg = ResolveScene("whiteboard_erase");
  auto twin = std::make_unique<Twin>(cfg, Twin::Options::WithSeed(3));
  mjData* d = twin->data();
  const mjModel* m = twin->model();
  for (int i = 0; i < m->nv; ++i) d->qvel[i] = 0.3 * ((i % 3) - 1.0);
  auto renderer = std::make_shared<Renderer>(m, GlBackend::kOsmesa, RenderSettings{});
  std::shared_ptr<hal::Camera> cam;
  const FisheyeProfile fisheye = LoadSensorProfile(DefaultSensorProfilePath()).fisheye;
  if (camera == "third")
    cam = std::make_shared<ThirdPersonCamera>(renderer.get(), d, 320, 240);
  else
    cam = std::make_shared<SimFisheyeCamera>(renderer.get(), d, "fisheye_mount", fisheye,
                                             cfg.mjcf_path);
  live->w = cam->width();
  live->h = cam->height();
  auto film = std::make_unique<Film>(m);
  const int tex = mj_name2id(m, mjOBJ_TEXTURE, "ink");
  ASSERT_GE(tex, 0);
  int k = 0;
  Film* f = film.get();
  twin->loop().Add("test.both", Stage::kRead, 30.0, [=, &k](double t, double) {
    if (k % 5 == 0) {
      const auto rgb = Pattern(m, tex, k / 5);
      renderer->UploadTexture(tex, rgb.data());
      f->UploadTexture(tex, rgb.data());
    }
    ++k;
    std::vector<unsigned char> img(static_cast<std::size_t>(3 * live->w * live->h));
    hal::ImageView v{live->w, live->h, 3, img.data(), nullptr};
    const core::Status st = cam->Grab(t, &v);
    if (!st.ok()) return st;
    live->frames.push_back(std::move(img));
    f->Capture(t, d);
    return core::Status::Ok();
  });
  twin->Run(seconds);
  *film_out = film.get();
  *film_hold = std::move(film);
  *twin_out = std::move(twin);
}

void ExpectSamePixels(const std::string& camera) {
  Live live;
  Film* film = nullptr;
  std::unique_ptr<Twin> twin;
  std::unique_ptr<Film> hold;
  RunBoth(camera, 1.0, &live, &film, &twin, &hold);
  ASSERT_EQ(film->frames(), static_cast<int>(live.frames.size()));
  ASSERT_GE(film->frames(), 29);
  FilmVideo v;
  v.camera = camera;
  v.width = 320;
  v.height = 240;
  v.fisheye = LoadSensorProfile(DefaultSensorProfilePath()).fisheye;
  int compared = 0;
  bool moved = false;
  RenderFilmFrames(twin->model(), *film, v, [&](int i, const unsigned char* rgb, int w, int h) {
    ASSERT_EQ(w, live.w);
    ASSERT_EQ(h, live.h);
    const auto& ref = live.frames[static_cast<std::size_t>(i)];
    const auto n = static_cast<std::size_t>(3 * w * h);
    std::size_t differ = 0;
    for (std::size_t p = 0; p < n; ++p) differ += rgb[p] != ref[p];
    EXPECT_EQ(differ, 0u) << camera << " frame " << i;
    if (i > 0 && !std::equal(ref.begin(), ref.end(), live.frames[0].begin())) moved = true;
    ++compared;
  });
  EXPECT_EQ(compared, film->frames());
  EXPECT_TRUE(moved) << "the scene should change over the second";
  EXPECT_GT(film->bytes(), 0u);
}

class FilmTest : public testing::MujocoTest {};

TEST_F(FilmTest, ThirdPersonFramesEqualTheLiveOnes) { ExpectSamePixels("third"); }

TEST_F(FilmTest, FisheyeFramesEqualTheLiveOnes) { ExpectSamePixels("fisheye"); }

}  // namespace
}  // namespace omniumi::sim
