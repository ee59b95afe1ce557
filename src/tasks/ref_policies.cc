#include "tasks/ref_policies.h"

#include <algorithm>
#include <cmath>

#include "core/status.h"
#include "sensors/depth_perception.h"
#include "tasks/demo_stats.h"

namespace omniumi::tasks {

bool WaypointFollower::Toward(const Eigen::Vector3d& goal, double scale) {
  const Eigen::Vector3d e = goal - cmd_;
  const double step = step_ * scale;
  if (e.norm() <= step) {
    cmd_ = goal;
    return true;
  }
  cmd_ += step * e.normalized();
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
        const auto obj = sensors::LocateSupportedObject(o.depth->depth().data(), o.depth_intrinsics,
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
            if (std::abs(f_int - force_) < 1.0) ++stable_;
            if (stable_ >= 5) Next(Phase::kLift);
          }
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
  void Regulate(double f_int) { width_ -= 1e-4 * (force_ - f_int); }
  void Hold(double f_int) {
    if (use_force_) Regulate(f_int);
  }

  bool use_force_;
  Mode mode_;
  WaypointFollower move_;
  Phase phase_ = Phase::kLocate;
  double force_ = 0.0;    // N, grasp_force_N
  double squeeze_ = 0.0;  // m, squeeze_m
  double width_ = kOpen, last_width_ = kOpen, table_z_ = 0.0;
  Eigen::Vector2d bottle_xy_ = Eigen::Vector2d::Zero();
  bool contact_ = false;
  int timer_ = 0, stable_ = 0;
};

// ---------------------------------------------------------------------------------------------
// Nested-cup selective release. Every variant holds the TCP still and loosens the grip from the
// start-up squeeze at 0.5 mm/s of width.
//   ref-tactile     watches both pads' marker fields: the inner cup leaving makes the load on
//                   the pads step down (the squeeze it took goes), a fall of a fifth within one
//                   period against a few per cent from loosening; it then tightens 0.3 mm and
//                   holds the outer cup.
//   ref-no-tactile  has the width (and vision, which cannot see the clear inner cup through
//                   the outer one): it opens its command by the demonstrations' median command
//                   opening at the release (cup_release_opening_m, tasks/demo_stats.h), then
//                   holds.
// and, without tactile, the same step rule on what else the inner cup leaving shows:
//   ref-force-release   on the motor-current grasp force estimate;
//   ref-width-release   on the encoder: the fingers held open beyond the command by the cups.
class CupPolicy final : public Policy {
 public:
  // What tells it the inner cup left: the pads' marker fields, the motor-current grasp force, the
  // encoder (the fingers' deflection beyond the command), or nothing (a fixed opening).
  enum class Mode { kTactile, kOpening, kForce, kWidth };
  explicit CupPolicy(Mode mode)
      : Policy(mode == Mode::kOpening
                   ? std::vector<ParamDoc>{{"opening_m",
                                            DefaultDemoStats().Get("cup_release_opening_m"), 0.0,
                                            0.02, "command width it opens by, then holds (m)"}}
                   : std::vector<ParamDoc>{}),
        mode_(mode) {}
  [[nodiscard]] std::string name() const override {
    switch (mode_) {
      case Mode::kTactile:
        return "ref-tactile";
      case Mode::kOpening:
        return "ref-no-tactile";
      case Mode::kForce:
        return "ref-force-release";
      case Mode::kWidth:
        return "ref-width-release";
    }
    return "";
  }
  void Reset(std::uint64_t) override {
    started_ = false;
    stopped_ = false;
    prev_load_ = 0.0;
    opening_ = mode_ == Mode::kOpening ? params_.Get("opening_m") : 0.0;
  }
  ActionChunk Act(const TaskObservation& o) override {
    const Eigen::Vector3d hold = (o.T_base_start * o.tcp).translation();
    if (!started_) {
      started_ = true;
      p_ = hold;
      w0_ = w_ = o.gripper_command;
    }
    // The load the detector watches, and the smallest fall of it that counts (its unit).
    double load = 0.0, min_step = 0.0;
    switch (mode_) {
      case Mode::kTactile:
        load = o.frame.tactile_left.norm() + o.frame.tactile_right.norm();
        min_step = kMinMarkerStep;
        break;
      case Mode::kForce:
        load = o.frame.gripper.grasp_force;
        min_step = kMinForceStep;
        break;
      case Mode::kWidth:
        load = o.gripper_width - o.gripper_command;
        min_step = kMinDeflectionStep;
        break;
      case Mode::kOpening:
        break;
    }
    if (!stopped_) {
      if (mode_ == Mode::kOpening) {
        w_ = std::min(w_ + kRate * kDt, w0_ + opening_);
        stopped_ = w_ >= w0_ + opening_;
      } else if (o.t > 0.5 && load < kStepRatio * prev_load_ && prev_load_ - load > min_step) {
        // The inner cup leaving: the load falls by a fifth within one period (smooth loosening
        // changes it by a few per cent).
        stopped_ = true;
        w_ -= kRetighten;
      } else {
        w_ += kRate * kDt;
      }
    }
    prev_load_ = load;
    return {ActionAt(o, p_, std::min(w_, kOpen))};
  }

