#pragma once
// Pinhole depth camera (RealSense class) and its noise model, MuJoCo-free: the same model turns
// an ideal depth image (sim) or a driver's image (hardware) into what a policy sees.

#include <cstdint>

namespace omniumi::sensors {

// Square pixels; pixel centres at integer coordinates (OpenCV).
struct PinholeIntrinsics {
  int width = 0, height = 0;
  double f = 0.0;  // px
  double cx = 0.0, cy = 0.0;
};

struct DepthNoiseSpec {
  bool enabled = true;           // noise and edge dropout; the range limits always apply
  double sigma_at_1m = 0.0036;   // m; the std grows with the square of the depth
  double edge_threshold = 0.03;  // m; a jump larger than this to a 4-neighbour invalidates
  double min_range = 0.1;        // m; nearer or farther depths read as 0 (invalid)
  double max_range = 3.0;        // m
};

// Pixel i of frame n draws core::NormalFromBits(SplitMix64(key(seed, episode, n) + i)): a frame's
// noise does not depend on which earlier frames were rendered (a twin renders only the frames
// that are read), nor a pixel's on the others. A few ns a pixel, against ~50 ns for Box-Muller
// over mt19937_64 (benchmarks/sensing_benchmark.cc).
class DepthNoiseModel {
 public:
  DepthNoiseModel(const DepthNoiseSpec& spec, std::uint64_t seed, std::uint64_t episode);
  // in: ideal z-depth (m, row-major w x h); out: measured depth, 0 where invalid. in != out.
  // `frame`: the frame's index in the camera's stream. Allocation-free.
  void Apply(const float* in, float* out, int width, int height, std::uint64_t frame);
  // The next frame of the stream (0, 1, 2, ... over calls).
  void Apply(const float* in, float* out, int width, int height) {
    Apply(in, out, width, height, next_frame_);
  }
  [[nodiscard]] const DepthNoiseSpec& spec() const { return spec_; }

 private:
  DepthNoiseSpec spec_;
  std::uint64_t stream_;
  std::uint64_t next_frame_ = 0;
};

}  // namespace omniumi::sensors
