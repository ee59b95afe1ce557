// The calibration's acceptance test (docs/calibration.md): logs recorded from a simulated device
// whose parameters were perturbed by hidden amounts (omniumi protocol --random-device: within
// +-30 % of the nominal twin, the F/T offset from the profile's spread) are fitted with the spec
// users run (benchmarks/calibrate/device.yaml, a smaller budget), and
// - every parameter the fit calls identifiable is within 5 % of the device's value (the F/T
//   offset: within 5 % of the profile's device-to-device spread);
// - the drift, too slow for 20 s of logs, is not called identifiable;
// - the model error (RMS above each stream's own noise) on held-out logs falls by 5x or more.
// Calibrate only ever sees the logs; the device stays here.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "calib/calibrate.h"
#include "calib/record_log.h"
#include "sim/scene.h"
#include "sim/sensor_models.h"

namespace omniumi::calib {
namespace {

using testing::Record;

TEST(CalibrationRecovery, FitsAHiddenDeviceAndItsHeldOutLogs) {
  const sim::TwinParams device = RandomDevice(20261222, 0.3);
  std::vector<Log> train, heldout;
  for (const auto& p : ProtocolNames()) {
    train.push_back(Record(p, 1, device, 101));
    heldout.push_back(Record(p, 2, device, 202));
  }
  CalibSpec spec = LoadCalibSpec(sim::DataDir() + "/benchmarks/calibrate/device.yaml");
  spec.budget = 50;
  CalibOptions opt;
  opt.threads = 2;
  const CalibResult r = Calibrate(spec, train, heldout, opt);

  std::printf("%s: objective %.6g -> %.6g, %zu evaluations\n", r.stop.c_str(), r.objective_initial,
              r.objective_best, r.history.size());
  const sim::SensorProfile profile = sim::LoadSensorProfile(sim::DefaultSensorProfilePath());
  int identifiable = 0;
  for (const auto& p : r.params) {
    const double truth = device.values.at(p.name);
    const bool bias = p.name.rfind("ft.bias_", 0) == 0;
    const double scale = bias ? (p.name.find("_Nm") != std::string::npos ? profile.ft.bias_torque
                                                                         : profile.ft.bias_force)
                              : std::abs(truth);
    const double err = std::abs(p.estimate - truth) / scale;
    std::printf("%-32s truth %12.6g estimate %12.6g error %6.2f%%  rel. SE %8.3g%%  %s\n",
                p.name.c_str(), truth, p.estimate, 100 * err, 100 * p.rel_se,
                p.identifiable ? "identifiable" : "not identifiable");
    if (p.identifiable) {
      ++identifiable;
      EXPECT_LE(err, 0.05) << p.name;
    }
    if (p.name.find("drift") != std::string::npos) {
      EXPECT_FALSE(p.identifiable) << p.name;
    }
  }
  EXPECT_EQ(identifiable, static_cast<int>(r.params.size()) - 2);  // all but the two drifts
  EXPECT_TRUE(r.fit_ok);
  for (const auto& s : r.streams) {
    const double before = s.ModelError(s.heldout_before), after = s.ModelError(s.heldout_after);
    std::printf("%-16s held-out model error %10.4g -> %10.4g\n", s.stream.c_str(), before, after);
    EXPECT_GE(s.logs_heldout, 1) << s.stream;
    EXPECT_GE(before, 5.0 * after) << s.stream;
  }
}

}  // namespace
}  // namespace omniumi::calib
