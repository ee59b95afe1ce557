#pragma once
// Nested-cup selective release (paper Sec. 4.3, tactile): the gripper holds two nested,
// upside-down cups; the policy must loosen the grip until the inner cup drops while the outer
// one stays held. Outcomes: selective_release (success), both_retained, both_dropped.

#include <utility>

#include "tasks/task.h"

namespace omniumi::tasks {

class CupTask final : public Task {
 public:
  CupTask();
  [[nodiscard]] std::string name() const override { return "nested_cup_release"; }
  [[nodiscard]] std::vector<TableColumn> table_columns() const override {
    return {{"pad force at the end, mean (N)", "pad_force_end_N", 1.0, 2, false}};
  }

 protected:
  [[nodiscard]] std::string scene() const override { return "nested_cup_release"; }
  void Randomize(core::Rng& rng, mjModel* m, mjData* d) override;
  void Begin(const mjModel* m, mjData* d) override;
  void Start(mjModel* m, mjData* d) override;
  void Monitor(double t, const mjModel* m, const mjData* d) override;
  [[nodiscard]] bool Done(double t) const override;
  void Finish(const mjModel* m, const mjData* d, EpisodeResult* r) override;
  [[nodiscard]] double time_limit() const override { return 15.0; }
  [[nodiscard]] double hold_width() const override { return 0.051; }

 private:
  // How far each cup (inner, outer) hangs below its place at the start, along z (m).
  [[nodiscard]] std::pair<double, double> Drops(const mjData* d) const;
  int outer_ = -1, inner_ = -1, finger_l_ = -1, finger_r_ = -1;
  double width0_ = -1, inner_drop_opening_ = -1, outer_drop_opening_ = -1;
  double k_outer_ = 0, k_inner_ = 0, friction_ = 0, mass_outer_ = 0, mass_inner_ = 0;
  double inner_drop_t_ = -1, outer_drop_t_ = -1, inner_drop_force_ = -1, pad_force_ = 0;
  Eigen::Vector3d outer_rel0_ = Eigen::Vector3d::Zero(), inner_rel0_ = Eigen::Vector3d::Zero();
  bool started_ = false;
};

}  // namespace omniumi::tasks
