#include "apps/bench_cmds.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "apps/files.h"
#include "bench/cluster.h"
#include "bench/html_report.h"
#include "bench/report.h"
#include "bench/runner.h"
#include "bench/suite.h"
#include "bench/sweep.h"
#include "core/parallel.h"
#include "core/status.h"
#include "sim/gl_context.h"
#include "sim/scene.h"
#include "sim/step_rate.h"
#include "tasks/registry.h"

namespace omniumi::app {

namespace fs = std::filesystem;
using core::UserError;
using nlohmann::json;

namespace {

using Clock = std::chrono::steady_clock;

std::string UtcStamp() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y%m%dT%H%M%SZ", &tm);
  return buf;
}

std::string Duration(double s) {
  char buf[32];
  if (s >= 3600)
    std::snprintf(buf, sizeof buf, "%dh%02dm", static_cast<int>(s / 3600),
                  static_cast<int>(s / 60) % 60);
  else if (s >= 60)
    std::snprintf(buf, sizeof buf, "%dm%02ds", static_cast<int>(s / 60), static_cast<int>(s) % 60);
  else
    std::snprintf(buf, sizeof buf, "%.0fs", s);
  return buf;
}

// "i/n" with 0 <= i < n.
std::pair<int, int> ParseShard(const std::string& s) {
  if (s.empty()) return {0, 1};
  int i = -1, n = 0;
  const auto slash = s.find('/');
  const char* end = s.data() + s.size();
  const bool ok = slash != std::string::npos &&
                  std::from_chars(s.data(), s.data() + slash, i).ptr == s.data() + slash &&
                  std::from_chars(s.data() + slash + 1, end, n).ptr == end && slash > 0 &&
                  slash + 1 < s.size();
  // n is bounded by what a run could ever be split into: one episode a shard.
  if (!ok || n < 1 || n > 1000000 || i < 0 || i >= n)
    throw UserError("--shard " + s + ": expected i/n with 0 <= i < n <= 1000000 (e.g. 0/4)");
  return {i, n};
}

// Progress on stderr: a bar with ETA on a terminal, one line per episode otherwise.
class Progress {
 public:
  Progress(int total, int already) : total_(total), done_(already), start_done_(already) {
    tty_ = ::isatty(STDERR_FILENO) == 1;
  }
  void Episode(const json& rec) {
    ++done_;
    if (rec.at("success").get<bool>()) ++ok_;
    const double el = std::chrono::duration<double>(Clock::now() - t0_).count();
    const int ran = done_ - start_done_;
    const double eta = ran > 0 ? el / ran * (total_ - done_) : 0.0;
    if (tty_) {
      const int w = 30, fill = total_ > 0 ? w * done_ / total_ : w;
      std::fprintf(stderr, "\r[%s%s] %d/%d episodes, %d successful, %s elapsed, ETA %s   ",
                   std::string(static_cast<std::size_t>(fill), '#').c_str(),
                   std::string(static_cast<std::size_t>(w - fill), '-').c_str(), done_, total_, ok_,
                   Duration(el).c_str(), Duration(eta).c_str());
      if (done_ == total_) std::fprintf(stderr, "\n");
    } else {
      std::fprintf(stderr, "bench: [%d/%d] %s #%d (seed %llu): %s%s%s, %.1f s (ETA %s)\n", done_,
                   total_, rec.at("row").get<std::string>().c_str(), rec.at("index").get<int>(),
                   static_cast<unsigned long long>(rec.at("seed").get<std::uint64_t>()),
                   rec.at("outcome").get<std::string>().c_str(),
                   rec.at("outcome") == "error" ? ": " : "",
                   rec.at("outcome") == "error" ? rec.at("reason").get<std::string>().c_str() : "",
                   rec.at("wall_seconds").get<double>(), Duration(eta).c_str());
    }
    std::fflush(stderr);
  }

 private:
  int total_, done_, start_done_, ok_ = 0;
  bool tty_ = false;
  Clock::time_point t0_ = Clock::now();
};

// Appends one record per line; each line goes in one write() and is synced, so that a crash
// loses at most the episode in flight.
class EpisodeLog {
 public:
  explicit EpisodeLog(const fs::path& path) : path_(path) {
    fd_ = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw UserError("--out: cannot write " + path.string());
  }
  ~EpisodeLog() {
    if (fd_ >= 0) ::close(fd_);
  }
  EpisodeLog(const EpisodeLog&) = delete;
  EpisodeLog& operator=(const EpisodeLog&) = delete;
  void Append(const json& rec) {
    const std::string line = rec.dump() + "\n";
    if (::write(fd_, line.data(), line.size()) != static_cast<ssize_t>(line.size()))
      throw UserError("--out: cannot append to " + path_.string() + " (disk full?)");
    ::fdatasync(fd_);
  }

