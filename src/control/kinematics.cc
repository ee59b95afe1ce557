#include "control/kinematics.h"

namespace omniumi::control {
namespace {

Eigen::Isometry3d Motion(JointType type, const Eigen::Vector3d& axis, double x) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  if (type == JointType::kRevolute) {
    T.linear() = Eigen::AngleAxisd(x, axis).toRotationMatrix();
  } else {
    T.translation() = x * axis;
  }
  return T;
}

Eigen::Isometry3d Motion(const ChainJoint& j, double x) { return Motion(j.type, j.axis, x); }

// One body of the RNEA forward pass: from its parent's angular velocity w_p, angular
// acceleration a_p and origin acceleration acc_p, the body's own at its joint origin, which
// lies r from the parent's; z is the joint axis in the base frame, v and a the joint's rate and
// acceleration. Fixed-size: no allocation on the control path.
void ForwardStep(JointType type, const Eigen::Vector3d& z, double v, double a,
                 const Eigen::Vector3d& r, const Eigen::Vector3d& w_p, const Eigen::Vector3d& a_p,
                 const Eigen::Vector3d& acc_p, Eigen::Vector3d& w, Eigen::Vector3d& al,
                 Eigen::Vector3d& acc) {
  acc = acc_p + a_p.cross(r) + w_p.cross(w_p.cross(r));
  w = w_p;
  al = a_p;
  if (type == JointType::kRevolute) {
    w += z * v;
    al += z * a + w_p.cross(z * v);
  } else {
    acc += z * a + 2.0 * w_p.cross(z * v);
  }
}

}  // namespace

KinematicsData::KinematicsData(const RobotModel& model) {
  const auto n = static_cast<size_t>(model.njoints());
  body_pose.assign(n, Eigen::Isometry3d::Identity());
  joint_position.setZero(model.njoints());
  joint_velocity.setZero(model.njoints());
  joint_acceleration.setZero(model.njoints());
  jacobian.setZero(6, model.nq());
  tau.setZero(model.nq());
  zeros.setZero(model.nq());
  for (auto* v : {&axis_w, &origin_w, &com_w, &omega, &alpha, &acc_o, &force, &moment}) {
    v->assign(n, Eigen::Vector3d::Zero());
  }
  const auto nm = model.mimic_bodies().size();
  mimic_pose.assign(nm, Eigen::Isometry3d::Identity());
  for (auto* v : {&mimic_axis_w, &mimic_force, &mimic_moment})
    v->assign(nm, Eigen::Vector3d::Zero());
}

void ForwardKinematics(const RobotModel& model, KinematicsData& data, const Eigen::VectorXd& q) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (int i = 0; i < model.njoints(); ++i) {
    const ChainJoint& j = model.joint(i);
    const double x = j.multiplier * q[j.q_index] + j.offset;
    data.joint_position[i] = x;
    T = T * j.origin * Motion(j, x);
    data.body_pose[static_cast<size_t>(i)] = T;
  }
  data.tip_pose = T * model.tip_offset();
  for (std::size_t s = 0; s < model.mimic_bodies().size(); ++s) {
    const MimicBody& b = model.mimic_bodies()[s];
    data.mimic_pose[s] = data.body_pose[static_cast<size_t>(b.parent)] * b.origin *
                         Motion(b.type, b.axis, b.multiplier * q[b.q_index] + b.offset);
  }
}

const Matrix6Xd& TipJacobian(const RobotModel& model, KinematicsData& data) {
  data.jacobian.setZero();
  const Eigen::Vector3d p_tip = data.tip_pose.translation();
  for (int i = 0; i < model.njoints(); ++i) {
    const ChainJoint& j = model.joint(i);
    const Eigen::Isometry3d& T = data.body_pose[static_cast<size_t>(i)];
    // The joint axis is fixed in the joint frame, which equals the child frame up to the motion
    // about/along that same axis, so the body rotation maps it to the base frame.
    const Eigen::Vector3d z = T.linear() * j.axis;
    if (j.type == JointType::kRevolute) {
      data.jacobian.col(j.q_index).head<3>() += j.multiplier * z.cross(p_tip - T.translation());
      data.jacobian.col(j.q_index).tail<3>() += j.multiplier * z;
    } else {
      data.jacobian.col(j.q_index).head<3>() += j.multiplier * z;
    }
  }
  return data.jacobian;
}

