#include "tasks/ref_policies.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/rotation.h"
#include "sensors/depth_perception.h"
#include "tasks/demo_stats.h"
#include "tasks/policy_kit.h"

namespace omniumi::tasks {

namespace {

using namespace kit;  // the policies are written in the kit's words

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
    clock_.Reset(Phase::kTurn);
    width_ = kOpen;
    turn_ = 0.0;
    contact_ = false;
    f_cmd_ = 0.0;
    pass_ = 0;
    path_.clear();
  }

  ActionChunk Act(const TaskObservation& o) override {
    const Eigen::Isometry3d T_base_tcp = o.T_base_start * o.T_start_tcp;
    const double f_int = o.frame.gripper.grasp_force;
    if (clock_.phase() == Phase::kTurn && clock_.ticks() == 0) {
      move_.Start(T_base_tcp.translation());
      R0_ = o.T_base_start.linear();
      // 45 deg about the vertical: the fingers close along world x, the pad's long side on y.
      R_turned_ = Eigen::AngleAxisd(-kQuarterPi, Eigen::Vector3d::UnitZ()) * R0_;
      R_cmd_ = R0_;
    }
    clock_.Tick();
    switch (clock_.phase()) {
      case Phase::kTurn:
        turn_ = std::min(1.0, turn_ + 0.05);
        R_cmd_ = Eigen::Quaterniond(R0_).slerp(turn_, Eigen::Quaterniond(R_turned_)).matrix();
        move_.Toward(kEraserView);
        if (turn_ >= 1.0 && Reach(T_base_tcp, kEraserView) && clock_.ticks() > 25)
          Next(Phase::kLocateEraser);
        break;
      case Phase::kLocateEraser: {
        if (o.depth == nullptr || o.depth->count == 0 || o.depth->stamp < o.frame.t - 0.2) break;
        const auto obj = sensors::LocateSupportedObject(o.depth->depth().data(), o.depth_intrinsics,
                                                        T_base_tcp * o.T_tcp_depth, {0, 0, -1},
                                                        0.04, 0.005, kFingerRange);
        if (!obj.found) return {};  // no eraser: give up
        table_z_ = -obj.support;
        eraser_ = Eigen::Vector3d(obj.top_center.x(), obj.top_center.y(), -obj.top);
        Next(Phase::kAboveEraser);
        break;
      }
      case Phase::kAboveEraser:
        if (Reach(T_base_tcp, Grasp(0.10))) Next(Phase::kDescend);
        break;
      case Phase::kDescend:
        if (Reach(T_base_tcp, Grasp(0.0))) Next(Phase::kClose);
        break;
      case Phase::kClose:
        if (CloseToForce(f_int, grip_, 1.5, &width_, &contact_, &clock_)) {
          seat_ = T_base_tcp.translation().z() - table_z_;
          Next(Phase::kLift);
        }
        width_ = std::max(width_, 0.0);
        break;
      case Phase::kLift:
        Regulate(f_int);
        if (Reach(T_base_tcp, Grasp(0.10))) Next(Phase::kBoardView);
        break;
      case Phase::kBoardView:
        Regulate(f_int);
        if (Reach(T_base_tcp, kBoardView) && clock_.ticks() > 5) Next(Phase::kFitBoard);
        break;
      case Phase::kFitBoard: {
        Regulate(f_int);
        if (o.depth == nullptr || o.depth->stamp < o.frame.t - 0.2) break;
        const auto plane = sensors::FitPlane(o.depth->depth().data(), o.depth_intrinsics,
                                             T_base_tcp * o.T_tcp_depth, {0, 0, -1}, kBoardCenter,
                                             {0.15, 0.1}, 0.003, kFingerRange);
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
        if (Reach(T_base_tcp, p) && clock_.ticks() > 5) {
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
        if (move_.Toward(p, 0.3) && clock_.ticks() > 12) Next(Phase::kWipe);
        break;
      }
      case Phase::kWipe: {
        Regulate(f_int);
        if (feedback_) {
          // The board's push on the pad, along the plane normal in the TCP frame.
          const Eigen::Vector3d df = o.frame.wrench.head<3>() - baseline_;
          const double normal = df.dot(T_base_tcp.linear().transpose() * plane_.normal);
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
        if (Reach(T_base_tcp, p)) Next(Phase::kCarryBack);
        break;
      }
      case Phase::kCarryBack:
        Regulate(f_int);
        R_cmd_ = R_turned_;
        if (Reach(T_base_tcp, Grasp(0.10))) Next(Phase::kSetDown);
        break;
      case Phase::kSetDown:
        Regulate(f_int);
        if (Reach(T_base_tcp, Grasp(0.002))) Next(Phase::kRelease);
        break;
      case Phase::kRelease:
        width_ = kOpen;
        if (clock_.ticks() > 10) Next(Phase::kRetreat);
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
  void Next(Phase p) { clock_.Next(p); }
  bool Reach(const Eigen::Isometry3d& T_base_tcp, const Eigen::Vector3d& p) {
    return MoveTo(&move_, clock_, T_base_tcp, p);
  }
  void Regulate(double f_int) {
    if (contact_) width_ = std::max(0.0, RegulateWidth(width_, grip_, f_int));
  }

  bool wrench_, feedback_;  // a force channel (f); F/T feedback on it
  WaypointFollower move_;
  PhaseClock<Phase> clock_{Phase::kTurn};
  Eigen::Matrix3d R0_ = Eigen::Matrix3d::Identity(), R_turned_ = R0_, R_cmd_ = R0_;
  double grip_ = 0.0, press_ = 0.0;  // N, grasp_force_N and press_force_N
  double depth_ = 0.0;               // m, press_depth_m (0 with a force channel)
  double width_ = kOpen, turn_ = 0.0, table_z_ = 0.0, seat_ = 0.0, f_cmd_ = 0.0;
  Eigen::Vector3d eraser_ = Eigen::Vector3d::Zero(), baseline_ = Eigen::Vector3d::Zero();
  sensors::PlaneFit plane_;
  std::vector<Eigen::Vector2d> path_;
  bool contact_ = false;
  int pass_ = 0;
};

}  // namespace

std::unique_ptr<Policy> MakeWhiteboardPolicy(const std::string& name) {
  using Mode = WhiteboardPolicy::Mode;
  if (name == "ref-wrench") return std::make_unique<WhiteboardPolicy>(Mode::kWrench);
  if (name == "ref-no-wrench") return std::make_unique<WhiteboardPolicy>(Mode::kPositions);
  if (name == "ref-ff-force") return std::make_unique<WhiteboardPolicy>(Mode::kFeedForward);
  return nullptr;
}

}  // namespace omniumi::tasks