 private:
  fs::path path_;
  int fd_ = -1;
};

// The records of DIR/episodes.jsonl. An unfinished last line (a crash mid-write) is dropped and,
// with `repair`, cut from the file; any other bad line is an error naming it.
std::vector<json> ReadEpisodes(const fs::path& path, bool repair) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UserError(path.string() + ": cannot read");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  std::vector<json> out;
  std::size_t pos = 0, line_no = 0;
  while (pos < text.size()) {
    const std::size_t nl = text.find('\n', pos);
    if (nl == std::string::npos) {
      std::fprintf(stderr, "bench: %s: dropping an unfinished last line (%zu bytes)\n",
                   path.c_str(), text.size() - pos);
      if (repair) fs::resize_file(path, pos);
      break;
    }
    ++line_no;
    const std::string line = text.substr(pos, nl - pos);
    pos = nl + 1;
    if (line.empty()) continue;
    json j = json::parse(line, nullptr, false);
    if (j.is_discarded() || !j.is_object() || !j.contains("ordinal") || !j.contains("row") ||
        !j.contains("success") || !j.contains("outcome") || !j.contains("metrics"))
      throw UserError(path.string() + ": line " + std::to_string(line_no) +
                      " is not an episode record");
    out.push_back(std::move(j));
  }
  return out;
}

json ReadJsonFile(const fs::path& path, const std::string& what) {
  std::ifstream in(path);
  if (!in) throw UserError(what + ": cannot read " + path.string());
  json j = json::parse(in, nullptr, false);
  if (j.is_discarded()) throw UserError(what + ": " + path.string() + " is not valid JSON");
  return j;
}

// Keeps one record per ordinal (the first); records of one ordinal must agree.
std::vector<json> Dedupe(const std::vector<json>& recs, const std::string& where) {
  std::map<int, json> by;
  for (const auto& r : recs) {
    const int o = r.at("ordinal").get<int>();
    auto [it, fresh] = by.emplace(o, r);
    if (!fresh) {
      // Wall time and which videos were kept depend on the machine and the completion order.
      json a = it->second, b = r;
      for (const char* k : {"wall_seconds", "videos", "video_error"}) {
        a.erase(k);
        b.erase(k);
      }
      if (a != b)
        throw UserError(where + ": two different results for " + r.at("row").get<std::string>() +
                        " episode " + std::to_string(r.at("index").get<int>()));
    }
  }
  std::vector<json> out;
  for (auto& [_, r] : by) out.push_back(std::move(r));
  return out;
}

struct Outputs {
  json summary;
  bench::GateResult gate;
  bool gated = false;
};

// report.html of a run directory from what it holds: run.json's suite, the records, gate.json
// (or `gate`), timing.json.
void WriteHtmlReport(const fs::path& dir, const json& suite_json, const json& summary,
                     const std::vector<json>& recs, const bench::GateResult* gate,
                     const std::string& baseline, const std::string& note) {
  bench::HtmlReportInput in;
  in.suite = suite_json;
  in.summary = summary;
  in.episodes = recs;
  in.gate = gate;
  in.baseline = baseline;
  std::error_code ec;
  if (fs::exists(dir / "timing.json", ec)) {
    std::ifstream is(dir / "timing.json");
    in.timing = json::parse(is, nullptr, false);
    if (in.timing.is_discarded()) in.timing = nullptr;
  }
  in.note = note;
  WriteFileAtomically("--out", dir / "report.html", bench::HtmlReport(in));
}

// summary.json, summary.md, junit.xml, gate.json (and the gate), report.html and, where rows
// form sweeps, sweep.md and sweep.json, from all records of the run.
Outputs WriteOutputs(const fs::path& dir, const bench::Suite& suite, const std::vector<json>& recs,
                     const std::string& baseline, bool update_baseline, double alpha, double wall_s,
                     const std::string& note = "") {
  Outputs o;
  o.summary = bench::Summarize(suite, recs);
  WriteFileAtomically("--out", dir / "summary.json", o.summary.dump(2) + "\n");
  WriteFileAtomically("--out", dir / "summary.md", bench::MarkdownTables(o.summary));
  if (const std::string md = bench::SweepMarkdown(o.summary); !md.empty()) {
    WriteFileAtomically("--out", dir / "sweep.md", md);
    WriteFileAtomically("--out", dir / "sweep.json", bench::SweepJson(o.summary).dump(2) + "\n");
  }
  if (!baseline.empty() && !update_baseline) {
    o.gate = bench::CheckBaseline(o.summary, ReadJsonFile(baseline, "--baseline"), baseline, alpha);
    o.gated = true;
    WriteFileAtomically("--out", dir / "gate.json",
                        bench::GateToJson(o.gate, baseline).dump(2) + "\n");
  }
  WriteFileAtomically("--out", dir / "junit.xml",
                      bench::JUnitXml(o.summary, o.gated ? &o.gate : nullptr, wall_s));
  if (update_baseline) {
    if (!o.summary.at("complete").get<bool>())
      throw UserError("--update-baseline: the run is incomplete; finish it first");
    WriteFileAtomically("--baseline", baseline,
                        bench::MakeBaseline(o.summary, alpha).dump(2) + "\n");
  }
  WriteHtmlReport(dir, suite.ToJson(), o.summary, recs, o.gated ? &o.gate : nullptr, baseline,
                  note);
  return o;
}

