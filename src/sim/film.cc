#include "sim/film.h"

#include <algorithm>
#include <stdexcept>

#include "core/status.h"
#include "sim/cameras.h"
#include "sim/model.h"
#include "sim/video.h"

namespace omniumi::sim {

Film::Film(const mjModel* m) : m_(m) {}

void Film::Capture(double t, const mjData* d) {
  Frame f;
  f.t = t;
  f.state.Capture(m_, d);
  f.textures = std::move(pending_);
  pending_.clear();
  bytes_ += f.state.bytes();
  for (const auto& tex : f.textures) bytes_ += tex.rle.size();
  frames_.push_back(std::move(f));
}

void Film::UploadTexture(int texid, const unsigned char* rgb) {
  if (texid < 0 || texid >= m_->ntex)
    throw std::logic_error("Film::UploadTexture: no such texture");
  const int n = m_->tex_width[texid] * m_->tex_height[texid];
  Texture tex;
  tex.id = texid;
  for (int i = 0; i < n;) {
    const unsigned char* px = rgb + 3 * i;
    int run = 1;
    while (i + run < n && run < 256 && std::equal(px, px + 3, rgb + 3 * (i + run))) ++run;
    tex.rle.push_back(static_cast<std::uint8_t>(run - 1));
    tex.rle.insert(tex.rle.end(), px, px + 3);
    i += run;
  }
  // A later painting of the same texture before the next frame replaces this one.
  std::erase_if(pending_, [&](const Texture& p) { return p.id == texid; });
  pending_.push_back(std::move(tex));
}

double Film::time(int frame) const { return frames_.at(static_cast<std::size_t>(frame)).t; }

void Film::Apply(int frame, mjData* d, TextureSink* sink) const {
  const Frame& f = frames_.at(static_cast<std::size_t>(frame));
  f.state.Apply(m_, d);
  if (sink == nullptr) return;
  for (const auto& tex : f.textures) {
    const int n = m_->tex_width[tex.id] * m_->tex_height[tex.id];
    std::vector<unsigned char> rgb(static_cast<std::size_t>(3 * n));
    std::size_t o = 0;
    for (std::size_t i = 0; i + 4 <= tex.rle.size() && o < rgb.size(); i += 4) {
      const int run = tex.rle[i] + 1;
      for (int k = 0; k < run && o + 3 <= rgb.size(); ++k, o += 3)
        std::copy(&tex.rle[i + 1], &tex.rle[i + 4], &rgb[o]);
    }
    sink->UploadTexture(tex.id, rgb.data());
  }
}

void RenderFilmFrames(
    const mjModel* m, const Film& film, const FilmVideo& v,
    const std::function<void(int frame, const unsigned char* rgb, int width, int height)>& frame) {
  if (film.frames() == 0) throw core::UserError("video " + v.path + ": no frames were filmed");
  Renderer renderer(m, v.backend, RenderSettings{});
  const DataPtr d = MakeData(m);
  std::unique_ptr<hal::Camera> camera;
  if (v.camera == "third") {
    camera = std::make_unique<ThirdPersonCamera>(&renderer, d.get(), v.width, v.height);
  } else if (v.camera == "fisheye") {
    camera = std::make_unique<SimFisheyeCamera>(&renderer, d.get(), "fisheye_mount", v.fisheye,
                                                v.model_name);
  } else {
    throw core::UserError("video camera '" + v.camera + "': expected third or fisheye");
  }
  const int w = camera->width(), h = camera->height();
  std::vector<unsigned char> rgb(static_cast<std::size_t>(3 * w * h));
  for (int i = 0; i < film.frames(); ++i) {
    film.Apply(i, d.get(), &renderer);
    hal::ImageView view{w, h, 3, rgb.data(), nullptr};
    const core::Status st = camera->Grab(film.time(i), &view);
    if (!st.ok()) throw core::UserError("video " + v.path + ": " + std::string(st.message()));
    frame(i, rgb.data(), w, h);
  }
}

void RenderFilm(const mjModel* m, const Film& film, const FilmVideo& v) {
  std::unique_ptr<VideoRecorder> out;
  RenderFilmFrames(m, film, v, [&](int, const unsigned char* rgb, int w, int h) {
    if (!out) out = std::make_unique<VideoRecorder>(v.path, v.fps, w, h);
    out->Write(rgb);
  });
  out->Commit();
}

}  // namespace omniumi::sim