 private:
  static constexpr double kRate = 0.0005;    // m/s of width
  static constexpr double kStepRatio = 0.8;  // load falls below this x the last one, by at least:
  static constexpr double kMinMarkerStep = 2e-6;  // m of marker motion (contact flicker ~1 um)
  // N of grasp force: the smallest one-period fall at the drop in ref-tactile's traces on training
  // seeds 800000-800009 (0.05-0.17 N; the estimate's one-period noise before the drop reaches
  // 0.10-0.21 N, so this rule has no margin: README "Tasks").
  static constexpr double kMinForceStep = 0.05;
  static constexpr double kMinDeflectionStep = 1e-5;  // m of width beyond the command
  static constexpr double kRetighten = 0.0003;        // m
  Mode mode_;
  bool started_ = false, stopped_ = false;
  Eigen::Vector3d p_ = Eigen::Vector3d::Zero();
  double w0_ = 0.0, w_ = 0.0, opening_ = 0.0;
  double prev_load_ = 0.0;
};

// ---------------------------------------------------------------------------------------------
// Whiteboard erasing. Both variants turn the gripper 45 deg (fingers across the eraser), find
// the eraser standing on the table in the wrist depth image, grasp it by its sides (grasp force
// from motor current regulated to 15 N: enough that pressing 10 N does not push it up the
// pads), note the seat (TCP height over the table at the grasp = over the felt), look at the
// board and fit its plane from depth (the tilt too), and wipe the drawing area in two rows of
// three passes, pad aligned with the fitted plane, then put the eraser back. They differ
// only in how they press:
//   ref-wrench     predicts a normal force (the action's f): 10 N into the board, ramped in
//                  over 0.5 s above it and corrected every period by the F/T sensor's
//                  normal force (tared in the air above the board, eraser held);
//   ref-no-wrench  has no force channel (f = 0): the TCP goes where its demonstrations put it,
//                  whiteboard_press_depth_m below the fitted surface (where ref-wrench's TCP
//                  sits pressing 10 N; tasks/demo_stats.h): positions are all that
//                  demonstrations without the F/T sensor keep of pressing, and the stiff
//                  position target that reproduces them presses less than the
//                  force-scheduled virtual target did;
//   ref-ff-force   the sensing ablated, the action kept: ref-wrench's force f fed forward
//                  (10 N, ramped in the same way) with no F/T feedback.
class WhiteboardPolicy final : public Policy {
 public:
  enum class Mode { kWrench, kPositions, kFeedForward };
  explicit WhiteboardPolicy(Mode mode)
      : Policy(Docs(mode != Mode::kPositions)),
        wrench_(mode != Mode::kPositions),
        feedback_(mode == Mode::kWrench),
        move_(kSpeed, kDt) {}
  [[nodiscard]] std::string name() const override {
    return feedback_ ? "ref-wrench" : wrench_ ? "ref-ff-force" : "ref-no-wrench";
  }
  [[nodiscard]] bool wants_depth() const override { return true; }
  void Reset(std::uint64_t) override {
    grip_ = params_.Get("grasp_force_N");
    press_ = wrench_ ? params_.Get("press_force_N") : 0.0;
    depth_ = wrench_ ? 0.0 : params_.Get("press_depth_m");
    phase_ = Phase::kTurn;
    width_ = kOpen;
    timer_ = 0;
    stable_ = 0;
    turn_ = 0.0;
    contact_ = false;
    f_cmd_ = 0.0;
    pass_ = 0;
    path_.clear();
  }

