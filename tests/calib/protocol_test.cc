// The excitation protocols: scripts drawn from their seeds, the bench simulation's determinism,
// what each protocol's streams carry, and that the parameters move them.
#include "calib/protocol.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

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

// pad_press logs carry tactile frames at the profile's 30 Hz (the other protocols none), which
// load when the pads press the block; the gel's modulus scales them as 1/E exactly (the elastic
// model does not act back on the contacts) and leaves the physics alone; the markers' noise is the
// device's.
TEST(Protocol, TactileFramesScaleWithTheGelAndCarryTheMarkersNoise) {
  sim::ModelCache cache;
  SimOptions o;
  o.models = &cache;
  const Script press = MakeScript("pad_press", 3);
  EXPECT_NE(press.block_z, MakeScript("pad_press", 4).block_z);  // spots drawn from the seed
  const Streams a = Simulate(press, {}, o);
  ASSERT_EQ(a.tactile_markers.size(), a.tactile_t.size() * kTactileFrame);
  EXPECT_NEAR(static_cast<double>(a.tactile_t.size()),
              30.0 * static_cast<double>(press.size()) * kBenchTimestep, 2.0);
  double peak = 0.0;
  for (double v : a.tactile_markers) peak = std::max(peak, std::abs(v));
  EXPECT_GT(peak, 1e-5);  // pressed: markers move by tens of microns
  EXPECT_TRUE(Simulate(MakeScript("gripper_free", 0), {}, o).tactile_t.empty());
  EXPECT_TRUE(Simulate(MakeScript("gripper_block", 0), {}, o).tactile_t.empty());
  sim::TwinParams stiff;
  stiff.values["tactile.youngs_modulus_Pa"] = 2.0 * BenchNominal().at("tactile.youngs_modulus_Pa");
  const Streams b = Simulate(press, stiff, o);
  EXPECT_EQ(b.block_force, a.block_force);
  ASSERT_EQ(b.tactile_markers.size(), a.tactile_markers.size());
  for (std::size_t i = 0; i < a.tactile_markers.size(); i += 97)
    EXPECT_NEAR(b.tactile_markers[i], 0.5 * a.tactile_markers[i], 1e-12);
  sim::TwinParams noisy;
  noisy.values["tactile.marker_noise_m"] = 4e-6;
  SimOptions device = o;
  device.noise = true;
  device.device_seed = 3;
  const Streams n = Simulate(press, noisy, device);
  double e2 = 0.0;
  for (std::size_t i = 0; i < n.tactile_markers.size(); ++i)
    e2 += std::pow(n.tactile_markers[i] - a.tactile_markers[i], 2);
  EXPECT_NEAR(std::sqrt(e2 / static_cast<double>(n.tactile_markers.size())), 4e-6, 0.2e-6);
}

// Every pad_press hold settles, and a twin a little off repeats it: the squeeze is steady over
// each hold's last 150 ms and moves by less than 0.01 N when the viscous friction (which sets no
// static force) is 0.2 % higher. With a 24 mm block, whose face a pad's fingertip edge then lay
// on at spots below -4 mm, 10 of these 36 holds failed: a 12 ms cycle of the box-box contact
// (0.1 N RMS), whose phase the slides' Coulomb friction makes chaotic (docs/calibration.md).
TEST(Protocol, PadPressHoldsSettleAndATwinALittleOffRepeatsThem) {
  sim::ModelCache cache;
  SimOptions o;
  o.models = &cache;
  sim::TwinParams off;
  off.values["gripper.viscous_Ns_per_m"] = 1.002 * BenchNominal().at("gripper.viscous_Ns_per_m");
  int holds = 0;
  for (std::uint64_t seed = 0; seed < 6; ++seed) {
    const Script s = MakeScript("pad_press", seed);
    const Streams a = Simulate(s, {}, o), b = Simulate(s, off, o);
    // A hold: 200 samples at one width target inside the block; its last 150 are compared.
    for (std::size_t i = 0, run = 1; i < s.size(); ++i, ++run) {
      if (i > 0 && s.width_command[i] != s.width_command[i - 1]) run = 1;
      if (run != 200 || s.width_command[i] >= kBlockWidth) continue;
      ++holds;
      double mean = 0.0, worst = 0.0;
      for (std::size_t k = i - 149; k <= i; ++k) mean += a.block_force[k] / 150.0;
      double var = 0.0;
      for (std::size_t k = i - 149; k <= i; ++k) {
        var += (a.block_force[k] - mean) * (a.block_force[k] - mean) / 150.0;
        worst = std::max(worst, std::abs(a.block_force[k] - b.block_force[k]));
      }
      EXPECT_GT(mean, 1.0) << "seed " << seed << " hold ending at " << i;
      EXPECT_LT(std::sqrt(var), 0.01) << "seed " << seed << " hold ending at " << i;
      EXPECT_LT(worst, 0.01) << "seed " << seed << " hold ending at " << i;
    }
  }
  EXPECT_EQ(holds, 36);
}

TEST(Protocol, RandomDevicesAreSeededAndWithinTheirRange) {
  const auto nominal = BenchNominal();
  const sim::TwinParams a = RandomDevice(11, 0.3), b = RandomDevice(11, 0.3),
                        c = RandomDevice(12, 0.3);
  EXPECT_EQ(a.values, b.values);
  EXPECT_NE(a.values, c.values);
  for (const auto& [k, v] : a.values) {
    if (k.rfind("ft.bias_", 0) == 0) continue;
    // The nominal twin's markers are noise-free; a device's noise is drawn around a typical one.
    const double base = k == "tactile.marker_noise_m" ? kDeviceMarkerNoiseM : nominal.at(k);
    EXPECT_GE(v, base * 0.7 - 1e-12) << k;
    EXPECT_LE(v, base * 1.3 + 1e-12) << k;
  }
  EXPECT_EQ(nominal.at("tactile.marker_noise_m"), 0.0);
  EXPECT_GE(a.values.at("pad.timeconst_s"), 2 * kBenchTimestep);
}

}  // namespace
}  // namespace omniumi::calib