// "WxH", both even (H.264) in [16, 4096].
std::pair<int, int> ParseSize(const std::string& flag, const std::string& s) {
  int w = 0, h = 0;
  char extra = 0;
  if (std::sscanf(s.c_str(), "%dx%d%c", &w, &h, &extra) != 2 || w < 16 || h < 16 || w > 4096 ||
      h > 4096 || w % 2 != 0 || h % 2 != 0)
    throw UserError(flag + " " + s + ": expected WxH, e.g. 480x360 (even, 16 to 4096 each)");
  return {w, h};
}

// Rewrites episodes.jsonl whole (a temporary renamed into place), e.g. after pruning videos.
void RewriteEpisodes(const fs::path& path, const std::vector<json>& recs) {
  std::string lines;
  for (const auto& r : recs) lines += r.dump() + "\n";
  WriteFileAtomically("--out", path, lines);
}

// Prints the tables and the gate's verdict; the exit code.
int Report(const fs::path& dir, const Outputs& o, const std::string& baseline, bool updated) {
  std::printf("%s", bench::MarkdownTables(o.summary).c_str());
  int code = 0;
  if (o.summary.contains("gaps"))
    for (const auto& g : o.summary.at("gaps"))
      if (g.at("shown").get<bool>()) std::printf("%s: shown\n", bench::GapText(g).c_str());
  for (const auto& f : bench::BoundFailures(o.summary)) {
    std::printf("FAILED: %s\n", f.c_str());
    code = 1;
  }
  if (o.gated) {
    for (const auto& n : o.gate.notes) std::printf("gate: %s\n", n.c_str());
    for (const auto& r : o.gate.regressions)
      std::printf(
          "REGRESSION: %s: %d/%d successes vs the baseline's %d/%d (one-sided Fisher exact "
          "p = %.3g < alpha %.3g)\n",
          r.key.c_str(), r.k, r.n, r.k0, r.n0, r.p, o.gate.alpha);
    std::printf("gate against %s: %s\n", baseline.c_str(), o.gate.passed() ? "passed" : "FAILED");
    if (!o.gate.passed()) code = 1;
  }
  if (updated) std::printf("baseline written: %s\n", baseline.c_str());
  std::printf("results: %s (report.html, episodes.jsonl, summary.json, summary.md, junit.xml)\n",
              dir.c_str());
  return code;
}

}  // namespace

