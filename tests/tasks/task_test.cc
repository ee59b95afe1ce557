// Tasks end to end: parameters, the action checks, a policy that emits NaN, determinism, and the
// reference policies of each task (with the modality: success; without: the paper's failure).
#include "tasks/task.h"

#include <gtest/gtest.h>

#include <limits>

#include "core/status.h"
#include "tasks/ref_policies.h"
#include "tasks/registry.h"

namespace omniumi::tasks {
namespace {

TEST(Params, UnknownKeysAndBadValuesAreUserErrors) {
  auto task = MakeTask("bottle_pick_place");
  task->params().SetFromString("mass_kg=0.6");
  EXPECT_DOUBLE_EQ(task->params().Get("mass_kg"), 0.6);
  EXPECT_THROW(task->params().SetFromString("mass=0.6"), core::UserError);
  EXPECT_THROW(task->params().SetFromString("mass_kg=heavy"), core::UserError);
  EXPECT_THROW(task->params().SetFromString("mass_kg=0.6x"), core::UserError);
  EXPECT_THROW(task->params().SetFromString("mass_kg=-1"), core::UserError);
  EXPECT_THROW(task->params().SetFromString("mass_kg"), core::UserError);
  EXPECT_THROW(MakeTask("juggling"), core::UserError);
  EXPECT_THROW(MakeReferencePolicy("ref-magic"), core::UserError);
}

TEST(Action, ChecksNamedProblems) {
  Action a;
  EXPECT_EQ(CheckAction(a), "");
  a.f.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(CheckAction(a).find("not finite"), std::string::npos);
  a = Action();
  a.r6d.setZero();
  EXPECT_NE(CheckAction(a).find("rotation"), std::string::npos);
  a = Action();
  a.w_g = 0.5;
  EXPECT_NE(CheckAction(a).find("width"), std::string::npos);
  const auto arr = Action().ToArray();
  EXPECT_EQ(Action::FromArray(arr.data()).ToArray(), arr);
}

class NanPolicy final : public Policy {
 public:
  [[nodiscard]] std::string name() const override { return "nan"; }
  void Reset(std::uint64_t) override { n_ = 0; }
  ActionChunk Act(const TaskObservation&) override {
    Action a;
    if (++n_ > 3) a.d.z() = std::numeric_limits<double>::quiet_NaN();
    return {a};
  }

