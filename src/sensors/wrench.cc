#include "sensors/wrench.h"

#include <Eigen/QR>
#include <cmath>
#include <string>

namespace omniumi::sensors {

Vector6d PayloadWrench(const PayloadParams& p, const Eigen::Matrix3d& R_world_sensor,
                       const Eigen::Vector3d& g_world) {
  const Eigen::Vector3d f = p.mass * (R_world_sensor.transpose() * g_world);
  Vector6d w;
  w << f + p.force_bias, p.com.cross(f) + p.torque_bias;
  return w;
}

Vector6d TransformWrench(const Eigen::Isometry3d& T_sensor_ee, const Vector6d& w_sensor) {
  const Eigen::Matrix3d R_se = T_sensor_ee.linear();
  const Eigen::Vector3d p_se = T_sensor_ee.translation();
  const Eigen::Vector3d f = w_sensor.head<3>();
  // Moment about the EE origin: tau_ee = tau_s - p x f (sensor axes), then rotate to EE axes.
  const Eigen::Vector3d tau = w_sensor.tail<3>() - p_se.cross(f);
  Vector6d out;
  out << R_se.transpose() * f, R_se.transpose() * tau;
  return out;
}

void PayloadIdentifier::AddPose(const Eigen::Matrix3d& R_world_sensor, const Vector6d& w_raw) {
  const Eigen::Vector3d gs = R_world_sensor.transpose() * g_;
  // Unknowns x = [m, mc (3), b_f (3), b_t (3)].
  for (int k = 0; k < 3; ++k) {
    Eigen::Matrix<double, 1, 10> r = Eigen::Matrix<double, 1, 10>::Zero();
    r(0) = gs[k];
    r(4 + k) = 1.0;
    rows_.push_back(r);
    rhs_.push_back(w_raw[k]);
  }
  // tau = (m c) x gs + b_t = -[gs]x (m c) + b_t.
  const Eigen::Matrix3d S = -core::Skew(gs);
  for (int k = 0; k < 3; ++k) {
    Eigen::Matrix<double, 1, 10> r = Eigen::Matrix<double, 1, 10>::Zero();
    r.segment<3>(1) = S.row(k);
    r(7 + k) = 1.0;
    rows_.push_back(r);
    rhs_.push_back(w_raw[3 + k]);
  }
}

PayloadParams PayloadIdentifier::Solve() const {
  const auto n = static_cast<Eigen::Index>(rows_.size());
  if (n < 12) {
    throw core::UserError("payload identification: need at least 2 static poses, got " +
                          std::to_string(n / 6));
  }
  Eigen::MatrixXd A(n, 10);
  Eigen::VectorXd b(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    A.row(i) = rows_[static_cast<size_t>(i)];
    b[i] = rhs_[static_cast<size_t>(i)];
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
  if (qr.rank() < 10) {
    throw core::UserError("payload identification: the poses do not determine the payload (rank " +
                          std::to_string(qr.rank()) +
                          " of 10): use orientations tilted about different axes");
  }
  const Eigen::VectorXd x = qr.solve(b);
  rms_ = std::sqrt((A * x - b).squaredNorm() / static_cast<double>(n));
  PayloadParams p;
  p.mass = x[0];
  p.com = std::abs(x[0]) > 1e-9 ? Eigen::Vector3d(x.segment<3>(1) / x[0]) : Eigen::Vector3d::Zero();
  p.force_bias = x.segment<3>(4);
  p.torque_bias = x.segment<3>(7);
  return p;
}

WrenchCompensator::WrenchCompensator(const Spec& spec)
    : spec_(spec), filter_({spec.cutoff_hz, spec.rate_hz}) {}

core::Status WrenchCompensator::Update(const Eigen::Matrix3d& R_world_sensor, const Vector6d& w_raw,
                                       Vector6d* w_ee) {
  if (!w_raw.allFinite() || !R_world_sensor.allFinite()) {
    *w_ee = last_;
    return {core::StatusCode::kInvalidArgument, "wrench compensation: non-finite input"};
  }
  const Vector6d contact = w_raw - PayloadWrench(spec_.payload, R_world_sensor, spec_.g_world);
  const Vector6d ee = TransformWrench(spec_.T_sensor_ee, contact);
  (void)filter_.Update(ee, &last_);
  *w_ee = last_;
  return core::Status::Ok();
}

}  // namespace omniumi::sensors
