#pragma once
// What MuJoCo's renderer reads of a moment's state (body, geom, site, camera and light poses,
// joint axes, tendon paths), copied out of mjData so that the moment can be drawn later from
// another mjData of the same model: a film's frames (sim/film.h) and the camera frames a loop
// tick takes but renders only when they are read (sim/camera_rig.h). Drawing the copy gives the
// pixels drawing the original would (tested); copying costs microseconds.

#include <vector>

#include <mujoco/mujoco.h>

namespace omniumi::sim {

class RenderState {
 public:
  // Copies d's render-relevant arrays (model m); reuses this object's memory.
  void Capture(const mjModel* m, const mjData* d);
  // Writes them into d (same model); d's other fields are untouched.
  void Apply(const mjModel* m, mjData* d) const;
  [[nodiscard]] bool empty() const { return state_.empty(); }
  [[nodiscard]] std::size_t bytes() const {
    return state_.size() * sizeof(mjtNum) + wraps_.size() * sizeof(int);
  }

 private:
  std::vector<mjtNum> state_;
  std::vector<int> wraps_;  // ten_wrapadr, ten_wrapnum, wrap_obj
};

}  // namespace omniumi::sim
