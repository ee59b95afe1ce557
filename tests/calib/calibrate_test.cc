// Protocol logs (the HDF5 round trip, malformed files), calibration specs (every error names the
// field) and the residual statistics on a device whose sensors the test draws.
#include "calib/calibrate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "calib/record_log.h"
#include "core/status.h"
#include "data/hdf5.h"

namespace omniumi::calib {
namespace {

namespace fs = std::filesystem;

std::string SpecError(const std::string& yaml) {
  try {
    (void)ParseCalibSpec(yaml, "spec.yaml");
  } catch (const core::UserError& e) {
    return e.what();
  }
  return "";
}

using testing::Record;

// A fit's parameters by name.
std::map<std::string, ParamResult> ByName(const CalibResult& r) {
  std::map<std::string, ParamResult> by;
  for (const auto& p : r.params) by[p.name] = p;
  return by;
}

TEST(CalibrationLogs, RoundTripThroughHdf5) {
  const std::string path = ::testing::TempDir() + "/logs.hdf5";
  const std::vector<Log> logs = {Record("gripper_free", 1, {}, 2), Record("pad_press", 1, {}, 3)};
  WriteLogs(path, logs);
  for (const auto& e : fs::directory_iterator(::testing::TempDir()))  // no temporary left
    EXPECT_EQ(e.path().filename().string().find("logs.hdf5.tmp"), std::string::npos);
  const std::vector<Log> back = ReadLogs(path);
  ASSERT_EQ(back.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(back[k].script.protocol, logs[k].script.protocol);
    EXPECT_EQ(back[k].script.width_command, logs[k].script.width_command);
    EXPECT_EQ(back[k].script.recorded, logs[k].script.recorded);
    EXPECT_EQ(back[k].streams.motor_current, logs[k].streams.motor_current);
    EXPECT_EQ(back[k].streams.block_shear, logs[k].streams.block_shear);
    ASSERT_EQ(back[k].streams.ft.size(), logs[k].streams.ft.size());
    EXPECT_EQ(back[k].streams.ft[100], logs[k].streams.ft[100]);
    EXPECT_EQ(back[k].streams.tactile_markers, logs[k].streams.tactile_markers);
    EXPECT_NEAR(back[k].script.hand[500].angularDistance(logs[k].script.hand[500]), 0.0, 1e-12);
  }
  EXPECT_EQ(back[1].source, path + "#demo_1");
}

TEST(CalibrationLogs, MalformedFilesNameWhatIsWrong) {
  const std::string dir = ::testing::TempDir();
  const auto message = [](const std::string& p) {
    try {
      (void)ReadLogs(p);
    } catch (const core::UserError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message(dir + "/none.hdf5").find("none.hdf5"), std::string::npos);
  {
    std::ofstream f(dir + "/text.hdf5");
    f << "not hdf5";
  }
  EXPECT_NE(message(dir + "/text.hdf5").find("text.hdf5"), std::string::npos);
  // A demo whose stream is shorter than its script.
  {
    data::H5File f = data::H5File::Create(dir + "/short.hdf5");
    const data::H5Group demo = f.Root().Create("data").Create("demo_0");
    demo.Attr("protocol", std::string("gripper_free"));
    const data::H5Group in = demo.Create("inputs");
    const std::vector<double> ten(10, 0.05), four(40, 0.0);
    std::vector<double> q;
    for (int i = 0; i < 10; ++i) q.insert(q.end(), {1.0, 0.0, 0.0, 0.0});
    in.Write("width_command", data::H5Type::kF64, {10}, ten.data());
    in.Write("block_z", data::H5Type::kF64, {10}, ten.data());
    in.Write("block_in", data::H5Type::kF64, {10}, ten.data());
    in.Write("recorded", data::H5Type::kF64, {10}, ten.data());
    in.Write("hand_quat", data::H5Type::kF64, {10, 4}, q.data());
    const data::H5Group raw = demo.Create("raw");
    raw.Write("gripper_stamp", data::H5Type::kF64, {9}, ten.data());
    f.Close();
  }
  EXPECT_NE(message(dir + "/short.hdf5")
                .find("short.hdf5: /data/demo_0/raw/gripper_stamp: expected 10 rows"),
            std::string::npos)
      << message(dir + "/short.hdf5");
}

TEST(CalibrationSpec, ParsesAndNamesEveryError) {
  const CalibSpec s = ParseCalibSpec(
      "params:\n  gripper.k_tau: {lo: 0.1, hi: 0.4}\n  ft.noise_force_N: {}\n"
      "streams: {motor_current: 0.01}\nbudget: 12\n",
      "spec.yaml");
  ASSERT_EQ(s.params.size(), 2u);
  EXPECT_EQ(s.params[0].initial, 0.2);  // the nominal twin's
  EXPECT_TRUE(s.params[0].log);
  EXPECT_EQ(s.budget, 12);
  EXPECT_EQ(s.stream_scale.size(), 1u);
  EXPECT_NE(SpecError("params: {gripper.mass: {lo: 1, hi: 2}}").find("unknown twin parameter"),
            std::string::npos);
  EXPECT_NE(SpecError("params: {gripper.k_tau: {}}").find("params.gripper.k_tau: a replay-fitted"),
            std::string::npos);
  EXPECT_NE(SpecError("params: {gripper.load_friction: {lo: 0, hi: 0.3}}").find("not fitted"),
            std::string::npos);
  EXPECT_NE(SpecError("params: {gripper.k_tau: {lo: 0.3, hi: 0.1}}").find("must be below hi"),
            std::string::npos);
  EXPECT_NE(SpecError("params: {gripper.k_tau: {lo: 0.3, hi: 0.5}}").find("outside [lo, hi]"),
            std::string::npos);
  EXPECT_NE(SpecError("params: {ft.noise_force_N: {}}\nstreams: {ft: 1}").find("stream 'ft'"),
            std::string::npos);
  EXPECT_NE(SpecError("params: {ft.noise_force_N: {}}\nalgorithm: adam").find("adam"),
            std::string::npos);
  EXPECT_NE(SpecError("params: {ft.noise_force_N: {}}\nbudjet: 3").find("budjet: unknown key"),
            std::string::npos);
  EXPECT_NE(SpecError("").find("empty"), std::string::npos);
  EXPECT_NE(SpecError("params: {ft.noise_force_N: {}}\nstarts: 4\nscreen: 2").find("screen"),
            std::string::npos);
  EXPECT_NE(SpecError("params: {ft.noise_force_N: {}}\nfit_check: 0.5").find("fit_check"),
            std::string::npos);
  const CalibSpec m = ParseCalibSpec("params: {ft.noise_force_N: {}}\nstarts: 3\n", "s.yaml");
  EXPECT_EQ(m.starts, 3);
  EXPECT_EQ(m.screen, 24);  // 8 x starts unless given
  EXPECT_EQ(m.fit_check, 3.0);
}

// The self-check: a fit stopped far from a device that the logs pin down leaves its streams far
// above their scales and claims no replayed parameter; the truth passes. Multi-start runs
// Levenberg-Marquardt from NLopt's best and the best screened points and keeps the lowest.
TEST(Calibrate, TheFitChecksItselfAndMultiStartKeepsTheLowestFloor) {
  sim::TwinParams device;
  device.values = {{"gripper.k_tau", 0.15}, {"gripper.viscous_Ns_per_m", 3.0}};
  const std::vector<Log> train = {Record("gripper_free", 1, device, 2)};
  const auto spec = [](const std::string& k_tau, const std::string& viscous) {
    return ParseCalibSpec("params:\n  gripper.k_tau: {lo: 0.1, hi: 0.4, initial: " + k_tau +
                              "}\n  gripper.viscous_Ns_per_m: {lo: 0.5, hi: 8, initial: " +
                              viscous + "}\nbudget: 1\nrefine_iterations: 0\n",
                          "spec.yaml");
  };
  // Stopped at a start with twice the device's motor constant and a third of its friction: the
  // streams are off by far more than their scales.
  const CalibResult off = Calibrate(spec("0.3", "1.0"), train, {}, {});
  EXPECT_FALSE(off.fit_ok);
  ASSERT_FALSE(off.fit_check.empty());
  double worst = 0.0;
  for (const auto& c : off.fit_check) worst = std::max(worst, c.ratio());
  std::printf("fit check off the device: worst stream %.1fx its scale\n", worst);
  EXPECT_GT(worst, 3.0);
  for (const auto& p : off.params) EXPECT_FALSE(p.identifiable) << p.name;
  // At the truth every stream is at its noise.
  const CalibResult at = Calibrate(spec("0.15", "3.0"), train, {}, {});
  EXPECT_TRUE(at.fit_ok);
  for (const auto& c : at.fit_check) EXPECT_LE(c.ratio(), 3.0) << c.stream;
  // Three starts from a spread screen: each run's floor is reported, the lowest kept.
  CalibSpec multi = spec("0.3", "1.0");
  multi.refine_iterations = 2;
  multi.starts = 3;
  multi.screen = 4;
  CalibOptions opt;
  opt.threads = 2;
  const CalibResult r = Calibrate(multi, train, {}, opt);
  ASSERT_EQ(r.start_costs.size(), 3u);
  EXPECT_EQ(r.start_costs[static_cast<std::size_t>(r.best_start)],
            *std::min_element(r.start_costs.begin(), r.start_costs.end()));
  EXPECT_EQ(r.objective_best, r.start_costs[static_cast<std::size_t>(r.best_start)]);
  int screened = 0;
  for (const auto& c : r.history) screened += c.stage == Stage::kScreen ? 1 : 0;
  EXPECT_EQ(screened, 4);
}

// The statistical parameters alone (no replay fit): the F/T zero offset and noise, the current
// noise, against the device the test drew; drift is too slow for these logs and says so.
TEST(Calibrate, ResidualStatisticsRecoverTheSensors) {
  sim::TwinParams device;
  device.values = {{"ft.bias_fx_N", 0.8},
                   {"ft.bias_tz_Nm", -0.02},
                   {"ft.noise_force_N", 0.05},
                   {"ft.noise_torque_Nm", 0.0007},
                   {"motor_current.noise_A", 0.02}};
  const std::vector<Log> train = {Record("ft_static", 5, device, 6),
                                  Record("gripper_free", 5, device, 7)};
  const CalibSpec spec = ParseCalibSpec(
      "params: {ft.bias_fx_N: {}, ft.bias_tz_Nm: {}, ft.noise_force_N: {}, "
      "ft.noise_torque_Nm: {}, ft.drift_force_N_per_sqrt_s: {}, motor_current.noise_A: {}}\n",
      "spec.yaml");
  const CalibResult r = Calibrate(spec, train, {}, {});
  auto by = ByName(r);
  EXPECT_NEAR(by["ft.bias_fx_N"].estimate, 0.8, 0.01);
  EXPECT_NEAR(by["ft.bias_tz_Nm"].estimate, -0.02, 2e-4);
  EXPECT_NEAR(by["ft.noise_force_N"].estimate, 0.05, 0.05 * 0.03);
  EXPECT_NEAR(by["ft.noise_torque_Nm"].estimate, 0.0007, 0.0007 * 0.03);
  EXPECT_NEAR(by["motor_current.noise_A"].estimate, 0.02, 0.02 * 0.03);
  EXPECT_TRUE(by["ft.noise_force_N"].identifiable);
  EXPECT_FALSE(by["ft.drift_force_N_per_sqrt_s"].identifiable);
  EXPECT_EQ(r.fitted.values.at("ft.bias_fx_N"), by["ft.bias_fx_N"].estimate);

  // A parameter no log carries is an error, not a silent default.
  const CalibSpec ft_only = ParseCalibSpec("params: {ft.noise_force_N: {}}\n", "s.yaml");
  EXPECT_THROW((void)Calibrate(ft_only, {train[1]}, {}, {}), core::UserError);
}

// The gel's modulus is a scale on the fitted twin's marker fields, so its standard error carries
// the replayed parameters' own: the squeeze goes with the motor constant, and so does the scale.
// The markers here are nearly noise-free (0.01 um), so that the markers' own part is a small
// fraction of what the motor constant's standard error carries over.
TEST(Calibrate, TheGelsStandardErrorCarriesTheReplayedParametersOwn) {
  sim::TwinParams device;
  device.values = {{"gripper.k_tau", 0.22},
                   {"tactile.youngs_modulus_Pa", 3.6e5},
                   {"tactile.marker_noise_m", 1e-8}};
  const std::vector<Log> train = {Record("gripper_block", 1, device, 4),
                                  Record("pad_press", 1, device, 2)};
  const CalibSpec spec = ParseCalibSpec(
      "params: {gripper.k_tau: {lo: 0.1, hi: 0.4}, tactile.youngs_modulus_Pa: {}, "
      "tactile.marker_noise_m: {}}\nbudget: 12\nrefine_iterations: 3\n",
      "spec.yaml");
  CalibOptions opt;
  opt.threads = 2;
  const CalibResult r = Calibrate(spec, train, {}, opt);
  auto by = ByName(r);
  const ParamResult &k_tau = by["gripper.k_tau"], &gel = by["tactile.youngs_modulus_Pa"];
  std::printf("k_tau %.5g (rel. SE %.3g %%), modulus %.5g (rel. SE %.3g %%)\n", k_tau.estimate,
              100 * k_tau.rel_se, gel.estimate, 100 * gel.rel_se);
  EXPECT_NEAR(gel.estimate, 3.6e5, 3.6e5 * 0.01);
  EXPECT_GE(gel.rel_se, 0.5 * k_tau.rel_se);
  EXPECT_LE(gel.rel_se, 2.0 * k_tau.rel_se);
}

// The gel's modulus and the markers' noise from pad_press frames; a held-out press scores the
// fitted twin's marker error at the noise floor.
TEST(Calibrate, TactileFramesGiveTheGelAndTheMarkersNoise) {
  sim::TwinParams device;
  device.values = {{"tactile.youngs_modulus_Pa", 3.6e5}, {"tactile.marker_noise_m", 3e-6}};
  const std::vector<Log> train = {Record("pad_press", 1, device, 2)};
  const std::vector<Log> held = {Record("pad_press", 9, device, 3)};
  const CalibSpec spec = ParseCalibSpec(
      "params: {tactile.youngs_modulus_Pa: {}, tactile.marker_noise_m: {}}\n", "spec.yaml");
  const CalibResult r = Calibrate(spec, train, held, {});
  auto by = ByName(r);
  EXPECT_NEAR(by["tactile.youngs_modulus_Pa"].estimate, 3.6e5, 3.6e5 * 0.01);
  EXPECT_EQ(by["tactile.youngs_modulus_Pa"].method, "replay scale");
  EXPECT_TRUE(by["tactile.youngs_modulus_Pa"].identifiable);
  EXPECT_NEAR(by["tactile.marker_noise_m"].estimate, 3e-6, 3e-6 * 0.03);
  bool found = false;
  for (const auto& s : r.streams) {
    if (s.stream != "tactile_markers") continue;
    found = true;
    EXPECT_GT(s.ModelError(s.heldout_before), 5.0 * s.ModelError(s.heldout_after));
    EXPECT_NEAR(s.heldout_after, 3e-6, 0.3e-6);
  }
  EXPECT_TRUE(found);
  // Without tactile frames there is nothing to fit them from.
  EXPECT_THROW((void)Calibrate(spec, {Record("gripper_free", 1, device, 2)}, {}, {}),
               core::UserError);
  // A log with fewer frames than its replay takes (another camera rate) is named, not misread.
  Log cut = train[0];
  cut.streams.tactile_t.pop_back();
  cut.streams.tactile_markers.resize(cut.streams.tactile_t.size() * kTactileFrame);
  try {
    (void)Calibrate(spec, {cut}, {}, {});
    ADD_FAILURE() << "no error";
  } catch (const core::UserError& e) {
    EXPECT_NE(std::string(e.what()).find(cut.source + ": "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("tactile frames"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace omniumi::calib
