#include "tasks/ref_policies.h"

#include <algorithm>
#include <cmath>

#include "sensors/depth_perception.h"
#include "tasks/demo_stats.h"
#include "tasks/policy_kit.h"

namespace omniumi::tasks {

namespace {

using namespace kit;  // the policies are written in the kit's words

// Bottle pick-and-place. Both variants find the bottle in the wrist depth image (the top of the
// object standing on the table), grasp it from above 0.19 m over the table, lift 0.16 m, carry
// it to the tray (its place is fixed in the workcell, as in the demonstrations) and set it
// down. They differ only in how they close the gripper:
//   ref-grasp-force     closes until the grasp-force estimate (motor current) reads 1 N, then
//                       regulates it to 10 N (2.5x the 4 N slip limit of a 0.57 kg bottle at
//                       mu 0.7) for the rest of the carry;
//   ref-no-grasp-force  has only the width: closes until the fingers stall on the bottle and
//                       then commands the width its demonstrations show in the air, the stall
//                       width less what the encoder width fell by under the demonstrators'
//                       ~10 N (bottle_measured_squeeze_m, tasks/demo_stats.h: a rigid bottle
//                       gives the width no other trace of the force);
// and three more without force sensing, the ones an engineer without it would field first:
//   ref-demo-command    as ref-no-grasp-force, but commands the width the demonstrations
//                       *commanded* in the air (bottle_command_squeeze_m inside the stall width),
//                       as if the demonstrations kept the gripper's commands;
//   ref-stall-hold      reads the encoder: closes until the fingers stall and holds the command
//                       it had reached then (well inside the bottle: the position loop keeps
//                       squeezing);
//   ref-full-close      reads the encoder only to know when the grasp is done: commands the
//                       gripper fully closed (the position loop at its current limit) and keeps
//                       it so until the release.
class BottlePolicy final : public Policy {
 public:
  enum class Mode { kForce, kDemoWidth, kDemoCommand, kStallHold, kFullClose };
  explicit BottlePolicy(Mode mode)
      : Policy(Docs(mode)), use_force_(mode == Mode::kForce), mode_(mode), move_(kSpeed, kDt) {}
  [[nodiscard]] std::string name() const override {
    switch (mode_) {
      case Mode::kForce:
        return "ref-grasp-force";
      case Mode::kDemoWidth:
        return "ref-no-grasp-force";
      case Mode::kDemoCommand:
        return "ref-demo-command";
      case Mode::kStallHold:
        return "ref-stall-hold";
      case Mode::kFullClose:
        return "ref-full-close";
    }
    return "";
  }
  [[nodiscard]] bool wants_depth() const override { return true; }
  void Reset(std::uint64_t) override {
    force_ = use_force_ ? params_.Get("grasp_force_N") : 0.0;
    squeeze_ = params_.Has("squeeze_m") ? params_.Get("squeeze_m") : 0.0;
    clock_.Reset(Phase::kLocate);
    width_ = kOpen;
    contact_ = false;
    last_width_ = kOpen;
  }

