// One 1 kHz sensor tick of the hardware-shared sensing code: wrench compensation (gravity model,
// sensor-to-TCP transform, 6-axis Butterworth) and grasp force from motor current. Target: far
// below 20 us so it fits a hardware loop next to the controller.
#include <benchmark/benchmark.h>

#include <numbers>

#include "core/rotation.h"
#include "sensors/grasp_force.h"
#include "sensors/wrench.h"

namespace omniumi {
namespace {

void BM_SensorTick(benchmark::State& st) {
  sensors::WrenchCompensator::Spec spec;
  spec.payload.mass = 0.646;
  spec.payload.com << 0, 0, 0.043;
  spec.T_sensor_ee.translation() << 0, 0, 0.105;
  spec.T_sensor_ee.linear() = core::ExpSO3({0, 0, -std::numbers::pi / 6});
  sensors::WrenchCompensator comp(spec);
  sensors::GraspForceEstimator grasp({});
  const Eigen::Matrix3d R = core::ExpSO3({0.3, -0.2, 0.1});
  core::Vector6d raw = sensors::PayloadWrench(spec.payload, R, spec.g_world), out;
  double f = 0, i = 0.5;
  for (auto _ : st) {
    raw[2] += 1e-6;
    benchmark::DoNotOptimize(comp.Update(R, raw, &out));
    benchmark::DoNotOptimize(grasp.Update(i += 1e-6, 0.1, &f));
  }
}
BENCHMARK(BM_SensorTick);

}  // namespace
}  // namespace omniumi
