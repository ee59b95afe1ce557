#include "demo/signal_distance.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace omniumi::demo {

double Dtw(const std::vector<double>& a, const std::vector<double>& b, std::size_t window) {
  const std::size_t n = a.size(), m = b.size();
  if (n == 0 || m == 0) return n == m ? 0.0 : std::numeric_limits<double>::infinity();
  const std::size_t diff = n > m ? n - m : m - n;
  const std::size_t w = window == 0 ? std::max(n, m) : std::max(window, diff);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  // Two rows of (accumulated cost, path length); the path length breaks ties and normalises.
  std::vector<double> prev(m + 1, kInf), cur(m + 1, kInf);
  std::vector<std::size_t> prev_len(m + 1, 0), cur_len(m + 1, 0);
  prev[0] = 0.0;
  for (std::size_t i = 1; i <= n; ++i) {
    std::fill(cur.begin(), cur.end(), kInf);
    const std::size_t lo = i > w ? i - w : 1, hi = std::min(m, i + w);
    for (std::size_t j = lo; j <= hi; ++j) {
      const double c = std::abs(a[i - 1] - b[j - 1]);
      double best = prev[j - 1];
      std::size_t len = prev_len[j - 1];
      if (prev[j] < best) {
        best = prev[j];
        len = prev_len[j];
      }
      if (cur[j - 1] < best) {
        best = cur[j - 1];
        len = cur_len[j - 1];
      }
      cur[j] = best + c;
      cur_len[j] = len + 1;
    }
    std::swap(prev, cur);
    std::swap(prev_len, cur_len);
  }
  return prev[m] / static_cast<double>(std::max<std::size_t>(1, prev_len[m]));
}

double Rmse(const std::vector<double>& a, const std::vector<double>& b) {
  const std::size_t n = std::min(a.size(), b.size());
  if (n == 0) return 0.0;
  double s = 0.0;
  for (std::size_t i = 0; i < n; ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(s / static_cast<double>(n));
}

double Oscillation(const std::vector<double>& x, std::size_t window, std::size_t from,
                   std::size_t to) {
  to = std::min(to, x.size());
  if (from >= to || window == 0) return 0.0;
  const std::size_t h = window / 2;
  double s = 0.0;
  for (std::size_t i = from; i < to; ++i) {
    const std::size_t lo = i > h ? i - h : 0, hi = std::min(x.size(), i + h + 1);
    double mean = 0.0;
    for (std::size_t k = lo; k < hi; ++k) mean += x[k];
    mean /= static_cast<double>(hi - lo);
    s += (x[i] - mean) * (x[i] - mean);
  }
  return std::sqrt(s / static_cast<double>(to - from));
}

}  // namespace omniumi::demo
