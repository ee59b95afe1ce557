#include "calib/covariance.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace omniumi::calib {
namespace {

struct Range {
  Eigen::Index begin = 0, end = 0;
  int stream = 0;
};

// The segments as row ranges, in row order.
std::vector<Range> Segments(const RowGroups& g, Eigen::Index rows) {
  std::vector<Range> out;
  for (Eigen::Index i = 0; i < rows; ++i) {
    const auto ii = static_cast<std::size_t>(i);
    if (i == 0 || g.segment[ii] != g.segment[ii - 1]) out.push_back({i, i, g.stream[ii]});
    out.back().end = i + 1;
  }
  return out;
}

}  // namespace

std::vector<double> AutocorrelationTimes(const Eigen::VectorXd& r, const RowGroups& g,
                                         int streams) {
  const std::vector<Range> segments = Segments(g, r.size());
  std::vector<double> tau(static_cast<std::size_t>(streams), 0.0);
  for (int k = 0; k < streams; ++k) {
    std::vector<const Range*> mine;
    Eigen::Index longest = 0;
    for (const Range& s : segments)
      if (s.stream == k) {
        mine.push_back(&s);
        longest = std::max(longest, s.end - s.begin);
      }
    // The autocovariance at lag l, pooled over the stream's segments (pairs within one segment).
    const auto autocov = [&](Eigen::Index l) {
      double sum = 0.0;
      long pairs = 0;
      for (const Range* s : mine)
        for (Eigen::Index i = s->begin; i + l < s->end; ++i) {
          sum += r[i] * r[i + l];
          ++pairs;
        }
      return pairs > 0 ? sum / static_cast<double>(pairs) : 0.0;
    };
    const double c0 = autocov(0);
    if (mine.empty() || !(c0 > 0.0)) continue;
    double t = 1.0;
    Eigen::Index m = 1;
    for (; m < longest; ++m) {
      t += 2.0 * autocov(m) / c0;
      if (static_cast<double>(m) >= 5.0 * t) break;
    }
    tau[static_cast<std::size_t>(k)] =
        m >= longest ? static_cast<double>(longest) : std::max(t, 1.0);
  }
  return tau;
}

Covariance SandwichCovariance(const Eigen::MatrixXd& J, const Eigen::VectorXd& r,
                              const RowGroups& g, int streams) {
  Covariance out;
  out.tau = AutocorrelationTimes(r, g, streams);
  const Eigen::Index p = J.cols();
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(p, p);
  Eigen::MatrixXd prefix;
  for (const Range& s : Segments(g, r.size())) {
    const Eigen::Index n = s.end - s.begin;
    const double tau = out.tau[static_cast<std::size_t>(s.stream)];
    const Eigen::Index b = std::clamp(
        static_cast<Eigen::Index>(std::ceil(5.0 * std::max(tau, 1.0))), Eigen::Index{1}, n);
    // prefix.col(t): the sum of the segment's first t scores.
    prefix.setZero(p, n + 1);
    for (Eigen::Index i = 0; i < n; ++i)
      prefix.col(i + 1) = prefix.col(i) + J.row(s.begin + i).transpose() * r[s.begin + i];
    Eigen::MatrixXd seg = Eigen::MatrixXd::Zero(p, p);
    for (Eigen::Index t = 0; t + b <= n; ++t) {
      const Eigen::VectorXd w = prefix.col(t + b) - prefix.col(t);
      seg.noalias() += w * w.transpose();
    }
    B += seg * (static_cast<double>(n) / (static_cast<double>(b) * static_cast<double>(n - b + 1)));
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeThinV);
  const Eigen::VectorXd sv = svd.singularValues();
  const Eigen::MatrixXd& V = svd.matrixV();
  Eigen::MatrixXd C = V.transpose() * B * V;  // B in the singular directions
  const auto seen = [&](Eigen::Index i) { return sv[i] > 1e-9 * std::max(sv[0], 1e-300); };
  for (Eigen::Index i = 0; i < sv.size(); ++i) {
    for (Eigen::Index j = 0; j < sv.size(); ++j)
      C(i, j) = seen(i) && seen(j) ? C(i, j) / (sv[i] * sv[i] * sv[j] * sv[j]) : 0.0;
    if (!seen(i)) C(i, i) = 1e18;
  }
  out.cov = V * C * V.transpose();
  return out;
}

}  // namespace omniumi::calib