int CmdBench(const BenchArgs& a) {
  auto cluster = bench::JoinCluster();
  const bool root = cluster->rank() == 0;
  if (a.update_baseline && a.baseline.empty())
    throw UserError("--update-baseline needs --baseline FILE (the file to write)");
  if (!(a.alpha > 0.0 && a.alpha < 0.5)) throw UserError("--alpha must be in (0, 0.5)");
  bench::Suite suite = bench::LoadSuite(a.suite);
  bench::SuiteOverrides ov;
  ov.episodes = a.episodes;
  ov.has_seed = a.has_seed;
  ov.seed = a.seed;
  ov.params = a.params;
  ov.only = a.only;
  ov.gains_file = a.gains;
  ov.sweeps = a.sweeps;
  std::vector<std::string> notes;
  bench::ApplyOverrides(&suite, ov, &notes);
  if (root)
    for (const auto& n : notes) std::fprintf(stderr, "bench: %s\n", n.c_str());
  const auto [shard_i, shard_n] = ParseShard(a.shard);
  const sim::GlBackend gl = sim::ParseGlBackend(a.gl);
  bench::VideoPicker::Spec video_spec;
  video_spec.mode = a.videos;
  video_spec.per_row = a.videos_per_row;
  video_spec.cameras = a.video_cameras;
  std::tie(video_spec.width, video_spec.height) = ParseSize("--video-size", a.video_size);
  video_spec.fps = a.video_fps;
  const int threads = core::DefaultThreads(a.threads);
  std::vector<bench::EpisodeJob> jobs;
  for (const auto& j : bench::AllJobs(suite))
    if (j.ordinal % shard_n == shard_i) jobs.push_back(j);

  const fs::path dir = a.out.empty()
                           ? fs::path("results") / ("bench-" + suite.name + "-" + UtcStamp())
                           : fs::path(a.out);
  const fs::path log_path = dir / "episodes.jsonl";
  const json run_info = {{"suite", suite.ToJson()},
                         {"shard", a.shard.empty() ? json(nullptr) : json({shard_i, shard_n})}};
  // Rank 0 prepares the directory and finds what is done; the others hear the outcome.
  std::vector<json> previous;
  std::string message;  // "" or an error
  if (root) {
    try {
      if (!a.baseline.empty() && !a.update_baseline)  // a bad baseline fails before the run
        bench::CheckBaseline({{"rows", json::array()}}, ReadJsonFile(a.baseline, "--baseline"),
                             a.baseline, a.alpha);
      std::error_code ec;
      if (fs::exists(log_path, ec)) {
        if (!a.resume)
          throw UserError("--out " + dir.string() +
                          " already holds a run (episodes.jsonl): add --resume to finish it, or "
                          "choose another --out");
        const json before = ReadJsonFile(dir / "run.json", "--resume");
        if (before != run_info)
          throw UserError("--resume: " + dir.string() +
                          "/run.json is another suite, seed, episode count or shard than this "
                          "command; rerun it with the same options");
        previous = Dedupe(ReadEpisodes(log_path, true), log_path.string());
        // Videos a killed run was writing (sim/video.h's temporaries) go; their episodes rerun.
        for (const auto& e : fs::directory_iterator(dir / "videos", ec)) {
          const std::string name = e.path().filename().string();
          if (name.starts_with(".") && name.find(".partial-") != std::string::npos)
            fs::remove(e.path(), ec);
        }
      } else {
        fs::create_directories(dir, ec);
        if (ec || !fs::is_directory(dir)) throw UserError("--out: cannot create " + dir.string());
        WriteFileAtomically("--out", dir / "run.json", run_info.dump(2) + "\n");
      }
    } catch (const UserError& e) {
      message = e.what();
    }
  }
  std::string shared = root ? json({{"error", message}, {"previous", previous}}).dump() : "";
  cluster->Broadcast(&shared);
  const json hello = json::parse(shared);
  if (!hello.at("error").get<std::string>().empty())
    throw UserError(hello.at("error").get<std::string>());
  std::set<int> done;
  for (const auto& r : hello.at("previous")) done.insert(r.at("ordinal").get<int>());
  std::vector<bench::EpisodeJob> todo;
  for (const auto& j : jobs)
    if (!done.count(j.ordinal)) todo.push_back(j);
  todo = bench::LongestFirst(suite, todo);
  std::vector<bench::EpisodeJob> mine;
  for (std::size_t i = 0; i < todo.size(); ++i)
    if (static_cast<int>(i % static_cast<std::size_t>(cluster->size())) == cluster->rank())
      mine.push_back(todo[i]);

  std::vector<json> previous_records;
  for (const auto& r : hello.at("previous")) previous_records.push_back(r);
  bench::VideoPicker videos(suite, video_spec, dir.string(), previous_records);
  std::vector<json> records = previous;
  std::unique_ptr<EpisodeLog> log;
  std::unique_ptr<Progress> progress;
  int finished_ranks = 0;
  const auto t0 = Clock::now();
  double sim_s = 0.0;
  if (root) {
    log = std::make_unique<EpisodeLog>(log_path);
    progress = std::make_unique<Progress>(static_cast<int>(jobs.size()),
                                          static_cast<int>(jobs.size() - todo.size()));
    std::fprintf(
        stderr,
        "bench: suite %s, %zu episodes (%zu done before) on %d thread%s x %d rank%s -> %s\n",
        suite.name.c_str(), jobs.size(), jobs.size() - todo.size(), threads,
        threads == 1 ? "" : "s", cluster->size(), cluster->size() == 1 ? "" : "s", dir.c_str());
  }
  const auto take = [&](json rec) {
    sim_s += rec.at("sim_seconds").get<double>();
    log->Append(rec);
    progress->Episode(rec);
    records.push_back(std::move(rec));
  };
  const auto pump = [&] {
    if (!root) return;
    for (auto& s : cluster->Poll(&finished_ranks)) take(json::parse(s));
  };
  bench::RunJobs(
      suite, mine, threads, gl,
      [&](json rec) {
        if (root)
          take(std::move(rec));
        else
          cluster->Send(rec.dump());
      },
      pump, &videos);
  if (!root) {
    cluster->Done();
    return cluster->AgreeExitCode(0);
  }
  while (finished_ranks < cluster->size() - 1) {
    pump();
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  const int ran = static_cast<int>(todo.size());
  const json timing = {{"wall_seconds", wall},
                       {"episodes_run", ran},
                       {"episodes_per_s", wall > 0 ? ran / wall : 0.0},
                       {"sim_seconds_per_wall_second", wall > 0 ? sim_s / wall : 0.0},
                       {"threads", threads},
                       {"ranks", cluster->size()},
                       {"videos", a.videos},
                       {"build", VersionString()}};
  int code = 1;
  try {
    // Several workers may have filmed a failure beyond the cap; keep the first ones by index.
    if (bench::PruneVideos(dir.string(), a.videos, a.videos_per_row, &records)) {
      log.reset();
      RewriteEpisodes(log_path, records);
    }
    WriteFileAtomically("--out", dir / "timing.json", timing.dump(2) + "\n");
    const Outputs o =
        WriteOutputs(dir, suite, records, a.baseline, a.update_baseline, a.alpha, wall);
    code = Report(dir, o, a.baseline, a.update_baseline);
    if (fs::exists(dir / "sweep.json") && !a.no_plot) {
      if (RunPlotScript("plot_sweep.py", dir.string()) == 0)
        std::printf("sweep: %s/sweep.md, sweep.png\n", dir.c_str());
    } else if (fs::exists(dir / "sweep.json")) {
      std::printf("sweep: %s/sweep.md\n", dir.c_str());
    }
    std::printf("%d episodes in %s (%.2f episodes/s, %.1f s simulated per wall second)\n", ran,
                Duration(wall).c_str(), timing["episodes_per_s"].get<double>(),
                timing["sim_seconds_per_wall_second"].get<double>());
    int kept = 0;
    for (const auto& r : records)
      if (r.contains("videos")) kept += static_cast<int>(r.at("videos").size());
    if (a.videos != "none")
      std::printf("videos: %d in %s/videos (--videos %s, %d per row)\n", kept, dir.c_str(),
                  a.videos.c_str(), a.videos_per_row);

  } catch (const UserError&) {
    cluster->AgreeExitCode(2);
    throw;
  }
  return cluster->AgreeExitCode(code);
}

int CmdReport(const ReportArgs& a) {
  const fs::path dir = a.dir;
  const json info = ReadJsonFile(dir / "run.json", "report " + a.dir);
  if (!info.is_object() || !info.contains("suite") || !info.at("suite").is_object())
    throw UserError("report " + a.dir + ": run.json has no suite (is it a bench run directory?)");
  bench::Suite suite;
  try {
    suite = bench::Suite::FromJson(info.at("suite"));
  } catch (const json::exception& e) {
    throw UserError("report " + a.dir + ": run.json: " + e.what());
  }
  const std::vector<json> recs = Dedupe(ReadEpisodes(dir / "episodes.jsonl", false), a.dir);
  for (const auto& r : recs)
    if (!r.contains("index") || !r.contains("seed") || !r.contains("reason"))
      throw UserError("report " + a.dir + ": episodes.jsonl has a record without index/seed");
  const json summary = bench::Summarize(suite, recs);
  bench::GateResult gate;
  std::string baseline;
  bool gated = false;
  if (!a.baseline.empty()) {
    if (!(a.alpha > 0.0 && a.alpha < 0.5)) throw UserError("--alpha must be in (0, 0.5)");
    gate =
        bench::CheckBaseline(summary, ReadJsonFile(a.baseline, "--baseline"), a.baseline, a.alpha);
    baseline = a.baseline;
    gated = true;
  } else if (std::error_code ec; fs::exists(dir / "gate.json", ec)) {
    gate = bench::GateFromJson(ReadJsonFile(dir / "gate.json", "report"), &baseline);
    gated = true;
  }
  WriteHtmlReport(dir, info.at("suite"), summary, recs, gated ? &gate : nullptr, baseline, "");
  int videos = 0;
  for (const auto& r : recs)
    if (r.contains("videos")) videos += static_cast<int>(r.at("videos").size());
  std::printf("report: %s (%zu episodes, %d videos%s)\n", (dir / "report.html").c_str(),
              recs.size(), videos,
              gated ? (gate.passed() ? ", gate passed" : ", gate FAILED") : "");
  return 0;
}

int CmdMerge(const MergeArgs& a) {
  if (a.dirs.empty()) throw UserError("merge: give the shard directories to merge");
  // Before anything is read or written (a bad --alpha used to fail after the outputs).
  if (!(a.alpha > 0.0 && a.alpha < 0.5)) throw UserError("--alpha must be in (0, 0.5)");
  json suite_json;
  std::vector<json> recs;
  std::set<int> shards_seen;
  int shard_n = 0;
  for (const auto& d : a.dirs) {
    const json info = ReadJsonFile(fs::path(d) / "run.json", "merge " + d);
    if (!info.contains("suite")) throw UserError("merge " + d + ": run.json has no suite");
    if (suite_json.is_null())
      suite_json = info.at("suite");
    else if (info.at("suite") != suite_json)
      throw UserError("merge " + d + ": another suite, seed or episode count than " + a.dirs[0]);
    if (info.at("shard").is_array()) {
      shards_seen.insert(info.at("shard")[0].get<int>());
      shard_n = info.at("shard")[1].get<int>();
    }
    auto part = ReadEpisodes(fs::path(d) / "episodes.jsonl", false);
    for (auto& r : part) r["__from"] = d;  // where its videos are (dropped below)
    recs.insert(recs.end(), part.begin(), part.end());
  }
  for (auto& r : recs) {  // a record without its video file keeps no video
    if (!r.contains("videos")) continue;
    json kept = json::object();
    for (const auto& [camera, rel] : r.at("videos").items()) {
      std::error_code ec;
      if (fs::is_regular_file(fs::path(r.at("__from").get<std::string>()) / rel.get<std::string>(),
                              ec))
        kept[camera] = rel;
    }
    r["videos"] = kept;
  }
  std::map<int, std::string> from;
  for (const auto& r : recs) from.emplace(r.at("ordinal").get<int>(), r.at("__from"));
  for (auto& r : recs) r.erase("__from");
  recs = Dedupe(recs, "merge");
  // The suite as the shards ran it (rows, seed), to summarise.
  const bench::Suite suite = bench::Suite::FromJson(suite_json);
  const auto all = bench::AllJobs(suite);
  if (static_cast<int>(recs.size()) < static_cast<int>(all.size())) {
    std::string missing;
    std::set<int> have;
    for (const auto& r : recs) have.insert(r.at("ordinal").get<int>());
    int shown = 0;
    for (const auto& j : all) {
      if (have.count(j.ordinal) || shown >= 3) continue;
      missing += (missing.empty() ? "" : ", ") + suite.rows[static_cast<std::size_t>(j.row)].key() +
                 " #" + std::to_string(j.index);
      ++shown;
    }
    throw UserError("merge: " + std::to_string(all.size() - recs.size()) + " of " +
                    std::to_string(all.size()) + " episodes are missing (" + missing +
                    (shard_n ? "...; shards seen: " + std::to_string(shards_seen.size()) + " of " +
                                   std::to_string(shard_n)
                             : "") +
                    "): run or --resume the missing shards first");
  }
  const fs::path dir = a.out;
  std::error_code ec;
  if (fs::exists(dir / "episodes.jsonl", ec))
    throw UserError("--out " + dir.string() + " already holds a run; choose another --out");
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) throw UserError("--out: cannot create " + dir.string());
  std::string mode, build;
  for (const auto& d : a.dirs) {  // the shards' video settings and build (timing.json)
    std::ifstream is(fs::path(d) / "timing.json");
    const json t = json::parse(is, nullptr, false);
    if (t.is_object() && t.contains("videos")) mode = t.at("videos").get<std::string>();
    if (t.is_object() && t.contains("build")) build = t.at("build").get<std::string>();
  }
  // Each shard capped its own rows; the merged run keeps the first failures of each row.
  if (mode == "failures") bench::PruneVideos(dir.string(), mode, a.videos_per_row, &recs);
  // The kept videos, copied from their shards.
  int copied = 0;
  for (auto& r : recs) {
    if (!r.contains("videos")) continue;
    if (r.at("videos").empty()) {
      r.erase("videos");
      continue;
    }
    for (const auto& [camera, rel] : r.at("videos").items()) {
      const fs::path src = fs::path(from.at(r.at("ordinal").get<int>())) / rel.get<std::string>();
      const fs::path dst = dir / rel.get<std::string>();
      std::error_code cec;
      fs::create_directories(dst.parent_path(), cec);
      fs::copy_file(src, dst, fs::copy_options::overwrite_existing, cec);
      if (cec) throw UserError("merge: cannot copy " + src.string() + " to " + dst.string());
      ++copied;
    }
  }
  std::string lines;
  for (const auto& r : recs) lines += r.dump() + "\n";
  WriteFileAtomically("--out", dir / "run.json",
                      json({{"suite", suite_json}, {"shard", nullptr}}).dump(2) + "\n");
  WriteFileAtomically("--out", dir / "episodes.jsonl", lines);
  double wall = 0.0;
  for (const auto& r : recs) wall += r.at("wall_seconds").get<double>();
  json timing = {{"merged_from", a.dirs.size()}, {"videos", mode.empty() ? "none" : mode}};
  if (!build.empty()) timing["build"] = build;
  WriteFileAtomically("--out", dir / "timing.json", timing.dump(2) + "\n");
  const Outputs o = WriteOutputs(dir, suite, recs, a.baseline, false, a.alpha, wall,
                                 "merged from " + std::to_string(a.dirs.size()) + " directories");
  if (copied > 0) std::printf("merge: %d videos copied into %s/videos\n", copied, dir.c_str());
  if (fs::exists(dir / "sweep.json") && RunPlotScript("plot_sweep.py", dir.string()) == 0)
    std::printf("sweep: %s/sweep.md, sweep.png\n", dir.c_str());
  std::printf("merged %zu episodes from %zu directories\n", recs.size(), a.dirs.size());
  return Report(dir, o, a.baseline, false);
}

