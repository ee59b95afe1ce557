#include "sim/mujoco_errors.h"

#include <gtest/gtest.h>

#include <mujoco/mujoco.h>

#include "common/mujoco_test.h"

namespace omniumi::sim {
namespace {

class MujocoErrors : public testing::MujocoTest {};

TEST_F(MujocoErrors, ErrorBecomesExceptionNamingTheModelFile) {
  InstallMujocoHandlers();
  ScopedMujocoContext ctx("scenes/some_scene.xml");
  try {
    mju_error("stack overflow");
    FAIL() << "mju_error returned";
  } catch (const MujocoError& e) {
    EXPECT_STREQ(e.what(), "scenes/some_scene.xml: MuJoCo error: stack overflow");
  }
}

TEST_F(MujocoErrors, WarningsAreCountedNotPrinted) {
  AllowMujocoWarnings();  // the subject
  InstallMujocoHandlers();
  const long before = MujocoWarningTally().total;
  (void)TakeMujocoWarnings();
  {
    ScopedMujocoContext ctx("a.xml");
    mju_warning("first");
    mju_warning("second");
  }
  const WarningReport r = TakeMujocoWarnings();
  EXPECT_EQ(r.count, 2);
  EXPECT_EQ(r.last, "a.xml: second");
  EXPECT_EQ(TakeMujocoWarnings().count, 0);
  // The fixtures' tally is not reset by Take.
  EXPECT_EQ(MujocoWarningTally().total, before + 2);
  EXPECT_EQ(MujocoWarningTally().last, "a.xml: second");
}

TEST_F(MujocoErrors, ContextsNest) {
  InstallMujocoHandlers();
  ScopedMujocoContext outer("outer.xml");
  {
    ScopedMujocoContext inner("inner.xml");
    EXPECT_THROW(mju_error("x"), MujocoError);
  }
  try {
    mju_error("y");
  } catch (const MujocoError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("outer.xml:", 0), 0u);
  }
}

}  // namespace
}  // namespace omniumi::sim
