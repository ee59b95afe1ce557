#pragma once
// Metric state machines of the tasks, fed per physics tick with what the task extracts from the
// simulator, so that they can be tested on constructed sequences.

namespace omniumi::tasks {

// Grasp of one object by two pads: established after both pads touch it for `establish_s`
// (each pad's contact may drop out for up to `grace_s`), slip = motion along the approach axis
// while a pad touches it, and the end of the grasp (no pad contact for `grace_s`) classified as
// a set-down (inside the target zone) or a loss.
class GraspTracker {
 public:
  struct Tick {
    double t = 0.0;
    bool left = false, right = false;  // pad contacts
    double axial = 0.0;                // object position along the approach axis, TCP frame (m)
    bool in_set_down_zone = false;     // where letting go is a placement
  };
  explicit GraspTracker(double establish_s = 0.3, double grace_s = 0.05)
      : establish_(establish_s), grace_(grace_s) {}
  void Update(const Tick& k);

  [[nodiscard]] bool established() const { return established_; }
  [[nodiscard]] double slip() const { return slip_; }
  [[nodiscard]] bool ended() const { return ended_at_ >= 0.0; }
  [[nodiscard]] double ended_at() const { return ended_at_; }
  [[nodiscard]] bool lost() const { return lost_; }  // ended outside the set-down zone
  [[nodiscard]] bool touching() const { return touching_; }

 private:
  double establish_, grace_;
  double left_seen_ = -1e9, right_seen_ = -1e9, both_since_ = -1.0, none_since_ = -1.0;
  double axial0_ = 0.0, slip_ = 0.0, ended_at_ = -1.0;
  bool established_ = false, lost_ = false, touching_ = false, zone_at_letting_go_ = false;
};

// Nested-cup outcome from the cups' drops below their held places (m, negative = down).
struct CupOutcome {
  bool success;
  const char* outcome;  // selective_release | both_retained | both_dropped
};
CupOutcome ClassifyCupRelease(double inner_dz, double outer_dz, double drop_distance);

}  // namespace omniumi::tasks