  ActionChunk Act(const TaskObservation& o) override {
    const Eigen::Isometry3d tcp = o.T_base_start * o.tcp;
    const double f_int = o.frame.gripper.grasp_force;
    if (phase_ == Phase::kTurn && timer_ == 0) {
      move_.Start(tcp.translation());
      R0_ = o.T_base_start.linear();
      // 45 deg about the vertical: the fingers close along world x, the pad's long side on y.
      R_turned_ = Eigen::AngleAxisd(-kQuarterPi, Eigen::Vector3d::UnitZ()) * R0_;
      R_cmd_ = R0_;
    }
    ++timer_;
    switch (phase_) {
      case Phase::kTurn:
        turn_ = std::min(1.0, turn_ + 0.05);
        R_cmd_ = Eigen::Quaterniond(R0_).slerp(turn_, Eigen::Quaterniond(R_turned_)).matrix();
        move_.Toward(kEraserView);
        if (turn_ >= 1.0 && move_.Toward(kEraserView) && Near(tcp, kEraserView) && timer_ > 25)
          Next(Phase::kLocateEraser);
        break;
      case Phase::kLocateEraser: {
        if (o.depth == nullptr || o.depth->count == 0 || o.depth->stamp < o.frame.t - 0.2) break;
        const auto obj = sensors::LocateSupportedObject(o.depth->depth().data(), o.depth_intrinsics,
                                                        tcp * o.T_tcp_depth, {0, 0, -1}, 0.04,
                                                        0.005, kFingerRange);
        if (!obj.found) return {};  // no eraser: give up
        table_z_ = -obj.support;
        eraser_ = Eigen::Vector3d(obj.top_center.x(), obj.top_center.y(), -obj.top);
        Next(Phase::kAboveEraser);
        break;
      }
      case Phase::kAboveEraser:
        if (move_.Toward(Grasp(0.10)) && Near(tcp, Grasp(0.10))) Next(Phase::kDescend);
        break;
      case Phase::kDescend:
        if (move_.Toward(Grasp(0.0)) && Near(tcp, Grasp(0.0))) Next(Phase::kClose);
        break;
      case Phase::kClose:
        if (f_int < 1.0 && !contact_) {
          width_ -= 0.004;
        } else {
          contact_ = true;
          Regulate(f_int);
          if (std::abs(f_int - grip_) < 1.5) ++stable_;
          if (stable_ >= 5) {
            seat_ = tcp.translation().z() - table_z_;
            Next(Phase::kLift);
          }
        }
        width_ = std::max(width_, 0.0);
        break;
      case Phase::kLift:
        Regulate(f_int);
        if (move_.Toward(Grasp(0.10)) && Near(tcp, Grasp(0.10))) Next(Phase::kBoardView);
        break;
      case Phase::kBoardView:
        Regulate(f_int);
        if (move_.Toward(kBoardView) && Near(tcp, kBoardView) && timer_ > 5) Next(Phase::kFitBoard);
        break;
      case Phase::kFitBoard: {
        Regulate(f_int);
        if (o.depth == nullptr || o.depth->stamp < o.frame.t - 0.2) break;
        const auto plane =
            sensors::FitPlane(o.depth->depth().data(), o.depth_intrinsics, tcp * o.T_tcp_depth,
                              {0, 0, -1}, kBoardCenter, {0.15, 0.1}, 0.003, kFingerRange);
        if (!plane.found) return {};  // no board: give up
        plane_ = plane;
        // Pad flat on the fitted plane: the approach axis along -normal.
        R_cmd_ = Eigen::Quaterniond::FromTwoVectors(R_turned_.col(2), -plane.normal).matrix() *
                 R_turned_;
        // The wipe: two rows of three passes each (out, back, out), joined on the board at
        // the clean margin.
        for (int row = 0; row < 2; ++row) {
          const double a = row == 0 ? kWipeX0 : kWipeX1, b = row == 0 ? kWipeX1 : kWipeX0;
          for (double x : {a, b, a, b}) path_.emplace_back(x, kRows[row]);
        }
        Next(Phase::kAboveBoard);
        break;
      }
      case Phase::kAboveBoard: {
        Regulate(f_int);
        const Eigen::Vector3d p = OnBoard(path_[0], 0.03);
        if (move_.Toward(p) && Near(tcp, p) && timer_ > 5) {
          if (feedback_) baseline_ = o.frame.wrench.head<3>();  // in the air: weight and bias
          Next(Phase::kTouch);
        }
        break;
      }
      case Phase::kTouch: {
        Regulate(f_int);
        // The last 3 cm at 0.3 x speed; ref-wrench's force is in before the felt lands.
        const Eigen::Vector3d p = OnBoard(path_[0], 0.0);
        if (wrench_) f_cmd_ = std::min(press_, f_cmd_ + 2.0 * press_ * kDt);
        if (move_.Toward(p, 0.3) && timer_ > 12) Next(Phase::kWipe);
        break;
      }
      case Phase::kWipe: {
        Regulate(f_int);
        if (feedback_) {
          // The board's push on the pad, along the plane normal in the TCP frame.
          const Eigen::Vector3d df = o.frame.wrench.head<3>() - baseline_;
          const double normal = df.dot(tcp.linear().transpose() * plane_.normal);
          f_cmd_ = std::clamp(f_cmd_ + kForceGain * (press_ - normal), 0.0, 25.0);
        }
        // Slow into and out of each reversal (over kRamp): a full-speed reversal flips the
        // arm's tracking lag at once and the pad unloads.
        const Eigen::Vector2d& goal = path_[static_cast<size_t>(pass_)];
        const Eigen::Vector2d& prev = path_[static_cast<size_t>(std::max(0, pass_ - 1))];
        const Eigen::Vector2d at = move_.command().head<2>();
        const double scale =
            std::clamp(std::min((goal - at).norm(), (at - prev).norm()) / kRamp, 0.25, 1.0);
        const Eigen::Vector3d p = OnBoard(goal, 0.0);
        if (move_.Toward(p, scale)) {
          if (++pass_ >= static_cast<int>(path_.size())) Next(Phase::kLiftOff);
        }
        break;
      }
      case Phase::kLiftOff: {
        Regulate(f_int);
        f_cmd_ = 0.0;
        const Eigen::Vector3d p = OnBoard(path_.back(), 0.08);
        if (move_.Toward(p) && Near(tcp, p)) Next(Phase::kCarryBack);
        break;
      }
      case Phase::kCarryBack:
        Regulate(f_int);
        R_cmd_ = R_turned_;
        if (move_.Toward(Grasp(0.10)) && Near(tcp, Grasp(0.10))) Next(Phase::kSetDown);
        break;
      case Phase::kSetDown:
        Regulate(f_int);
        if (move_.Toward(Grasp(0.002)) && Near(tcp, Grasp(0.002))) Next(Phase::kRelease);
        break;
      case Phase::kRelease:
        width_ = kOpen;
        if (timer_ > 10) Next(Phase::kRetreat);
        break;
      case Phase::kRetreat:
        move_.Toward(Grasp(0.12));
        break;
    }
    Action a = ActionAt(o, move_.command(), width_);
    a.r6d = core::ToRot6d(R0_.transpose() * R_cmd_);
    // The predicted external force on the tool: the board pushing back along its normal (base
    // frame -> start TCP frame; control/virtual_target.h).
    a.f = R0_.transpose() * (f_cmd_ * plane_.normal);
    return {a};
  }

