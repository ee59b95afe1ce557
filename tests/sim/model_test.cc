#include "sim/model.h"

#include <gtest/gtest.h>

#include "core/status.h"

namespace omniumi::sim {
namespace {

TEST(Model, LoadsInlineMjcf) {
  const auto m = LoadModelFromString(
      "<mujoco><worldbody><body name='b'><freejoint/><geom "
      "size='0.1'/></body></worldbody></mujoco>");
  EXPECT_EQ(m->nq, 7);
  const auto d = MakeData(m.get());
  mj_step(m.get(), d.get());
  EXPECT_LT(d->qpos[2], 0.0);  // falls
  EXPECT_EQ(DataWarningCount(d.get()), 0);
  EXPECT_EQ(RequireId(m.get(), mjOBJ_BODY, "b", "inline"), 1);
  EXPECT_THROW(RequireId(m.get(), mjOBJ_BODY, "nope", "inline"), core::UserError);
}

TEST(Model, MalformedMjcfIsAOneLineUserError) {
  try {
    (void)LoadModelFromString("<mujoco><worldbody><body></worldbody></mujoco>", "broken.xml");
    FAIL();
  } catch (const core::UserError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind("broken.xml: ", 0), 0u);
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
}

TEST(Model, MissingFileIsAUserError) {
  EXPECT_THROW((void)LoadModel("/nonexistent/scene.xml"), core::UserError);
}

TEST(Model, InstabilityShowsInTheWarningCounters) {
  const auto m = LoadModelFromString(
      "<mujoco><option timestep='0.01'/><worldbody><body><joint type='slide' stiffness='1e12'/>"
      "<geom size='0.1' mass='0.001'/></body></worldbody></mujoco>");
  const auto d = MakeData(m.get());
  d->qpos[0] = 1.0;
  for (int i = 0; i < 2000; ++i) mj_step(m.get(), d.get());
  EXPECT_GT(DataWarningCount(d.get()), 0);
  EXPECT_NE(DataWarningSummary(d.get()), "");
}

}  // namespace
}  // namespace omniumi::sim
