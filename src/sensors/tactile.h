#pragma once
// Visuotactile pad model shared with the hardware: a 9 x 7 marker grid in the gel (63 markers,
// a 126-D marker offset vector dm per pad, as in the paper), the elastic model that turns
// contact loads on the pad into marker displacements, per-pad summaries, a slip indicator, a
// fitted PCA tactile embedding z_tac = phi(dm), and the tactile image proxy.
//
// Pad frame: origin at the gel surface centre, z = inward normal (towards the grasped object),
// x/y in the surface (x across the finger, y along the approach axis). Markers lie at depth h
// below the surface. Loads are point forces *on the pad* at surface points: a pressing object
// gives f_z < 0 (it pushes the gel outward, away from the object); the normal load is P = -f_z.
//
// Elastic model: linear-elastic half-space (the gel), superposition of point loads (in the
// manner of Taxim), using the displacements *below* the surface at the marker depth h:
//   normal load P (Boussinesq):   u_r = (1+nu) P / (2 pi E) [ r h / R^3 - (1-2nu) r / (R (R+h)) ]
//                                 u_z = (1+nu) P / (2 pi E R) [ 2 (1-nu) + h^2 / R^2 ]
//   tangential load Q along x (Cerruti):
//       u_x = (1+nu) Q / (2 pi E R) [ 1 + x^2/R^2 + (1-2nu) (R/(R+h) - x^2/(R+h)^2) ]
//       u_y = (1+nu) Q / (2 pi E R) [ x y / R^2 - (1-2nu) x y / (R+h)^2 ]
// with R = sqrt(r^2 + h^2). For a nearly incompressible gel, normal load spreads markers
// outward from the contact and shear translates them along the shear.

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/status.h"

namespace omniumi::sensors {

constexpr int kMarkerRows = 9;  // along pad y
constexpr int kMarkerCols = 7;  // along pad x
constexpr int kMarkers = kMarkerRows * kMarkerCols;
constexpr int kMarkerDims = 2 * kMarkers;                   // 126
using MarkerField = Eigen::Matrix<double, kMarkerDims, 1>;  // [dx0, dy0, dx1, dy1, ...], m
using MarkerDepth = Eigen::Matrix<double, kMarkers, 1>;     // indentation u_z per marker, m

struct PadLoad {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // m, on the surface, pad frame
  Eigen::Vector3d force = Eigen::Vector3d::Zero();     // N, on the pad, pad frame
};

class ElasticMarkerModel {
 public:
  struct Spec {
    double width = 0.018;         // m, grid extent along x (first to last column)
    double height = 0.026;        // m, along y
    double depth = 0.001;         // m, marker depth h below the surface
    double youngs_modulus = 3e5;  // Pa, soft silicone gel
    double poisson = 0.49;
  };
  explicit ElasticMarkerModel(const Spec& spec);  // throws core::UserError on bad values
  // Marker rest positions (x, y) in the pad frame, index = row * kMarkerCols + col.
  [[nodiscard]] const std::array<Eigen::Vector2d, kMarkers>& markers() const { return markers_; }
  // dm (and optionally indentation) from point loads. Allocation-free.
  void Compute(const PadLoad* loads, int n, MarkerField* dm, MarkerDepth* depth = nullptr) const;
  [[nodiscard]] const Spec& spec() const { return spec_; }

 private:
  Spec spec_;
  std::array<Eigen::Vector2d, kMarkers> markers_;
};

// Per-pad summaries of a marker field.
struct TactileSummary {
  double norm = 0.0;                                // ||dm||_2, m
  Eigen::Vector2d shear = Eigen::Vector2d::Zero();  // mean marker translation, m (shear proxy)
  double spread =
      0.0;  // mean outward displacement from the field's centre of action, m (normal proxy)
  double rate = 0.0;  // ||dm_t - dm_{t-1}|| / dt, m/s
  bool slip = false;  // rate above the slip threshold while loaded
};

class TactileSummarizer {
 public:
  struct Spec {
    double slip_rate = 0.002;  // m/s of ||d dm / dt|| counted as slip
    double min_norm = 1e-5;    // m: below, the pad is unloaded and never slips
  };
  TactileSummarizer(const ElasticMarkerModel& model, const Spec& spec)
      : model_(model), spec_(spec) {}
  TactileSummary Update(double t, const MarkerField& dm);

 private:
  const ElasticMarkerModel& model_;
  Spec spec_;
  MarkerField prev_ = MarkerField::Zero();
  double t_prev_ = -1.0;
};

// PCA tactile encoder z_tac = W^T (dm - mean), fitted on recorded marker fields.
class TactilePca {
 public:
  // Fits `dims` components on rows of `samples` (N x 126, N > dims). Throws core::UserError.
  static TactilePca Fit(const Eigen::MatrixXd& samples, int dims);
  // Text file: "omniumi-tactile-pca 1 <in> <dims>", the mean, then one component per line,
  // then the explained variance per component. Written atomically (temp file + rename).
  void Save(const std::string& path) const;
  static TactilePca Load(const std::string& path);  // core::UserError naming file and problem

  [[nodiscard]] int dims() const { return static_cast<int>(components_.cols()); }
  // z (dim dims()) for a marker field; allocation-free once z has the right size.
  void Encode(const MarkerField& dm, Eigen::VectorXd* z) const;
  [[nodiscard]] MarkerField Decode(const Eigen::VectorXd& z) const;
  [[nodiscard]] const Eigen::VectorXd& explained_variance() const { return variance_; }

 private:
  MarkerField mean_ = MarkerField::Zero();
  Eigen::MatrixXd components_;  // 126 x dims, orthonormal columns
  Eigen::VectorXd variance_;
};

}  // namespace omniumi::sensors