const Eigen::VectorXd& Rnea(const RobotModel& model, KinematicsData& data, const Eigen::VectorXd& q,
                            const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) {
  ForwardKinematics(model, data, q);
  const int n = model.njoints();
  // Forward pass: velocities and accelerations in the base frame. Gravity enters as an upward
  // acceleration of the base.
  Eigen::Vector3d w_prev = Eigen::Vector3d::Zero();
  Eigen::Vector3d a_prev = Eigen::Vector3d::Zero();
  Eigen::Vector3d acc_prev = -model.gravity();
  Eigen::Vector3d o_prev = Eigen::Vector3d::Zero();
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<size_t>(i);
    const ChainJoint& j = model.joint(i);
    const double v = j.multiplier * qd[j.q_index];
    const double a = j.multiplier * qdd[j.q_index];
    const Eigen::Isometry3d& T = data.body_pose[k];
    const Eigen::Vector3d z = T.linear() * j.axis;
    const Eigen::Vector3d o = T.translation();
    Eigen::Vector3d w, al, acc;
    ForwardStep(j.type, z, v, a, o - o_prev, w_prev, a_prev, acc_prev, w, al, acc);
    data.axis_w[k] = z;
    data.origin_w[k] = o;
    data.omega[k] = w;
    data.alpha[k] = al;
    data.acc_o[k] = acc;
    const Eigen::Vector3d c = T * j.body.com;
    data.com_w[k] = c;
    const Eigen::Vector3d rc = c - o;
    const Eigen::Vector3d acc_c = acc + al.cross(rc) + w.cross(w.cross(rc));
    const Eigen::Matrix3d I = T.linear() * j.body.inertia * T.linear().transpose();
    data.force[k] = j.body.mass * acc_c;
    data.moment[k] = I * al + w.cross(I * w);
    w_prev = w;
    a_prev = al;
    acc_prev = acc;
    o_prev = o;
  }
  // Mimic bodies: the same recursion from their parent body; each has no children, so its
  // wrench about its own joint origin is its inertial wrench alone.
  data.tau.setZero();
  for (std::size_t s = 0; s < model.mimic_bodies().size(); ++s) {
    const MimicBody& b = model.mimic_bodies()[s];
    const auto k = static_cast<size_t>(b.parent);
    const double v = b.multiplier * qd[b.q_index];
    const double a = b.multiplier * qdd[b.q_index];
    const Eigen::Isometry3d& T = data.mimic_pose[s];
    const Eigen::Vector3d z = T.linear() * b.axis;
    const Eigen::Vector3d o = T.translation();
    Eigen::Vector3d w, al, acc;
    ForwardStep(b.type, z, v, a, o - data.origin_w[k], data.omega[k], data.alpha[k], data.acc_o[k],
                w, al, acc);
    const Eigen::Vector3d rc = T * b.body.com - o;
    const Eigen::Vector3d acc_c = acc + al.cross(rc) + w.cross(w.cross(rc));
    const Eigen::Matrix3d I = T.linear() * b.body.inertia * T.linear().transpose();
    const Eigen::Vector3d f = b.body.mass * acc_c;
    const Eigen::Vector3d nm = I * al + w.cross(I * w) + rc.cross(f);
    data.mimic_axis_w[s] = z;
    data.mimic_force[s] = f;
    data.mimic_moment[s] = nm;
    data.tau[b.q_index] += b.multiplier * (b.type == JointType::kRevolute ? z.dot(nm) : z.dot(f));
  }
  // Backward pass: wrenches about each joint origin.
  Eigen::Vector3d f_next = Eigen::Vector3d::Zero();
  Eigen::Vector3d n_next = Eigen::Vector3d::Zero();
  Eigen::Vector3d o_next = Eigen::Vector3d::Zero();
  std::size_t m = model.mimic_bodies().size();
  for (int i = n - 1; i >= 0; --i) {
    const auto k = static_cast<size_t>(i);
    const ChainJoint& j = model.joint(i);
    const Eigen::Vector3d& o = data.origin_w[k];
    Eigen::Vector3d f = data.force[k] + f_next;
    Eigen::Vector3d nm =
        data.moment[k] + n_next + (data.com_w[k] - o).cross(data.force[k]) +
        (i == n - 1 ? Eigen::Vector3d::Zero() : Eigen::Vector3d((o_next - o).cross(f_next)));
    // mimic_bodies() is in the order of the parent bodies: those of body i end at `m`.
    for (; m > 0 && model.mimic_bodies()[m - 1].parent == i; --m) {
      const std::size_t s = m - 1;
      f += data.mimic_force[s];
      nm +=
          data.mimic_moment[s] + (data.mimic_pose[s].translation() - o).cross(data.mimic_force[s]);
    }
    const double t =
        j.type == JointType::kRevolute ? data.axis_w[k].dot(nm) : data.axis_w[k].dot(f);
    data.tau[j.q_index] += j.multiplier * t;
    f_next = f;
    n_next = nm;
    o_next = o;
  }
  return data.tau;
}

const Eigen::VectorXd& GravityTorques(const RobotModel& model, KinematicsData& data,
                                      const Eigen::VectorXd& q) {
  return Rnea(model, data, q, data.zeros, data.zeros);
}

}  // namespace omniumi::control
