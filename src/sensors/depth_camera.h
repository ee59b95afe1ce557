#pragma once
// Pinhole depth camera (RealSense class) and its noise model, MuJoCo-free: the same model turns
// an ideal depth image (sim) or a driver's image (hardware) into what a policy sees.

#include <cstdint>

#include "core/rng.h"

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

class DepthNoiseModel {
 public:
  DepthNoiseModel(const DepthNoiseSpec& spec, std::uint64_t seed, std::uint64_t episode);
  // in: ideal z-depth (m, row-major w x h); out: measured depth, 0 where invalid. in != out.
  // Allocation-free.
  void Apply(const float* in, float* out, int width, int height);
  [[nodiscard]] const DepthNoiseSpec& spec() const { return spec_; }

 private:
  DepthNoiseSpec spec_;
  core::Rng rng_;
};

}  // namespace omniumi::sensors