int CmdPerfStep(const PerfStepArgs& a) {
  if (!a.json.empty()) RequireParentDirectory("--json", a.json);
  json scenes = json::array();
  bool ok = true;
  std::printf("%-22s %14s %14s %9s\n", "scene", "raw steps/s", "twin steps/s", "overhead");
  for (const auto& t : tasks::ListTasks()) {
    const std::string name = tasks::MakeTask(t.name)->scene_name();
    const sim::SceneConfig cfg = sim::ResolveScene(name);
    // Interleaved, best of three each: the machine's load shifts between measurements.
    double raw = 0.0, tw = 0.0;
    for (int rep = 0; rep < 3; ++rep) {
      const sim::StepRates sr = sim::MeasureStepRates(cfg, a.seconds);
      raw = std::max(raw, sr.raw);
      tw = std::max(tw, sr.twin);
    }
    const double ratio = raw / tw;
    ok = ok && ratio <= 1.5;
    std::printf("%-22s %14.0f %14.0f %8.2fx\n", name.c_str(), raw, tw, ratio);
    scenes.push_back({{"scene", name},
                      {"raw_steps_per_s", raw},
                      {"twin_steps_per_s", tw},
                      {"overhead_ratio", ratio}});
  }
  json out = {{"scenes", scenes}};
  if (!a.no_suite) {
    bench::Suite suite = bench::LoadSuite(a.suite);
    bench::SuiteOverrides ov;
    ov.episodes = a.episodes;
    bench::ApplyOverrides(&suite, ov);
    const auto jobs = bench::LongestFirst(suite, bench::AllJobs(suite));
    json eps = json::object(), simrate = json::object();
    for (int threads : {1, 2}) {
      std::fprintf(stderr, "perf step: suite %s, %zu episodes on %d thread%s...\n",
                   suite.name.c_str(), jobs.size(), threads, threads == 1 ? "" : "s");
      double sim_s = 0.0;
      const auto t0 = Clock::now();
      bench::RunJobs(suite, jobs, threads, sim::GlBackend::kOsmesa,
                     [&](json rec) { sim_s += rec.at("sim_seconds").get<double>(); });
      const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
      eps[std::to_string(threads)] = static_cast<double>(jobs.size()) / wall;
      simrate[std::to_string(threads)] = sim_s / wall;
      std::printf("suite %s at %d thread%s: %.3f episodes/s, %.1f s simulated per wall second\n",
                  suite.name.c_str(), threads, threads == 1 ? "" : "s",
                  eps[std::to_string(threads)].get<double>(), sim_s / wall);
    }
    const double scaling = eps["2"].get<double>() / eps["1"].get<double>();
    std::printf("thread scaling (2 vs 1): %.2fx\n", scaling);
    out["suite"] = suite.name;
    out["episodes"] = jobs.size();
    out["episodes_per_s"] = eps;
    out["sim_seconds_per_wall_second"] = simrate;
    out["thread_scaling"] = scaling;
    out["hardware_threads"] = std::thread::hardware_concurrency();
  }
  if (!a.json.empty()) WriteFileAtomically("--json", a.json, out.dump(2) + "\n");
  std::printf("twin overhead %s 1.5x raw stepping on every task scene\n", ok ? "within" : "ABOVE");
  return 0;
}

