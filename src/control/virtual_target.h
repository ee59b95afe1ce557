#pragma once
// Virtual target with force-scheduled stiffness (paper eqs. kp_diag_main, delta_p_main_revised,
// vt_pose_main_revised):
//   K_p = diag(k(|f_x|), k(|f_y|), k(|f_z|)),  dp = K_p^-1 f,  p_vt = p_ref - dp,
//   T_vt = (R_ref, p_vt).
//
// Sign convention: f is the predicted *external* force on the end effector in the base frame,
// i.e. what the compensated F/T sensor reads as the environment pushing on the tool. To press
// down on a table with 8 N the policy predicts f = (0, 0, +8) N (the table pushes up); the
// target then sits 8/k_z below the reference pose, and an impedance of stiffness k_z holding the
// tool on the surface produces exactly that force.
//
// Stiffness schedule (per axis, monotonically non-increasing in |f|, ACP-style: small force ->
// stiff, large force -> compliant):
//   kLinear:      k = max(k_min, k_max - (k_max - k_min) |f| / f_scale)
//   kExponential: k = k_min + (k_max - k_min) exp(-|f| / f_scale)
// Allocation-free.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace omniumi::control {

class StiffnessSchedule {
 public:
  enum class Shape { kLinear, kExponential };
  struct Spec {
    double k_max = 2000.0;  // N/m, at zero predicted force
    double k_min = 300.0;   // N/m, at large predicted force
    double f_scale = 10.0;  // N, force at which the schedule reaches k_min (linear) / 1/e (exp)
    Shape shape = Shape::kExponential;
  };
  // Throws core::UserError unless 0 < k_min <= k_max and f_scale > 0 (all finite).
  explicit StiffnessSchedule(const Spec& spec);
  [[nodiscard]] double Stiffness(double force_magnitude) const;
  [[nodiscard]] Eigen::Vector3d Diagonal(const Eigen::Vector3d& f) const;
  [[nodiscard]] const Spec& spec() const { return spec_; }

 private:
  Spec spec_;
};

struct VirtualTarget {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // T_vt
  Eigen::Vector3d stiffness = Eigen::Vector3d::Zero();     // diag K_p, N/m
  Eigen::Vector3d displacement = Eigen::Vector3d::Zero();  // dp = K_p^-1 f, m
};

// T_vt from the reference pose and the predicted force (both in the base frame).
VirtualTarget ComputeVirtualTarget(const StiffnessSchedule& schedule,
                                   const Eigen::Isometry3d& reference, const Eigen::Vector3d& f);

}  // namespace omniumi::control
