#pragma once
// `omniumi perf step`'s measurement: the twin's physics ticks per second (its controllers and
// sensing stack, as a task runs them without cameras) against raw mj_step of the bare model
// through the same states, so the overhead ratio compares like with like.

#include "sim/scene_config.h"

namespace omniumi::sim {

struct StepRates {
  double raw = 0.0;                    // mj_step per second of the bare model
  double twin = 0.0;                   // twin ticks per second (scheduler + mj_step)
  long raw_steps = 0, twin_ticks = 0;  // what each rate was timed over
};

// Runs the scene's twin for `seconds` (seed 0, gripper open, holding the start pose), taking a
// physics snapshot every 0.1 s; times a second twin over `seconds` after 0.05 s of untimed
// warm-up; then, from each snapshot, times 0.1 s of mj_step of the bare model with the
// snapshot's controls held.
StepRates MeasureStepRates(const SceneConfig& cfg, double seconds);

}  // namespace omniumi::sim