 private:
  int n_ = 0;
};

TEST(Task, APolicyThatEmitsNanEndsItsEpisodeAsAFailureAndTheProcessGoesOn) {
  auto task = MakeTask("bottle_pick_place");
  NanPolicy nan;
  const EpisodeResult r = task->Run(nan, 3);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.outcome, "policy_error");
  EXPECT_NE(r.reason.find("not finite"), std::string::npos) << r.reason;
  EXPECT_LT(r.sim_seconds, 1.0);
  // The next episode runs normally.
  const EpisodeResult again = task->Run(nan, 4);
  EXPECT_EQ(again.outcome, "policy_error");
}

TEST(Episode, SteppedFromOutsideItIsTheEpisodeRunGives) {
  auto task = MakeTask("nested_cup_release");
  auto policy = MakeReferencePolicy("ref-tactile");
  const EpisodeResult run = task->Run(*policy, 6);
  Episode ep(*task, 6, *policy);
  policy->Reset(6);
  int steps = 0;
  while (!ep.done()) {
    const ActionChunk chunk = policy->Act(ep.Observe());
    ASSERT_EQ(chunk.size(), 1u);
    // A rejected action executes nothing: the time stays where it was.
    Action bad = chunk[0];
    bad.w_g = std::numeric_limits<double>::quiet_NaN();
    const double t = ep.time();
    EXPECT_NE(ep.Step(bad).find("not finite"), std::string::npos);
    EXPECT_EQ(ep.time(), t);
    ASSERT_EQ(ep.Step(chunk[0]), "");
    EXPECT_NEAR(ep.time(), t + 0.1, 1e-9);
    ++steps;
  }
  const EpisodeResult stepped = ep.Finish();
  EXPECT_EQ(stepped.outcome, run.outcome);
  EXPECT_EQ(stepped.metrics, run.metrics);
  EXPECT_EQ(stepped.sim_seconds, run.sim_seconds);
  EXPECT_NEAR(steps * 0.1, run.sim_seconds, 0.11);
}

TEST(BottleTask, WithGraspForcePlacesWithoutItSlipsAndSeedsRepeat) {
  auto task = MakeTask("bottle_pick_place");
  auto with = MakeReferencePolicy("ref-grasp-force");
  auto without = MakeReferencePolicy("ref-no-grasp-force");
  const EpisodeResult a = task->Run(*with, 5);
  EXPECT_TRUE(a.success) << a.outcome << ": " << a.reason;
  EXPECT_EQ(a.outcome, "placed");
  EXPECT_NEAR(a.metrics.at("mean_pad_force_N"), 10.0, 1.5);  // the 10 N the policy regulates
  EXPECT_LT(a.metrics.at("slip_m"), 0.005);
  EXPECT_EQ(a.metrics.at("mujoco_warnings"), 0.0);
  const EpisodeResult b = task->Run(*without, 5);
  EXPECT_FALSE(b.success);
  EXPECT_EQ(b.outcome, "slipped") << b.reason;
  // Same seed, same episode.
  const EpisodeResult a2 = task->Run(*with, 5);
  EXPECT_EQ(a2.metrics, a.metrics);
}

// A fitted device whose motor is stronger than the driver believes (gains twin.gripper.k_tau):
// the grasp-force estimate (the driver's constant times the measured current) still reads the
// 10 N the policy regulates, and the pads press k_tau / 0.2 times harder.
TEST(BottleTask, AStrongerMotorThanTheDriverBelievesSqueezesHarder) {
  auto task = MakeTask("bottle_pick_place");
  auto with = MakeReferencePolicy("ref-grasp-force");
  sim::Gains device;
  device.twin.values["gripper.k_tau"] = 0.3;
  RunOptions o;
  o.gains = &device;
  const EpisodeResult a = task->Run(*with, 5, o);
  EXPECT_TRUE(a.success) << a.outcome << ": " << a.reason;
  EXPECT_NEAR(a.metrics.at("mean_pad_force_N"), 15.0, 1.5);
}

TEST(BottleTask, WithoutForceSensingAFirmerGraspHoldsTheRigidBottleToo) {
  // The strongest modality-free baselines: squeezing harder than the 10 N the force policy
  // regulates costs nothing here (README "Against the strongest modality-free baselines").
  auto task = MakeTask("bottle_pick_place");
  for (const char* name : {"ref-stall-hold", "ref-full-close"}) {
    auto p = MakeReferencePolicy(name);
    const EpisodeResult r = task->Run(*p, 5);
    EXPECT_TRUE(r.success) << name << ": " << r.outcome << ": " << r.reason;
    EXPECT_GT(r.metrics.at("mean_pad_force_N"), 15.0) << name;  // firmer than ref-grasp-force
    EXPECT_LT(r.metrics.at("slip_m"), 0.005) << name;
    EXPECT_EQ(r.metrics.at("mujoco_warnings"), 0.0) << name;
  }
}

TEST(BottleTask, TheDemonstratedCommandHoldsTheBottleAtTheDemonstratorsForce) {
  // ref-demo-command commands what ref-grasp-force's demonstrations commanded in the air
  // (models/policies/demo_stats.yaml): without force sensing it squeezes about the 10 N they
  // regulated to, where ref-no-grasp-force's demonstrated *encoder* width lets the bottle slip.
  auto task = MakeTask("bottle_pick_place");
  auto p = MakeReferencePolicy("ref-demo-command");
  const EpisodeResult r = task->Run(*p, 5);
  EXPECT_TRUE(r.success) << r.outcome << ": " << r.reason;
  EXPECT_NEAR(r.metrics.at("mean_pad_force_N"), 10.0, 3.0);
  auto weak = MakeReferencePolicy("ref-no-grasp-force");
  EXPECT_FALSE(task->Run(*weak, 5).success);
}

TEST(WhiteboardTask, TheForceActionFedForwardWithoutTheFtSensorErasesToo) {
  // README "The whiteboard's gap vanishes too when the force action is kept".
  auto task = MakeTask("whiteboard_erase");
  auto ff = MakeReferencePolicy("ref-ff-force");
  const EpisodeResult r = task->Run(*ff, 2);
  EXPECT_TRUE(r.success) << r.outcome << ": " << r.reason;
  EXPECT_GT(r.metrics.at("mean_normal_force_N"), 7.0);
  EXPECT_EQ(r.metrics.at("mujoco_warnings"), 0.0);
}

TEST(CupTask, WithTactileTheInnerCupDropsAndTheOuterStays) {
  auto task = MakeTask("nested_cup_release");
  auto with = MakeReferencePolicy("ref-tactile");
  const EpisodeResult r = task->Run(*with, 2);
  EXPECT_TRUE(r.success) << r.outcome << ": " << r.reason;
  EXPECT_EQ(r.outcome, "selective_release");
  EXPECT_GT(r.metrics.at("opening_at_inner_drop_m"), 0.0);
  EXPECT_EQ(r.metrics.at("mujoco_warnings"), 0.0);
  // Without tactile: what the policy commands is checked in ref_policies_test.cc; here, that
  // the episode runs clean and is the same on the same seed.
  auto without = MakeReferencePolicy("ref-no-tactile");
  const EpisodeResult b = task->Run(*without, 2);
  EXPECT_NE(b.outcome, "error") << b.reason;
  EXPECT_EQ(b.metrics.at("mujoco_warnings"), 0.0);
  EXPECT_EQ(b.metrics.at("controller_faults"), 0.0);
  EXPECT_EQ(task->Run(*without, 2).metrics, b.metrics);
}

TEST(WhiteboardTask, WithTheWrenchTheDrawingsGoWithoutThemTheyStay) {
  auto task = MakeTask("whiteboard_erase");
  auto with = MakeReferencePolicy("ref-wrench");
  const EpisodeResult r = task->Run(*with, 2);
  EXPECT_TRUE(r.success) << r.outcome << ": " << r.reason;
  EXPECT_EQ(r.outcome, "erased");
  EXPECT_LE(r.metrics.at("residual_fraction"), 0.05);
  EXPECT_GT(r.metrics.at("mean_normal_force_N"), 7.0);
  EXPECT_GT(r.metrics.at("ink_cells"), 100.0);
  EXPECT_EQ(r.metrics.at("eraser_returned"), 1.0);
  EXPECT_EQ(r.metrics.at("mujoco_warnings"), 0.0);
  // Positions only: the same wipe presses too lightly to clean the board.
  auto without = MakeReferencePolicy("ref-no-wrench");
  const EpisodeResult b = task->Run(*without, 2);
  EXPECT_FALSE(b.success) << b.reason;
  EXPECT_GT(b.metrics.at("residual_fraction"), 0.5);
  EXPECT_LT(b.metrics.at("mean_normal_force_N"), 5.0);
}

}  // namespace
}  // namespace omniumi::tasks
