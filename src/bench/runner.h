#pragma once
// Runs a suite's episodes on a pool of worker threads. Workers share one compiled model per scene
// (sim::ModelCache; each episode copies it before randomising) and build their own data,
// sensing and renderer. Results come back to the calling thread as JSON records, in completion
// order; a record depends only on the suite and the job (README "Benchmark runner").

#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench/suite.h"
#include "sim/gains.h"
#include "sim/gl_context.h"
#include "sim/model.h"
#include "sim/renderer.h"

namespace omniumi::tasks {
struct EpisodeResult;
}

namespace omniumi::bench {

// Which episodes of a run keep a video (bench --videos): every episode is filmed while it runs
// (poses only, sim/film.h) and rendered at its end when chosen here, so nothing is rerun.
//   none      no film at all
//   failures  the first per_row failed episodes of each row, by index (the default; 2 per row)
//   all       the first per_row episodes of each row (per_row 0: every one)
// The kept set depends only on the results, not on threads or completion order: a failure is
// rendered unless per_row failures of lower index already have videos, and Prune drops the
// few rendered beyond the cap at the end. Videos go to DIR/videos/ROW-seedS-CAMERA.webm and are
// named in the episode's record as "videos": {camera: "videos/..."}. Thread-safe.
class VideoPicker {
 public:
  struct Spec {
    std::string mode = "failures";
    int per_row = 2;
    std::vector<std::string> cameras = {"third"};
    int width = 320, height = 240;
    double fps = 15.0;
  };
  // `dir`: the run's directory; `previous`: records already there (resume), whose videos count.
  VideoPicker(const Suite& suite, const Spec& spec, std::string dir,
              const std::vector<nlohmann::json>& previous);
  [[nodiscard]] bool enabled() const { return spec_.mode != "none"; }
  [[nodiscard]] const Spec& spec() const { return spec_; }
  // The file to write for this episode and camera, "" for none.
  std::string Choose(const EpisodeJob& job, const tasks::EpisodeResult& result,
                     const std::string& camera);
  // "videos/ROW-seedS-CAMERA.mp4"
  [[nodiscard]] std::string RelativePath(const EpisodeJob& job, const std::string& camera) const;

 private:
  const Suite& suite_;
  Spec spec_;
  std::string dir_;
  std::mutex mutex_;
  std::map<int, std::set<int>> kept_;  // row -> indices with videos
};

// Keeps the videos of the first `per_row` failed (mode failures) episodes of each row by index:
// deletes the other video files under dir and drops them from their records. True when a record
// changed. For a merged run and for the end of a run with several workers.
bool PruneVideos(const std::string& dir, const std::string& mode, int per_row,
                 std::vector<nlohmann::json>* records);

// One episode as its record: row, task, policy, label, index, seed, success, outcome, reason,
// metrics (non-finite values as null), sim_seconds, wall_seconds. An episode that cannot run
// (an exception) is a failure with outcome "error" and the message as its reason.
// `videos` (may be null) films the episode and adds "videos" (and "video_error") to the record.
// `renderers` (may be null): the calling thread's kept renderers.
// `gains`: the row's (RowGainsOf), null for the defaults.
nlohmann::json RunEpisode(const Suite& suite, const EpisodeJob& job, const sim::Gains* gains,
                          sim::ModelCache* models, sim::GlBackend gl, VideoPicker* videos = nullptr,
                          sim::RendererPool* renderers = nullptr);

// Each row's gains (bench::RowGains: the suite's gains file and the row's gains.* keys) parsed
// once; nullopt where the row runs with the defaults. core::UserError as RowGains.
std::vector<std::optional<sim::Gains>> RowGainsOf(const Suite& suite);

// The jobs reordered longest task first (by time limit; ties in suite order), so that a long
// episode does not start last and run alone.
std::vector<EpisodeJob> LongestFirst(const Suite& suite, std::vector<EpisodeJob> jobs);

// Runs `jobs` on `threads` workers. `done` receives each record and `pump` runs every ~20 ms,
// both on the calling thread (which does all I/O and messaging). Returns when all are done.
void RunJobs(const Suite& suite, const std::vector<EpisodeJob>& jobs, int threads,
             sim::GlBackend gl, const std::function<void(nlohmann::json)>& done,
             const std::function<void()>& pump = {}, VideoPicker* videos = nullptr);

}  // namespace omniumi::bench