void RegisterPerfStepCommand(CLI::App* app, Commands* commands) {
  auto ps = std::make_shared<PerfStepArgs>();
  auto* perf_step = app->add_subcommand(
      "step",
      "Raw mj_step steps/s vs the twin's (sensors + controllers) per task scene, and episodes/s "
      "of a suite at 1 and 2 threads");
  perf_step->add_option("--json", ps->json, "Write the results as JSON");
  perf_step->add_option("--seconds", ps->seconds, "Simulated seconds stepped per measurement")
      ->default_val(2.0)
      ->check(CLI::Range(0.01, 1000.0));
  perf_step->add_option("--suite", ps->suite, "Suite timed at 1 and 2 threads")->default_val("ci");
  perf_step
      ->add_option("--episodes", ps->episodes, "Episodes per row of that suite (default: its own)")
      ->check(CLI::Range(1, 100000));
  perf_step->add_flag("--no-suite", ps->no_suite, "Only the stepping rates");
  commands->emplace_back(perf_step, [ps] { return CmdPerfStep(*ps); });
}

void RegisterBenchCommand(CLI::App* app, Commands* commands) {
  auto ba = std::make_shared<BenchArgs>();
  auto* bench = app->add_subcommand(
      "bench",
      "Run a benchmark suite (tasks x policies x seeds) on all cores: episodes.jsonl, "
      "summary.json, tables, JUnit XML, a regression gate; MPI under mpirun");
  bench
      ->add_option("--suite", ba->suite,
                   "Suite name (benchmarks/suites/NAME.yaml: paper, ci, ...) or a .yaml file")
      ->required();
  bench->add_option("--episodes", ba->episodes, "Episodes per row (default: the suite's)")
      ->check(CLI::Range(1, 1000000));
  bench->add_option("--threads", ba->threads, "Worker threads (default: one per core)")
      ->check(CLI::Range(1, 1024));
  bench->add_option("--out", ba->out, "Results directory (default results/bench-SUITE-UTCTIME)");
  auto* seed_opt = bench->add_option("--seed", ba->seed, "Suite seed (episode k runs seed+k)");
  bench->add_option("--param", ba->params,
                    "key=value for every row whose task, policy or gains has the key "
                    "(repeatable)");
  bench->add_option("--gains", ba->gains,
                    "Gains file for every episode (best.yaml of 'omniumi tune', fitted.yaml of "
                    "'omniumi calibrate')");
  bench->add_option(
      "--sweep", ba->sweeps,
      "KEY=v1,v2,...: run every row that has KEY (a task or policy --param key, or "
      "gains.SECTION.FIELD; 'omniumi list' shows them) once per value, on the same seeds; "
      "several make a grid. Writes sweep.md and sweep.png (success versus value, Wilson 95 %)");
  bench->add_flag("--no-plot", ba->no_plot, "Write no sweep.png (no matplotlib needed)");
  bench->add_option("--only", ba->only, "Only the rows whose task/policy[label] contains TEXT");
  bench->add_flag("--resume", ba->resume,
                  "Finish the run in --out: skip the episodes episodes.jsonl already has");
  bench->add_option("--baseline", ba->baseline,
                    "Fail (exit 1) when a success rate is significantly below this baseline's");
  bench->add_flag("--update-baseline", ba->update_baseline,
                  "Write this run's success counts to the --baseline file instead");
  bench->add_option("--alpha", ba->alpha, "Level of the gate's one-sided Fisher exact test")
      ->default_val(0.05);
  bench->add_option("--shard", ba->shard,
                    "Run only shard i of n (i/n: episodes whose suite index is i mod n); "
                    "combine with 'omniumi merge'");
  bench->add_option("--gl", ba->gl, "OpenGL backend of the cameras: osmesa or egl")
      ->default_val("osmesa");
  bench
      ->add_option("--videos", ba->videos,
                   "Episode videos for report.html, filmed while the episodes run (no rerun): "
                   "none, failures (the first --videos-per-row failed episodes of each row) or "
                   "all (the first --videos-per-row episodes)")
      ->check(CLI::IsMember({"none", "failures", "all"}))
      ->default_val("failures");
  bench->add_option("--videos-per-row", ba->videos_per_row, "Videos kept per row (0: no cap)")
      ->check(CLI::Range(0, 1000000))
      ->default_val(2);
  bench
      ->add_option("--video-camera", ba->video_cameras,
                   "Cameras of the videos: third (third-person) and/or fisheye (the wrist view)")
      ->check(CLI::IsMember({"third", "fisheye"}))
      ->default_val(std::vector<std::string>{"third"});
  bench->add_option("--video-size", ba->video_size, "Third-person video size WxH")
      ->default_val("320x240");
  bench->add_option("--video-fps", ba->video_fps, "Video frames per second of simulated time")
      ->check(CLI::Range(1.0, 120.0))
      ->default_val(15.0);
  commands->emplace_back(bench, [ba, seed_opt] {
    ba->has_seed = seed_opt->count() > 0;
    return CmdBench(*ba);
  });
}

