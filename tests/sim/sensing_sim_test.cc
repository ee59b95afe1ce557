// The sensing chain on MuJoCo signals: F/T calibration (paper Sec. 4.1) and grasp force from
// motor current against MuJoCo's true contact forces.
#include <gtest/gtest.h>

#include <fstream>

#include <unistd.h>

#include "common/mujoco_test.h"
#include "core/status.h"
#include "sensors/grasp_force.h"
#include "sim/ft_calibration.h"
#include "sim/loop.h"
#include "sim/model.h"
#include "sim/mujoco_hal.h"
#include "sim/scene.h"
#include "sim/sensor_models.h"

namespace omniumi::sim {
namespace {

class FtCalibration : public testing::MujocoTest {};

TEST_F(FtCalibration, ReproducesThePapersGravityCompensationResult) {
  const FtCalibrationResult r = RunFtCalibration({});
  std::printf(
      "raw spread [%.2f %.2f %.2f] N, compensated [%.3f %.3f %.3f] N, mass %.4f / %.4f kg\n",
      r.raw_spread.x(), r.raw_spread.y(), r.raw_spread.z(), r.compensated_spread.x(),
      r.compensated_spread.y(), r.compensated_spread.z(), r.identified.mass, r.truth.mass);
  EXPECT_GT(r.raw_spread.maxCoeff(), 3.0);
  EXPECT_LT(r.compensated_spread.maxCoeff(), 0.3);
  EXPECT_NEAR(r.identified.mass, r.truth.mass, 0.02 * r.truth.mass);
  EXPECT_LT((r.identified.com - r.truth.com).norm(), 2e-3);
  EXPECT_LT((r.identified.force_bias - r.truth.force_bias).norm(), 0.05);
  EXPECT_EQ(r.contacts, 0);
  EXPECT_EQ(r.samples.size(), 10u * 1000u);
  EXPECT_NEAR(r.truth.mass, 0.646, 1e-9);
}

TEST_F(FtCalibration, SameSeedSameResultOtherSeedOtherBias) {
  FtCalibrationOptions o;
  o.poses = 6;
  o.seconds_per_pose = 0.2;
  const auto a = RunFtCalibration(o), b = RunFtCalibration(o);
  EXPECT_EQ(a.identified.mass, b.identified.mass);
  EXPECT_EQ(a.samples.back().raw, b.samples.back().raw);
  o.seed = 7;
  EXPECT_NE(RunFtCalibration(o).truth.force_bias, a.truth.force_bias);
  o.poses = 3;
  EXPECT_THROW(RunFtCalibration(o), core::UserError);
}

class SensorProfileTest : public testing::MujocoTest {};

TEST_F(SensorProfileTest, ValidationNamesTheField) {
  const std::string src = DefaultSensorProfilePath();
  std::ifstream in(src);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  const std::string path =
      ::testing::TempDir() + "/profile_" + std::to_string(::getpid()) + ".yaml";
  auto error_of = [&](const std::string& yaml) -> std::string {
    std::ofstream(path) << yaml;
    try {
      (void)LoadSensorProfile(path);
    } catch (const core::UserError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(error_of(text), "");
  std::string neg = text;
  neg.replace(neg.find("noise_force_N: 0.03"), 19, "noise_force_N: -0.03");
  EXPECT_NE(error_of(neg).find("ft.noise_force_N: value"), std::string::npos) << error_of(neg);
  std::string unknown = text + "tactile_typo: {}\n";
  EXPECT_NE(error_of(unknown).find("tactile_typo: unknown key"), std::string::npos);
  // The fault injection and monitor sections (sensor_models.h).
  std::string kinds = text;
  kinds.replace(kinds.find("stuck, bias_jump]"), 17, "stuck, melt]");
  EXPECT_NE(error_of(kinds).find("ft.faults.kinds: unknown kind 'melt'"), std::string::npos)
      << error_of(kinds);
  std::string rate = text;
  rate.replace(rate.find("rate_hz: 0 "), 10, "rate_hz: -1");
  EXPECT_NE(error_of(rate).find("ft.faults.rate_hz: value"), std::string::npos) << error_of(rate);
  std::string stuck = text;
  stuck.replace(stuck.find("stuck_samples: 50"), 17, "stuck_samples: 1 ");
  EXPECT_NE(error_of(stuck).find("ft.monitor.stuck_samples: value"), std::string::npos)
      << error_of(stuck);
  std::string gkinds = text;
  gkinds.replace(gkinds.find("encoder_glitch, current_spike]"), 30, "encoder_glitch, smoke]");
  EXPECT_NE(error_of(gkinds).find("gripper.faults.kinds: unknown kind 'smoke'"), std::string::npos)
      << error_of(gkinds);
  std::string spike = text;
  spike.replace(spike.find("spike_current_A: 0.5"), 20, "spike_current_A: 0  ");
  EXPECT_NE(error_of(spike).find("gripper.monitor.spike_current_A: value"), std::string::npos)
      << error_of(spike);
  std::string nogripper = text;  // the gripper section is optional
  nogripper.erase(nogripper.find("gripper:  "),
                  nogripper.find("tactile:") - nogripper.find("gripper:  "));
  EXPECT_EQ(error_of(nogripper), "");
  EXPECT_EQ(LoadSensorProfile(src).gripper.monitor.stop_after_s, 0.1);
  EXPECT_EQ(LoadSensorProfile(src).depth.faults.duration_s, 0.2);
  std::string drops = text;  // the cameras' drop sections
  drops.replace(drops.find("duration_s: 0.2                   # mean length of an event: no frame"),
                15, "duration_s: 0  ");
  EXPECT_NE(error_of(drops).find("fisheye.faults.duration_s: value"), std::string::npos)
      << error_of(drops);
  std::string none = text;  // both sections are optional
  none.erase(none.find("  faults:"), none.find("motor_current:") - none.find("  faults:"));
  EXPECT_EQ(error_of(none), "");
  std::string missing = text;
  missing.erase(missing.find("  quantization_A"));
  EXPECT_NE(error_of(missing).find("motor_current.quantization_A: missing required field"),
            std::string::npos);
}

// scenes/handheld_block at its start keyframe with the slave gripper as a hal device.
struct BlockRig {
  explicit BlockRig(double load_friction = 0.0)
      : m(LoadModel(ResolveScene("handheld_block").mjcf_path)),
        d(MakeData(m.get())),
        gp(LoadGripperParams(DataDir() + "/models/gripper/gripper.yaml")),
        gripper(m.get(), d.get(),
                {"gripper_travel", true, "gripper_motor", gp.k_tau, gp.r_g, gp.width_open, gp.r_g,
                 load_friction},
                "block", m.get()) {
    mj_resetDataKeyframe(m.get(), d.get(), mj_name2id(m.get(), mjOBJ_KEY, "start"));
    mj_forward(m.get(), d.get());
  }
  ModelPtr m;
  DataPtr d;
  GripperParams gp;
  MujocoGripper gripper;
};

class GraspForce : public testing::MujocoTest {};

// MuJoCo's normal force between the left pad and the block.
double PadNormalForce(const mjModel* m, const mjData* d) {
  const int pad = RequireId(m, mjOBJ_GEOM, "pad_left_geom", "block");
  const int block = RequireId(m, mjOBJ_GEOM, "block_geom", "block");
  double normal = 0.0;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    if ((c.geom1 == pad && c.geom2 == block) || (c.geom1 == block && c.geom2 == pad)) {
      mjtNum w[6];
      mj_contactForce(m, d, i, w);
      normal += w[0];
    }
  }
  return normal;
}

// The pad force at 1.2 A after the current rose to it from 0.6 A, and 2.5 s after it fell back
// to it from 2.0 A (slow ramps, so the fingers' inertia does not overshoot), for a gearbox losing
// `load_friction` of the motor's force.
std::pair<double, double> LoadingAndUnloadingForce(double load_friction) {
  BlockRig rig(load_friction);
  Loop loop(rig.m.get(), rig.d.get());
  double amps = 0.0, from = 0.0, to = 0.6, t0 = 0.0;
  loop.Add("gripper", Stage::kWrite, 1000, [&](double t, double) {
    amps = from + (to - from) * std::min(1.0, (t - t0) / 0.5);
    return rig.gripper.Write(t, {amps});
  });
  const auto ramp = [&](double target) {
    from = amps;
    to = target;
    t0 = rig.d->time;
    loop.Run(1.0);
  };
  ramp(0.6);
  ramp(1.2);
  const double loading = PadNormalForce(rig.m.get(), rig.d.get());
  ramp(2.0);
  ramp(1.2);
  loop.Run(2.0);  // held: the dry friction does not creep
  return {loading, PadNormalForce(rig.m.get(), rig.d.get())};
}

TEST_F(GraspForce, GearboxLoadFrictionMakesTheForceAtACurrentDependOnTheLastDirection) {
  const GripperParams gp = LoadGripperParams(DataDir() + "/models/gripper/gripper.yaml");
  const double motor = gp.k_tau * 1.2 / gp.r_g;  // 19.2 N per finger
  const auto [ideal_up, ideal_down] = LoadingAndUnloadingForce(0.0);
  const auto [up, down] = LoadingAndUnloadingForce(0.1);
  std::printf(
      "1.2 A (%.2f N of motor force): ideal gearbox %.2f / %.2f N, 10 %% load friction "
      "%.2f N closing, %.2f N after easing off\n",
      motor, ideal_up, ideal_down, up, down);
  // An ideal gearbox has no memory (the slides' 0.1 N Coulomb friction aside).
  EXPECT_NEAR(ideal_up, motor, 0.02 * motor);
  EXPECT_NEAR(ideal_down, motor, 0.02 * motor);
  // With 10 %: (1 - 0.1) of the motor's force while closing, (1 + 0.1) held after easing off.
  EXPECT_NEAR(up, 0.9 * motor, 0.02 * motor);
  EXPECT_NEAR(down, 1.1 * motor, 0.02 * motor);
}

TEST_F(GraspForce, LoadFrictionNeedsAWritableModelAndAFractionBelowOne) {
  const ModelPtr m = LoadModel(ResolveScene("handheld_block").mjcf_path);
  const DataPtr d = MakeData(m.get());
  MujocoGripper::Spec spec{"gripper_travel", true,  "gripper_motor", 0.2,
                           0.0125,           0.076, 0.0125,          0.1};
  // A writable model is passed on purpose, never picked by the pointer's constness.
  EXPECT_THROW(MujocoGripper(m.get(), d.get(), spec, "block"), core::UserError);
  EXPECT_NO_THROW(MujocoGripper(m.get(), d.get(), spec, "block", m.get()));
  spec.load_friction = 1.0;
  EXPECT_THROW(MujocoGripper(m.get(), d.get(), spec, "block", m.get()), core::UserError);
}

TEST_F(GraspForce, MotorCurrentEstimateWithin10PercentOfTheTrueNormalForce) {
  BlockRig rig;
  ModelPtr& m = rig.m;
  DataPtr& d = rig.d;
  const GripperParams& gp = rig.gp;
  MujocoGripper& gripper = rig.gripper;
  const SensorProfile profile = LoadSensorProfile(DefaultSensorProfilePath());
  CurrentSensorModel current(profile.motor_current, 1, 0, "gripper_current");
  const int pad = RequireId(m.get(), mjOBJ_GEOM, "pad_left_geom", "block");
  const int block = RequireId(m.get(), mjOBJ_GEOM, "block_geom", "block");
  Loop loop(m.get(), d.get());
  double command = 0.0, f_int = 0.0;
  sensors::GraspForceEstimator est({.k_tau = gp.k_tau, .r_g = gp.r_g});
  hal::GripperState s;
  loop.Add("gripper", Stage::kUpdate, 1000, [&](double t, double) {
    (void)gripper.Read(t, &s);
    (void)est.Update(current.Measure(s.motor_current), s.motor_velocity, &f_int);
    return gripper.Write(t, {command});
  });
  for (double amps : {0.15, 0.3, 0.6, 1.2, 2.0}) {
    command = amps;
    loop.Run(1.0);
    double normal = 0.0;
    for (int i = 0; i < d->ncon; ++i) {
      const mjContact& c = d->contact[i];
      if ((c.geom1 == pad && c.geom2 == block) || (c.geom1 == block && c.geom2 == pad)) {
        mjtNum w[6];
        mj_contactForce(m.get(), d.get(), i, w);
        normal += w[0];
      }
    }
    std::printf("current %.2f A: F_int %.2f N, MuJoCo pad normal force %.2f N (%+.1f %%)\n", amps,
                f_int, normal, 100.0 * (f_int / normal - 1.0));
    ASSERT_GT(normal, 2.0);
    EXPECT_NEAR(f_int, normal, 0.10 * normal);
  }
}

}  // namespace
}  // namespace omniumi::sim

namespace omniumi::sim {
namespace {

class Tactile : public testing::MujocoTest {};

TEST_F(Tactile, MarkerNormRisesMonotonicallyWithTheSqueezeOnARigidBlock) {
  BlockRig rig;
  ModelPtr& m = rig.m;
  DataPtr& d = rig.d;
  const GripperParams& gp = rig.gp;
  MujocoGripper& gripper = rig.gripper;
  const sensors::ElasticMarkerModel gel({});
  SimTactileSensor left(m.get(), d.get(), "pad_left_geom", "pad_left", gel, "block");
  SimTactileSensor right(m.get(), d.get(), "pad_right_geom", "pad_right", gel, "block");
  Loop loop(m.get(), d.get());
  double amps = 0.0;
  loop.Add("gripper", Stage::kWrite, 1000,
           [&](double t, double) { return gripper.Write(t, {amps}); });
  std::array<double, sensors::kMarkerDims> buf{};
  double prev = 0.0;
  for (int step = 0; step <= 20; ++step) {
    amps = 0.1 * step;
    loop.Run(0.3);
    ASSERT_TRUE(left.Read(d->time, buf.data()).ok());
    const double norm = Eigen::Map<const sensors::MarkerField>(buf.data()).norm();
    if (step > 1) {
      EXPECT_GT(norm, prev) << "at " << amps << " A";
      // The pad feels the squeeze: loads point into the gel with the motor's force.
      EXPECT_NEAR(left.normal_force(), gp.k_tau * amps / gp.r_g, 0.1 * gp.k_tau * amps / gp.r_g);
    }
    prev = norm;
  }
  ASSERT_TRUE(right.Read(d->time, buf.data()).ok());
  std::printf("tactile at 2 A (32 N): ||dm|| left %.3f mm, right %.3f mm, %d contact points\n",
              1e3 * prev, 1e3 * Eigen::Map<const sensors::MarkerField>(buf.data()).norm(),
              left.loads());
  EXPECT_GT(prev, 1e-4);
}

TEST_F(Tactile, QuantisedMarkersLieOnTheTrackersGridWithinOneStepOfTheContinuousOnes) {
  BlockRig rig;
  const sensors::ElasticMarkerModel gel({});
  SimTactileSensor exact(rig.m.get(), rig.d.get(), "pad_left_geom", "pad_left", gel, "block");
  SimTactileSensor tracked(rig.m.get(), rig.d.get(), "pad_left_geom", "pad_left", gel, "block");
  const double step = 8e-6;
  tracked.SetMarkerQuantization(step);
  Loop loop(rig.m.get(), rig.d.get());
  loop.Add("gripper", Stage::kWrite, 1000,
           [&](double t, double) { return rig.gripper.Write(t, {1.0}); });
  loop.Run(1.0);
  std::array<double, sensors::kMarkerDims> a{}, b{};
  ASSERT_TRUE(exact.Read(rig.d->time, a.data()).ok());
  ASSERT_TRUE(tracked.Read(rig.d->time, b.data()).ok());
  int moved = 0;
  for (int k = 0; k < sensors::kMarkers; ++k) {
    for (int j = 0; j < 2; ++j) {
      const std::size_t i = static_cast<std::size_t>(2 * k + j);
      const double rest = gel.markers()[static_cast<std::size_t>(k)][j];
      const double on_grid = (std::round(rest / step) * step + b[i]) / step;
      EXPECT_NEAR(on_grid, std::round(on_grid), 1e-6) << "marker " << k;
      EXPECT_LE(std::abs(b[i] - a[i]), step) << "marker " << k;
      if (std::abs(a[i]) > step) ++moved;
    }
  }
  EXPECT_GT(moved, 10);  // the squeeze moves markers by more than a step
}

}  // namespace
}  // namespace omniumi::sim

#include "sim/sensing.h"
#include "sim/twin.h"
#include "sim/twin_params.h"

namespace omniumi::sim {
namespace {

struct FrameRun {
  std::vector<sensors::ObservationFrame> frames;
};

FrameRun RunFrames(double drop, std::uint64_t seed, const TwinParams& device = {}) {
  SceneConfig cfg = ResolveScene("handheld_block");
  Twin twin(cfg, Twin::Options::WithSeed(seed));
  SensingStack::Spec spec;
  spec.profile = LoadSensorProfile(DefaultSensorProfilePath());
  spec.profile.hub.drop_probability = drop;
  ApplyTwinParams(device, &spec.profile);
  spec.gripper = LoadGripperParams(DataDir() + "/models/gripper/gripper.yaml");
  spec.payload.mass = 0.646;  // as calibrate-ft identifies it
  spec.payload.com << 0, 0, 0.0434;
  spec.seed = seed;
  SensingStack sensing(twin.model(), twin.data(), &twin.loop(), spec, "handheld_block");
  FrameRun run;
  twin.loop().Add("policy", Stage::kUpdate, 10.0, [&](double t, double) {
    sensors::ObservationFrame f;
    sensing.Assemble(t, &f);
    run.frames.push_back(f);
    return core::Status::Ok();
  });
  twin.Run(3.0);
  return run;
}

class ObservationFrames : public testing::MujocoTest {};

TEST_F(ObservationFrames, LatestSampleOfEachModalityWithItsAgeAtThePolicyRate) {
  const FrameRun run = RunFrames(0.0, 2);
  ASSERT_EQ(run.frames.size(), 30u);  // 10 Hz for 3 s
  const auto& last = run.frames.back();
  // Rates: 1 kHz F/T and current, 30 Hz tactile, 100 Hz tracker (received counts after 2.9 s).
  EXPECT_NEAR(static_cast<double>(last.status[sensors::kWrench].received), 2900, 5);
  EXPECT_NEAR(static_cast<double>(last.status[sensors::kTactileLeft].received), 87, 2);
  EXPECT_NEAR(static_cast<double>(last.status[sensors::kTrajectory].received), 290, 2);
  for (const auto& f : run.frames) {
    if (f.t < 0.2) continue;
    for (int m = 0; m < sensors::kModalities; ++m) {
      ASSERT_TRUE(f.status[static_cast<size_t>(m)].valid) << sensors::ModalityName(m);
      EXPECT_GE(f.status[static_cast<size_t>(m)].age, 0.0);
    }
    // Age <= latency + jitter + one sample period.
    EXPECT_LE(f.status[sensors::kWrench].age, 0.001 + 0.002 + 0.001 + 1e-9);
    EXPECT_GE(f.status[sensors::kTactileLeft].age, 0.040);
    EXPECT_LE(f.status[sensors::kTactileLeft].age, 0.040 + 0.002 + 1.0 / 30 + 1e-9);
  }
  // The block scene closes the gripper on the block in its second second: grasp force and
  // tactile respond; the device is held still, so the relative pose stays near identity.
  double max_force = 0, max_tactile = 0;
  for (const auto& f : run.frames) {
    max_force = std::max(max_force, f.gripper.grasp_force);
    max_tactile = std::max(max_tactile, f.tactile_left.norm());
  }
  EXPECT_GT(max_force, 2.0);
  EXPECT_GT(max_tactile, 1e-4);
  EXPECT_LT(last.tcp_relative.translation().norm(), 0.01);
}

TEST_F(ObservationFrames, DropsAreToleratedAndReported) {
  const FrameRun run = RunFrames(0.2, 2);
  const auto& last = run.frames.back();
  const auto& w = last.status[sensors::kWrench];
  const double frac = static_cast<double>(w.dropped) / static_cast<double>(w.dropped + w.received);
  EXPECT_NEAR(frac, 0.2, 0.03);
  for (const auto& f : run.frames) {
    if (f.t > 0.2) {
      EXPECT_TRUE(f.status[sensors::kWrench].valid);
    }
  }
}

// A fitted device's gel and marker noise (twin: tactile) reach the frames: a gel twice as stiff
// halves every marker offset, and noisy markers read their noise before the pads touch.
TEST_F(ObservationFrames, TheDevicesGelAndMarkerNoiseReachTheTactileFrames) {
  const FrameRun nominal = RunFrames(0.0, 2);
  TwinParams stiff;
  stiff.values["tactile.youngs_modulus_Pa"] = 6e5;  // the profile's 3e5 doubled
  const FrameRun s = RunFrames(0.0, 2, stiff);
  TwinParams noisy;
  noisy.values["tactile.marker_noise_m"] = 1e-5;
  const FrameRun n = RunFrames(0.0, 2, noisy);
  ASSERT_EQ(s.frames.size(), nominal.frames.size());
  ASSERT_EQ(n.frames.size(), nominal.frames.size());
  double loaded = 0.0;
  for (std::size_t i = 0; i < nominal.frames.size(); ++i) {
    const auto& a = nominal.frames[i].tactile_left;
    loaded = std::max(loaded, a.norm());
    EXPECT_LE((s.frames[i].tactile_left - 0.5 * a).norm(), 1e-12 + 1e-9 * a.norm()) << i;
    if (nominal.frames[i].t > 0.2 && nominal.frames[i].t < 0.8) {  // open, before the squeeze
      EXPECT_EQ(a.norm(), 0.0);
      EXPECT_NEAR(n.frames[i].tactile_left.norm() / std::sqrt(126.0), 1e-5, 0.25e-5) << i;
    }
  }
  EXPECT_GT(loaded, 1e-4);
  EXPECT_EQ(nominal.frames.back().wrench, n.frames.back().wrench);  // other streams untouched
}

TEST_F(ObservationFrames, SameSeedSameFrames) {
  const FrameRun a = RunFrames(0.1, 5), b = RunFrames(0.1, 5);
  ASSERT_EQ(a.frames.size(), b.frames.size());
  for (size_t i = 0; i < a.frames.size(); ++i) {
    EXPECT_EQ(a.frames[i].wrench, b.frames[i].wrench);
    EXPECT_EQ(a.frames[i].tactile_left, b.frames[i].tactile_left);
    EXPECT_EQ(a.frames[i].status[sensors::kTrajectory].stamp,
              b.frames[i].status[sensors::kTrajectory].stamp);
  }
}

}  // namespace
}  // namespace omniumi::sim

#include "sim/tactile_fit.h"

namespace omniumi::sim {
namespace {

class TactileEmbedding : public testing::MujocoTest {};

TEST_F(TactileEmbedding, ShippedEncoderLoadsAndEncodesRecordedFields) {
  const auto pca = sensors::TactilePca::Load(DataDir() + "/models/sensors/tactile_pca.txt");
  EXPECT_EQ(pca.dims(), 16);
  // A fresh recording (other seed) is encoded and decoded with most of its variance kept.
  const TactileFitResult fresh = FitTactileEmbedding(6.0, 16, 99);
  EXPECT_EQ(fresh.samples, 360);
  EXPECT_GT(fresh.explained, 0.85);
  EXPECT_GT(fresh.max_norm, 1e-4);
  EXPECT_THROW(FitTactileEmbedding(0.0, 16, 1), core::UserError);
}

}  // namespace
}  // namespace omniumi::sim
