#include "tasks/ref_policies.h"

#include <algorithm>
#include <cmath>

#include "core/status.h"
#include "sensors/depth_perception.h"

namespace omniumi::tasks {

bool WaypointFollower::Toward(const Eigen::Vector3d& goal) {
  const Eigen::Vector3d e = goal - cmd_;
  if (e.norm() <= step_) {
    cmd_ = goal;
    return true;
  }
  cmd_ += step_ * e.normalized();
  return false;
}

Action ActionAt(const TaskObservation& obs, const Eigen::Vector3d& p_base, double width,
                const Eigen::Vector3d& f_start) {
  Action a;
  a.d = obs.T_base_start.inverse() * p_base;
  a.w_g = width;
  a.f = f_start;
  return a;
}

namespace {

constexpr double kDt = 0.1;      // s, the policies' control period (10 Hz)
constexpr double kOpen = 0.076;  // m, gripper fully open
constexpr double kSpeed = 0.12;  // m/s, TCP speed between waypoints
constexpr double kFingerRange =
    0.2;  // m: the fingers fill the wrist camera's view nearer than this

// ---------------------------------------------------------------------------------------------
// Bottle pick-and-place. Both variants find the bottle in the wrist depth image (the top of the
// object standing on the table), grasp it from above 0.19 m over the table, lift 0.16 m, carry
// it to the tray (its place is fixed in the workcell, as in the demonstrations) and set it
// down. They differ only in how they close the gripper:
//   ref-grasp-force     closes until the grasp-force estimate (motor current) reads 1 N, then
//                       regulates it to 10 N (2.5x the 4 N slip limit of a 0.57 kg bottle at
//                       mu 0.7) for the rest of the carry;
//   ref-no-grasp-force  has only the width: closes until the fingers stall on the bottle and
//                       then commands the width its demonstrations show at the grasp, the stall
//                       width less the 0.4 mm the pads compress under the demonstrators' ~10 N
//                       (a rigid bottle gives the width no other trace of the force).
class BottlePolicy final : public Policy {
 public:
  explicit BottlePolicy(bool use_force) : use_force_(use_force), move_(kSpeed, kDt) {}
  [[nodiscard]] std::string name() const override {
    return use_force_ ? "ref-grasp-force" : "ref-no-grasp-force";
  }
  [[nodiscard]] bool wants_depth() const override { return true; }
  void Reset(std::uint64_t) override {
    phase_ = Phase::kLocate;
    width_ = kOpen;
    timer_ = 0;
    stable_ = 0;
    contact_ = false;
    last_width_ = kOpen;
  }

  ActionChunk Act(const TaskObservation& o) override {
    const Eigen::Isometry3d tcp = o.T_base_start * o.tcp;
    const double f_int = o.frame.gripper.grasp_force;
    ++timer_;
    switch (phase_) {
      case Phase::kLocate: {
        move_.Start(tcp.translation());
        if (o.depth == nullptr || o.depth->count == 0) return {ActionAt(o, move_.command(), kOpen)};
        const auto obj = sensors::LocateSupportedObject(o.depth->depth.data(), o.depth_intrinsics,
                                                        tcp * o.T_tcp_depth, {0, 0, -1}, 0.04, 0.01,
                                                        kFingerRange);
        if (!obj.found) return {};  // nothing on the table: give up
        table_z_ = -obj.support;
        bottle_xy_ = obj.top_center.head<2>();
        Next(Phase::kAbove);
        break;
      }
      case Phase::kAbove:
        if (move_.Toward(At(0.30)) && Near(tcp, At(0.30))) Next(Phase::kDescend);
        break;
      case Phase::kDescend:
        if (move_.Toward(At(0.19)) && Near(tcp, At(0.19))) Next(Phase::kClose);
        break;
      case Phase::kClose:
        if (use_force_) {
          if (f_int < 1.0 && !contact_) {
            width_ -= 0.004;
          } else {
            contact_ = true;
            Regulate(f_int);
            if (std::abs(f_int - kForce) < 1.0) ++stable_;
            if (stable_ >= 5) Next(Phase::kLift);
          }
        } else {
          const double w = o.gripper_width;
          if (!contact_) {
            // Stalled: the command is well inside the measured width and the width stopped.
            if (w - width_ > 0.002 && std::abs(w - last_width_) < 0.0002) {
              contact_ = true;
              width_ = w - kDemoSqueeze;
            } else {
              width_ -= 0.004;
            }
          } else if (++stable_ >= 5) {
            Next(Phase::kLift);
          }
          last_width_ = w;
        }
        width_ = std::max(width_, 0.0);
        break;
      case Phase::kLift:
        Hold(f_int);
        if (move_.Toward(At(0.35)) && Near(tcp, At(0.35))) Next(Phase::kCarry);
        break;
      case Phase::kCarry:
        Hold(f_int);
        if (move_.Toward(Tray(0.35)) && Near(tcp, Tray(0.35))) Next(Phase::kLower);
        break;
      case Phase::kLower:
        Hold(f_int);
        if (move_.Toward(Tray(0.200)) && Near(tcp, Tray(0.200))) Next(Phase::kRelease);
        break;
      case Phase::kRelease:
        width_ = kOpen;
        if (timer_ > 10) Next(Phase::kRetreat);
        break;
      case Phase::kRetreat:
        move_.Toward(Tray(0.35));
        break;
    }
    return {ActionAt(o, move_.command(), width_)};
  }

 private:
  enum class Phase { kLocate, kAbove, kDescend, kClose, kLift, kCarry, kLower, kRelease, kRetreat };
  static constexpr double kForce = 10.0;          // N
  static constexpr double kDemoSqueeze = 0.0004;  // m
  // Tray centre in the robot base frame (the workcell layout of the demonstrations).
  static constexpr double kTrayX = 0.45, kTrayY = 0.30;

