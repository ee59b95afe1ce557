#pragma once
// What the reference policies of every task share (tasks/*_policy.cc): the control period and
// the gripper's range, a TCP command moving toward waypoints at a bounded speed, the action at a
// position, a phase clock, and the grasp-force regulation through the width command. Positions
// are in the robot base frame (p_base_tcp); the action carries them in the start TCP frame.

#include <cmath>

#include <Eigen/Geometry>

#include "tasks/task.h"

namespace omniumi::tasks::kit {

constexpr double kDt = 0.1;      // s, the policies' control period (10 Hz)
constexpr double kOpen = 0.076;  // m, gripper fully open
constexpr double kSpeed = 0.12;  // m/s, TCP speed between waypoints
constexpr double kFingerRange =
    0.2;  // m: the fingers fill the wrist camera's view nearer than this

// Moves a commanded TCP position toward waypoints at a bounded speed (base frame).
class WaypointFollower {
 public:
  explicit WaypointFollower(double speed_m_s, double dt) : step_(speed_m_s * dt) {}
  void Start(const Eigen::Vector3d& p_base_tcp) { cmd_ = p_base_tcp; }
  // Advances the command toward `goal` (at `scale` x the speed); true when it has arrived.
  bool Toward(const Eigen::Vector3d& goal, double scale = 1.0);
  [[nodiscard]] const Eigen::Vector3d& command() const { return cmd_; }

 private:
  double step_;
  Eigen::Vector3d cmd_ = Eigen::Vector3d::Zero();
};

// The action holding the start orientation with the TCP at p_base_tcp.
Action ActionAt(const TaskObservation& obs, const Eigen::Vector3d& p_base_tcp, double width,
                const Eigen::Vector3d& f_start = Eigen::Vector3d::Zero());

// A policy's phase, the periods spent in it (ticks) and a count of settled periods (stable).
template <typename Phase>
class PhaseClock {
 public:
  explicit PhaseClock(Phase first) : phase_(first) {}
  void Reset(Phase first) {
    phase_ = first;
    ticks_ = 0;
    stable_ = 0;
  }
  void Tick() { ++ticks_; }
  void Next(Phase p) {
    phase_ = p;
    ticks_ = 0;
    stable_ = 0;
  }
  void Settle() { ++stable_; }  // one more settled period in this phase
  [[nodiscard]] Phase phase() const { return phase_; }
  [[nodiscard]] int ticks() const { return ticks_; }
  [[nodiscard]] int stable() const { return stable_; }
  // The TCP within 6 mm of p, or 40 periods (4 s) in the phase: time to move on.
  [[nodiscard]] bool Near(const Eigen::Isometry3d& T_base_tcp, const Eigen::Vector3d& p) const {
    return (T_base_tcp.translation() - p).norm() < 0.006 || ticks_ > 40;
  }

 private:
  Phase phase_;
  int ticks_ = 0, stable_ = 0;
};

// Moves the command toward p; true once it is there and the TCP near it (or the phase has run
// out of time: PhaseClock::Near).
template <typename Phase>
bool MoveTo(WaypointFollower* move, const PhaseClock<Phase>& clock,
            const Eigen::Isometry3d& T_base_tcp, const Eigen::Vector3d& p) {
  return move->Toward(p) && clock.Near(T_base_tcp, p);
}

// Integral regulation of the grasp-force estimate through the width command: the gripper's
// position loop is ~3200 N/m at the pads, so 1e-4 m/N per period moves the force by a third of
// the error. The next width command.
inline double RegulateWidth(double width, double target_N, double grasp_force_N) {
  return width - 1e-4 * (target_N - grasp_force_N);
}

// The force-sensed close: the width command closes 4 mm a period until the grasp force reads
// 1 N (*contact), then regulates the force to target_N; true once it has been within tol_N of
// it for 5 periods of this phase (the grasp is made). The caller keeps the width >= 0.
template <typename Phase>
bool CloseToForce(double grasp_force_N, double target_N, double tol_N, double* width, bool* contact,
                  PhaseClock<Phase>* clock) {
  if (grasp_force_N < 1.0 && !*contact) {
    *width -= 0.004;
    return false;
  }
  *contact = true;
  *width = RegulateWidth(*width, target_N, grasp_force_N);
  if (std::abs(grasp_force_N - target_N) < tol_N) clock->Settle();
  return clock->stable() >= 5;
}

}  // namespace omniumi::tasks::kit
