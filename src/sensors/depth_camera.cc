#include "sensors/depth_camera.h"

#include <cmath>
#include <cstddef>

#include "core/rng.h"

namespace omniumi::sensors {

DepthNoiseModel::DepthNoiseModel(const DepthNoiseSpec& spec, std::uint64_t seed,
                                 std::uint64_t episode)
    : spec_(spec), stream_(core::DeriveSeed(seed, episode, "depth_noise")) {}

void DepthNoiseModel::Apply(const float* in, float* out, int width, int height,
                            std::uint64_t frame) {
  next_frame_ = frame + 1;
  // Pixel i of this frame draws from counter key + i: its noise needs no other pixel's.
  const std::uint64_t key = core::SplitMix64(stream_ ^ core::SplitMix64(frame));
  const auto zmin = static_cast<float>(spec_.min_range), zmax = static_cast<float>(spec_.max_range);
  const auto edge_dz = static_cast<float>(spec_.edge_threshold);
  const auto sigma = static_cast<float>(spec_.sigma_at_1m);
  const auto w = static_cast<std::size_t>(width);
  for (int r = 0; r < height; ++r) {
    const float* row = in + static_cast<std::size_t>(r) * w;
    const float* up = r > 0 ? row - w : nullptr;
    const float* down = r + 1 < height ? row + w : nullptr;
    float* o = out + static_cast<std::size_t>(r) * w;
    for (std::size_t c = 0; c < w; ++c) {
      const float z = row[c];
      if (!(z >= zmin && z <= zmax)) {
        o[c] = 0.0f;
        continue;
      }
      if (!spec_.enabled) {
        o[c] = z;
        continue;
      }
      const float n =
          core::NormalFromBits(core::SplitMix64(key + static_cast<std::uint64_t>(r) * w + c));
      bool edge = false;
      if (up != nullptr) edge |= std::abs(up[c] - z) > edge_dz;
      if (down != nullptr) edge |= std::abs(down[c] - z) > edge_dz;
      if (c > 0) edge |= std::abs(row[c - 1] - z) > edge_dz;
      if (c + 1 < w) edge |= std::abs(row[c + 1] - z) > edge_dz;
      o[c] = edge ? 0.0f : z + sigma * z * z * n;
    }
  }
}

}  // namespace omniumi::sensors