 private:
  enum class Phase {
    kTurn,
    kLocateEraser,
    kAboveEraser,
    kDescend,
    kClose,
    kLift,
    kBoardView,
    kFitBoard,
    kAboveBoard,
    kTouch,
    kWipe,
    kLiftOff,
    kCarryBack,
    kSetDown,
    kRelease,
    kRetreat
  };
  static constexpr double kQuarterPi = 0.7853981633974483;
  static std::vector<ParamDoc> Docs(bool use_wrench) {
    std::vector<ParamDoc> d = {{"grasp_force_N", 15.0, 0.5, 40.0, "grasp force on the eraser (N)"}};
    if (use_wrench)
      d.push_back({"press_force_N", 10.0, 0.0, 30.0, "normal force it wipes with (N)"});
    else
      d.push_back({"press_depth_m", DefaultDemoStats().Get("whiteboard_press_depth_m"), -0.005,
                   0.02, "TCP below the fitted board while wiping (m)"});
    return d;
  }
  static constexpr double kForceGain = 0.4;       // N of f per N of error, per period
  static constexpr double kSeatBelowTop = 0.019;  // m, TCP below the eraser's top at the grasp
  // The workcell layout (as in the demonstrations): where to look for the eraser and the board,
  // and the drawing area's wipe rows (base frame).
  inline static const Eigen::Vector3d kEraserView{0.45, 0.25, 0.33};
  inline static const Eigen::Vector3d kBoardView{0.47, -0.08, 0.33};
  inline static const Eigen::Vector2d kBoardCenter{0.5, -0.08};
  static constexpr double kWipeX0 = 0.35, kWipeX1 = 0.65;
  static constexpr double kRamp = 0.04;  // m of slow-down before and speed-up after a reversal
  static constexpr double kRows[2] = {-0.125, -0.035};

