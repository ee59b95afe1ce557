#pragma once
// Fits the tactile embedding (PCA of the 126-D marker fields) on tactile data recorded in the
// twin: the handheld device squeezes and releases the rigid block (scenes/handheld_block) while
// the hand sways, so the pads see normal load, shear and their mixtures.

#include <cstdint>

#include "sensors/tactile.h"

namespace omniumi::sim {

struct TactileFitResult {
  sensors::TactilePca pca;
  int samples = 0;
  double explained = 0.0;  // fraction of the total variance the components explain
  double max_norm = 0.0;   // largest ||dm|| recorded, m
};

TactileFitResult FitTactileEmbedding(double seconds, int dims, std::uint64_t seed);

}  // namespace omniumi::sim
