#include "tasks/ink.h"

#include <algorithm>
#include <cmath>

#include "core/status.h"

namespace omniumi::tasks {

InkBoard::InkBoard(const Spec& spec) : spec_(spec) {
  if (!(spec.cell > 0.0 && spec.width > 0.0 && spec.height > 0.0 && spec.p_min >= 0.0 &&
        spec.wear_to_erase > 0.0))
    throw core::UserError("ink board: sizes and wear threshold must be positive");
  nx_ = static_cast<int>(std::ceil(spec.width / spec.cell));
  ny_ = static_cast<int>(std::ceil(spec.height / spec.cell));
  cells_.resize(static_cast<size_t>(nx_) * static_cast<size_t>(ny_));
}

void InkBoard::DrawStroke(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double half_width) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = std::max(ab.squaredNorm(), 1e-18);
  for (int iy = 0; iy < ny_; ++iy) {
    for (int ix = 0; ix < nx_; ++ix) {
      const Eigen::Vector2d p((ix + 0.5) * spec_.cell, (iy + 0.5) * spec_.cell);
      const double s = std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
      if ((p - (a + s * ab)).norm() > half_width) continue;
      Cell& c = cell(ix, iy);
      if (!c.ink) {
        c.ink = true;
        c.wear = 0.0;
        ++inked_;
        ++initial_;
      }
    }
  }
}

void InkBoard::Wipe(const Eigen::Vector2d& center, double yaw, double hx, double hy, double force,
                    double ds, const Eigen::Vector2d& cop) {
  if (!(force > 0.0 && ds > 0.0 && hx > 0.0 && hy > 0.0)) return;
  // p(u, v) = p0 (1 + gu u + gv v): the first moments of the linear field put its centre at cop.
  const double p0 = force / (4.0 * hx * hy);
  const double gu = 3.0 * cop.x() / (hx * hx), gv = 3.0 * cop.y() / (hy * hy);
  if (p0 * (1.0 + std::abs(gu) * hx + std::abs(gv) * hy) <= spec_.p_min) return;
  const double c = std::cos(yaw), s = std::sin(yaw);
  const double rx = std::abs(c) * hx + std::abs(s) * hy, ry = std::abs(s) * hx + std::abs(c) * hy;
  const int x0 = std::max(0, static_cast<int>(std::floor((center.x() - rx) / spec_.cell)));
  const int x1 = std::min(nx_ - 1, static_cast<int>(std::floor((center.x() + rx) / spec_.cell)));
  const int y0 = std::max(0, static_cast<int>(std::floor((center.y() - ry) / spec_.cell)));
  const int y1 = std::min(ny_ - 1, static_cast<int>(std::floor((center.y() + ry) / spec_.cell)));
  for (int iy = y0; iy <= y1; ++iy) {
    for (int ix = x0; ix <= x1; ++ix) {
      Cell& cl = cell(ix, iy);
      if (!cl.ink) continue;
      const Eigen::Vector2d d =
          Eigen::Vector2d((ix + 0.5) * spec_.cell, (iy + 0.5) * spec_.cell) - center;
      const double u = c * d.x() + s * d.y(), v = -s * d.x() + c * d.y();
      if (std::abs(u) > hx || std::abs(v) > hy) continue;
      const double p = p0 * (1.0 + gu * u + gv * v);
      if (p <= spec_.p_min) continue;
      cl.wear += (p - spec_.p_min) * ds;
      if (cl.wear >= spec_.wear_to_erase) {
        cl.ink = false;
        --inked_;
      }
    }
  }
}

double InkBoard::residual_fraction() const {
  return initial_ > 0 ? static_cast<double>(inked_) / static_cast<double>(initial_) : 0.0;
}

}  // namespace omniumi::tasks
