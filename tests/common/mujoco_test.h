#pragma once
// The tests/sim fixtures, after MuJoCo's own test suite (whose fixture fails any test that raises
// a MuJoCo warning): a test fails when MuJoCo warned on its thread while it ran, naming the last
// warning, unless it says it expects them. MuJoCo errors are exceptions already (the handlers of
// sim/mujoco_errors.h), which fail the test where they are not caught.

#include <gtest/gtest.h>

#include "sim/mujoco_errors.h"

namespace omniumi::testing {

class MujocoWarningCheck {
 protected:
  void BeginMujocoCheck() {
    sim::InstallMujocoHandlers();
    start_ = sim::MujocoWarningTally().total;
  }
  void EndMujocoCheck() const {
    if (allow_) return;
    const sim::WarningTally& w = sim::MujocoWarningTally();
    EXPECT_EQ(w.total - start_, 0) << "MuJoCo warned during the test; the last: " << w.last;
  }
  // For a test whose subject is a warning.
  void AllowMujocoWarnings() { allow_ = true; }

 private:
  long start_ = 0;
  bool allow_ = false;
};

class MujocoTest : public ::testing::Test, protected MujocoWarningCheck {
 protected:
  void SetUp() override { BeginMujocoCheck(); }
  void TearDown() override { EndMujocoCheck(); }
};

template <typename T>
class MujocoTestWithParam : public ::testing::TestWithParam<T>, protected MujocoWarningCheck {
 protected:
  void SetUp() override { BeginMujocoCheck(); }
  void TearDown() override { EndMujocoCheck(); }
};

}  // namespace omniumi::testing
