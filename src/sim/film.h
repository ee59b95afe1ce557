#pragma once
// A film of an episode: what MuJoCo's renderer reads of each frame's state (body, geom, site,
// camera and light poses, tendon paths) and the task textures painted at that frame, taken at a
// video's rate while the episode runs, so that a video can be rendered after the episode ends,
// only if it is wanted (a benchmark keeps the videos of failed episodes) and without rerunning
// the physics. Rendering a film gives the same pixels as grabbing the camera live at those ticks
// (tested). Copying the arrays costs microseconds a frame; rendering costs milliseconds.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "sim/gl_context.h"
#include "sim/render_state.h"
#include "sim/renderer.h"
#include "sim/sensor_models.h"

namespace omniumi::sim {

class Film final : public TextureSink {
 public:
  // m: the episode's model (after randomisation); it must outlive the film.
  explicit Film(const mjModel* m);
  // A frame from d's current render-relevant state, with the textures painted since the last.
  void Capture(double t, const mjData* d);
  // TextureSink: recorded (run-length coded) and applied before the next captured frame.
  [[nodiscard]] const mjModel* model() const override { return m_; }
  void UploadTexture(int texid, const unsigned char* rgb) override;

  [[nodiscard]] int frames() const { return static_cast<int>(frames_.size()); }
  [[nodiscard]] double time(int frame) const;
  // Memory held (bytes), for the caller's budget.
  [[nodiscard]] std::size_t bytes() const { return bytes_; }
  // Writes frame i's state into d (same model) and paints its textures into `sink` (may be
  // null); d's other fields are untouched.
  void Apply(int frame, mjData* d, TextureSink* sink) const;

 private:
  struct Texture {
    int id = 0;
    std::vector<std::uint8_t> rle;  // (count-1, r, g, b) quadruples, runs of <= 256 pixels
  };
  struct Frame {
    double t = 0.0;
    RenderState state;
    std::vector<Texture> textures;
  };
  const mjModel* m_;
  std::vector<Frame> frames_;
  std::vector<Texture> pending_;
  std::size_t bytes_ = 0;
};

struct FilmVideo {
  std::string path;               // .mp4 (H.264: plays in browsers), .webm or .avi
  std::string camera = "third";   // third (the scene's "third" camera) or fisheye (the wrist view)
  int width = 320, height = 240;  // third only (even, for H.264); fisheye: the profile's size
  double fps = 15.0;              // frames per second of the video file (the film's rate)
  GlBackend backend = GlBackend::kOsmesa;
  FisheyeProfile fisheye;  // lens and size of the fisheye view
  std::string model_name;  // for error messages
};

// Renders every frame of `film` (of model m) through the video's camera and hands each image
// (top-down RGB, width x height) to `frame`. Makes its own GL context on the calling thread.
// core::UserError when the camera cannot be had.
void RenderFilmFrames(
    const mjModel* m, const Film& film, const FilmVideo& video,
    const std::function<void(int frame, const unsigned char* rgb, int width, int height)>& frame);

// The frames into a video written atomically (sim/video.h); core::UserError when the camera or
// the file cannot be had.
void RenderFilm(const mjModel* m, const Film& film, const FilmVideo& video);

}  // namespace omniumi::sim
