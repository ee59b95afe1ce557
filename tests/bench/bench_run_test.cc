// A whole benchmark run through the library (no CLI): the events, the episode log, the outputs,
// and a resume that runs nothing; two short cup episodes on one thread.
#include "bench/bench_run.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "common/user_error.h"

namespace omniumi::bench {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using omniumi::test_util::ErrorOf;

Suite TwoCupEpisodes() {
  Suite s;
  s.name = "unit";
  s.seed = 4242;
  SuiteRow r;
  r.task = "nested_cup_release";
  r.policy = "ref-tactile";
  r.episodes = 2;
  s.rows.push_back(r);
  return s;
}

TEST(RunBench, RunsTheSuiteIntoItsDirectoryAndAResumeRunsNothing) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("bench_run_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const Suite suite = TwoCupEpisodes();
  BenchRunSpec spec;
  spec.dir = dir;
  spec.videos.mode = "none";
  spec.build = "unit";
  Cluster single;
  std::vector<int> seen;
  int started = -1;
  BenchRunEvents events;
  events.start = [&](int episodes, int before) { started = episodes * 10 + before; };
  events.episode = [&](const json& rec) { seen.push_back(rec.at("index").get<int>()); };
  const BenchRunResult r = RunBench(suite, spec, &single, events);
  EXPECT_TRUE(r.root);
  EXPECT_EQ(started, 20);  // 2 episodes, none before
  EXPECT_EQ(seen.size(), 2U);
  EXPECT_EQ(r.ran, 2);
  ASSERT_EQ(r.records.size(), 2U);
  EXPECT_EQ(ReadEpisodes(dir / "episodes.jsonl", false).size(), 2U);
  EXPECT_EQ(ReadJsonFile(dir / "summary.json", "t"), r.outputs.summary);
  EXPECT_EQ(r.outputs.summary.at("rows")[0].at("episodes"), 2);
  EXPECT_EQ(ReadJsonFile(dir / "timing.json", "t").at("build"), "unit");
  for (const char* f : {"run.json", "summary.md", "junit.xml", "report.html"})
    EXPECT_TRUE(fs::is_regular_file(dir / f)) << f;

  // The same command again is refused; with resume it finds everything done.
  EXPECT_NE(ErrorOf([&] { RunBench(suite, spec, &single); }).find("add --resume"),
            std::string::npos);
  spec.resume = true;
  const BenchRunResult again = RunBench(suite, spec, &single);
  EXPECT_EQ(again.ran, 0);
  EXPECT_EQ(again.outputs.summary, r.outputs.summary);
  // A bad baseline fails before any episode runs.
  spec.outputs.baseline = (dir / "missing.json").string();
  EXPECT_EQ(ErrorOf([&] { RunBench(suite, spec, &single); }),
            "--baseline: cannot read " + spec.outputs.baseline);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace omniumi::bench
