#pragma once
// A benchmark run directory and its life: created with run.json (the suite as it ran and the
// shard), grown one episode record a line in episodes.jsonl (each line one write() and synced,
// so a crash loses at most the episodes in flight), resumed (the unfinished last line cut, one
// record kept per ordinal, half-written videos removed), summarised into its outputs (summary,
// tables, JUnit, gate, report.html, sweep files) and merged from shards. The CLI (`omniumi bench`,
// `report`, `merge`) is a front end over these; errors are core::UserError naming the flag or
// file to fix.

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench/report.h"
#include "bench/suite.h"

namespace omniumi::bench {

// "i/n" (0 <= i < n <= 1000000) as {i, n}; "" is {0, 1}. core::UserError names --shard.
std::pair<int, int> ParseShard(const std::string& s);

// DIR/episodes.jsonl opened for appending: one record a line, each in one write() followed by
// fdatasync.
class EpisodeLog {
 public:
  explicit EpisodeLog(const std::filesystem::path& path);
  ~EpisodeLog();
  EpisodeLog(const EpisodeLog&) = delete;
  EpisodeLog& operator=(const EpisodeLog&) = delete;
  void Append(const nlohmann::json& record);

 private:
  std::filesystem::path path_;
  int fd_ = -1;
};

// The records of an episodes.jsonl. An unfinished last line (a crash mid-write) is dropped (its
// size in *dropped_bytes, when given) and, with `repair`, cut from the file; any other line that
// is not an episode record is an error naming its number.
std::vector<nlohmann::json> ReadEpisodes(const std::filesystem::path& path, bool repair,
                                         std::size_t* dropped_bytes = nullptr);

// A JSON file; core::UserError "<what>: ..." when it cannot be read or parsed.
nlohmann::json ReadJsonFile(const std::filesystem::path& path, const std::string& what);

// One record per ordinal (the first), in ordinal order. Records of one ordinal must agree but
// for what depends on the machine (wall_seconds, videos, video_error).
std::vector<nlohmann::json> Dedupe(const std::vector<nlohmann::json>& records,
                                   const std::string& where);

// episodes.jsonl written whole through a temporary (after videos were pruned, or a merge).
void RewriteEpisodes(const std::filesystem::path& path, const std::vector<nlohmann::json>& records);

// run.json's content: {"suite": suite.ToJson(), "shard": null or [i, n]}.
nlohmann::json RunInfo(const Suite& suite, int shard_i, int shard_n, bool sharded);

// Opens `dir` for a run described by `run_info`. A directory without episodes.jsonl is created
// (with parents) and gets run.json; one with episodes.jsonl needs `resume` and the same run.json,
// and gives back its records (ReadEpisodes with repair, then Dedupe); the videos a killed run
// was writing are removed so that their episodes rerun. `notes` (may be null) receives what was
// repaired.
std::vector<nlohmann::json> OpenRunDir(const std::filesystem::path& dir,
                                       const nlohmann::json& run_info, bool resume,
                                       std::vector<std::string>* notes = nullptr);

struct RunOutputs {
  nlohmann::json summary;
  GateResult gate;
  bool gated = false;
};

struct OutputOptions {
  std::string baseline;          // gate against this file ("" for no gate)
  bool update_baseline = false;  // write this run's counts to `baseline` instead
  double alpha = 0.05;           // the gate's level
  double wall_seconds = 0.0;     // for junit.xml
  std::string note;              // a line for report.html
};

// summary.json, summary.md, junit.xml, gate.json (and the gate), report.html and, where rows
// form sweeps, sweep.md and sweep.json, from all records of the run; each file atomically.
RunOutputs WriteRunOutputs(const std::filesystem::path& dir, const Suite& suite,
                           const std::vector<nlohmann::json>& records, const OutputOptions& opt);

// report.html of a run directory from what it holds: the suite, the records, the gate (may be
// null), timing.json when there is one.
void WriteHtmlReport(const std::filesystem::path& dir, const nlohmann::json& suite_json,
                     const nlohmann::json& summary, const std::vector<nlohmann::json>& records,
                     const GateResult* gate, const std::string& baseline, const std::string& note);

// Shard directories of one suite merged into a new directory `out`: every episode must be
// present once (core::UserError naming the first missing ones and the shards seen otherwise).
// Writes run.json, episodes.jsonl, timing.json and the videos the merged run keeps (the first
// `videos_per_row` failures of each row under --videos failures); not the outputs.
struct MergedRun {
  Suite suite;
  std::vector<nlohmann::json> records;
  int videos_copied = 0;
  double wall_seconds = 0.0;       // the episodes' wall time summed
  std::vector<std::string> notes;  // what a reader should hear (a shard's unfinished last line)
};
MergedRun MergeRunDirs(const std::vector<std::string>& dirs, const std::filesystem::path& out,
                       int videos_per_row);

}  // namespace omniumi::bench
