#include "sensors/depth_camera.h"

#include <cmath>
#include <cstddef>

namespace omniumi::sensors {

DepthNoiseModel::DepthNoiseModel(const DepthNoiseSpec& spec, std::uint64_t seed,
                                 std::uint64_t episode)
    : spec_(spec), rng_(seed, episode, "depth_noise") {}

void DepthNoiseModel::Apply(const float* in, float* out, int width, int height) {
  const auto at = [&](int r, int c) {
    return in[static_cast<std::size_t>(r) * static_cast<std::size_t>(width) +
              static_cast<std::size_t>(c)];
  };
  for (int r = 0; r < height; ++r) {
    for (int c = 0; c < width; ++c) {
      const double z = at(r, c);
      float& o = out[static_cast<std::size_t>(r) * static_cast<std::size_t>(width) +
                     static_cast<std::size_t>(c)];
      if (!(z >= spec_.min_range && z <= spec_.max_range)) {
        o = 0.0f;
        continue;
      }
      if (!spec_.enabled) {
        o = static_cast<float>(z);
        continue;
      }
      bool edge = false;
      if (r > 0) edge |= std::abs(at(r - 1, c) - z) > spec_.edge_threshold;
      if (r + 1 < height) edge |= std::abs(at(r + 1, c) - z) > spec_.edge_threshold;
      if (c > 0) edge |= std::abs(at(r, c - 1) - z) > spec_.edge_threshold;
      if (c + 1 < width) edge |= std::abs(at(r, c + 1) - z) > spec_.edge_threshold;
      // Draw for every in-range pixel, edge or not, so one pixel's state never shifts the
      // stream of the others.
      const double noisy = z + rng_.Normal(0.0, spec_.sigma_at_1m * z * z);
      o = edge ? 0.0f : static_cast<float>(noisy);
    }
  }
}

}  // namespace omniumi::sensors
