// The excitation protocols: scripts drawn from their seeds, the bench simulation's determinism,
// what each protocol's streams carry, and that the parameters move them.
#include "calib/protocol.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/status.h"

namespace omniumi::calib {
namespace {

double MaxAbsDiff(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

TEST(Protocol, ScriptsComeFromTheirSeeds) {
  for (const auto& name : ProtocolNames()) {
    const Script a = MakeScript(name, 3), b = MakeScript(name, 3), c = MakeScript(name, 4);
    ASSERT_GT(a.size(), 1000u) << name;
    EXPECT_EQ(a.width_command, b.width_command) << name;
    EXPECT_EQ(a.hand.size(), a.size());
    EXPECT_EQ(a.recorded.size(), a.size());
    if (name == "ft_static") {
      EXPECT_GT(a.hand.back().angularDistance(c.hand.back()), 0.01);
    } else {
      EXPECT_NE(a.width_command, c.width_command) << name;
    }
  }
  EXPECT_THROW((void)MakeScript("press", 0), core::UserError);
  // ft_static records only after settling at each of its eight poses: 8 s of 12.8.
  const Script ft = MakeScript("ft_static", 0);
  long recorded = 0;
  for (int r : ft.recorded) recorded += r;
  EXPECT_EQ(recorded, 8000);
}

TEST(Protocol, SimulationIsDeterministicAndIdealWithoutNoise) {
  const Script s = MakeScript("gripper_block", 1);
  sim::ModelCache cache;
  SimOptions ideal;
  ideal.models = &cache;
  const Streams a = Simulate(s, {}, ideal), b = Simulate(s, {}, ideal);
  ASSERT_EQ(a.t.size(), s.size());
  EXPECT_EQ(a.gripper_width, b.gripper_width);
  EXPECT_EQ(a.block_force, b.block_force);
  EXPECT_EQ(a.motor_current, a.current_command);  // no sensor noise
  // The block is squeezed (its load cell reads newtons) and pulled (shear) in this protocol.
  double squeeze = 0.0, shear = 0.0;
  for (std::size_t i = 0; i < a.t.size(); ++i) {
    squeeze = std::max(squeeze, a.block_force[i]);
    shear = std::max(shear, std::abs(a.block_shear[i]));
  }
  EXPECT_GT(squeeze, 3.0);
  EXPECT_GT(shear, 2.0);

  SimOptions device = ideal;
  device.noise = true;
  device.device_seed = 7;
  const Streams n = Simulate(s, {}, device), n2 = Simulate(s, {}, device);
  EXPECT_EQ(n.motor_current, n2.motor_current);
  EXPECT_EQ(n.gripper_width, a.gripper_width);  // the noise is the sensors', not the physics'
  EXPECT_GT(MaxAbsDiff(n.motor_current, n.current_command), 0.02);
}

TEST(Protocol, EachParameterMovesTheStreamsItShould) {
  sim::ModelCache cache;
  SimOptions o;
  o.models = &cache;
  const Script free = MakeScript("gripper_free", 0), block = MakeScript("gripper_block", 0);
  const Streams f0 = Simulate(free, {}, o), b0 = Simulate(block, {}, o);
  for (const char* name :
       {"gripper.k_tau", "gripper.coulomb_N", "gripper.viscous_Ns_per_m", "gripper.inertia_kg"}) {
    sim::TwinParams p;
    p.values[name] = BenchNominal().at(name) * 1.2;
    const Streams f = Simulate(free, p, o);
    EXPECT_GT(MaxAbsDiff(f.gripper_width, f0.gripper_width), 1e-6) << name;
  }
  sim::TwinParams mu;
  mu.values["pad.friction"] = 0.6;
  EXPECT_GT(MaxAbsDiff(Simulate(block, mu, o).block_shear, b0.block_shear), 0.5);
  // The pads' friction does not act in free air.
  EXPECT_EQ(MaxAbsDiff(Simulate(free, mu, o).gripper_width, f0.gripper_width), 0.0);
}

TEST(Protocol, RandomDevicesAreSeededAndWithinTheirRange) {
  const auto nominal = BenchNominal();
  const sim::TwinParams a = RandomDevice(11, 0.3), b = RandomDevice(11, 0.3),
                        c = RandomDevice(12, 0.3);
  EXPECT_EQ(a.values, b.values);
  EXPECT_NE(a.values, c.values);
  for (const auto& [k, v] : a.values) {
    if (k.rfind("ft.bias_", 0) == 0) continue;
    EXPECT_GE(v, nominal.at(k) * 0.7 - 1e-12) << k;
    EXPECT_LE(v, nominal.at(k) * 1.3 + 1e-12) << k;
  }
  EXPECT_GE(a.values.at("pad.timeconst_s"), 2 * kBenchTimestep);
}

}  // namespace
}  // namespace omniumi::calib
