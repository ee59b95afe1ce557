// The demonstration-quality study on a few seeds: OmniUMI's demonstrations are closer to the
// direct human's than teleoperation's on all three channels (DTW), from the operator models
// alone; the teleoperator's delayed visual loop overshoots and oscillates.
#include <gtest/gtest.h>

#include "demo/demonstration.h"
#include "demo/study.h"

namespace omniumi::demo {
namespace {

TEST(DemoQuality, OmniumiIsCloserToTheHumanThanTeleoperationOnEveryChannel) {
  StudyOptions o;
  o.seeds = 3;
  o.first_seed = 40;
  o.threads = 2;
  o.ablations = false;
  const StudyResult r = RunStudy(o);
  const auto& j = r.summary;
  for (const auto& c : Channels()) {
    const double teleop = j["dtw_to_human"]["teleop"][c].get<double>();
    const double omniumi = j["dtw_to_human"]["omniumi"][c].get<double>();
    std::printf("%s: DTW to the human teleop %.3f, omniumi %.3f\n", c.c_str(), teleop, omniumi);
    EXPECT_LT(omniumi, teleop) << c;
    EXPECT_EQ(j["omniumi_closer_seeds"][c].get<int>(), 3) << c;
    EXPECT_TRUE(j["rmse_to_human"]["omniumi"].contains(c));
  }
  // Delay and missing feedback, not noise: the teleoperator over-squeezes and its normal force
  // oscillates more than the human's.
  EXPECT_GT(j["peak"]["teleop"]["grasp_force_N"].get<double>(),
            1.5 * j["peak"]["human"]["grasp_force_N"].get<double>());
  EXPECT_GT(j["oscillation"]["teleop"]["fz_N"].get<double>(),
            2.0 * j["oscillation"]["human"]["fz_N"].get<double>());
  EXPECT_EQ(j["mujoco_warnings"].get<int>(), 0);
  ASSERT_EQ(r.example.size(), 3u);
  EXPECT_TRUE(r.example[0].eraser_lifted);
}

TEST(DemoQuality, TheSameSeedGivesTheSameDemonstration) {
  const DemoTrace a = RunDemonstration(OmniumiOperator(), 7);
  const DemoTrace b = RunDemonstration(OmniumiOperator(), 7);
  EXPECT_EQ(a.grasp_force, b.grasp_force);
  EXPECT_EQ(a.fz, b.fz);
  EXPECT_EQ(a.tactile, b.tactile);
  const DemoTrace c = RunDemonstration(OmniumiOperator(), 8);
  EXPECT_NE(a.grasp_target, c.grasp_target);
}

}  // namespace
}  // namespace omniumi::demo
