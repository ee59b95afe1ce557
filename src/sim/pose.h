#pragma once
// World poses of MuJoCo sites, bodies and geoms as Eigen isometries (from xpos and the
// row-major xmat after mj_kinematics or mj_step): the one place the twin reads rotations out of
// mjData.

#include <Eigen/Geometry>

#include <mujoco/mujoco.h>

namespace omniumi::sim {

Eigen::Isometry3d SitePose(const mjData* d, int site);
Eigen::Isometry3d BodyPose(const mjData* d, int body);
Eigen::Isometry3d GeomPose(const mjData* d, int geom);

}  // namespace omniumi::sim
