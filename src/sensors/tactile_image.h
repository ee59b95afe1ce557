#pragma once
// Tactile image proxy of a marker-based gel pad: a 240 x 320 BGR image with indentation shading
// (darker where the gel is pressed in) and the 63 markers drawn at their displaced positions,
// displacement magnified for visibility. Pad y runs along the image width, pad x along its height.

#include <opencv2/core.hpp>

#include "sensors/tactile.h"

namespace omniumi::sensors {

struct TactileImageSpec {
  int width = 320;
  int height = 240;
  double magnification = 2.0;      // marker displacement drawn this many times larger
  double full_scale_depth = 2e-3;  // m of indentation drawn as the darkest shade
  int marker_radius = 4;           // px
};

// Draws into `image` (reallocated only if its size or type differ).
void RenderTactileImage(const ElasticMarkerModel& model, const MarkerField& dm,
                        const MarkerDepth& depth, const TactileImageSpec& spec, cv::Mat* image);

}  // namespace omniumi::sensors
