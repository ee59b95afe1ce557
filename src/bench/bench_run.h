#pragma once
// A benchmark run from a loaded suite to its outputs and gate, on this process's threads and,
// under MPI, every rank (bench/cluster.h): rank 0 opens (or resumes) the run directory and tells
// the others what is done, every rank runs its share of the remaining episodes, rank 0 appends
// each record to the episode log as it arrives, prunes the videos beyond the cap and writes
// timing.json and the outputs (bench/run_dir.h). `omniumi bench` is a front end over this.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench/cluster.h"
#include "bench/run_dir.h"
#include "bench/runner.h"
#include "bench/suite.h"
#include "sim/gl_context.h"

namespace omniumi::bench {

struct BenchRunSpec {
  std::filesystem::path dir;  // the run directory (created, or resumed with `resume`)
  bool resume = false;        // finish the run in `dir`: skip the episodes it has
  std::string shard;          // "i/n" (ParseShard), "" for the whole suite
  int threads = 1;            // worker threads of this rank
  sim::GlBackend gl = sim::GlBackend::kOsmesa;
  VideoPicker::Spec videos;  // which episodes keep a video
  OutputOptions outputs;     // baseline, gate, update; wall_seconds is measured here
  std::string build;         // the build recorded in timing.json
};

// What a run tells its front end, on rank 0 only, from the calling thread.
struct BenchRunEvents {
  std::function<void(const std::string&)> note;  // a line worth saying (a repaired log)
  // Before the first episode: the shard's episodes and how many of them were done before.
  std::function<void(int episodes, int done_before)> start;
  std::function<void(const nlohmann::json& record)> episode;  // each record as it lands
};

struct BenchRunResult {
  bool root = true;                     // false on ranks other than 0 (nothing else is set)
  RunOutputs outputs;                   // summary, gate
  std::vector<nlohmann::json> records;  // every record of the run, the earlier ones too
  nlohmann::json timing;                // timing.json
  int episodes = 0, ran = 0;            // the shard's episodes, and how many ran now
};

// Runs `suite` (its overrides applied) as `spec` says. core::UserError (on every rank) for a
// bad shard, baseline or directory before any episode runs; on rank 0 for a failed output
// after, when it has agreed exit code 2 with the other ranks. After a return the caller agrees
// the exit code on every rank (Cluster::AgreeExitCode: the other ranks with 0, which rank 0's
// code overrides).
BenchRunResult RunBench(const Suite& suite, const BenchRunSpec& spec, Cluster* cluster,
                        const BenchRunEvents& events = {});

}  // namespace omniumi::bench
