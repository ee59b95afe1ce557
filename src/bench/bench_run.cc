#include "bench/bench_run.h"

#include <chrono>
#include <memory>
#include <set>
#include <thread>

#include "core/atomic_file.h"
#include "core/status.h"

namespace omniumi::bench {

using core::UserError;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

BenchRunResult RunBench(const Suite& suite, const BenchRunSpec& spec, Cluster* cluster,
                        const BenchRunEvents& events) {
  const bool root = cluster->rank() == 0;
  const auto [shard_i, shard_n] = ParseShard(spec.shard);
  std::vector<EpisodeJob> jobs;
  for (const auto& j : AllJobs(suite))
    if (j.ordinal % shard_n == shard_i) jobs.push_back(j);
  const std::filesystem::path& dir = spec.dir;
  const std::filesystem::path log_path = dir / "episodes.jsonl";
  const OutputOptions& out = spec.outputs;

  // Rank 0 prepares the directory and finds what is done; the others hear the outcome.
  std::vector<json> previous;
  std::string message;  // "" or an error
  if (root) {
    try {
      if (!out.baseline.empty() && !out.update_baseline)  // a bad baseline fails before the run
        CheckBaseline({{"rows", json::array()}}, ReadJsonFile(out.baseline, "--baseline"),
                      out.baseline, out.alpha);
      std::vector<std::string> repaired;
      previous = OpenRunDir(dir, RunInfo(suite, shard_i, shard_n, !spec.shard.empty()), spec.resume,
                            &repaired);
      if (events.note)
        for (const auto& n : repaired) events.note(n);
    } catch (const UserError& e) {
      message = e.what();
    }
  }
  std::string shared = root ? json({{"error", message}, {"previous", previous}}).dump() : "";
  cluster->Broadcast(&shared);
  const json hello = json::parse(shared);
  if (!hello.at("error").get<std::string>().empty())
    throw UserError(hello.at("error").get<std::string>());
  if (!root) previous = hello.at("previous").get<std::vector<json>>();
  std::set<int> done;
  for (const auto& r : previous) done.insert(r.at("ordinal").get<int>());
  std::vector<EpisodeJob> todo;
  for (const auto& j : jobs)
    if (!done.count(j.ordinal)) todo.push_back(j);
  todo = LongestFirst(suite, todo);
  std::vector<EpisodeJob> mine;
  for (std::size_t i = 0; i < todo.size(); ++i)
    if (static_cast<int>(i % static_cast<std::size_t>(cluster->size())) == cluster->rank())
      mine.push_back(todo[i]);

  VideoPicker videos(suite, spec.videos, dir.string(), previous);
  BenchRunResult res;
  res.root = root;
  res.episodes = static_cast<int>(jobs.size());
  res.ran = static_cast<int>(todo.size());
  res.records = previous;
  std::unique_ptr<EpisodeLog> log;
  int finished_ranks = 0;
  double sim_s = 0.0;
  const auto t0 = Clock::now();
  if (root) {
    log = std::make_unique<EpisodeLog>(log_path);
    if (events.start) events.start(res.episodes, res.episodes - res.ran);
  }
  const auto take = [&](json rec) {
    sim_s += rec.at("sim_seconds").get<double>();
    log->Append(rec);
    if (events.episode) events.episode(rec);
    res.records.push_back(std::move(rec));
  };
  const auto pump = [&] {
    if (!root) return;
    for (auto& s : cluster->Poll(&finished_ranks)) take(json::parse(s));
  };
  RunJobs(
      suite, mine, spec.threads, spec.gl,
      [&](json rec) {
        if (root)
          take(std::move(rec));
        else
          cluster->Send(rec.dump());
      },
      pump, &videos);
  if (!root) {
    cluster->Done();
    BenchRunResult other;
    other.root = false;
    return other;
  }
  while (finished_ranks < cluster->size() - 1) {
    pump();
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  res.timing = {{"wall_seconds", wall},
                {"episodes_run", res.ran},
                {"episodes_per_s", wall > 0 ? res.ran / wall : 0.0},
                {"sim_seconds_per_wall_second", wall > 0 ? sim_s / wall : 0.0},
                {"threads", spec.threads},
                {"ranks", cluster->size()},
                {"videos", spec.videos.mode},
                {"build", spec.build}};
  try {
    // Several workers may have filmed a failure beyond the cap; keep the first ones by index.
    if (PruneVideos(dir.string(), spec.videos.mode, spec.videos.per_row, &res.records)) {
      log.reset();
      RewriteEpisodes(log_path, res.records);
    }
    core::WriteFileAtomically((dir / "timing.json").string(), "--out", res.timing.dump(2) + "\n");
    OutputOptions opt = out;
    opt.wall_seconds = wall;
    res.outputs = WriteRunOutputs(dir, suite, res.records, opt);
  } catch (const UserError&) {
    cluster->AgreeExitCode(2);  // the other ranks wait for it
    throw;
  }
  return res;
}

}  // namespace omniumi::bench
