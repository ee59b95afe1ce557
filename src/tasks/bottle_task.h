#pragma once
// Force-sensitive pick-and-place of a full, unopened water bottle (paper Sec. 4.3, internal
// grasp force): grasp from above, lift, place upright in the tray. Success: placed in the tray
// without slipping. Slip: the bottle's motion along the TCP approach axis while both pads hold it,
// beyond `slip_threshold_m`, or its falling out of the grasp.

#include "tasks/metrics.h"
#include "tasks/task.h"

namespace omniumi::tasks {

class BottleTask final : public Task {
 public:
  BottleTask();
  [[nodiscard]] std::string name() const override { return "bottle_pick_place"; }
  [[nodiscard]] std::vector<TableColumn> table_columns() const override {
    return {{"pad force in the air, mean (N)", "mean_pad_force_N", 1.0, 1, false},
            {"slip, mean (mm)", "slip_m", 1e3, 1, false}};
  }

 protected:
  [[nodiscard]] std::string scene() const override { return "bottle_pick_place"; }
  void Randomize(core::Rng& rng, mjModel* m, mjData* d) override;
  void Begin(const mjModel* m, mjData* d) override;
  void Monitor(double t, const mjModel* m, const mjData* d) override;
  [[nodiscard]] bool Done(double t) const override;
  void Finish(const mjModel* m, const mjData* d, EpisodeResult* r) override;

 private:
  struct State {
    double max_lift = 0.0, force_sum = 0.0, rest_since = -1.0, last_speed = 0.0;
    long force_n = 0;
  };
  int bottle_ = -1, body_geom_ = -1, cap_geom_ = -1;
  int tray_ = -1;
  double half_height_ = 0.105, radius_ = 0.0325, mass_ = 0.57, friction_ = 0.75;
  State s_;
  GraspTracker grasp_;
};

}  // namespace omniumi::tasks
