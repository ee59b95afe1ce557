// The whiteboard stiffness-schedule problem from its deliberately poor start (stiff, nearly
// flat schedule, little damping), with a small budget: the held-out objective improves. Full
// whiteboard episodes (~7 s each): left out of the sanitizer build.
#include <gtest/gtest.h>

#include "tune/problem.h"
#include "tune/tuner.h"

namespace omniumi::tune {
namespace {

TEST(Tune, WhiteboardScheduleImprovesOnHeldOutSeeds) {
  ProblemSpec spec = LoadProblem("whiteboard_schedule");
  const auto ev = MakeEvaluator(spec.evaluator);
  TuneOptions o;
  o.budget = 3;
  o.threads = 2;
  const TuneResult r = Tune(spec, *ev, o);
  std::printf("whiteboard: train %.4f -> %.4f, held-out %.4f -> %.4f\n", r.initial.objective,
              r.best.objective, r.heldout_initial.objective, r.heldout_best.objective);
  EXPECT_FALSE(r.heldout_best.failed) << r.heldout_best.reason;
  EXPECT_LT(r.heldout_best.objective, r.heldout_initial.objective);
}

}  // namespace
}  // namespace omniumi::tune