  // TCP over the eraser's place: h above the grasp height (top less the seat).
  Eigen::Vector3d Grasp(double h) const {
    return {eraser_.x(), eraser_.y(), eraser_.z() - kSeatBelowTop + h};
  }
  // TCP with the felt h above the fitted board at (x, y); ref-no-wrench presses depth_ in.
  Eigen::Vector3d OnBoard(const Eigen::Vector2d& xy, double h) const {
    return {xy.x(), xy.y(), plane_.HeightAt(xy.x(), xy.y()) + seat_ + h - depth_};
  }
  bool Near(const Eigen::Isometry3d& tcp, const Eigen::Vector3d& p) const {
    return (tcp.translation() - p).norm() < 0.006 || timer_ > 40;
  }
  void Next(Phase p) {
    phase_ = p;
    timer_ = 0;
    stable_ = 0;
  }
  // Integral regulation of the grasp force through the width (as the bottle policy).
  void Regulate(double f_int) {
    if (contact_) width_ = std::max(0.0, width_ - 1e-4 * (grip_ - f_int));
  }

  bool wrench_, feedback_;  // a force channel (f); F/T feedback on it
  WaypointFollower move_;
  Phase phase_ = Phase::kTurn;
  Eigen::Matrix3d R0_ = Eigen::Matrix3d::Identity(), R_turned_ = R0_, R_cmd_ = R0_;
  double grip_ = 0.0, press_ = 0.0;  // N, grasp_force_N and press_force_N
  double depth_ = 0.0;               // m, press_depth_m (0 with a force channel)
  double width_ = kOpen, turn_ = 0.0, table_z_ = 0.0, seat_ = 0.0, f_cmd_ = 0.0;
  Eigen::Vector3d eraser_ = Eigen::Vector3d::Zero(), baseline_ = Eigen::Vector3d::Zero();
  sensors::PlaneFit plane_;
  std::vector<Eigen::Vector2d> path_;
  bool contact_ = false;
  int timer_ = 0, stable_ = 0, pass_ = 0;
};

}  // namespace