  ActionChunk Act(const TaskObservation& o) override {
    const Eigen::Isometry3d T_base_tcp = o.T_base_start * o.T_start_tcp;
    const double f_int = o.frame.gripper.grasp_force;
    clock_.Tick();
    switch (clock_.phase()) {
      case Phase::kLocate: {
        move_.Start(T_base_tcp.translation());
        if (o.depth == nullptr || o.depth->count == 0) return {ActionAt(o, move_.command(), kOpen)};
        const auto obj = sensors::LocateSupportedObject(o.depth->depth().data(), o.depth_intrinsics,
                                                        T_base_tcp * o.T_tcp_depth, {0, 0, -1},
                                                        0.04, 0.01, kFingerRange);
        if (!obj.found) return {};  // nothing on the table: give up
        table_z_ = -obj.support;
        bottle_xy_ = obj.top_center.head<2>();
        Next(Phase::kAbove);
        break;
      }
      case Phase::kAbove:
        if (Reach(T_base_tcp, At(0.30))) Next(Phase::kDescend);
        break;
      case Phase::kDescend:
        if (Reach(T_base_tcp, At(0.19))) Next(Phase::kClose);
        break;
      case Phase::kClose:
        if (use_force_) {
          if (CloseToForce(f_int, force_, 1.0, &width_, &contact_, &clock_)) Next(Phase::kLift);
        } else {
          const double w = o.gripper_width;
          if (!contact_) {
            // Stalled: the command is well inside the measured width and the width stopped.
            if (GraspStalled(w, last_width_, width_)) {
              contact_ = true;
              if (mode_ == Mode::kDemoWidth || mode_ == Mode::kDemoCommand) width_ = w - squeeze_;
            } else {
              width_ = mode_ == Mode::kFullClose ? 0.0 : width_ - 0.004;
            }
          } else {
            clock_.Settle();
            if (clock_.stable() >= 5) Next(Phase::kLift);
          }
          last_width_ = w;
        }
        width_ = std::max(width_, 0.0);
        break;
      case Phase::kLift:
        Hold(f_int);
        if (Reach(T_base_tcp, At(0.35))) Next(Phase::kCarry);
        break;
      case Phase::kCarry:
        Hold(f_int);
        if (Reach(T_base_tcp, Tray(0.35))) Next(Phase::kLower);
        break;
      case Phase::kLower:
        Hold(f_int);
        if (Reach(T_base_tcp, Tray(0.200))) Next(Phase::kRelease);
        break;
      case Phase::kRelease:
        width_ = kOpen;
        if (clock_.ticks() > 10) Next(Phase::kRetreat);
        break;
      case Phase::kRetreat:
        move_.Toward(Tray(0.35));
        break;
    }
    return {ActionAt(o, move_.command(), width_)};
  }

 private:
  enum class Phase { kLocate, kAbove, kDescend, kClose, kLift, kCarry, kLower, kRelease, kRetreat };
  static std::vector<ParamDoc> Docs(Mode mode) {
    switch (mode) {
      case Mode::kForce:
        return {{"grasp_force_N", 10.0, 0.5, 40.0, "grasp force it regulates to (N)"}};
      case Mode::kDemoWidth:
        return {{"squeeze_m", DefaultDemoStats().Get("bottle_measured_squeeze_m"), -0.005, 0.03,
                 "commands the stall width less this (m; demonstrations' encoder width)"}};
      case Mode::kDemoCommand:
        return {{"squeeze_m", DefaultDemoStats().Get("bottle_command_squeeze_m"), -0.005, 0.03,
                 "commands the stall width less this (m; demonstrations' commands)"}};
      default:
        return {};
    }
  }
  // Tray centre in the robot base frame (the workcell layout of the demonstrations).
  static constexpr double kTrayX = 0.45, kTrayY = 0.30;

  Eigen::Vector3d At(double h) const { return {bottle_xy_.x(), bottle_xy_.y(), table_z_ + h}; }
  Eigen::Vector3d Tray(double h) const { return {kTrayX, kTrayY, table_z_ + h}; }
  void Next(Phase p) { clock_.Next(p); }
  bool Reach(const Eigen::Isometry3d& T_base_tcp, const Eigen::Vector3d& p) {
    return MoveTo(&move_, clock_, T_base_tcp, p);
  }
  void Regulate(double f_int) { width_ = RegulateWidth(width_, force_, f_int); }
  void Hold(double f_int) {
    if (use_force_) Regulate(f_int);
  }

  bool use_force_;
  Mode mode_;
  WaypointFollower move_;
  PhaseClock<Phase> clock_{Phase::kLocate};
  double force_ = 0.0;    // N, grasp_force_N
  double squeeze_ = 0.0;  // m, squeeze_m
  double width_ = kOpen, last_width_ = kOpen, table_z_ = 0.0;
  Eigen::Vector2d bottle_xy_ = Eigen::Vector2d::Zero();
  bool contact_ = false;
};

}  // namespace

std::unique_ptr<Policy> MakeBottlePolicy(const std::string& name) {
  using Mode = BottlePolicy::Mode;
  if (name == "ref-grasp-force") return std::make_unique<BottlePolicy>(Mode::kForce);
  if (name == "ref-no-grasp-force") return std::make_unique<BottlePolicy>(Mode::kDemoWidth);
  if (name == "ref-demo-command") return std::make_unique<BottlePolicy>(Mode::kDemoCommand);
  if (name == "ref-stall-hold") return std::make_unique<BottlePolicy>(Mode::kStallHold);
  if (name == "ref-full-close") return std::make_unique<BottlePolicy>(Mode::kFullClose);
  return nullptr;
}

}  // namespace omniumi::tasks
