// Videos of benchmark episodes (sim/film.h): filming a frame while the episode runs against one
// physics tick, and rendering + encoding a filmed frame afterwards against grabbing the same
// third-person camera live, in the same run, at the sizes a report's video can have.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "sim/cameras.h"
#include "sim/film.h"
#include "sim/renderer.h"
#include "sim/scene.h"
#include "sim/twin.h"

namespace omniumi {
namespace {

constexpr const char* kScene = "whiteboard_erase";

// A twin of the whiteboard scene after 0.5 s with everything set moving.
std::unique_ptr<sim::Twin> MovingTwin() {
  auto twin =
      std::make_unique<sim::Twin>(sim::ResolveScene(kScene), sim::Twin::Options::WithSeed(1));
  for (int i = 0; i < twin->model()->nv; ++i) twin->data()->qvel[i] = 0.2 * ((i % 3) - 1.0);
  twin->Run(0.5);
  return twin;
}

void BM_TwinTick(benchmark::State& state) {
  auto twin = MovingTwin();
  for (auto _ : state) twin->loop().Tick();
  state.SetItemsProcessed(state.iterations());
}

void BM_FilmCapture(benchmark::State& state) {
  auto twin = MovingTwin();
  sim::Film film(twin->model());
  for (auto _ : state) {
    film.Capture(0.0, twin->data());
    if (film.frames() >= 2000) {
      state.PauseTiming();
      film = sim::Film(twin->model());
      state.ResumeTiming();
    }
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["bytes_per_frame"] =
      static_cast<double>(film.bytes()) / std::max(1, film.frames());
}

// The baseline: the third-person camera grabbed live (render + read back), w x h.
void BM_LiveGrab(benchmark::State& state) {
  const int w = static_cast<int>(state.range(0)), h = w * 3 / 4;
  auto twin = MovingTwin();
  sim::Renderer r(twin->model(), sim::GlBackend::kOsmesa, sim::RenderSettings{});
  sim::ThirdPersonCamera cam(&r, twin->data(), w, h);
  std::vector<unsigned char> rgb(static_cast<std::size_t>(3 * w * h));
  for (auto _ : state) {
    hal::ImageView v{w, h, 3, rgb.data(), nullptr};
    benchmark::DoNotOptimize(cam.Grab(0.0, &v));
  }
  state.SetItemsProcessed(state.iterations());
}

// A filmed frame rendered and encoded into an H.264 video (per frame, 60-frame films).
void BM_FilmToVideo(benchmark::State& state) {
  const int w = static_cast<int>(state.range(0)), h = w * 3 / 4;
  auto twin = MovingTwin();
  sim::Film film(twin->model());
  for (int i = 0; i < 60; ++i) {
    twin->Run(1.0 / 30.0);
    film.Capture(i / 30.0, twin->data());
  }
  const auto path = std::filesystem::temp_directory_path() / "omniumi_film_benchmark.mp4";
  sim::FilmVideo v;
  v.path = path.string();
  v.width = w;
  v.height = h;
  for (auto _ : state) sim::RenderFilm(twin->model(), film, v);
  state.SetItemsProcessed(state.iterations() * film.frames());
  std::filesystem::remove(path);
}

BENCHMARK(BM_TwinTick);
BENCHMARK(BM_FilmCapture);
BENCHMARK(BM_LiveGrab)->Arg(320)->Arg(480)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FilmToVideo)->Arg(320)->Arg(480)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace omniumi
