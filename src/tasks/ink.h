#pragma once
// Dry-erase ink on a board as state: a grid of cells (board frame, metres) that an eraser pad
// wears off with an Archard-style law. Each inked cell under the pad accumulates
// max(0, p - p_min) * ds (pressure above the dislodging threshold times the distance slid) and
// is clean once that exceeds `wear_to_erase`: a light touch leaves ink, a firm wipe erases it,
// and where one turns into the other is set by p_min and wear_to_erase (README "Tasks").
// MuJoCo-free; the whiteboard task feeds it the pad's pose and normal force each tick.

#include <vector>

#include <Eigen/Core>

namespace omniumi::tasks {

class InkBoard {
 public:
  struct Spec {
    double width = 0.6, height = 0.4;  // m, inked area
    double cell = 0.002;               // m
    double p_min = 700.0;              // Pa: below this the felt slides over the ink
    double wear_to_erase = 60.0;       // Pa m (= N/m) above p_min to clean a cell
  };
  explicit InkBoard(const Spec& spec);

  // Inks the cells within half_width of the segment a-b (board frame).
  void DrawStroke(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double half_width);
  // The pad, a rectangle of half sizes (hx, hy) at `center` turned by `yaw`, pressing with
  // `force` (N) while sliding `ds` (m) this step. The pressure is the linear field over the pad
  // with that total and its centre at `cop` (pad frame; zero = uniform), clipped at zero.
  void Wipe(const Eigen::Vector2d& center, double yaw, double hx, double hy, double force,
            double ds, const Eigen::Vector2d& cop = Eigen::Vector2d::Zero());

  [[nodiscard]] int inked_cells() const { return inked_; }
  [[nodiscard]] int initial_cells() const { return initial_; }
  // Ink left / ink drawn (0 when nothing was drawn).
  [[nodiscard]] double residual_fraction() const;
  [[nodiscard]] bool inked(int ix, int iy) const { return cell(ix, iy).ink; }
  [[nodiscard]] int nx() const { return nx_; }
  [[nodiscard]] int ny() const { return ny_; }
  [[nodiscard]] const Spec& spec() const { return spec_; }

 private:
  struct Cell {
    bool ink = false;
    double wear = 0.0;
  };
  [[nodiscard]] const Cell& cell(int ix, int iy) const {
    return cells_[static_cast<size_t>(iy) * static_cast<size_t>(nx_) + static_cast<size_t>(ix)];
  }
  Cell& cell(int ix, int iy) {
    return cells_[static_cast<size_t>(iy) * static_cast<size_t>(nx_) + static_cast<size_t>(ix)];
  }
  Spec spec_;
  int nx_ = 0, ny_ = 0, inked_ = 0, initial_ = 0;
  std::vector<Cell> cells_;
};

}  // namespace omniumi::tasks
