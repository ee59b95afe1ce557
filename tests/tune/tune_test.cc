// omniumi tune: problem files are checked; from the shipped, deliberately poor starting gains a
// small budget improves the objective on held-out seeds; an unstable candidate is scored as
// failed and the search goes on; the trajectory does not depend on the thread count.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/status.h"
#include "tune/problem.h"
#include "tune/tuner.h"

namespace omniumi::tune {
namespace {

namespace fs = std::filesystem;

std::string WriteProblem(const std::string& name, const std::string& text) {
  const std::string path =
      ::testing::TempDir() + "/" + name + "_" + std::to_string(::getpid()) + ".yaml";
  std::ofstream(path) << text;
  return path;
}

const char* kBilateral =
    "evaluator: bilateral_gripper\n"
    "params:\n"
    "  kp: {lo: 0.03, hi: 2.0, initial: 0.24, log: true}\n"
    "  kd: {lo: 0.0003, hi: 0.05, initial: 0.0008, log: true}\n"
    "  a: {lo: 1.0, hi: 20.0, initial: 5.0, log: true}\n"
    "  b_l: {lo: 0.0, hi: 0.024, initial: 0.012}\n"
    "weights: {tracking_mm: 0.5, reflection: 1.0, oscillation: 1.0}\n"
    "train_seeds: [1, 2]\n"
    "heldout_seeds: [101]\n";

TEST(TuneProblem, RejectsBadProblemFiles) {
  const auto expect = [](const std::string& text, const std::string& needle) {
    try {
      (void)LoadProblem(WriteProblem("bad", text));
      ADD_FAILURE() << "accepted: " << text;
    } catch (const core::UserError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  std::string ok = kBilateral;
  EXPECT_NO_THROW((void)LoadProblem(WriteProblem("ok", ok)));
  expect("evaluator: wiping\n", "unknown evaluator 'wiping'");
  std::string s = ok;
  s.replace(s.find("  b_l"), std::string("  b_l").size(), "  b_x");
  expect(s, "params.b_l: missing");
  s = ok;
  s.replace(s.find("lo: 1.0, hi: 20.0"), 17, "lo: 30.0, hi: 20.0");
  expect(s, "params.a.lo: must be below hi");
  s = ok;
  s.replace(s.find("tracking_mm: 0.5"), 11, "tracking_m");
  expect(s, "weights.tracking_m: unknown name");
  s = ok;
  s.replace(s.find("[101]"), 5, "[2]");
  expect(s, "also a training seed");
  expect(ok + "budgett: 3\n", "budgett: unknown key");
  // A seed beyond 2^53 was converted from a double to uint64 out of range (undefined: UBSan).
  s = ok;
  s.replace(s.find("[101]"), 5, "[1e300]");
  expect(s, "heldout_seeds: seeds are whole numbers from 0 to 2^53");
  EXPECT_THROW((void)LoadProblem("no_such_problem"), core::UserError);
  EXPECT_GE(ListProblems().size(), 3u);
}

TEST(Tune, UnknownAlgorithmIsAUserError) {
  const ProblemSpec spec = LoadProblem("bilateral_gripper");
  TuneOptions o;
  o.algorithm = "gradient_descent";
  EXPECT_THROW((void)Tune(spec, *MakeEvaluator(spec.evaluator), o), core::UserError);
}

// From the shipped problem's poor start (soft slave loop, 15x attenuated reflection).
TEST(Tune, BilateralGripperImprovesOnHeldOutSeedsAndIsThreadCountInvariant) {
  const ProblemSpec spec = LoadProblem("bilateral_gripper");
  const auto ev = MakeEvaluator(spec.evaluator);
  TuneOptions o;
  o.budget = 12;
  o.threads = 2;
  const TuneResult a = Tune(spec, *ev, o);
  std::printf("bilateral: train %.4f -> %.4f, held-out %.4f -> %.4f\n", a.initial.objective,
              a.best.objective, a.heldout_initial.objective, a.heldout_best.objective);
  EXPECT_EQ(a.history.size(), 12u);
  EXPECT_LT(a.best.objective, a.initial.objective);
  EXPECT_LT(a.heldout_best.objective, 0.8 * a.heldout_initial.objective);
  o.threads = 1;
  o.budget = 5;
  const TuneResult b = Tune(spec, *ev, o);
  ASSERT_EQ(b.history.size(), 5u);
  for (std::size_t i = 0; i < b.history.size(); ++i) {
    EXPECT_EQ(b.history[i].x, a.history[i].x) << i;
    EXPECT_EQ(b.history[i].objective, a.history[i].objective) << i;
  }
}

TEST(Tune, AnUnstableCandidateIsScoredAsFailedAndTheSearchGoesOn) {
  const ProblemSpec spec = LoadProblem(WriteProblem("unstable", kBilateral));
  const auto ev = MakeEvaluator(spec.evaluator);
  TuneOptions o;
  o.budget = 16;
  o.threads = 2;
  const TuneResult r = Tune(spec, *ev, o);
  // B_l = 0.012 N m s/rad outweighs the trigger's and the finger's damping: it oscillates.
  EXPECT_TRUE(r.initial.failed);
  EXPECT_GT(r.initial.objective, spec.failed_objective);
  EXPECT_NE(r.initial.reason.find("unstable"), std::string::npos) << r.initial.reason;
  EXPECT_EQ(r.history.size(), 16u);
  EXPECT_FALSE(r.best.failed);
  EXPECT_LT(r.best.x[3], 0.01);
  EXPECT_FALSE(r.heldout_best.failed);
}

// From stiff joints with almost no joint damping: contact-force overshoot.
TEST(Tune, JointImpedanceImprovesOnHeldOutSeeds) {
  const ProblemSpec spec = LoadProblem("joint_impedance");
  const auto ev = MakeEvaluator(spec.evaluator);
  TuneOptions o;
  o.budget = 8;
  o.threads = 2;
  const TuneResult r = Tune(spec, *ev, o);
  std::printf("joint impedance: train %.4f -> %.4f, held-out %.4f -> %.4f\n", r.initial.objective,
              r.best.objective, r.heldout_initial.objective, r.heldout_best.objective);
  EXPECT_LT(r.heldout_best.objective, 0.8 * r.heldout_initial.objective);
  EXPECT_LT(r.heldout_best.terms.at("overshoot"), r.heldout_initial.terms.at("overshoot"));
}

}  // namespace
}  // namespace omniumi::tune
