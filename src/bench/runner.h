#pragma once
// Runs a suite's episodes on a pool of worker threads. Workers share one compiled model per scene
// (sim::ModelCache; each episode copies it before randomising) and build their own data,
// sensing and renderer. Results come back to the calling thread as JSON records, in completion
// order; a record depends only on the suite and the job (README "Benchmark runner").

#include <functional>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench/suite.h"
#include "sim/gl_context.h"
#include "sim/model.h"

namespace omniumi::bench {

// One episode as its record: row, task, policy, label, index, seed, success, outcome, reason,
// metrics (non-finite values as null), sim_seconds, wall_seconds. An episode that cannot run
// (an exception) is a failure with outcome "error" and the message as its reason.
nlohmann::json RunEpisode(const Suite& suite, const EpisodeJob& job, sim::ModelCache* models,
                          sim::GlBackend gl);

// The jobs reordered longest task first (by time limit; ties in suite order), so that a long
// episode does not start last and run alone.
std::vector<EpisodeJob> LongestFirst(const Suite& suite, std::vector<EpisodeJob> jobs);

// Runs `jobs` on `threads` workers. `done` receives each record and `pump` runs every ~20 ms,
// both on the calling thread (which does all I/O and messaging). Returns when all are done.
void RunJobs(const Suite& suite, const std::vector<EpisodeJob>& jobs, int threads,
             sim::GlBackend gl, const std::function<void(nlohmann::json)>& done,
             const std::function<void()>& pump = {});

}  // namespace omniumi::bench
