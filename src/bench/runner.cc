#include "bench/runner.h"

#include <stdlib.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <deque>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>

#include "core/parallel.h"
#include "core/status.h"
#include "policy/episode_setup.h"
#include "sim/gains.h"
#include "tasks/ref_policies.h"
#include "tasks/registry.h"

namespace omniumi::bench {

namespace {

// A row key as a file name: letters, digits, '.', '-' and '_' kept, the rest '_'; '/' -> '.'.
std::string FileName(const std::string& key) {
  std::string o;
  for (char c : key) {
    if (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.')
      o += c;
    else if (c == '/')
      o += '.';
    else if (c != ']')
      o += '_';
  }
  return o;
}

}  // namespace

VideoPicker::VideoPicker(const Suite& suite, const Spec& spec, std::string dir,
                         const std::vector<nlohmann::json>& previous)
    : suite_(suite), spec_(spec), dir_(std::move(dir)) {
  if (spec_.mode != "none" && spec_.mode != "failures" && spec_.mode != "all")
    throw core::UserError("--videos " + spec_.mode + ": expected none, failures or all");
  if (spec_.per_row < 0) throw core::UserError("--videos-per-row must be >= 0");
  if (spec_.cameras.empty()) throw core::UserError("--video-camera: name at least one camera");
  for (const auto& c : spec_.cameras)
    if (c != "third" && c != "fisheye")
      throw core::UserError("--video-camera " + c + ": expected third or fisheye");
  std::map<std::string, int> row_of;
  for (std::size_t i = 0; i < suite.rows.size(); ++i)
    row_of[suite.rows[i].key()] = static_cast<int>(i);
  for (const auto& r : previous) {
    if (!r.contains("videos") || r.at("videos").empty()) continue;
    const auto it = row_of.find(r.at("row").get<std::string>());
    if (it != row_of.end()) kept_[it->second].insert(r.at("index").get<int>());
  }
}

std::string VideoPicker::RelativePath(const EpisodeJob& job, const std::string& camera) const {
  return "videos/" + FileName(suite_.rows.at(static_cast<std::size_t>(job.row)).key()) + "-seed" +
         std::to_string(job.seed) + "-" + camera + ".mp4";
}

std::string VideoPicker::Choose(const EpisodeJob& job, const tasks::EpisodeResult& result,
                                const std::string& camera) {
  if (!enabled()) return "";
  std::lock_guard<std::mutex> lock(mutex_);
  auto& kept = kept_[job.row];
  if (!kept.count(job.index)) {
    if (spec_.mode == "all") {
      if (spec_.per_row > 0 && job.index >= spec_.per_row) return "";
    } else {
      if (result.success) return "";
      const auto lower = std::distance(kept.begin(), kept.lower_bound(job.index));
      if (spec_.per_row > 0 && lower >= spec_.per_row) return "";
    }
    kept.insert(job.index);
  }
  const std::filesystem::path p = std::filesystem::path(dir_) / RelativePath(job, camera);
  std::error_code ec;
  std::filesystem::create_directories(p.parent_path(), ec);
  return p.string();
}

bool PruneVideos(const std::string& dir, const std::string& mode, int per_row,
                 std::vector<nlohmann::json>* records) {
  if (per_row <= 0) return false;
  std::map<std::string, std::vector<nlohmann::json*>> by_row;
  for (auto& r : *records)
    if (r.contains("videos") && !r.at("videos").empty())
      by_row[r.at("row").get<std::string>()].push_back(&r);
  bool changed = false;
  for (auto& [row, recs] : by_row) {
    std::sort(recs.begin(), recs.end(), [](const nlohmann::json* a, const nlohmann::json* b) {
      return a->at("index").get<int>() < b->at("index").get<int>();
    });
    int kept = 0;
    for (auto* r : recs) {
      const bool wanted = mode == "all" ? r->at("index").get<int>() < per_row
                                        : !r->at("success").get<bool>() && kept < per_row;
      if (wanted) {
        ++kept;
        continue;
      }
      for (const auto& [camera, rel] : r->at("videos").items()) {
        std::error_code ec;
        std::filesystem::remove(std::filesystem::path(dir) / rel.get<std::string>(), ec);
      }
      r->erase("videos");
      changed = true;
    }
  }
  return changed;
}

std::vector<std::optional<sim::Gains>> RowGainsOf(const Suite& suite) {
  std::vector<std::optional<sim::Gains>> out;
  for (const auto& row : suite.rows) {
    out.emplace_back();
    if (const std::string text = RowGains(suite, row); !text.empty())
      out.back() = sim::ParseGains(text, "--gains");
  }
  return out;
}

nlohmann::json RunEpisode(const Suite& suite, const EpisodeJob& job, const sim::Gains* gains,
                          sim::ModelCache* models, sim::GlBackend gl, VideoPicker* videos,
                          sim::RendererPool* renderers) {
  const SuiteRow& row = suite.rows.at(static_cast<std::size_t>(job.row));
  nlohmann::json j = {{"row", row.key()},      {"task", row.task},   {"policy", row.policy},
                      {"label", row.label},    {"index", job.index}, {"seed", job.seed},
                      {"ordinal", job.ordinal}};
  const auto wall0 = std::chrono::steady_clock::now();
  try {
    auto [task, policy] = policy::MakeTaskAndPolicy(row.task, row.policy, row.params, IsGainsKey);
    tasks::RunOptions opt;
    opt.gl = gl;
    opt.models = models;
    opt.renderers = renderers;
    if (videos != nullptr && videos->enabled()) {
      opt.film_cameras = videos->spec().cameras;
      opt.film_fps = videos->spec().fps;
      opt.film_width = videos->spec().width;
      opt.film_height = videos->spec().height;
      opt.video_path = [&](const tasks::EpisodeResult& r, const std::string& camera) {
        return videos->Choose(job, r, camera);
      };
    }
    opt.gains = gains;
    const tasks::EpisodeResult r = task->Run(*policy, job.seed, opt);
    nlohmann::json metrics = nlohmann::json::object();
    for (const auto& [k, v] : r.metrics) {
      if (std::isfinite(v))
        metrics[k] = v;
      else
        metrics[k] = nullptr;
    }
    j["success"] = r.success;
    j["outcome"] = r.outcome;
    j["reason"] = r.reason;
    j["metrics"] = metrics;
    j["sim_seconds"] = r.sim_seconds;
    if (videos != nullptr && !r.videos.empty()) {
      nlohmann::json v = nlohmann::json::object();
      for (const auto& camera : videos->spec().cameras) {
        const std::string rel = videos->RelativePath(job, camera);
        for (const auto& written : r.videos)
          if (written.size() >= rel.size() &&
              written.compare(written.size() - rel.size(), rel.size(), rel) == 0)
            v[camera] = rel;
      }
      j["videos"] = v;
    }
    if (!r.video_error.empty()) j["video_error"] = r.video_error;
  } catch (const std::exception& e) {
    j["success"] = false;
    j["outcome"] = "error";
    j["reason"] = e.what();
    j["metrics"] = nlohmann::json::object();
    j["sim_seconds"] = 0.0;
  }
  j["wall_seconds"] =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  // The record as every reader sees it (doubles printed shortest-round-trip and parsed back).
  return nlohmann::json::parse(j.dump());
}

std::vector<EpisodeJob> LongestFirst(const Suite& suite, std::vector<EpisodeJob> jobs) {
  std::vector<double> limit;
  for (const auto& r : suite.rows) limit.push_back(tasks::MakeTask(r.task)->max_seconds());
  std::stable_sort(jobs.begin(), jobs.end(), [&](const EpisodeJob& a, const EpisodeJob& b) {
    const double la = limit[static_cast<std::size_t>(a.row)];
    const double lb = limit[static_cast<std::size_t>(b.row)];
    if (la != lb) return la > lb;
    return a.ordinal < b.ordinal;
  });
  return jobs;
}

void RunJobs(const Suite& suite, const std::vector<EpisodeJob>& jobs, int threads,
             sim::GlBackend gl, const std::function<void(nlohmann::json)>& done,
             const std::function<void()>& pump, VideoPicker* videos) {
  // Parallelism is per episode, one worker per core: Mesa's software rasteriser (llvmpipe) then
  // renders on each worker's own thread (0) instead of sharing one pool of rasteriser threads
  // across workers, which made 2 workers only 1.6x as fast as 1 (README "Benchmark runner").
  // Must be set before the process's first GL context; a user's own setting wins.
  ::setenv("LP_NUM_THREADS", "0", 0);
  sim::ModelCache models;
  const auto gains = RowGainsOf(suite);  // parsed once per suite, not per episode
  std::mutex mutex;
  std::deque<nlohmann::json> finished;
  core::ParallelForWithPoll(
      static_cast<int>(jobs.size()), threads,
      [&] {
        // This worker's GL contexts, reused across its episodes, made and freed on its thread.
        auto renderers = std::make_shared<sim::RendererPool>();
        return [&, renderers](int i) {
          const EpisodeJob& job = jobs[static_cast<std::size_t>(i)];
          const auto& g = gains[static_cast<std::size_t>(job.row)];
          nlohmann::json rec =
              RunEpisode(suite, job, g ? &*g : nullptr, &models, gl, videos, renderers.get());
          const std::lock_guard<std::mutex> lock(mutex);
          finished.push_back(std::move(rec));
        };
      },
      [&] {
        std::deque<nlohmann::json> batch;
        {
          const std::lock_guard<std::mutex> lock(mutex);
          batch.swap(finished);
        }
        for (auto& rec : batch) done(std::move(rec));
        if (pump) pump();
      });
}

}  // namespace omniumi::bench
