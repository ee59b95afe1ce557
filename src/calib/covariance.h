#pragma once
// The covariance of a least-squares fit whose residuals are correlated in time (the
// identifiability of `omniumi calibrate`, docs/calibration.md).
//
// The Gauss-Newton covariance (J'J)^-1 sigma^2 counts every residual as an independent sample.
// A replayed twin's residual is not: the width an ideal encoder reads stays correlated over
// hundreds of samples or a whole log, the squeeze's is often one offset per log, and on the
// ctest's devices 2 and 3 that covariance put standard errors 6-220x below the errors
// (docs/calibration.md, "Identifiability"). The sandwich form
// A^+ B A^+ (A = J'J) with B the long-run covariance of the scores counts that correlation
// (Newey and West 1987; here by overlapping batch means, whose batch is set per stream by its
// measured integrated autocorrelation time).
#include <Eigen/Dense>
#include <vector>

namespace omniumi::calib {

// What each row of a residual vector is: its stream (0 .. streams - 1) and its segment, a run of
// consecutive samples of one stream of one log. The rows of a segment are contiguous and in
// time order.
struct RowGroups {
  std::vector<int> stream;
  std::vector<int> segment;
};

// The integrated autocorrelation time, in samples, of each stream's residual pooled over its
// segments: tau = 1 + 2 sum_{l=1..M} rho(l), with Sokal's automatic window (the smallest M with
// M >= 5 tau(M)), so 1 for white residuals. A residual that stays correlated over its whole
// segments (a bias) gets the longest segment's length. 0 for a stream with no rows or no
// variance.
std::vector<double> AutocorrelationTimes(const Eigen::VectorXd& r, const RowGroups& g, int streams);

struct Covariance {
  Eigen::MatrixXd cov;      // of the fitted parameters u
  std::vector<double> tau;  // AutocorrelationTimes of the residual, per stream
};

// The covariance of u where sum r(u)^2 was minimised (J = dr/du there): A^+ B A^+, A = J'J, B
// the long-run covariance of the scores s_i = J_i' r_i, summed over segments, each estimated by
// overlapping batch means: B_seg = n / (b (n - b + 1)) sum_t W_t W_t', W_t the sum of b
// consecutive scores, b = ceil(5 tau) of the segment's stream (at most its length n). For white
// residuals (b = 1) it is the heteroscedasticity-consistent covariance, for independent
// residuals of one variance sigma^2 (J'J)^-1. A direction of u that J does not see (a singular
// value below 1e-9 of the largest) gets variance 1e18, whatever B says.
Covariance SandwichCovariance(const Eigen::MatrixXd& J, const Eigen::VectorXd& r,
                              const RowGroups& g, int streams);

}  // namespace omniumi::calib
