#pragma once
// `omniumi perf episode`: a whole episode's wall time against the bare physics of the same
// episode, and where the wall time went. The episode runs twice with the same seed (it is
// deterministic): once timed, once recording the state and controls of every physics tick; the
// recorded states are then stepped one tick each through raw mj_step on a copy of the episode's
// model, and only the mj_step calls are timed. Cold (the default), the timed run comes first in
// the process and makes its own renderer, as a lone `omniumi run` does; warm, the recording run
// goes first and both share a renderer pool, so the timed run is a benchmark worker's steady
// state (the process's one-off OSMesa/LLVM start-up and the renderer's context paid already).

#include <cstdint>

#include "tasks/task.h"

namespace omniumi::tasks {

struct EpisodePerf {
  EpisodeResult result;
  EpisodeStages stages;
  long ticks = 0;               // physics ticks of the episode (settling included)
  double bare_physics_s = 0.0;  // the same ticks through raw mj_step
  [[nodiscard]] double ratio() const {
    return bare_physics_s > 0.0 ? stages.wall / bare_physics_s : 0.0;
  }
};

// options: as for Task::Run (gl, models, gains, render_every_frame); its stages and
// before_physics_step are the measurement's own. reads_images: the policy also reads the fisheye
// and depth images of every control period (its chunks' every step), as a learned policy with
// both images in its observation does.
EpisodePerf MeasureEpisode(Task& task, Policy& policy, std::uint64_t seed,
                           const RunOptions& options = {}, bool reads_images = false,
                           bool warm = false);

}  // namespace omniumi::tasks
