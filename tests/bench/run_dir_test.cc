// A run directory's life without running an episode: open, append, crash, resume, summarise,
// and merge shards, on records written by hand.
#include "bench/run_dir.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "common/user_error.h"
#include "core/status.h"

namespace omniumi::bench {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string Read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

using omniumi::test_util::ErrorOf;

Suite TwoRows() {
  Suite s;
  s.name = "unit";
  s.seed = 100;
  for (const char* policy : {"ref-grasp-force", "ref-no-grasp-force"}) {
    SuiteRow r;
    r.task = "bottle_pick_place";
    r.policy = policy;
    r.episodes = 2;
    s.rows.push_back(r);
  }
  return s;
}

json Record(const Suite& s, const EpisodeJob& j, bool success) {
  const SuiteRow& row = s.rows[static_cast<std::size_t>(j.row)];
  return {{"row", row.key()},
          {"task", row.task},
          {"policy", row.policy},
          {"label", row.label},
          {"index", j.index},
          {"seed", j.seed},
          {"ordinal", j.ordinal},
          {"success", success},
          {"outcome", success ? "success" : "dropped"},
          {"reason", ""},
          {"metrics", {{"lift_m", 0.01 * j.ordinal}}},
          {"sim_seconds", 1.5},
          {"wall_seconds", 0.25}};
}

class RunDirTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::path(::testing::TempDir()) / ("run_dir_" + std::to_string(::getpid()));
    fs::remove_all(root_);
  }
  void TearDown() override { fs::remove_all(root_); }
  fs::path root_;
  Suite suite_ = TwoRows();
};

TEST(ParseShardTest, ReadsIOfNAndRejectsTheRest) {
  EXPECT_EQ(ParseShard(""), std::make_pair(0, 1));
  EXPECT_EQ(ParseShard("2/4"), std::make_pair(2, 4));
  for (const char* bad : {"4/4", "-1/4", "1/", "/4", "1/0", "a/b", "1/4x", "1/2000000"})
    EXPECT_EQ(
        ErrorOf([&] { ParseShard(bad); }),
        std::string("--shard ") + bad + ": expected i/n with 0 <= i < n <= 1000000 (e.g. 0/4)")
        << bad;
}

TEST_F(RunDirTest, AFreshDirectoryGetsRunJsonAndAppendedRecordsReadBack) {
  const fs::path dir = root_ / "a" / "b";
  const json info = RunInfo(suite_, 0, 1, false);
  EXPECT_TRUE(info.at("shard").is_null());
  EXPECT_TRUE(OpenRunDir(dir, info, false).empty());
  EXPECT_EQ(ReadJsonFile(dir / "run.json", "t"), info);
  const auto jobs = AllJobs(suite_);
  {
    EpisodeLog log(dir / "episodes.jsonl");
    log.Append(Record(suite_, jobs[1], true));
    log.Append(Record(suite_, jobs[0], false));
  }
  const auto recs = ReadEpisodes(dir / "episodes.jsonl", false);
  ASSERT_EQ(recs.size(), 2U);
  EXPECT_EQ(recs[0].at("ordinal"), 1);  // in the order they were appended
  EXPECT_EQ(recs[1], Record(suite_, jobs[0], false));
}

TEST_F(RunDirTest, ResumeNeedsTheFlagAndTheSameRunAndCutsAnUnfinishedLine) {
  const fs::path dir = root_ / "run";
  const json info = RunInfo(suite_, 1, 2, true);
  EXPECT_EQ(info.at("shard"), json({1, 2}));
  OpenRunDir(dir, info, false);
  const auto jobs = AllJobs(suite_);
  const std::string whole = Record(suite_, jobs[0], true).dump() + "\n";
  std::ofstream(dir / "episodes.jsonl", std::ios::binary)
      << whole << whole << R"({"ordinal": 1, "ro)";  // a duplicate and a crash mid-line
  fs::create_directories(dir / "videos");
  std::ofstream(dir / "videos" / ".x.webm.partial-12") << "half";
  std::ofstream(dir / "videos" / "kept.webm") << "whole";

  EXPECT_NE(ErrorOf([&] { OpenRunDir(dir, info, false); }).find("add --resume to finish it"),
            std::string::npos);
  EXPECT_NE(ErrorOf([&] {
              OpenRunDir(dir, RunInfo(suite_, 0, 2, true), true);
            }).find("/run.json is another suite, seed, episode count or shard"),
            std::string::npos);
  EXPECT_EQ(Read(dir / "episodes.jsonl").size(), 2 * whole.size() + 18);  // nothing was cut yet

  std::vector<std::string> notes;
  const auto done = OpenRunDir(dir, info, true, &notes);
  ASSERT_EQ(done.size(), 1U);
  EXPECT_EQ(done[0].at("ordinal"), 0);
  ASSERT_EQ(notes.size(), 1U);
  EXPECT_NE(notes[0].find("dropping an unfinished last line (18 bytes)"), std::string::npos);
  EXPECT_EQ(Read(dir / "episodes.jsonl"), whole + whole);
  EXPECT_FALSE(fs::exists(dir / "videos" / ".x.webm.partial-12"));
  EXPECT_TRUE(fs::exists(dir / "videos" / "kept.webm"));
}

