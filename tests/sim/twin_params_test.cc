// A fitted device's parameters (the gains file's twin: section): parsing with the field named,
// the YAML round trip, and what they change in the model, the sensor profile and the twin.
#include "sim/twin_params.h"

#include <gtest/gtest.h>

#include <fstream>

#include "common/mujoco_test.h"
#include "core/status.h"
#include "sim/gains.h"
#include "sim/model.h"
#include "sim/scene.h"
#include "sim/twin.h"

namespace omniumi::sim {
namespace {

std::string Error(const std::string& yaml) {
  try {
    (void)ParseGains(yaml, "g.yaml");
  } catch (const core::UserError& e) {
    return e.what();
  }
  return "";
}

class TwinParamsTest : public testing::MujocoTest {};

TEST_F(TwinParamsTest, ParsesTheSectionAndRoundTrips) {
  const Gains g = ParseGains(
      "twin:\n  gripper: {k_tau: 0.25, coulomb_N: 0.12}\n  pad: {friction: 0.6}\n"
      "  ft: {bias_fz_N: -1.5, noise_force_N: 0.04}\n  motor_current: {noise_A: 0.02}\n",
      "g.yaml");
  EXPECT_FALSE(g.empty());
  EXPECT_EQ(g.twin.values.size(), 6u);
  EXPECT_EQ(g.twin.values.at("gripper.k_tau"), 0.25);
  EXPECT_EQ(g.twin.values.at("ft.bias_fz_N"), -1.5);
  const Gains back = ParseGains(GainsToYaml(g), "back.yaml");
  EXPECT_EQ(back.twin.values, g.twin.values);
  EXPECT_EQ(GainsToYaml(back), GainsToYaml(g));
}

TEST_F(TwinParamsTest, RejectsBadSectionsNamingTheField) {
  EXPECT_NE(Error("twin: {gripper: {k_tau: 0.2, ktau: 1}}").find("twin.gripper.ktau: unknown key"),
            std::string::npos);
  EXPECT_NE(Error("twin: {gripper: {coulomb_N: -0.1}}").find("twin.gripper.coulomb_N: value"),
            std::string::npos);
  EXPECT_NE(Error("twin: {arm: {k: 1}}").find("twin.arm: unknown key"), std::string::npos);
  EXPECT_NE(Error("twin: {}").find("sets no parameter"), std::string::npos);
  EXPECT_NE(Error("twin: {pad: {friction: .nan}}").find("twin.pad.friction"), std::string::npos);
  EXPECT_THROW((void)TwinParam("gripper.mass", "x"), core::UserError);
}

TEST_F(TwinParamsTest, WritesTheModelAndTheProfile) {
  const SceneConfig cfg = ResolveScene("calib_bench");
  ModelPtr m = LoadModel(cfg.mjcf_path);
  const SensorProfile profile = LoadSensorProfile(DefaultSensorProfilePath());
  const auto nominal = NominalTwinParams(m.get(), cfg.gripper->params, profile, cfg.mjcf_path);
  EXPECT_EQ(nominal.size(), TwinParamList().size());
  EXPECT_EQ(nominal.at("gripper.coulomb_N"), 0.1);  // models/gripper/gripper_top.xml
  EXPECT_EQ(nominal.at("gripper.inertia_kg"), 0.5);
  EXPECT_EQ(nominal.at("pad.friction"), 0.5);
  EXPECT_EQ(nominal.at("ft.bias_fx_N"), 0.0);
  EXPECT_EQ(nominal.at("tactile.youngs_modulus_Pa"), 3e5);  // models/sensors/default.yaml
  EXPECT_EQ(nominal.at("tactile.marker_noise_m"), 0.0);

  TwinParams p;
  p.values = {{"gripper.coulomb_N", 0.2},
              {"gripper.inertia_kg", 0.7},
              {"pad.timeconst_s", 0.003},
              {"pad.friction", 0.8},
              {"ft.bias_ty_Nm", 0.05},
              {"motor_current.noise_A", 0.03},
              {"tactile.youngs_modulus_Pa", 4e5},
              {"tactile.marker_noise_m", 2e-6}};
  ApplyTwinParams(p, m.get(), cfg.mjcf_path);
  SensorProfile q = profile;
  ApplyTwinParams(p, &q);
  const auto now = NominalTwinParams(m.get(), cfg.gripper->params, q, cfg.mjcf_path);
  for (const auto& [k, v] : p.values) EXPECT_EQ(now.at(k), v) << k;
  // Both fingers, both pads.
  const int right = m->jnt_dofadr[mj_name2id(m.get(), mjOBJ_JOINT, "finger_right")];
  EXPECT_EQ(m->dof_frictionloss[right], 0.2);
  EXPECT_EQ(m->geom_friction[3 * mj_name2id(m.get(), mjOBJ_GEOM, "pad_right_geom")], 0.8);
  EXPECT_TRUE(q.ft.device_bias_set);
  EXPECT_EQ(q.ft.device_bias[4], 0.05);
  EXPECT_EQ(q.ft.device_bias[0], 0.0);
  EXPECT_EQ(q.tactile.youngs_modulus, 4e5);
  EXPECT_EQ(q.tactile.marker_noise, 2e-6);

  // A model without the gripper's parts says what is missing.
  const std::string bare = ::testing::TempDir() + "/bare.xml";
  {
    std::ofstream f(bare);
    f << "<mujoco><worldbody><body><joint type='slide'/><geom size='0.1'/></body></worldbody>"
         "</mujoco>";
  }
  ModelPtr b = LoadModel(bare);
  try {
    ApplyTwinParams(p, b.get(), "bare.xml");
    ADD_FAILURE() << "no error";
  } catch (const core::UserError& e) {
    EXPECT_NE(std::string(e.what()).find("bare.xml: has no 'finger_left'"), std::string::npos)
        << e.what();
  }
}

// The motor's own constant moves the fingers; the driver keeps the file's (the twin's position
// loop converts torque to current with it), so a stronger motor closes faster.
TEST_F(TwinParamsTest, MotorConstantActsOnThePlantOnly) {
  const SceneConfig cfg = ResolveScene("calib_bench");
  const auto width_after = [&](const Gains* g) {
    Twin::Options o = Twin::Options::WithSeed(0);
    o.gains = g;
    Twin twin(cfg, o);
    twin.SetGripperWidth(0.066);  // a small step: the loop's current stays below its limit
    twin.Run(0.01);
    return twin.gripper_state().width;
  };
  Gains strong;
  strong.twin.values["gripper.k_tau"] = 0.3;
  const double nominal = width_after(nullptr), stronger = width_after(&strong);
  EXPECT_LT(stronger, nominal - 1e-5) << nominal;
}

}  // namespace
}  // namespace omniumi::sim
