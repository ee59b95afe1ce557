#include "sim/scene_run.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "common/mujoco_test.h"
#include "core/status.h"
#include "sim/scene.h"

namespace omniumi::sim {
namespace {

class SceneRunTest : public testing::MujocoTest {};

std::vector<std::string> Lines(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream is(s);
  for (std::string l; std::getline(is, l);) out.push_back(l);
  return out;
}

// The arm holding its home pose for 0.2 s: a CSV row at t0 and one per tick, the flange's
// columns, and a drift well under a millimetre.
TEST_F(SceneRunTest, ArmSceneLogsEveryTickAndMeasuresTheFlangeDrift) {
  std::ostringstream log;
  SceneRunOptions o;
  o.seconds = 0.2;
  o.log = &log;
  int reports = 0;
  o.progress = [&](double, double) { ++reports; };
  const SceneRunResult r = RunScene(ResolveScene("arm_home"), o);
  EXPECT_EQ(r.ticks, 200);
  EXPECT_NEAR(r.simulated_s, 0.2, 1e-9);
  EXPECT_FALSE(r.controller.empty());
  ASSERT_TRUE(r.max_drift_m.has_value());
  EXPECT_LT(*r.max_drift_m, 1e-3);
  EXPECT_LE(*r.final_drift_m, *r.max_drift_m);
  EXPECT_EQ(r.warnings, 0) << r.warning_summary;
  EXPECT_EQ(reports, 10);
  const auto lines = Lines(log.str());
  ASSERT_EQ(lines.size(), 202u);  // header, t0, 200 ticks
  EXPECT_EQ(lines[0].rfind("time,qpos0,", 0), 0u) << lines[0];
  EXPECT_NE(lines[0].find(",flange_x,flange_y,flange_z"), std::string::npos) << lines[0];
  EXPECT_EQ(lines[1].rfind("0,", 0), 0u) << lines[1];
}

TEST_F(SceneRunTest, HandheldSceneHasNoFlangeAndNoController) {
  std::ostringstream log;
  SceneRunOptions o;
  o.seconds = 0.05;
  o.log = &log;
  const SceneRunResult r = RunScene(ResolveScene("handheld_free"), o);
  EXPECT_FALSE(r.max_drift_m.has_value());
  EXPECT_TRUE(r.controller.empty());
  EXPECT_EQ(Lines(log.str())[0].find("flange"), std::string::npos);
}

TEST_F(SceneRunTest, AControllerWithoutAnArmIsAUserError) {
  SceneRunOptions o;
  o.controller = "hybrid";
  EXPECT_THROW(RunScene(ResolveScene("handheld_free"), o), core::UserError);
}

}  // namespace
}  // namespace omniumi::sim
