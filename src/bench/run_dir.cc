#include "bench/run_dir.h"

#include <fcntl.h>
#include <unistd.h>

#include <charconv>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "bench/html_report.h"
#include "bench/runner.h"
#include "bench/sweep.h"
#include "core/atomic_file.h"
#include "core/status.h"

namespace omniumi::bench {

namespace fs = std::filesystem;
using core::UserError;
using nlohmann::json;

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

EpisodeLog::EpisodeLog(const fs::path& path) : path_(path) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw UserError("--out: cannot write " + path.string());
}

EpisodeLog::~EpisodeLog() {
  if (fd_ >= 0) ::close(fd_);
}

void EpisodeLog::Append(const json& record) {
  const std::string line = record.dump() + "\n";
  if (::write(fd_, line.data(), line.size()) != static_cast<ssize_t>(line.size()))
    throw UserError("--out: cannot append to " + path_.string() + " (disk full?)");
  ::fdatasync(fd_);
}

std::vector<json> ReadEpisodes(const fs::path& path, bool repair, std::size_t* dropped_bytes) {
  if (dropped_bytes != nullptr) *dropped_bytes = 0;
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
      if (dropped_bytes != nullptr) *dropped_bytes = text.size() - pos;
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

std::vector<json> Dedupe(const std::vector<json>& records, const std::string& where) {
  std::map<int, json> by;
  for (const auto& r : records) {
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

void RewriteEpisodes(const fs::path& path, const std::vector<json>& records) {
  std::string lines;
  for (const auto& r : records) lines += r.dump() + "\n";
  core::WriteFileAtomically(path.string(), "--out", lines);
}

json RunInfo(const Suite& suite, int shard_i, int shard_n, bool sharded) {
  return {{"suite", suite.ToJson()}, {"shard", sharded ? json({shard_i, shard_n}) : json(nullptr)}};
}

std::vector<json> OpenRunDir(const fs::path& dir, const json& run_info, bool resume,
                             std::vector<std::string>* notes) {
  const fs::path log_path = dir / "episodes.jsonl";
  std::error_code ec;
  if (!fs::exists(log_path, ec)) {
    fs::create_directories(dir, ec);
    if (ec || !fs::is_directory(dir)) throw UserError("--out: cannot create " + dir.string());
    core::WriteFileAtomically((dir / "run.json").string(), "--out", run_info.dump(2) + "\n");
    return {};
  }
  if (!resume)
    throw UserError("--out " + dir.string() +
                    " already holds a run (episodes.jsonl): add --resume to finish it, or "
                    "choose another --out");
  const json before = ReadJsonFile(dir / "run.json", "--resume");
  if (before != run_info)
    throw UserError("--resume: " + dir.string() +
                    "/run.json is another suite, seed, episode count or shard than this "
                    "command; rerun it with the same options");
  std::size_t dropped = 0;
  std::vector<json> done = Dedupe(ReadEpisodes(log_path, true, &dropped), log_path.string());
  if (dropped > 0 && notes != nullptr)
    notes->push_back(log_path.string() + ": dropping an unfinished last line (" +
                     std::to_string(dropped) + " bytes)");
  // Videos a killed run was writing (sim/video.h's temporaries) go; their episodes rerun.
  for (const auto& e : fs::directory_iterator(dir / "videos", ec)) {
    const std::string name = e.path().filename().string();
    if (name.starts_with(".") && name.find(".partial-") != std::string::npos)
      fs::remove(e.path(), ec);
  }
  return done;
}

void WriteHtmlReport(const fs::path& dir, const json& suite_json, const json& summary,
                     const std::vector<json>& records, const GateResult* gate,
                     const std::string& baseline, const std::string& note) {
  HtmlReportInput in;
  in.suite = suite_json;
  in.summary = summary;
  in.episodes = records;
  in.gate = gate;
  in.baseline = baseline;
  std::error_code ec;
  if (fs::exists(dir / "timing.json", ec)) {
    std::ifstream is(dir / "timing.json");
    in.timing = json::parse(is, nullptr, false);
    if (in.timing.is_discarded()) in.timing = nullptr;
  }
  in.note = note;
  core::WriteFileAtomically((dir / "report.html").string(), "--out", HtmlReport(in));
}

RunOutputs WriteRunOutputs(const fs::path& dir, const Suite& suite,
                           const std::vector<json>& records, const OutputOptions& opt) {
  const auto write = [&](const std::string& name, const std::string& bytes) {
    core::WriteFileAtomically((dir / name).string(), "--out", bytes);
  };
  RunOutputs o;
  o.summary = Summarize(suite, records);
  write("summary.json", o.summary.dump(2) + "\n");
  write("summary.md", MarkdownTables(o.summary));
  if (const std::string md = SweepMarkdown(o.summary); !md.empty()) {
    write("sweep.md", md);
    write("sweep.json", SweepJson(o.summary).dump(2) + "\n");
  }
  if (!opt.baseline.empty() && !opt.update_baseline) {
    o.gate =
        CheckBaseline(o.summary, ReadJsonFile(opt.baseline, "--baseline"), opt.baseline, opt.alpha);
    o.gated = true;
    write("gate.json", GateToJson(o.gate, opt.baseline).dump(2) + "\n");
  }
  write("junit.xml", JUnitXml(o.summary, o.gated ? &o.gate : nullptr, opt.wall_seconds));
  if (opt.update_baseline) {
    if (!o.summary.at("complete").get<bool>())
      throw UserError("--update-baseline: the run is incomplete; finish it first");
    core::WriteFileAtomically(opt.baseline, "--baseline",
                              MakeBaseline(o.summary, opt.alpha).dump(2) + "\n");
  }
  WriteHtmlReport(dir, suite.ToJson(), o.summary, records, o.gated ? &o.gate : nullptr,
                  opt.baseline, opt.note);
  return o;
}

MergedRun MergeRunDirs(const std::vector<std::string>& dirs, const fs::path& out,
                       int videos_per_row) {
  if (dirs.empty()) throw UserError("merge: give the shard directories to merge");
  json suite_json;
  std::vector<json> recs;
  std::set<int> shards_seen;
  int shard_n = 0;
  std::vector<std::string> notes;
  for (const auto& d : dirs) {
    const json info = ReadJsonFile(fs::path(d) / "run.json", "merge " + d);
    if (!info.contains("suite")) throw UserError("merge " + d + ": run.json has no suite");
    if (suite_json.is_null())
      suite_json = info.at("suite");
    else if (info.at("suite") != suite_json)
      throw UserError("merge " + d + ": another suite, seed or episode count than " + dirs[0]);
    if (info.at("shard").is_array()) {
      shards_seen.insert(info.at("shard")[0].get<int>());
      shard_n = info.at("shard")[1].get<int>();
    }
    std::size_t dropped = 0;
    auto part = ReadEpisodes(fs::path(d) / "episodes.jsonl", false, &dropped);
    if (dropped > 0)
      notes.push_back(d + "/episodes.jsonl: skipping an unfinished last line (" +
                      std::to_string(dropped) + " bytes)");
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
  MergedRun m;
  m.notes = std::move(notes);
  m.suite = Suite::FromJson(suite_json);
  const auto all = AllJobs(m.suite);
  if (static_cast<int>(recs.size()) < static_cast<int>(all.size())) {
    std::string missing;
    std::set<int> have;
    for (const auto& r : recs) have.insert(r.at("ordinal").get<int>());
    int shown = 0;
    for (const auto& j : all) {
      if (have.count(j.ordinal) || shown >= 3) continue;
      missing += (missing.empty() ? "" : ", ") +
                 m.suite.rows[static_cast<std::size_t>(j.row)].key() + " #" +
                 std::to_string(j.index);
      ++shown;
    }
    throw UserError("merge: " + std::to_string(all.size() - recs.size()) + " of " +
                    std::to_string(all.size()) + " episodes are missing (" + missing +
                    (shard_n ? "...; shards seen: " + std::to_string(shards_seen.size()) + " of " +
                                   std::to_string(shard_n)
                             : "") +
                    "): run or --resume the missing shards first");
  }
  std::error_code ec;
  if (fs::exists(out / "episodes.jsonl", ec))
    throw UserError("--out " + out.string() + " already holds a run; choose another --out");
  fs::create_directories(out, ec);
  if (ec || !fs::is_directory(out)) throw UserError("--out: cannot create " + out.string());
  std::string mode, build;
  for (const auto& d : dirs) {  // the shards' video settings and build (timing.json)
    std::ifstream is(fs::path(d) / "timing.json");
    const json t = json::parse(is, nullptr, false);
    if (t.is_object() && t.contains("videos")) mode = t.at("videos").get<std::string>();
    if (t.is_object() && t.contains("build")) build = t.at("build").get<std::string>();
  }
  // Each shard capped its own rows; the merged run keeps the first failures of each row.
  if (mode == "failures") PruneVideos(out.string(), mode, videos_per_row, &recs);
  // The kept videos, copied from their shards.
  for (auto& r : recs) {
    if (!r.contains("videos")) continue;
    if (r.at("videos").empty()) {
      r.erase("videos");
      continue;
    }
    for (const auto& [camera, rel] : r.at("videos").items()) {
      const fs::path src = fs::path(from.at(r.at("ordinal").get<int>())) / rel.get<std::string>();
      const fs::path dst = out / rel.get<std::string>();
      std::error_code cec;
      fs::create_directories(dst.parent_path(), cec);
      fs::copy_file(src, dst, fs::copy_options::overwrite_existing, cec);
      if (cec) throw UserError("merge: cannot copy " + src.string() + " to " + dst.string());
      ++m.videos_copied;
    }
  }
  core::WriteFileAtomically((out / "run.json").string(), "--out",
                            json({{"suite", suite_json}, {"shard", nullptr}}).dump(2) + "\n");
  RewriteEpisodes(out / "episodes.jsonl", recs);
  for (const auto& r : recs) m.wall_seconds += r.at("wall_seconds").get<double>();
  json timing = {{"merged_from", dirs.size()}, {"videos", mode.empty() ? "none" : mode}};
  if (!build.empty()) timing["build"] = build;
  core::WriteFileAtomically((out / "timing.json").string(), "--out", timing.dump(2) + "\n");
  m.records = std::move(recs);
  return m;
}

}  // namespace omniumi::bench
