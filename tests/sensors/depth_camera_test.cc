#include "sensors/depth_camera.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "common/alloc_counter.h"

namespace omniumi::sensors {
namespace {

std::vector<float> Flat(int w, int h, float z) {
  return std::vector<float>(static_cast<size_t>(w * h), z);
}

double Rms(const std::vector<float>& a, float z) {
  double s = 0;
  for (float v : a) s += (v - z) * (v - z);
  return std::sqrt(s / static_cast<double>(a.size()));
}

TEST(DepthNoise, StdGrowsWithTheSquareOfDepth) {
  DepthNoiseSpec spec;
  DepthNoiseModel model(spec, 7, 0);
  std::vector<float> out(100 * 100);
  model.Apply(Flat(100, 100, 1.0f).data(), out.data(), 100, 100);
  const double at1 = Rms(out, 1.0f);
  model.Apply(Flat(100, 100, 2.0f).data(), out.data(), 100, 100);
  const double at2 = Rms(out, 2.0f);
  EXPECT_NEAR(at1, spec.sigma_at_1m, 0.1 * spec.sigma_at_1m);
  EXPECT_NEAR(at2 / at1, 4.0, 0.3);
}

TEST(DepthNoise, OutOfRangeAndEdgesReadZero) {
  DepthNoiseSpec spec;
  DepthNoiseModel model(spec, 7, 0);
  // Left half 0.5 m, right half 1.5 m, one pixel too near and one too far.
  const int w = 10, h = 4;
  std::vector<float> in(static_cast<size_t>(w * h)), out(in.size());
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) in[static_cast<size_t>(r * w + c)] = c < 5 ? 0.5f : 1.5f;
  in[0] = 0.05f;
  in[static_cast<size_t>(w * h - 1)] = 5.0f;
  model.Apply(in.data(), out.data(), w, h);
  EXPECT_EQ(out[0], 0.0f);
  EXPECT_EQ(out[static_cast<size_t>(w * h - 1)], 0.0f);
  for (int r = 0; r < h; ++r) {
    EXPECT_EQ(out[static_cast<size_t>(r * w + 4)], 0.0f) << "edge, row " << r;
    EXPECT_EQ(out[static_cast<size_t>(r * w + 5)], 0.0f) << "edge, row " << r;
    EXPECT_NEAR(out[static_cast<size_t>(r * w + 2)], 0.5f, 0.01f);
  }
}

TEST(DepthNoise, SwitchedOffPassesDepthThroughWithinRange) {
  DepthNoiseSpec spec;
  spec.enabled = false;
  DepthNoiseModel model(spec, 7, 0);
  std::vector<float> in{0.05f, 0.5f, 1.5f, 2.9f, 3.5f}, out(5);
  model.Apply(in.data(), out.data(), 5, 1);
  EXPECT_EQ(out, (std::vector<float>{0.0f, 0.5f, 1.5f, 2.9f, 0.0f}));
}

TEST(DepthNoise, SeededAndAllocationFree) {
  DepthNoiseSpec spec;
  DepthNoiseModel a(spec, 3, 1), b(spec, 3, 1), c(spec, 3, 2);
  const auto in = Flat(64, 48, 1.2f);
  std::vector<float> oa(in.size()), ob(in.size()), oc(in.size());
  const long before = testing::AllocationCount();
  a.Apply(in.data(), oa.data(), 64, 48);
  EXPECT_EQ(testing::AllocationCount(), before);
  b.Apply(in.data(), ob.data(), 64, 48);
  c.Apply(in.data(), oc.data(), 64, 48);
  EXPECT_EQ(oa, ob);
  EXPECT_NE(oa, oc);
}

// The noise residuals of a flat 1 m image, over four frames, are N(0, sigma^2): moments and a
// Kolmogorov-Smirnov distance below the 0.1 % critical value.
TEST(DepthNoise, ResidualsAreNormalWithTheModelsSigma) {
  DepthNoiseSpec spec;
  DepthNoiseModel model(spec, 11, 2);
  const int w = 320, h = 240;
  const auto in = Flat(w, h, 1.0f);
  std::vector<float> out(in.size());
  std::vector<double> r;
  for (int f = 0; f < 4; ++f) {
    model.Apply(in.data(), out.data(), w, h);
    for (float v : out) r.push_back((v - 1.0) / spec.sigma_at_1m);
  }
  const auto n = static_cast<double>(r.size());
  double s1 = 0, s2 = 0, s3 = 0, s4 = 0;
  for (double v : r) s1 += v, s2 += v * v, s3 += v * v * v, s4 += v * v * v * v;
  EXPECT_NEAR(s1 / n, 0.0, 4.0 / std::sqrt(n));
  EXPECT_NEAR(s2 / n, 1.0, 0.015);
  EXPECT_NEAR(s3 / n, 0.0, 0.03);
  EXPECT_NEAR(s4 / n, 3.0, 0.08);
  std::sort(r.begin(), r.end());
  double ks = 0.0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    const double f = 0.5 * std::erfc(-r[i] / std::sqrt(2.0));
    ks = std::max({ks, std::abs(f - static_cast<double>(i) / n),
                   std::abs(f - static_cast<double>(i + 1) / n)});
  }
  EXPECT_LT(ks, 1.95 / std::sqrt(n)) << "KS distance " << ks;
}

// Frame n's noise is frame n's whichever frames were drawn before it (lazy rendering).
TEST(DepthNoise, EachFrameHasItsOwnStream) {
  DepthNoiseSpec spec;
  const auto in = Flat(40, 30, 1.5f);
  std::vector<float> seq(in.size()), direct(in.size()), other(in.size());
  DepthNoiseModel a(spec, 5, 0), b(spec, 5, 0);
  for (int f = 0; f <= 6; ++f) a.Apply(in.data(), seq.data(), 40, 30);
  b.Apply(in.data(), direct.data(), 40, 30, 6);
  EXPECT_EQ(seq, direct);
  b.Apply(in.data(), other.data(), 40, 30, 5);
  EXPECT_NE(other, direct);
}

}  // namespace
}  // namespace omniumi::sensors