const std::vector<PolicyInfo>& ReferencePolicies() {
  static const std::vector<PolicyInfo> list = {
      {"ref-grasp-force", "bottle_pick_place",
       "depth-located grasp, grasp force from motor current regulated to 10 N"},
      {"ref-no-grasp-force", "bottle_pick_place",
       "same motion, width only: closes to the demonstrations' encoder width in the air"},
      {"ref-demo-command", "bottle_pick_place",
       "same motion, width only: closes to the demonstrations' commanded width in the air"},
      {"ref-stall-hold", "bottle_pick_place",
       "same motion, encoder only: closes until the fingers stall, holds that command"},
      {"ref-full-close", "bottle_pick_place",
       "same motion, no grasp sensing: commands the gripper fully closed (current limit)"},
      {"ref-wrench", "whiteboard_erase",
       "depth-fitted board, 10 N normal force predicted and corrected by the F/T sensor"},
      {"ref-no-wrench", "whiteboard_erase",
       "same motion, positions only: the TCP as far into the fitted board as demonstrated"},
      {"ref-ff-force", "whiteboard_erase",
       "same motion, no F/T: ref-wrench's 10 N force action fed forward without feedback"},
      {"ref-tactile", "nested_cup_release",
       "loosens until the pads' marker fields step as the inner cup leaves, then holds"},
      {"ref-no-tactile", "nested_cup_release",
       "loosens its command by the demonstrations' median release opening, then holds"},
      {"ref-force-release", "nested_cup_release",
       "loosens until the motor-current grasp force steps down as the inner cup leaves"},
      {"ref-width-release", "nested_cup_release",
       "loosens until the fingers' deflection beyond the command (encoder) steps down"},
  };
  return list;
}

void RequirePolicyOfTask(const std::string& policy, const std::string& task) {
  for (const auto& p : ReferencePolicies()) {
    if (p.name == policy && p.task != task)
      throw core::UserError("--policy " + policy + " is a reference policy of task " + p.task +
                            ", not " + task);
  }
}

std::unique_ptr<Policy> MakeReferencePolicy(const std::string& name) {
  using Bottle = BottlePolicy::Mode;
  if (name == "ref-grasp-force") return std::make_unique<BottlePolicy>(Bottle::kForce);
  if (name == "ref-no-grasp-force") return std::make_unique<BottlePolicy>(Bottle::kDemoWidth);
  if (name == "ref-demo-command") return std::make_unique<BottlePolicy>(Bottle::kDemoCommand);
  if (name == "ref-stall-hold") return std::make_unique<BottlePolicy>(Bottle::kStallHold);
  if (name == "ref-full-close") return std::make_unique<BottlePolicy>(Bottle::kFullClose);
  using Board = WhiteboardPolicy::Mode;
  if (name == "ref-wrench") return std::make_unique<WhiteboardPolicy>(Board::kWrench);
  if (name == "ref-no-wrench") return std::make_unique<WhiteboardPolicy>(Board::kPositions);
  if (name == "ref-ff-force") return std::make_unique<WhiteboardPolicy>(Board::kFeedForward);
  using Cups = CupPolicy::Mode;
  if (name == "ref-tactile") return std::make_unique<CupPolicy>(Cups::kTactile);
  if (name == "ref-no-tactile") return std::make_unique<CupPolicy>(Cups::kOpening);
  if (name == "ref-force-release") return std::make_unique<CupPolicy>(Cups::kForce);
  if (name == "ref-width-release") return std::make_unique<CupPolicy>(Cups::kWidth);
  std::string known;
  for (const auto& p : ReferencePolicies()) known += (known.empty() ? "" : ", ") + p.name;
  throw core::UserError("--policy: unknown policy '" + name + "' (known: " + known + ")");
}

}  // namespace omniumi::tasks
