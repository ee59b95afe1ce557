// Suite files: the shipped suites load; bad files and overrides are one-line user errors that
// name the file, the row and the problem; episode seeds follow the suite seed.
#include "bench/suite.h"

#include <gtest/gtest.h>

#include <unistd.h>
#include <algorithm>

#include <fstream>
#include <string>

#include "core/status.h"
#include "sim/gains.h"

namespace omniumi::bench {
namespace {

std::string Write(const std::string& name, const std::string& text) {
  const std::string path =
      ::testing::TempDir() + "/" + std::to_string(::getpid()) + "_" + name + ".yaml";
  std::ofstream(path) << text;
  return path;
}

void ExpectError(const std::string& text, const std::string& needle) {
  const std::string path = Write("bad", text);
  try {
    LoadSuite(path);
    ADD_FAILURE() << "no error for:\n" << text;
  } catch (const core::UserError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(needle), std::string::npos) << msg;
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
}

TEST(Suite, SuiteSeedsAreTheSeedAndTheLargestRowOfEveryShippedSuite) {
  for (const std::string& name : ListSuites()) {
    const Suite s = LoadSuite(name);
    int most = 0;
    for (const auto& r : s.rows) most = std::max(most, r.episodes);
    const SeedRange seeds = SuiteSeeds(name);
    EXPECT_EQ(seeds.first, s.seed) << name;
    EXPECT_EQ(seeds.count, static_cast<std::uint64_t>(most)) << name;
  }
  EXPECT_EQ(SuiteSeeds("ci").first, 1000u);
  EXPECT_EQ(SuiteSeeds("ci").count, 6u);
}

TEST(Suite, ShippedSuitesLoad) {
  const Suite paper = LoadSuite("paper");
  EXPECT_EQ(paper.name, "paper");
  // 6 reference rows, the 6 learned checkpoints, then the strongest modality-free baselines.
  ASSERT_EQ(paper.rows.size(), 20u);
  EXPECT_EQ(paper.total_episodes(), 1000);
  EXPECT_EQ(paper.rows[12].key(), "bottle_pick_place/ref-stall-hold[encoder]");
  EXPECT_EQ(paper.rows[0].key(), "bottle_pick_place/ref-grasp-force");
  EXPECT_EQ(paper.rows[6].key(), "bottle_pick_place/models/policies/bottle_pick_place-with");
  const Suite ci = LoadSuite("ci");
  EXPECT_EQ(ci.rows.size(), 9u);
  EXPECT_LT(ci.total_episodes(), 60);
  // One knob at a time, 4 values each, for two policies per task (README "Sensitivity").
  const Suite sens = LoadSuite("sensitivity");
  EXPECT_EQ(sens.rows.size(), 96u);
  EXPECT_EQ(sens.total_episodes(), 704);
  EXPECT_TRUE(sens.gaps.empty());
  const auto names = ListSuites();
  EXPECT_NE(std::find(names.begin(), names.end(), "ci"), names.end());
}

TEST(Suite, SuiteSeedsAreTheSeedAndTheLongestRow) {
  // What demo-stats keeps its training seeds clear of (paper: 0..49; ci: 1000..1005).
  const SeedRange paper = SuiteSeeds("paper");
  EXPECT_EQ(paper.first, 0u);
  EXPECT_EQ(paper.count, 50u);
  const SeedRange ci = SuiteSeeds("ci");
  EXPECT_EQ(ci.first, 1000u);
  EXPECT_EQ(ci.count, 6u);  // the whiteboard row's 3 episodes are fewer
  EXPECT_THROW((void)SuiteSeeds("no_such_suite"), core::UserError);
}

TEST(Suite, SeedsFollowTheSuiteSeed) {
  const Suite ci = LoadSuite("ci");
  const auto jobs = AllJobs(ci);
  ASSERT_EQ(static_cast<int>(jobs.size()), ci.total_episodes());
  EXPECT_EQ(jobs[0].seed, ci.seed);
  EXPECT_EQ(jobs[1].seed, ci.seed + 1);
  for (std::size_t i = 0; i < jobs.size(); ++i) EXPECT_EQ(jobs[i].ordinal, static_cast<int>(i));
  // Row 2 starts again at the suite seed: common random numbers across policies.
  EXPECT_EQ(jobs[static_cast<std::size_t>(ci.rows[0].episodes)].seed, ci.seed);
}

TEST(Suite, BadFilesNameTheProblem) {
  ExpectError("name: x\nrows: []\n", "rows");
  ExpectError(
      "name: x\nepisodes: 2\nwobble: 1\nrows:\n  - {task: nested_cup_release, policy: "
      "ref-tactile}\n",
      "wobble");
  ExpectError("episodes: 2\nrows:\n  - {task: juggle, policy: ref-tactile}\n", "juggle");
  ExpectError("episodes: 2\nrows:\n  - {task: nested_cup_release, policy: ref-wrench}\n",
              "ref-wrench");
  ExpectError("episodes: 2\nrows:\n  - {task: nested_cup_release}\n", "policy");
  ExpectError("rows:\n  - {task: nested_cup_release, policy: ref-tactile}\n", "episodes");
  ExpectError(
      "episodes: 2\nrows:\n  - {task: nested_cup_release, policy: ref-tactile, "
      "params: {cup_mass_spread: 9}}\n",
      "cup_mass_spread");
  ExpectError(
      "episodes: 2\nrows:\n  - {task: nested_cup_release, policy: ref-tactile}\n"
      "  - {task: nested_cup_release, policy: ref-tactile}\n",
      "twice");
  ExpectError(
      "episodes: 2\nrows:\n  - {task: nested_cup_release, policy: ref-tactile, "
      "min_success: 2}\n",
      "min_success");
  ExpectError("episodes: [\n", "line");
  // Complex keys (yaml-cpp could not convert them: "internal error ... bad conversion").
  ExpectError("? [a, b]\n: 1\nrows:\n  - {task: nested_cup_release, policy: ref-tactile}\n",
              "a key that is a list or a mapping");
  ExpectError(
      "episodes: 2\nrows:\n  - {task: nested_cup_release, policy: ref-tactile, "
      "? {x: 1} : 2}\n",
      "rows[0]: a key that is a list or a mapping");
  ExpectError(
      "episodes: 2\nrows:\n  - {task: nested_cup_release, policy: ref-tactile, "
      "params: {? [k] : 1}}\n",
      "params: a key that is a list or a mapping");
  EXPECT_THROW(LoadSuite("no_such_suite"), core::UserError);
}

// Found by fuzz/suite_fuzz.cc: a label that is not UTF-8 loaded and then made run.json's writer
// throw ("internal error", exit 1) once the run had started; episode counts had no bound, so
// the total could overflow an int.
TEST(Suite, TextThatIsNotUtf8AndEpisodeCountsBeyondTheBoundAreRefused) {
  ExpectError(
      "episodes: 2\nrows:\n  - {task: nested_cup_release, policy: ref-tactile, label: \"a\xff\"}\n",
      "line 3: not UTF-8 text");
  // yaml-cpp reads the escape "\\_" (U+00A0) as the single byte 0xA0: UTF-8 in, not UTF-8 out.
  ExpectError(
      "episodes: 2\nrows:\n  - {task: nested_cup_release, policy: ref-tactile, label: "
      "\"a\\_b\"}\n",
      "rows[0]: label: not UTF-8 text (after its escapes are read)");
  ExpectError("episodes: 10000001\nrows:\n  - {task: nested_cup_release, policy: ref-tactile}\n",
              "episodes must be in [1, 10000000]");
  std::string rows = "episodes: 6000000\nrows:\n";
  for (int i = 0; i < 2; ++i)
    rows +=
        "  - {task: nested_cup_release, policy: ref-tactile, label: r" + std::to_string(i) + "}\n";
  ExpectError(rows, "rows[1]: the suite has more than 10000000 episodes in all");
  Suite s = LoadSuite("ci");
  SuiteOverrides o;
  o.episodes = 2000000;
  EXPECT_THROW(ApplyOverrides(&s, o), core::UserError);
}

TEST(Suite, OverridesApplyToTheRowsThatHaveTheKey) {
  Suite s = LoadSuite("ci");
  SuiteOverrides o;
  // The bottle's and the eraser's grasp in the reference policies: not the cups', and not a
  // learned policy's (a checkpoint has no such parameter).
  o.params = {"grasp_force_N=5"};
  o.episodes = 2;
  ApplyOverrides(&s, o);
  for (const auto& r : s.rows) {
    EXPECT_EQ(r.episodes, 2);
    const bool has =
        std::find(r.params.begin(), r.params.end(), "grasp_force_N=5") != r.params.end();
    EXPECT_EQ(has, r.policy == "ref-grasp-force" || r.policy == "ref-wrench" ||
                       r.policy == "ref-no-wrench")
        << r.key();
  }
  Suite t = LoadSuite("ci");
  SuiteOverrides bad;
  bad.params = {"wobble=1"};
  EXPECT_THROW(ApplyOverrides(&t, bad), core::UserError);
  SuiteOverrides out_of_range;
  out_of_range.params = {"grasp_force_N=500"};
  EXPECT_THROW(ApplyOverrides(&t, out_of_range), core::UserError);
  SuiteOverrides only;
  only.only = "nested_cup";
  ApplyOverrides(&t, only);
  EXPECT_EQ(t.rows.size(), 3u);
  SuiteOverrides none;
  none.only = "nothing matches this";
  EXPECT_THROW(ApplyOverrides(&t, none), core::UserError);
}

TEST(Suite, GainsTravelWithTheSuiteIntoRunJson) {
  Suite suite = LoadSuite("ci");
  EXPECT_TRUE(suite.gains.empty());
  EXPECT_FALSE(suite.ToJson().contains("gains"));
  const std::string path = ::testing::TempDir() + "/gains_" + std::to_string(::getpid()) + ".yaml";
  std::ofstream(path) << "virtual_target: {k_min: 500}\n";
  SuiteOverrides o;
  o.gains_file = path;
  ApplyOverrides(&suite, o);
  EXPECT_EQ(suite.gains, "virtual_target: {k_min: 500}\n");
  const Suite back = Suite::FromJson(suite.ToJson());
  EXPECT_EQ(back.gains, suite.gains);  // --resume and merge compare it
  std::ofstream(path) << "virtual_target: {k_min: -5}\n";
  EXPECT_THROW(ApplyOverrides(&suite, o), core::UserError);
}

TEST(Sweep, EveryRowWithTheKeyRunsAtEveryValueOnTheSameSeeds) {
  const SweepAxis a = ParseSweep("grasp_force_N=5,10,20");
  EXPECT_EQ(a.key, "grasp_force_N");
  EXPECT_EQ(a.values, (std::vector<std::string>{"5", "10", "20"}));
  for (const char* bad :
       {"grasp_force_N", "=1,2", "grasp_force_N=", "grasp_force_N=1,,2", "grasp_force_N=1,2,1"})
    EXPECT_THROW(ParseSweep(bad), core::UserError) << bad;

  Suite s = LoadSuite("ci");
  s.gaps = {{"bottle_pick_place/ref-grasp-force", "bottle_pick_place/ref-no-grasp-force", 0.2}};
  SuiteOverrides o;
  o.only = "bottle_pick_place/ref";
  o.sweeps = {"grasp_force_N=5,10", "gains.virtual_target.k_max=1500,2500"};
  ApplyOverrides(&s, o);
  // ref-grasp-force has both keys (a 2 x 2 grid, the first axis slowest); ref-no-grasp-force
  // only the gains (2 rows).
  std::vector<std::string> keys;
  for (const auto& r : s.rows) keys.push_back(r.key());
  EXPECT_EQ(keys, (std::vector<std::string>{
                      "bottle_pick_place/ref-grasp-force[grasp_force_N=5 "
                      "gains.virtual_target.k_max=1500]",
                      "bottle_pick_place/ref-grasp-force[grasp_force_N=5 "
                      "gains.virtual_target.k_max=2500]",
                      "bottle_pick_place/ref-grasp-force[grasp_force_N=10 "
                      "gains.virtual_target.k_max=1500]",
                      "bottle_pick_place/ref-grasp-force[grasp_force_N=10 "
                      "gains.virtual_target.k_max=2500]",
                      "bottle_pick_place/ref-no-grasp-force[gains.virtual_target.k_max=1500]",
                      "bottle_pick_place/ref-no-grasp-force[gains.virtual_target.k_max=2500]"}));
  EXPECT_EQ(s.rows[1].params,
            (std::vector<std::string>{"grasp_force_N=5", "gains.virtual_target.k_max=2500"}));
  EXPECT_EQ(s.rows[1].swept,
            (std::vector<std::string>{"grasp_force_N", "gains.virtual_target.k_max"}));
  EXPECT_EQ(s.rows[1].swept_label, "");
  EXPECT_EQ(s.rows[4].swept, (std::vector<std::string>{"gains.virtual_target.k_max"}));
  // The same seeds at every value.
  for (const auto& j : AllJobs(s)) EXPECT_EQ(j.seed, s.seed + static_cast<std::uint64_t>(j.index));
  // The gains reach the row's episodes on top of the suite's gains file.
  EXPECT_EQ(RowGains(s, s.rows[1]), "virtual_target:\n  k_max: 2500\n");
  EXPECT_EQ(RowGains(s, s.rows[1]).find("k_min"), std::string::npos);
  // The swept value replaces a row's own setting of the key (the paper suite's labelled
  // ref-no-tactile row sets opening_m=0.013).
  {
    Suite t = LoadSuite("paper");
    SuiteOverrides o13;
    o13.only = "nested_cup_release/ref-no-tactile[opening";
    o13.sweeps = {"opening_m=0.004,0.006"};
    ApplyOverrides(&t, o13);
    ASSERT_EQ(t.rows.size(), 2u);
    EXPECT_EQ(t.rows[0].params, (std::vector<std::string>{"opening_m=0.004"}));
    EXPECT_EQ(t.rows[0].label, "opening from training seeds opening_m=0.004");
    // The row records what the sweep set and the label it had, for the report's curves.
    EXPECT_EQ(t.rows[0].swept, (std::vector<std::string>{"opening_m"}));
    EXPECT_EQ(t.rows[0].swept_label, "opening from training seeds");
  }
  // A device parameter (the gains file's twin section) is a sweep key as well: pad softness,
  // sensor noise (sim/twin_params.h), nested as the gains parser reads it.
  {
    Suite t = LoadSuite("ci");
    SuiteOverrides dev;
    dev.sweeps = {"gains.twin.pad.timeconst_s=0.004,0.008"};
    dev.only = "bottle_pick_place/ref-grasp-force";
    ApplyOverrides(&t, dev);
    ASSERT_EQ(t.rows.size(), 2u);
    const std::string text = RowGains(t, t.rows[1]);
    EXPECT_EQ(text, "twin:\n  pad:\n    timeconst_s: 0.008\n");
    EXPECT_EQ(sim::ParseGains(text, "x").twin.values.at("pad.timeconst_s"), 0.008);
    const auto gains_keys = GainsKeys();
    EXPECT_NE(std::find(gains_keys.begin(), gains_keys.end(), "gains.twin.tactile.marker_noise_m"),
              gains_keys.end());
    Suite u = LoadSuite("ci");
    SuiteOverrides bad;
    bad.sweeps = {"gains.twin.pad.stiffness=1,2"};
    EXPECT_THROW(ApplyOverrides(&u, bad), core::UserError);
  }
  // The gap holds at each gains value: pairs that agree on k_max.
  ASSERT_EQ(s.gaps.size(), 4u);
  for (const auto& g : s.gaps) {
    const auto kmax = [](const std::string& k) { return k.substr(k.find("k_max=")); };
    EXPECT_EQ(kmax(g.better), kmax(g.than)) << g.better << " vs " << g.than;
  }
  // The run.json round trip keeps what the sweep made (--resume compares it).
  EXPECT_EQ(Suite::FromJson(s.ToJson()).ToJson(), s.ToJson());

  // A grid too large is refused before any row is made (10^12 rows here).
  {
    Suite t = LoadSuite("ci");
    SuiteOverrides big;
    std::string many = "grasp_force_N=";
    for (int i = 0; i < 1000; ++i) many += (i ? "," : "") + std::to_string(1.0 + 0.01 * i);
    std::string kmax = "gains.virtual_target.k_max=";
    for (int i = 0; i < 1000; ++i) kmax += (i ? "," : "") + std::to_string(1000 + i);
    big.sweeps = {many, kmax};
    try {
      ApplyOverrides(&t, big);
      ADD_FAILURE() << "no error for a 10^6-point grid";
    } catch (const core::UserError& e) {
      EXPECT_NE(std::string(e.what()).find("more than 10000 rows"), std::string::npos) << e.what();
    }
  }
  // A key no row has, or a value out of range, names the key.
  for (const char* bad : {"wobble=1,2", "grasp_force_N=5,500", "gains.virtual_target.k_mx=1",
                          "gains.virtual_target.k_max=-3"}) {
    Suite t = LoadSuite("ci");
    SuiteOverrides b;
    b.sweeps = {bad};
    try {
      ApplyOverrides(&t, b);
      ADD_FAILURE() << "no error for --sweep " << bad;
    } catch (const core::UserError& e) {
      const std::string key = std::string(bad).substr(0, std::string(bad).find('='));
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
}

TEST(Sweep, SuiteRowsSweepAndGapsAreCheckedAtLoad) {
  const std::string path = Write("sweep", R"(name: sw
seed: 5
episodes: 2
rows:
  - task: nested_cup_release
    policies: [ref-tactile, ref-no-tactile]
    sweep: {wall_stiffness_max: [400, 1000]}
  - task: whiteboard_erase
    policies: [ref-wrench, ref-no-wrench]
    sweep: {press_force_N: [5, 10]}
    max_success: 0.9
gaps:
  - {better: "nested_cup_release/ref-tactile[wall_stiffness_max=400]",
     than: "nested_cup_release/ref-no-tactile[wall_stiffness_max=400]", by: 0.1}
)");
  const Suite s = LoadSuite(path);
  std::vector<std::string> keys;
  for (const auto& r : s.rows) keys.push_back(r.key());
  // ref-no-wrench has no press_force_N: it runs once, as it is.
  EXPECT_EQ(keys,
            (std::vector<std::string>{"nested_cup_release/ref-tactile[wall_stiffness_max=400]",
                                      "nested_cup_release/ref-tactile[wall_stiffness_max=1000]",
                                      "nested_cup_release/ref-no-tactile[wall_stiffness_max=400]",
                                      "nested_cup_release/ref-no-tactile[wall_stiffness_max=1000]",
                                      "whiteboard_erase/ref-wrench[press_force_N=5]",
                                      "whiteboard_erase/ref-wrench[press_force_N=10]",
                                      "whiteboard_erase/ref-no-wrench"}));
  EXPECT_DOUBLE_EQ(s.rows.back().max_success, 0.9);
  ASSERT_EQ(s.gaps.size(), 1u);
  EXPECT_DOUBLE_EQ(s.gaps[0].by, 0.1);
  const Suite back = Suite::FromJson(s.ToJson());
  EXPECT_EQ(back.ToJson(), s.ToJson());
  // Suites without ceilings or gaps keep run.json as it was.
  Suite plain = LoadSuite("ci");
  EXPECT_EQ(plain.gaps.size(), 2u);  // the bottle's and the whiteboard's reference ablations
  plain.gaps.clear();
  EXPECT_FALSE(plain.ToJson().contains("gaps"));
  EXPECT_FALSE(plain.ToJson()["rows"][0].contains("max_success"));
  // --only that leaves out a gap's row drops the gap, with a note.
  Suite only = s;
  SuiteOverrides o;
  o.only = "ref-tactile";
  std::vector<std::string> notes;
  ApplyOverrides(&only, o, &notes);
  EXPECT_TRUE(only.gaps.empty());
  ASSERT_EQ(notes.size(), 1u);

  const std::string head = "name: x\nepisodes: 1\nrows:\n  - task: nested_cup_release\n";
  ExpectError(head + "    policy: ref-tactile\n    sweep: {wobble: [1, 2]}\n", "wobble");
  ExpectError(head + "    policy: ref-tactile\n    sweep: {drop_distance_m: []}\n",
              "non-empty list");
  ExpectError(head + "    policy: ref-tactile\n    sweep: {drop_distance_m: [0.05, 0.05]}\n",
              "appears twice");
  ExpectError(head + "    policy: ref-tactile\n    max_success: 1.5\n", "max_success");
  ExpectError(head + "    policy: ref-tactile\n    min_success: 0.5\n    max_success: 0.4\n",
              "max_success");
  ExpectError(head + "    policy: ref-tactile\ngaps:\n  - {better: a, than: b}\n", "no row a");
  ExpectError(head +
                  "    policy: ref-tactile\ngaps:\n  - {better: nested_cup_release/ref-tactile, "
                  "than: nested_cup_release/ref-tactile}\n",
              "the same row");
  ExpectError(head +
                  "    policies: [ref-tactile, ref-no-tactile]\ngaps:\n  - {better: "
                  "nested_cup_release/ref-tactile, than: nested_cup_release/ref-no-tactile, by: "
                  "1}\n",
              "by must be in");
  ExpectError(head + "    policy: ref-tactile\ngaps:\n  - {better: a, than: b, over: 2}\n",
              "unknown key 'over'");
}

}  // namespace
}  // namespace omniumi::bench
