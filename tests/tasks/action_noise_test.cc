#include "tasks/action_noise.h"

#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

namespace omniumi::tasks {
namespace {

ActionNoiseConfig Config() {
  ActionNoiseConfig c;
  c.pos_sigma_m = 0.004;
  c.rot_sigma_rad = 0.02;
  c.width_sigma_m = 0.001;
  c.tau_s = 0.5;
  c.seed = 3;
  return c;
}

TEST(ActionNoise, OffByDefaultAndTheLabelIsUntouched) {
  EXPECT_FALSE(ActionNoiseConfig{}.enabled());
  EXPECT_TRUE(Config().enabled());
  ActionNoise n(Config(), 7, 10.0);
  const Action a;
  const Action before = a;
  (void)n.Apply(a);
  EXPECT_EQ(a.ToArray(), before.ToArray());
}

TEST(ActionNoise, OffsetsHaveTheirSigmaAndCorrelationTime) {
  ActionNoise n(Config(), 11, 10.0);
  Action a;
  a.w_g = 0.05;
  std::vector<double> x, w;
  for (int i = 0; i < 20000; ++i) {
    const Action e = n.Apply(a);
    x.push_back(e.d.x());
    w.push_back(e.w_g - a.w_g);
    EXPECT_EQ(CheckAction(e), "");
  }
  const auto stats = [](const std::vector<double>& v, int lag) {
    double m = 0, s = 0, c = 0;
    for (double q : v) m += q;
    m /= static_cast<double>(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) s += (v[i] - m) * (v[i] - m);
    for (std::size_t i = static_cast<std::size_t>(lag); i < v.size(); ++i)
      c += (v[i] - m) * (v[i - static_cast<std::size_t>(lag)] - m);
    return std::pair{std::sqrt(s / static_cast<double>(v.size())), c / s};
  };
  const auto [sx, rx] = stats(x, 5);  // 5 periods = 0.5 s = tau: correlation exp(-1)
  EXPECT_NEAR(sx, 0.004, 0.0006);
  EXPECT_NEAR(rx, std::exp(-1.0), 0.06);
  const auto [sw, rw] = stats(w, 1);
  EXPECT_NEAR(sw, 0.001, 0.00015);
  EXPECT_NEAR(rw, std::exp(-0.2), 0.05);
}

TEST(ActionNoise, SameSeedsSameNoiseAndOtherEpisodesOtherNoise) {
  ActionNoise a(Config(), 5, 10.0), b(Config(), 5, 10.0), c(Config(), 6, 10.0);
  const Action act;
  bool differs = false;
  for (int i = 0; i < 50; ++i) {
    const auto ea = a.Apply(act).ToArray(), eb = b.Apply(act).ToArray();
    EXPECT_EQ(ea, eb);
    differs = differs || ea != c.Apply(act).ToArray();
  }
  EXPECT_TRUE(differs);
}

TEST(ActionNoise, WidthStaysInTheGrippersRangeAndRotationsStayRotations) {
  ActionNoiseConfig cfg = Config();
  cfg.width_sigma_m = 0.05;
  cfg.rot_sigma_rad = 0.5;
  ActionNoise n(cfg, 1, 10.0);
  Action a;
  a.w_g = 0.099;
  for (int i = 0; i < 2000; ++i) {
    const Action e = n.Apply(a);
    ASSERT_GE(e.w_g, 0.0);
    ASSERT_LE(e.w_g, 0.1);
    const Eigen::Matrix3d R = core::FromRot6d(e.r6d);
    ASSERT_NEAR((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-9);
    ASSERT_NEAR(R.determinant(), 1.0, 1e-9);
  }
}

TEST(ActionNoise, BadConfigsAreNamed) {
  ActionNoiseConfig c = Config();
  EXPECT_EQ(c.Check(), "");
  c.pos_sigma_m = -1.0;
  EXPECT_NE(c.Check().find("position sigma"), std::string::npos);
  c = Config();
  c.width_sigma_m = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(c.Check().find("width sigma"), std::string::npos);
  c = Config();
  c.tau_s = 0.0;
  EXPECT_NE(c.Check().find("correlation time"), std::string::npos);
}

}  // namespace
}  // namespace omniumi::tasks
