#include "sim/tactile_fit.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/rng.h"
#include "sim/model.h"

#include "sim/scene.h"
#include "sim/sensor_models.h"
#include "sim/twin.h"

namespace omniumi::sim {

TactileFitResult FitTactileEmbedding(double seconds, int dims, std::uint64_t seed) {
  if (!(seconds > 0.0)) throw core::UserError("--seconds: must be > 0");
  Twin twin(ResolveScene("handheld_block"), Twin::Options::WithSeed(seed));
  const SensorProfile profile = LoadSensorProfile(DefaultSensorProfilePath());
  const sensors::ElasticMarkerModel gel({});
  SimTactileSensor left(twin.model(), twin.data(), "pad_left_geom", "pad_left", gel,
                        "handheld_block");
  SimTactileSensor right(twin.model(), twin.data(), "pad_right_geom", "pad_right", gel,
                         "handheld_block");
  // Slide the (mocap) block between the pads on a smooth seeded path: along the approach axis
  // and across the fingers by a few millimetres and tilted a little, so the pads see contact
  // at different places and friction-limited shear besides the squeeze cycle's normal load.
  const int block =
      twin.model()->body_mocapid[RequireId(twin.model(), mjOBJ_BODY, "block", "handheld_block")];
  if (block < 0)
    throw core::UserError("scenes/handheld_block.xml: body 'block' must be a mocap body");
  mjData* d = twin.data();
  const Eigen::Vector3d p0(d->mocap_pos + 3 * block);
  core::Rng rng(seed, 0, "tactile_fit_path");
  double ph[6];
  for (double& x : ph) x = rng.Uniform(0.0, 6.283185307179586);
  twin.loop().Add("record.block", Stage::kWrite, 1000.0, [=](double t, double) {
    const double a = 0.004;
    d->mocap_pos[3 * block + 0] =
        p0.x() + a * std::sin(0.37 * 6.2832 * t + ph[0]) * std::sin(0.05 * 6.2832 * t + ph[1]);
    d->mocap_pos[3 * block + 2] =
        p0.z() + a * std::sin(0.29 * 6.2832 * t + ph[2]) * std::sin(0.07 * 6.2832 * t + ph[3]);
    const double tilt = 0.08 * std::sin(0.23 * 6.2832 * t + ph[4]);
    d->mocap_quat[4 * block + 0] = std::cos(0.5 * tilt);
    d->mocap_quat[4 * block + 1] = std::sin(0.5 * tilt);  // about world x (across the fingers)
    d->mocap_quat[4 * block + 2] = 0.0;
    d->mocap_quat[4 * block + 3] = 0.0;
    return core::Status::Ok();
  });
  std::vector<sensors::MarkerField> rows;
  sensors::MarkerField dm;
  twin.loop().Add("record.tactile", Stage::kRead, profile.tactile.rate_hz, [&](double t, double) {
    (void)left.Read(t, dm.data());
    rows.push_back(dm);
    (void)right.Read(t, dm.data());
    rows.push_back(dm);
    return core::Status::Ok();
  });
  twin.Run(seconds);
  Eigen::MatrixXd X(static_cast<Eigen::Index>(rows.size()), sensors::kMarkerDims);
  for (size_t i = 0; i < rows.size(); ++i)
    X.row(static_cast<Eigen::Index>(i)) = rows[i].transpose();
  TactileFitResult r{sensors::TactilePca::Fit(X, dims), static_cast<int>(rows.size()), 0.0};
  const Eigen::MatrixXd C = X.rowwise() - X.colwise().mean();
  const double total = C.squaredNorm() / static_cast<double>(X.rows() - 1);
  r.explained = total > 0 ? r.pca.explained_variance().sum() / total : 0.0;
  for (const auto& x : rows) r.max_norm = std::max(r.max_norm, x.norm());
  return r;
}

}  // namespace omniumi::sim
