#include "sim/contacts.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/mujoco_test.h"
#include "sim/model.h"
#include "sim/pose.h"

namespace omniumi::sim {
namespace {

// A 2 kg box resting on the floor, off the origin.
constexpr const char* kBox = R"(<mujoco><option timestep='0.001'/>
  <worldbody><geom name='floor' type='plane' size='1 1 0.1'/>
    <body name='box' pos='0.2 -0.1 0.05' euler='0 0 30'><freejoint/>
      <geom name='box' type='box' size='0.05 0.05 0.05' mass='2'/></body>
    <body name='ball' pos='0.5 0.5 0.5'><freejoint/><geom name='ball' size='0.02' mass='0.1'/></body>
  </worldbody></mujoco>)";

class Contacts : public testing::MujocoTest {
 protected:
  Contacts() : m_(LoadModelFromString(kBox)), d_(MakeData(m_.get())) {
    for (int i = 0; i < 1000; ++i) mj_step(m_.get(), d_.get());  // settles; the ball falls
    floor_ = mj_name2id(m_.get(), mjOBJ_GEOM, "floor");
    box_ = mj_name2id(m_.get(), mjOBJ_GEOM, "box");
    ball_ = mj_name2id(m_.get(), mjOBJ_GEOM, "ball");
  }
  ModelPtr m_;
  DataPtr d_;
  int floor_ = -1, box_ = -1, ball_ = -1;
};

TEST_F(Contacts, TheFloorCarriesTheBoxAtItsCentre) {
  const PairContact p = ContactBetween(m_.get(), d_.get(), floor_, box_, true);
  EXPECT_NEAR(p.force, 2.0 * 9.81, 0.05);
  const Eigen::Vector3d c = p.centre();
  EXPECT_NEAR(c.x(), 0.2, 1e-3);
  EXPECT_NEAR(c.y(), -0.1, 1e-3);
  // Argument order does not matter; a pair with no contact has no force and no centre.
  EXPECT_DOUBLE_EQ(ContactBetween(m_.get(), d_.get(), box_, floor_, true).force, p.force);
  EXPECT_EQ(ContactBetween(m_.get(), d_.get(), box_, ball_, false).force, 0.0);
  EXPECT_TRUE(ContactBetween(m_.get(), d_.get(), box_, ball_, false).centre().isZero());
}

TEST_F(Contacts, NormalForceOnGeomsSumsEveryContactOfEither) {
  const double box = NormalForceOnGeoms(m_.get(), d_.get(), box_);
  const double ball = NormalForceOnGeoms(m_.get(), d_.get(), ball_);
  EXPECT_NEAR(box, 2.0 * 9.81, 0.05);
  EXPECT_NEAR(ball, 0.1 * 9.81, 0.01);
  EXPECT_NEAR(NormalForceOnGeoms(m_.get(), d_.get(), box_, ball_), box + ball, 1e-12);
  EXPECT_NEAR(NormalForceOnGeoms(m_.get(), d_.get(), floor_), box + ball, 1e-12);
  // The whole contact force on the box's body balances its weight.
  const int body = mj_name2id(m_.get(), mjOBJ_BODY, "box");
  EXPECT_NEAR(ContactForceOnBody(m_.get(), d_.get(), body).z(), 2.0 * 9.81, 0.05);
}

TEST_F(Contacts, PosesAreTheDataArrays) {
  const int body = mj_name2id(m_.get(), mjOBJ_BODY, "box");
  const Eigen::Isometry3d B = BodyPose(d_.get(), body), G = GeomPose(d_.get(), box_);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(B.translation()[i], d_->xpos[3 * body + i]);
    EXPECT_EQ(G.translation()[i], d_->geom_xpos[3 * box_ + i]);
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(B.linear()(i, k), d_->xmat[9 * body + 3 * i + k]);
      EXPECT_EQ(G.linear()(i, k), d_->geom_xmat[9 * box_ + 3 * i + k]);
    }
  }
  // The box is yawed 30 degrees about z.
  EXPECT_NEAR(std::atan2(B.linear()(1, 0), B.linear()(0, 0)), std::numbers::pi / 6.0, 1e-3);
}

}  // namespace
}  // namespace omniumi::sim
