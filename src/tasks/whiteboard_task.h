#pragma once
// Whiteboard erasing (paper Sec. 4.3, external wrench): pick the eraser up from the table,
// wipe the red drawings off the board with sustained normal force, put the eraser back.
// The ink is state on the board (tasks/ink.h): each physics tick the felt-board contact forces
// (total and centre of pressure) and the pad's slide over the board wear the cells under it.
// Metrics: residual_fraction (ink left / ink drawn), Success@5 % (the headline) and @50 %, the
// mean and minimum normal force while wiping (0.1 s means between the first and last felt
// contact, 0.5 s trimmed at each end), their standard deviation, the force oscillation (RMS of the
// 1 kHz force about each 0.1 s mean), and whether the eraser went back to its place.

#include <vector>

#include "tasks/ink.h"
#include "tasks/task.h"

namespace omniumi::tasks {

class WhiteboardTask final : public Task {
 public:
  WhiteboardTask();
  [[nodiscard]] std::string name() const override { return "whiteboard_erase"; }
  [[nodiscard]] std::vector<TableColumn> table_columns() const override {
    return {{"Success@5 %", "success_at_5pct", 1.0, 0, true},
            {"Success@50 %", "success_at_50pct", 1.0, 0, true},
            {"residual red area, mean (%)", "residual_fraction", 100.0, 1, false},
            {"normal force while wiping, mean (N)", "mean_normal_force_N", 1.0, 1, false},
            {"min (N)", "min_normal_force_N", 1.0, 1, false}};
  }
  // Board half sizes (m) and the drawing area in board coordinates (origin at the corner).
  static constexpr double kBoardHx = 0.2, kBoardHy = 0.15;
  [[nodiscard]] const InkBoard& ink() const { return ink_; }

 protected:
  [[nodiscard]] std::string scene() const override { return "whiteboard_erase"; }
  void Randomize(core::Rng& rng, mjModel* m, mjData* d) override;
  void Begin(const mjModel* m, mjData* d) override;
  void Monitor(double t, const mjModel* m, const mjData* d) override;
  [[nodiscard]] bool Done(double t) const override;
  void Finish(const mjModel* m, const mjData* d, EpisodeResult* r) override;
  [[nodiscard]] double time_limit() const override { return 50.0; }
  [[nodiscard]] long texture_version() const override { return ink_version_; }
  void PaintTextures(sim::TextureSink* sink) override;

 private:
  struct Window {
    double t;
    double force;  // mean felt normal force over the window (N)
    double var;    // variance of the 1 kHz felt force within the window (N^2)
  };
  int board_ = -1, board_geom_ = -1, eraser_ = -1, felt_ = -1, block_ = -1, ink_tex_ = -1;
  double hx_ = 0.0225, hy_ = 0.06;  // felt half sizes
  double mass_ = 0.15, felt_friction_ = 0.3, height_offset_ = 0, tilt_x_ = 0, tilt_y_ = 0;
  Eigen::Vector2d eraser_xy0_ = Eigen::Vector2d::Zero();
  InkBoard ink_{InkBoard::Spec{}};
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> strokes_;
  // Monitoring.
  bool was_touching_ = false, lifted_ = false;
  Eigen::Vector2d last_pad_ = Eigen::Vector2d::Zero();
  double first_contact_ = -1, last_contact_ = -1, rest_since_ = -1, wiped_m_ = 0;
  double window_sum_ = 0, window_sq_ = 0, max_force_ = 0;
  int window_n_ = 0;
  long ink_version_ = 0;
  std::vector<Window> windows_;
};

}  // namespace omniumi::tasks
