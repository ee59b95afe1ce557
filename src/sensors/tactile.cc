#include "sensors/tactile.h"

#include <unistd.h>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "core/atomic_file.h"

namespace omniumi::sensors {

ElasticMarkerModel::ElasticMarkerModel(const Spec& spec) : spec_(spec) {
  if (!(spec.width > 0) || !(spec.height > 0) || !(spec.depth > 0) || !(spec.youngs_modulus > 0) ||
      !(spec.poisson >= 0 && spec.poisson < 0.5)) {
    throw core::UserError(
        "tactile model: width, height, depth, youngs_modulus must be > 0 and "
        "poisson in [0, 0.5)");
  }
  for (int r = 0; r < kMarkerRows; ++r) {
    for (int c = 0; c < kMarkerCols; ++c) {
      markers_[static_cast<size_t>(r * kMarkerCols + c)] = {
          spec.width * (static_cast<double>(c) / (kMarkerCols - 1) - 0.5),
          spec.height * (static_cast<double>(r) / (kMarkerRows - 1) - 0.5)};
    }
  }
}

void ElasticMarkerModel::Compute(const PadLoad* loads, int n, MarkerField* dm,
                                 MarkerDepth* depth) const {
  dm->setZero();
  if (depth) depth->setZero();
  const double nu = spec_.poisson, h = spec_.depth;
  const double k = (1.0 + nu) / (2.0 * std::numbers::pi * spec_.youngs_modulus);
  for (int i = 0; i < n; ++i) {
    const PadLoad& l = loads[i];
    const double P = -l.force.z();  // pressing load
    for (int mk = 0; mk < kMarkers; ++mk) {
      const Eigen::Vector2d d = markers_[static_cast<size_t>(mk)] - l.position;
      const double r2 = d.squaredNorm(), R = std::sqrt(r2 + h * h), Rh = R + h;
      Eigen::Vector2d u = Eigen::Vector2d::Zero();
      // Boussinesq (normal load): radial, outward for nu near 0.5.
      if (r2 > 0.0) {
        const double r = std::sqrt(r2);
        const double ur = k * P * (r * h / (R * R * R) - (1.0 - 2.0 * nu) * r / (R * Rh));
        u += ur * d / r;
      }
      // Cerruti (tangential loads along x and y).
      const double x = d.x(), y = d.y();
      const double a = k / R, b = 1.0 - 2.0 * nu;
      const double qx = l.force.x(), qy = l.force.y();
      u.x() += a * qx * (1.0 + x * x / (R * R) + b * (R / Rh - x * x / (Rh * Rh)));
      u.y() += a * qx * (x * y / (R * R) - b * x * y / (Rh * Rh));
      u.y() += a * qy * (1.0 + y * y / (R * R) + b * (R / Rh - y * y / (Rh * Rh)));
      u.x() += a * qy * (x * y / (R * R) - b * x * y / (Rh * Rh));
      dm->segment<2>(2 * mk) += u;
      if (depth) (*depth)[mk] += k * P / R * (2.0 * (1.0 - nu) + h * h / (R * R));
    }
  }
}

TactileSummary TactileSummarizer::Update(double t, const MarkerField& dm) {
  TactileSummary s;
  s.norm = dm.norm();
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (int i = 0; i < kMarkers; ++i) mean += dm.segment<2>(2 * i);
  s.shear = mean / kMarkers;
  // Centre of action: markers weighted by their displacement magnitude beyond the mean.
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double wsum = 0.0;
  for (int i = 0; i < kMarkers; ++i) {
    const double w = (dm.segment<2>(2 * i) - s.shear).norm();
    centre += w * model_.markers()[static_cast<size_t>(i)];
    wsum += w;
  }
  if (wsum > 0.0) centre /= wsum;
  double spread = 0.0;
  for (int i = 0; i < kMarkers; ++i) {
    const Eigen::Vector2d r = model_.markers()[static_cast<size_t>(i)] - centre;
    const double rn = r.norm();
    if (rn > 1e-9) spread += (dm.segment<2>(2 * i) - s.shear).dot(r / rn);
  }
  s.spread = spread / kMarkers;
  if (t_prev_ >= 0.0 && t > t_prev_) s.rate = (dm - prev_).norm() / (t - t_prev_);
  s.slip = s.norm > spec_.min_norm && s.rate > spec_.slip_rate;
  prev_ = dm;
  t_prev_ = t;
  return s;
}

TactilePca TactilePca::Fit(const Eigen::MatrixXd& samples, int dims) {
  if (samples.cols() != kMarkerDims) {
    throw core::UserError("tactile PCA: samples must have 126 columns, got " +
                          std::to_string(samples.cols()));
  }
  if (dims < 1 || dims > kMarkerDims || samples.rows() <= dims) {
    throw core::UserError("tactile PCA: need 1 <= dims <= 126 and more samples than dims (dims " +
                          std::to_string(dims) + ", samples " + std::to_string(samples.rows()) +
                          ")");
  }
  TactilePca p;
  p.mean_ = samples.colwise().mean().transpose();
  const Eigen::MatrixXd X = samples.rowwise() - p.mean_.transpose();
  const Eigen::MatrixXd C = (X.transpose() * X) / static_cast<double>(samples.rows() - 1);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(C);
  p.components_.resize(kMarkerDims, dims);
  p.variance_.resize(dims);
  for (int i = 0; i < dims; ++i) {  // eigenvalues ascend: take from the end
    p.components_.col(i) = eig.eigenvectors().col(kMarkerDims - 1 - i);
    // Sign convention: largest-magnitude entry positive, so refits are comparable.
    Eigen::Index at = 0;
    p.components_.col(i).cwiseAbs().maxCoeff(&at);
    if (p.components_(at, i) < 0) p.components_.col(i) *= -1.0;
    p.variance_[i] = eig.eigenvalues()[kMarkerDims - 1 - i];
  }
  return p;
}

void TactilePca::Save(const std::string& path) const {
  // A failed write or rename (`path` a directory, say) leaves neither a temporary nor a part.
  core::WriteAtomically(path, path, [&](const std::string& tmp) {
    std::ofstream os(tmp);
    os.precision(17);
    os << "omniumi-tactile-pca 1 " << kMarkerDims << ' ' << dims() << '\n';
    for (int i = 0; i < kMarkerDims; ++i) os << mean_[i] << (i + 1 < kMarkerDims ? ' ' : '\n');
    for (int c = 0; c < dims(); ++c) {
      for (int i = 0; i < kMarkerDims; ++i)
        os << components_(i, c) << (i + 1 < kMarkerDims ? ' ' : '\n');
    }
    for (int c = 0; c < dims(); ++c) os << variance_[c] << (c + 1 < dims() ? ' ' : '\n');
    os.close();
    if (!os) throw core::UserError(path + ": cannot write the tactile PCA file");
  });
}

TactilePca TactilePca::Load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw core::UserError(path + ": cannot open tactile PCA file");
  std::string magic;
  int version = 0, in_dims = 0, dims = 0;
  in >> magic >> version >> in_dims >> dims;
  if (magic != "omniumi-tactile-pca" || version != 1) {
    throw core::UserError(
        path + ": not an omniumi tactile PCA file (expected header 'omniumi-tactile-pca 1')");
  }
  if (in_dims != kMarkerDims || dims < 1 || dims > kMarkerDims) {
    throw core::UserError(path + ": bad dimensions " + std::to_string(in_dims) + " x " +
                          std::to_string(dims));
  }
  TactilePca p;
  p.components_.resize(kMarkerDims, dims);
  p.variance_.resize(dims);
  for (int i = 0; i < kMarkerDims; ++i) in >> p.mean_[i];
  for (int c = 0; c < dims; ++c) {
    for (int i = 0; i < kMarkerDims; ++i) in >> p.components_(i, c);
  }
  for (int c = 0; c < dims; ++c) in >> p.variance_[c];
  if (!in || !p.components_.allFinite() || !p.mean_.allFinite()) {
    throw core::UserError(path + ": truncated or non-numeric tactile PCA file");
  }
  return p;
}

void TactilePca::Encode(const MarkerField& dm, Eigen::VectorXd* z) const {
  z->noalias() = components_.transpose() * (dm - mean_);
}

MarkerField TactilePca::Decode(const Eigen::VectorXd& z) const { return mean_ + components_ * z; }

}  // namespace omniumi::sensors
