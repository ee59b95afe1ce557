#include "bench/stats.h"

#include <algorithm>
#include <cmath>

namespace omniumi::bench {

std::pair<double, double> Wilson(int k, int n, double z) {
  if (n <= 0) return {0.0, 0.0};
  const double nn = n, p = k / nn, z2 = z * z;
  const double d = 1.0 + z2 / nn;
  const double c = (p + z2 / (2.0 * nn)) / d;
  const double h = z * std::sqrt(p * (1.0 - p) / nn + z2 / (4.0 * nn * nn)) / d;
  return {std::max(0.0, c - h), std::min(1.0, c + h)};
}

std::pair<double, double> NewcombeDifference(int k1, int n1, int k0, int n0, double z) {
  if (n1 <= 0 || n0 <= 0) return {0.0, 0.0};
  const double p1 = static_cast<double>(k1) / n1, p0 = static_cast<double>(k0) / n0;
  const auto [l1, u1] = Wilson(k1, n1, z);
  const auto [l0, u0] = Wilson(k0, n0, z);
  const double d = p1 - p0;
  return {d - std::sqrt((p1 - l1) * (p1 - l1) + (u0 - p0) * (u0 - p0)),
          d + std::sqrt((u1 - p1) * (u1 - p1) + (p0 - l0) * (p0 - l0))};
}

namespace {
double LogChoose(int n, int k) {
  return std::lgamma(n + 1.0) - std::lgamma(k + 1.0) - std::lgamma(n - k + 1.0);
}
}  // namespace

double FisherLowerP(int k1, int n1, int k0, int n0) {
  if (n1 <= 0 || n0 <= 0) return 1.0;
  const int total = n1 + n0, succ = k1 + k0;
  const int lo = std::max(0, succ - n0);
  const double denom = LogChoose(total, n1);
  double p = 0.0;
  for (int x = lo; x <= k1; ++x)
    p += std::exp(LogChoose(succ, x) + LogChoose(total - succ, n1 - x) - denom);
  return std::min(1.0, p);
}

}  // namespace omniumi::bench