void RegisterMergeCommand(CLI::App* app, Commands* commands) {
  auto ma = std::make_shared<MergeArgs>();
  auto* merge = app->add_subcommand(
      "merge", "Merge the --out directories of 'bench --shard i/n' runs into one run");
  merge->add_option("dirs", ma->dirs, "Shard result directories")->required();
  merge->add_option("--out", ma->out, "Directory of the merged run")->required();
  merge->add_option("--baseline", ma->baseline, "Gate the merged run against this baseline");
  merge->add_option("--alpha", ma->alpha, "Level of the gate's test")->default_val(0.05);
  merge
      ->add_option("--videos-per-row", ma->videos_per_row,
                   "Failure videos kept per row of the merged run (0: all the shards made)")
      ->check(CLI::Range(0, 1000000))
      ->default_val(3);
  commands->emplace_back(merge, [ma] { return CmdMerge(*ma); });
}

void RegisterReportCommand(CLI::App* app, Commands* commands) {
  auto rp = std::make_shared<ReportArgs>();
  auto* report = app->add_subcommand(
      "report",
      "Rebuild report.html of a bench or merge run directory from its episodes.jsonl and "
      "run.json (tables, gate, episode strips, videos, metric plots, sweeps)");
  report->add_option("dir", rp->dir, "The run directory")->required();
  report->add_option("--baseline", rp->baseline,
                     "Gate against this baseline (default: the run's own gate.json, if any)");
  report->add_option("--alpha", rp->alpha, "Level of the gate's test")->default_val(0.05);
  commands->emplace_back(report, [rp] { return CmdReport(*rp); });
}

}  // namespace omniumi::app
