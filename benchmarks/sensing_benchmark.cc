// One 1 kHz sensor tick of the hardware-shared sensing code: wrench compensation (gravity model,
// sensor-to-TCP transform, 6-axis Butterworth) and grasp force from motor current. Target: far
// below 20 us so it fits a hardware loop next to the controller.
#include <benchmark/benchmark.h>

#include <numbers>
#include <vector>

#include "core/rng.h"
#include "core/rotation.h"
#include "sensors/depth_camera.h"
#include "sensors/grasp_force.h"
#include "sensors/tactile.h"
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

// Four contact points (the box-on-box maximum) and a 16-D encoder, for the tactile benchmarks.
struct TactileFixture {
  TactileFixture() {
    for (int i = 0; i < 4; ++i) {
      loads[i].position << 0.005 * (i % 2) - 0.0025, 0.008 * (i / 2) - 0.004;
      loads[i].force << 0.2, -0.1, -3.0;
    }
  }
  sensors::PadLoad loads[4];
  sensors::TactilePca pca =
      sensors::TactilePca::Fit(Eigen::MatrixXd::Random(200, sensors::kMarkerDims) * 1e-4, 16);
};

// The tactile model of one pad (4 contact points, the box-on-box maximum) plus its embedding; it
// runs at 30 Hz, so its share of a 1 kHz tick is this time / 33.
void BM_TactilePadUpdate(benchmark::State& st) {
  sensors::ElasticMarkerModel gel({});
  TactileFixture fx;
  sensors::PadLoad* loads = fx.loads;
  const sensors::TactilePca& pca = fx.pca;
  sensors::MarkerField dm;
  sensors::MarkerDepth depth;
  Eigen::VectorXd z(16);
  for (auto _ : st) {
    loads[0].force.z() -= 1e-6;
    gel.Compute(loads, 4, &dm, &depth);
    pca.Encode(dm, &z);
    benchmark::DoNotOptimize(z.data());
  }
}
BENCHMARK(BM_TactilePadUpdate);

// The budgeted figure: one 1 kHz tick of wrench compensation + F_int, plus both tactile pads
// (model + embedding) every 33rd tick as at 30 Hz, i.e. the tactile cost amortised. Target < 20 us.
void BM_SensorTickAmortized(benchmark::State& st) {
  sensors::WrenchCompensator::Spec spec;
  spec.payload.mass = 0.646;
  spec.payload.com << 0, 0, 0.043;
  sensors::WrenchCompensator comp(spec);
  sensors::GraspForceEstimator grasp({});
  sensors::ElasticMarkerModel gel({});
  TactileFixture fx;
  sensors::PadLoad* loads = fx.loads;
  const sensors::TactilePca& pca = fx.pca;
  sensors::MarkerField dm;
  sensors::MarkerDepth depth;
  Eigen::VectorXd z(16);
  const Eigen::Matrix3d R = core::ExpSO3({0.3, -0.2, 0.1});
  core::Vector6d raw = sensors::PayloadWrench(spec.payload, R, spec.g_world), out;
  double f = 0;
  long tick = 0;
  for (auto _ : st) {
    raw[2] += 1e-6;
    benchmark::DoNotOptimize(comp.Update(R, raw, &out));
    benchmark::DoNotOptimize(grasp.Update(0.5, 0.1, &f));
    if (tick++ % 33 == 0) {
      for (int pad = 0; pad < 2; ++pad) {
        gel.Compute(loads, 4, &dm, &depth);
        pca.Encode(dm, &z);
      }
      benchmark::DoNotOptimize(z.data());
    }
  }
}
BENCHMARK(BM_SensorTickAmortized);

// The depth noise of one 320 x 240 frame (the default profile's), against its baseline in the
// same run: the Box-Muller draws over mt19937_64 (core::Rng::Normal) the model used before, one
// per pixel, with the same range and edge logic left out (they cost the same in both).
constexpr int kDepthW = 320, kDepthH = 240;

void BM_DepthNoiseFrame(benchmark::State& st) {
  sensors::DepthNoiseModel model(sensors::DepthNoiseSpec{}, 1, 0);
  std::vector<float> in(kDepthW * kDepthH, 1.2f), out(in.size());
  for (int i = 0; i < kDepthW; ++i) in[static_cast<std::size_t>(i)] = 1.5f;  // an edge row
  for (auto _ : st) {
    model.Apply(in.data(), out.data(), kDepthW, kDepthH);
    benchmark::DoNotOptimize(out.data());
  }
  st.SetItemsProcessed(st.iterations() * kDepthW * kDepthH);
}
BENCHMARK(BM_DepthNoiseFrame);

void BM_DepthNoiseFrameBaselineBoxMuller(benchmark::State& st) {
  core::Rng rng(1, 0, "depth_noise");
  std::vector<float> in(kDepthW * kDepthH, 1.2f), out(in.size());
  for (auto _ : st) {
    for (std::size_t i = 0; i < in.size(); ++i) {
      const double z = in[i];
      out[i] = static_cast<float>(z + rng.Normal(0.0, 0.0036 * z * z));
    }
    benchmark::DoNotOptimize(out.data());
  }
  st.SetItemsProcessed(st.iterations() * kDepthW * kDepthH);
}
BENCHMARK(BM_DepthNoiseFrameBaselineBoxMuller);

}  // namespace
}  // namespace omniumi
