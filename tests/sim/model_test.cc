#include "sim/model.h"

#include <string>

#include <gtest/gtest.h>

#include "common/mujoco_test.h"
#include "core/status.h"

namespace omniumi::sim {
namespace {

class Model : public testing::MujocoTest {};

TEST_F(Model, LoadsInlineMjcf) {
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

TEST_F(Model, MalformedMjcfIsAOneLineUserError) {
  try {
    (void)LoadModelFromString("<mujoco><worldbody><body></worldbody></mujoco>", "broken.xml");
    FAIL();
  } catch (const core::UserError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind("broken.xml: ", 0), 0u);
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
}

TEST_F(Model, ValuesMujocoCannotSimulateAreRefusedNamingThem) {
  AllowMujocoWarnings();  // MuJoCo warns about the NaN it is given
  for (const std::string ts : {"0", "-0.001", "nan", "inf"}) {
    try {
      (void)LoadModelFromString("<mujoco><option timestep='" + ts +
                                    "'/><worldbody><body><freejoint/><geom size='0.1'/></body>"
                                    "</worldbody></mujoco>",
                                "ts.xml");
      ADD_FAILURE() << "timestep " << ts << " was accepted";
    } catch (const core::UserError& e) {
      const std::string want =
          ts == "nan" ? "ts.xml: the XML contains a NaN" : "ts.xml: option timestep";
      EXPECT_NE(std::string(e.what()).find(want), std::string::npos) << e.what();
    }
  }
  try {
    (void)LoadModelFromString(
        "<mujoco><worldbody><body name='b'><inertial pos='0 0 0' mass='nan' "
        "diaginertia='1 1 1'/></body><body><freejoint/><geom size='0.1'/></body></worldbody>"
        "</mujoco>",
        "mass.xml");
    ADD_FAILURE() << "a NaN mass was accepted";  // MuJoCo refuses it on moving bodies only
  } catch (const core::UserError& e) {
    EXPECT_NE(std::string(e.what()).find("mass.xml: the XML contains a NaN"), std::string::npos)
        << e.what();
  }
}

TEST_F(Model, MissingFileIsAUserError) {
  EXPECT_THROW((void)LoadModel("/nonexistent/scene.xml"), core::UserError);
}

TEST_F(Model, InstabilityShowsInTheWarningCounters) {
  AllowMujocoWarnings();  // the subject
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
