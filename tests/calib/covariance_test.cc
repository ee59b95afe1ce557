// The sandwich covariance of calib/covariance.h on least-squares problems whose answer is known:
// a line fitted to AR(1) noise, whose estimates' spread over many draws is what the covariance
// must predict, and white noise, for which it is the textbook sigma^2 (J'J)^-1.
#include "calib/covariance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "core/rng.h"

namespace omniumi::calib {
namespace {

struct Problem {
  Eigen::MatrixXd J;  // d r / d (intercept, slope)
  RowGroups groups;
};

// Two segments of n samples of one stream; the regressor a slow sine.
Problem Line(int n) {
  Problem p;
  p.J.resize(2 * n, 2);
  for (int i = 0; i < 2 * n; ++i) {
    p.J(i, 0) = -1.0;
    p.J(i, 1) = -std::sin(2.0 * std::numbers::pi * (i % n) / 500.0);
    p.groups.stream.push_back(0);
    p.groups.segment.push_back(i / n);
  }
  return p;
}

// AR(1) noise of unit variance, each segment started from its stationary law.
Eigen::VectorXd Ar1(core::Rng& rng, int n, int segments, double phi) {
  Eigen::VectorXd e(n * segments);
  const double innovation = std::sqrt(1.0 - phi * phi);
  for (int s = 0; s < segments; ++s) {
    double x = rng.Normal();
    for (int i = 0; i < n; ++i) {
      if (i > 0) x = phi * x + innovation * rng.Normal();
      e[s * n + i] = x;
    }
  }
  return e;
}

// The least-squares fit of y = a + b x: its estimate and the residual it leaves.
Eigen::Vector2d Fit(const Problem& p, const Eigen::VectorXd& y, Eigen::VectorXd* r) {
  const Eigen::MatrixXd X = -p.J;
  const Eigen::Vector2d u = (X.transpose() * X).ldlt().solve(X.transpose() * y);
  *r = y - X * u;
  return u;
}

TEST(SandwichCovariance, PredictsTheSpreadOfALineFittedToCorrelatedNoise) {
  constexpr int kN = 3000, kDraws = 400;
  constexpr double kPhi = 0.9;  // tau = (1 + phi) / (1 - phi) = 19 samples
  const Problem p = Line(kN);
  core::Rng rng(7);
  Eigen::Vector2d sum = Eigen::Vector2d::Zero(), sum2 = Eigen::Vector2d::Zero(),
                  se = Eigen::Vector2d::Zero(), se_white = Eigen::Vector2d::Zero();
  double tau = 0.0;
  for (int d = 0; d < kDraws; ++d) {
    Eigen::VectorXd r;
    const Eigen::Vector2d u = Fit(p, Ar1(rng, kN, 2, kPhi), &r);
    sum += u;
    sum2 += u.cwiseProduct(u);
    const Covariance c = SandwichCovariance(p.J, r, p.groups, 1);
    se += c.cov.diagonal().cwiseSqrt();
    tau += c.tau[0];
    // The covariance that counts every residual as independent.
    const Eigen::MatrixXd white =
        (p.J.transpose() * p.J).inverse() * r.squaredNorm() / static_cast<double>(r.size());
    se_white += white.diagonal().cwiseSqrt();
  }
  const Eigen::Vector2d mean = sum / kDraws;
  const Eigen::Vector2d spread = (sum2 / kDraws - mean.cwiseProduct(mean)).cwiseSqrt();
  se /= kDraws;
  se_white /= kDraws;
  tau /= kDraws;
  EXPECT_NEAR(tau, (1 + kPhi) / (1 - kPhi), 2.0);
  for (int k = 0; k < 2; ++k) {
    std::printf("parameter %d: spread %.4g, sandwich SE %.4g (%.3f x), white SE %.4g (%.3f x)\n", k,
                spread[k], se[k], se[k] / spread[k], se_white[k], se_white[k] / spread[k]);
    // The spread over 400 draws is known to about 4 %, the batch means' bias is about 5 %.
    EXPECT_NEAR(se[k] / spread[k], 1.0, 0.15) << "parameter " << k;
    // The independent-sample covariance is about sqrt(19) too small: the test sees the
    // correlation.
    EXPECT_LT(se_white[k] / spread[k], 0.35) << "parameter " << k;
  }
}

TEST(SandwichCovariance, IsTheTextbookCovarianceForWhiteNoise) {
  constexpr int kN = 6000;
  const Problem p = Line(kN);
  core::Rng rng(11);
  Eigen::VectorXd r;
  Fit(p, 0.3 * Ar1(rng, kN, 2, 0.0), &r);
  const Covariance c = SandwichCovariance(p.J, r, p.groups, 1);
  EXPECT_NEAR(c.tau[0], 1.0, 0.15);
  const Eigen::MatrixXd textbook =
      (p.J.transpose() * p.J).inverse() * r.squaredNorm() / static_cast<double>(r.size());
  for (int k = 0; k < 2; ++k)
    EXPECT_NEAR(std::sqrt(c.cov(k, k) / textbook(k, k)), 1.0, 0.1) << "parameter " << k;
}

TEST(SandwichCovariance, CountsEachStreamsOwnCorrelation) {
  // Stream 0 white, stream 1 correlated over 39 samples: the times come apart. The estimate's
  // relative spread is about sqrt(2 (2 M + 1) / n) with the window M ~ 5 tau (Sokal): 9 % here.
  constexpr int kN = 100000;
  core::Rng rng(3);
  const Eigen::VectorXd white = Ar1(rng, kN, 1, 0.0), slow = Ar1(rng, kN, 1, 0.95);
  Eigen::VectorXd r(2 * kN);
  r << white, slow;
  RowGroups g;
  for (int i = 0; i < 2 * kN; ++i) {
    g.stream.push_back(i / kN);
    g.segment.push_back(i / kN);
  }
  const std::vector<double> tau = AutocorrelationTimes(r, g, 3);
  ASSERT_EQ(tau.size(), 3u);
  EXPECT_NEAR(tau[0], 1.0, 0.2);
  EXPECT_NEAR(tau[1], 39.0, 10.0);
  EXPECT_EQ(tau[2], 0.0);  // no rows
}

TEST(SandwichCovariance, ABiasIsCorrelatedOverItsWholeSegment) {
  const Problem p = Line(1000);
  const Eigen::VectorXd r = Eigen::VectorXd::Constant(2000, 0.01);
  const Covariance c = SandwichCovariance(p.J, r, p.groups, 1);
  EXPECT_EQ(c.tau[0], 1000.0);
  // Each segment then counts as one sample: B is the sum of its scores' outer products.
  Eigen::Matrix2d B = Eigen::Matrix2d::Zero();
  for (int s = 0; s < 2; ++s) {
    const Eigen::Vector2d w =
        p.J.middleRows(s * 1000, 1000).transpose() * r.segment(s * 1000, 1000);
    B += w * w.transpose();
  }
  const Eigen::Matrix2d Ai = (p.J.transpose() * p.J).inverse();
  EXPECT_TRUE(c.cov.isApprox(Ai * B * Ai, 1e-9));
}

TEST(SandwichCovariance, AParameterTheResidualsDoNotSeeIsUnknown) {
  Problem p = Line(1000);
  p.J.conservativeResize(Eigen::NoChange, 3);
  p.J.col(2).setZero();
  core::Rng rng(5);
  Eigen::VectorXd r;
  Fit(Line(1000), Ar1(rng, 1000, 2, 0.5), &r);
  const Covariance c = SandwichCovariance(p.J, r, p.groups, 1);
  EXPECT_GE(c.cov(2, 2), 1e17);
  EXPECT_LT(c.cov(0, 0), 1.0);
  EXPECT_LT(c.cov(1, 1), 1.0);
}

}  // namespace
}  // namespace omniumi::calib
