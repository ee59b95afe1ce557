// A film written as a video, on its own executable: FFmpeg's encoder threads (through OpenCV's
// videoio) can still be winding down at exit, and LeakSanitizer's exit-time scan of them crashed
// once on CI ("Tracer caught signal 11" after the test had passed, 1 run in ~25), so the
// sanitizer build runs this file without the leak check (tests/CMakeLists.txt). The film's own
// code is leak-checked by film_test, which draws the same frames without encoding them.

#include <unistd.h>

#include <filesystem>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "common/mujoco_test.h"
#include "core/status.h"
#include "sim/film.h"
#include "sim/scene.h"
#include "sim/twin.h"

namespace omniumi::sim {
namespace {

class FilmTest : public testing::MujocoTest {};

TEST_F(FilmTest, WritesAWebmVideoAtomically) {
  Twin twin(ResolveScene("whiteboard_erase"), Twin::Options::WithSeed(3));
  mjData* d = twin.data();
  for (int i = 0; i < twin.model()->nv; ++i) d->qvel[i] = 0.3 * ((i % 3) - 1.0);
  Film film(twin.model());
  twin.loop().Add("test.film", Stage::kRead, 30.0, [&](double t, double) {
    film.Capture(t, d);
    return core::Status::Ok();
  });
  twin.Run(0.3);
  ASSERT_GE(film.frames(), 9);
  const auto dir =
      std::filesystem::temp_directory_path() / ("omniumi_film_video_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  FilmVideo v;
  v.path = (dir / "clip.webm").string();
  v.width = 320;
  v.height = 240;
  RenderFilm(twin.model(), film, v);
  EXPECT_GT(std::filesystem::file_size(v.path), 1000u);
  for (const auto& e : std::filesystem::directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find(".partial"), std::string::npos);
  v.camera = "sideways";
  EXPECT_THROW(RenderFilm(twin.model(), film, v), core::UserError);
  const Film empty(twin.model());
  v.camera = "third";
  EXPECT_THROW(RenderFilm(twin.model(), empty, v), core::UserError);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace omniumi::sim
