#include "bench/runner.h"

#include <stdlib.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <optional>
#include <thread>

#include "policy/remote_policy.h"
#include "sim/gains.h"
#include "tasks/ref_policies.h"
#include "tasks/registry.h"

namespace omniumi::bench {

nlohmann::json RunEpisode(const Suite& suite, const EpisodeJob& job, sim::ModelCache* models,
                          sim::GlBackend gl) {
  const SuiteRow& row = suite.rows.at(static_cast<std::size_t>(job.row));
  nlohmann::json j = {{"row", row.key()},      {"task", row.task},   {"policy", row.policy},
                      {"label", row.label},    {"index", job.index}, {"seed", job.seed},
                      {"ordinal", job.ordinal}};
  const auto wall0 = std::chrono::steady_clock::now();
  try {
    auto task = tasks::MakeTask(row.task);
    auto policy = policy::MakePolicy(row.policy, row.task);
    for (const auto& kv : row.params) tasks::ApplyParam(*task, *policy, kv);
    tasks::RunOptions opt;
    opt.gl = gl;
    opt.models = models;
    std::optional<sim::Gains> gains;
    if (!suite.gains.empty()) {
      gains = sim::ParseGains(suite.gains, "--gains");
      opt.gains = &*gains;
    }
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
             const std::function<void()>& pump) {
  // Parallelism is per episode, one worker per core: Mesa's software rasteriser (llvmpipe) then
  // renders on each worker's own thread (0) instead of sharing one pool of rasteriser threads
  // across workers, which made 2 workers only 1.6x as fast as 1 (README "Benchmark runner").
  // Must be set before the process's first GL context; a user's own setting wins.
  ::setenv("LP_NUM_THREADS", "0", 0);
  sim::ModelCache models;
  std::atomic<std::size_t> next{0};
  std::mutex mutex;
  std::condition_variable cv;
  std::deque<nlohmann::json> finished;
  std::size_t received = 0;
  const auto worker = [&] {
    for (std::size_t i = next++; i < jobs.size(); i = next++) {
      nlohmann::json rec = RunEpisode(suite, jobs[i], &models, gl);
      std::lock_guard<std::mutex> lock(mutex);
      finished.push_back(std::move(rec));
      cv.notify_one();
    }
  };
  const int n = std::max(1, std::min<int>(threads, static_cast<int>(jobs.size())));
  std::vector<std::thread> pool;
  for (int t = 0; t < n && !jobs.empty(); ++t) pool.emplace_back(worker);
  try {
    while (received < jobs.size()) {
      std::deque<nlohmann::json> batch;
      {
        std::unique_lock<std::mutex> lock(mutex);
        cv.wait_for(lock, std::chrono::milliseconds(20), [&] { return !finished.empty(); });
        batch.swap(finished);
      }
      for (auto& rec : batch) {
        ++received;
        done(std::move(rec));
      }
      if (pump) pump();
    }
  } catch (...) {
    next = jobs.size();  // no new episodes; the running ones finish
    for (auto& t : pool) t.join();
    throw;
  }
  for (auto& t : pool) t.join();
}

}  // namespace omniumi::bench