  Eigen::Vector3d At(double h) const { return {bottle_xy_.x(), bottle_xy_.y(), table_z_ + h}; }
  Eigen::Vector3d Tray(double h) const { return {kTrayX, kTrayY, table_z_ + h}; }
  bool Near(const Eigen::Isometry3d& tcp, const Eigen::Vector3d& p) const {
    return (tcp.translation() - p).norm() < 0.006 || timer_ > 40;
  }
  void Next(Phase p) {
    phase_ = p;
    timer_ = 0;
    stable_ = 0;
  }
  // Integral regulation of the grasp-force estimate through the width command (the gripper's
  // position loop is ~3200 N/m at the pads: 1e-4 m/N per step moves F by a third of the error).
  void Regulate(double f_int) { width_ -= 1e-4 * (kForce - f_int); }
  void Hold(double f_int) {
    if (use_force_) Regulate(f_int);
  }

  bool use_force_;
  WaypointFollower move_;
  Phase phase_ = Phase::kLocate;
  double width_ = kOpen, last_width_ = kOpen, table_z_ = 0.0;
  Eigen::Vector2d bottle_xy_ = Eigen::Vector2d::Zero();
  bool contact_ = false;
  int timer_ = 0, stable_ = 0;
};

// ---------------------------------------------------------------------------------------------
// Nested-cup selective release. Both variants hold the TCP still and loosen the grip from the
// start-up squeeze at 0.5 mm/s of width.
//   ref-tactile     watches both pads' marker fields: the inner cup leaving makes the load on
//                   the pads step down (the squeeze it took goes), a fall of a fifth within one
//                   period against a few per cent from loosening; it then tightens 0.3 mm and
//                   holds the outer cup.
//   ref-no-tactile  has the width (and vision, which cannot see the clear inner cup through
//                   the outer one): it opens by the median opening at which the inner cup
//                   dropped in the demonstrations (ref-tactile, seeds 0-19: 4.55 mm, range
//                   3.9-4.9 mm), then holds.
class CupPolicy final : public Policy {
 public:
  explicit CupPolicy(bool use_tactile) : tactile_(use_tactile) {}
  [[nodiscard]] std::string name() const override {
    return tactile_ ? "ref-tactile" : "ref-no-tactile";
  }
  void Reset(std::uint64_t) override {
    started_ = false;
    stopped_ = false;
    prev_load_ = 0.0;
  }
  ActionChunk Act(const TaskObservation& o) override {
    const Eigen::Vector3d hold = (o.T_base_start * o.tcp).translation();
    if (!started_) {
      started_ = true;
      p_ = hold;
      w0_ = w_ = o.gripper_command;
    }
    const double load = o.frame.tactile_left.norm() + o.frame.tactile_right.norm();
    if (!stopped_) {
      if (tactile_) {
        // The inner cup leaving: the pads' marker motion falls by a fifth within one period
        // (smooth loosening changes it by a few per cent; contact flicker by ~1 um).
        if (o.t > 0.5 && load < kStepRatio * prev_load_ && prev_load_ - load > kMinStep) {
          stopped_ = true;
          w_ -= kRetighten;
        } else {
          w_ += kRate * kDt;
        }
      } else {
        w_ = std::min(w_ + kRate * kDt, w0_ + kDemoOpening);
        stopped_ = w_ >= w0_ + kDemoOpening;
      }
    }
    prev_load_ = load;
    return {ActionAt(o, p_, std::min(w_, kOpen))};
  }

 private:
  static constexpr double kRate = 0.0005;          // m/s of width
  static constexpr double kStepRatio = 0.8;        // load falls below this x the last one ...
  static constexpr double kMinStep = 2e-6;         // ... by at least this much marker motion (m)
  static constexpr double kRetighten = 0.0003;     // m
  static constexpr double kDemoOpening = 0.00455;  // m: median over 20 ref-tactile runs
  bool tactile_, started_ = false, stopped_ = false;
  Eigen::Vector3d p_ = Eigen::Vector3d::Zero();
  double w0_ = 0.0, w_ = 0.0;
  double prev_load_ = 0.0;
};

}  // namespace

const std::vector<PolicyInfo>& ReferencePolicies() {
  static const std::vector<PolicyInfo> list = {
      {"ref-grasp-force", "bottle_pick_place",
       "depth-located grasp, grasp force from motor current regulated to 10 N"},
      {"ref-no-grasp-force", "bottle_pick_place",
       "same motion, width only: closes to the demonstrated grasp width"},
      {"ref-tactile", "nested_cup_release",
       "loosens until the pads' marker fields step as the inner cup leaves, then holds"},
      {"ref-no-tactile", "nested_cup_release",
       "loosens by the demonstrations' median release opening, then holds"},
  };
  return list;
}

std::unique_ptr<Policy> MakeReferencePolicy(const std::string& name) {
  if (name == "ref-grasp-force") return std::make_unique<BottlePolicy>(true);
  if (name == "ref-no-grasp-force") return std::make_unique<BottlePolicy>(false);
  if (name == "ref-tactile") return std::make_unique<CupPolicy>(true);
  if (name == "ref-no-tactile") return std::make_unique<CupPolicy>(false);
  std::string known;
  for (const auto& p : ReferencePolicies()) known += (known.empty() ? "" : ", ") + p.name;
  throw core::UserError("--policy: unknown policy '" + name + "' (known: " + known + ")");
}

}  // namespace omniumi::tasks