TEST_F(RunDirTest, ABadLineIsNamedAndTwoDifferentResultsOfOneEpisodeAreAnError) {
  fs::create_directories(root_);
  const auto jobs = AllJobs(suite_);
  std::ofstream(root_ / "episodes.jsonl")
      << Record(suite_, jobs[0], true).dump() << "\n\n{\"ordinal\": 3}\n";
  EXPECT_EQ(ErrorOf([&] { ReadEpisodes(root_ / "episodes.jsonl", false); }),
            (root_ / "episodes.jsonl").string() + ": line 3 is not an episode record");

  json again = Record(suite_, jobs[0], true);
  again["wall_seconds"] = 9.0;  // the machine's, not the result's
  again["videos"] = {{"third", "videos/x.webm"}};
  EXPECT_EQ(Dedupe({Record(suite_, jobs[0], true), again}, "w").size(), 1U);
  EXPECT_EQ(ErrorOf([&] {
              Dedupe({Record(suite_, jobs[0], true), Record(suite_, jobs[0], false)}, "where");
            }),
            "where: two different results for bottle_pick_place/ref-grasp-force episode 0");
}

TEST_F(RunDirTest, TheOutputsSummariseEveryRecordAndAnIncompleteRunWritesNoBaseline) {
  const fs::path dir = root_ / "out";
  OpenRunDir(dir, RunInfo(suite_, 0, 1, false), false);
  const auto jobs = AllJobs(suite_);
  std::vector<json> recs;
  for (const auto& j : jobs) recs.push_back(Record(suite_, j, j.ordinal != 2));
  OutputOptions opt;
  opt.wall_seconds = 1.0;
  const RunOutputs o = WriteRunOutputs(dir, suite_, recs, opt);
  EXPECT_FALSE(o.gated);
  EXPECT_EQ(ReadJsonFile(dir / "summary.json", "t"), o.summary);
  EXPECT_TRUE(o.summary.at("complete").get<bool>());
  for (const char* f : {"summary.md", "junit.xml", "report.html"})
    EXPECT_TRUE(fs::is_regular_file(dir / f)) << f;
  EXPECT_FALSE(fs::exists(dir / "gate.json"));

  opt.baseline = (root_ / "baseline.json").string();
  opt.update_baseline = true;
  recs.pop_back();
  EXPECT_EQ(ErrorOf([&] { WriteRunOutputs(dir, suite_, recs, opt); }),
            "--update-baseline: the run is incomplete; finish it first");
  EXPECT_FALSE(fs::exists(opt.baseline));
}

TEST_F(RunDirTest, MergeNeedsEveryEpisodeAndJoinsTheShards) {
  const auto jobs = AllJobs(suite_);
  std::vector<std::string> dirs;
  for (int i = 0; i < 2; ++i) {
    const fs::path d = root_ / ("shard" + std::to_string(i));
    OpenRunDir(d, RunInfo(suite_, i, 2, true), false);
    EpisodeLog log(d / "episodes.jsonl");
    for (const auto& j : jobs)
      if (j.ordinal % 2 == i) log.Append(Record(suite_, j, true));
    dirs.push_back(d.string());
  }
  EXPECT_EQ(ErrorOf([&] { MergeRunDirs({dirs[0]}, root_ / "m0", 2); }),
            "merge: 2 of 4 episodes are missing (bottle_pick_place/ref-grasp-force #1, "
            "bottle_pick_place/ref-no-grasp-force #1...; shards seen: 1 of 2): run or --resume the "
            "missing shards first");
  EXPECT_FALSE(fs::exists(root_ / "m0"));

  {  // a shard killed mid-write: its unfinished last line is skipped, and said
    std::ofstream f(fs::path(dirs[1]) / "episodes.jsonl", std::ios::app);
    f << "{\"ordinal\": 3, \"suc";
  }
  const MergedRun m = MergeRunDirs(dirs, root_ / "m", 2);
  ASSERT_EQ(m.notes.size(), 1U);
  EXPECT_EQ(m.notes[0], dirs[1] + "/episodes.jsonl: skipping an unfinished last line (19 bytes)");
  ASSERT_EQ(m.records.size(), 4U);
  for (int o = 0; o < 4; ++o) EXPECT_EQ(m.records[static_cast<std::size_t>(o)].at("ordinal"), o);
  EXPECT_DOUBLE_EQ(m.wall_seconds, 1.0);
  EXPECT_EQ(m.suite.ToJson(), suite_.ToJson());
  EXPECT_EQ(ReadEpisodes(root_ / "m" / "episodes.jsonl", false), m.records);
  EXPECT_TRUE(ReadJsonFile(root_ / "m" / "run.json", "t").at("shard").is_null());
  EXPECT_NE(ErrorOf([&] { MergeRunDirs(dirs, root_ / "m", 2); }).find("already holds a run"),
            std::string::npos);
}

}  // namespace
}  // namespace omniumi::bench
