#include "tasks/ref_policies.h"

#include <algorithm>
#include <vector>

#include "tasks/demo_stats.h"
#include "tasks/policy_kit.h"

namespace omniumi::tasks {

namespace {

using namespace kit;  // the policies are written in the kit's words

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
    const Eigen::Vector3d p_base_tcp = (o.T_base_start * o.T_start_tcp).translation();
    if (!started_) {
      started_ = true;
      p_base_hold_ = p_base_tcp;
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
    return {ActionAt(o, p_base_hold_, std::min(w_, kOpen))};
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
  Eigen::Vector3d p_base_hold_ = Eigen::Vector3d::Zero();  // the TCP where it started
  double w0_ = 0.0, w_ = 0.0, opening_ = 0.0;
  double prev_load_ = 0.0;
};

}  // namespace

std::unique_ptr<Policy> MakeCupPolicy(const std::string& name) {
  using Mode = CupPolicy::Mode;
  if (name == "ref-tactile") return std::make_unique<CupPolicy>(Mode::kTactile);
  if (name == "ref-no-tactile") return std::make_unique<CupPolicy>(Mode::kOpening);
  if (name == "ref-force-release") return std::make_unique<CupPolicy>(Mode::kForce);
  if (name == "ref-width-release") return std::make_unique<CupPolicy>(Mode::kWidth);
  return nullptr;
}

}  // namespace omniumi::tasks
