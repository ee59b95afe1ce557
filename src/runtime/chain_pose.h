#pragma once
// A frame fixed on the arm (the F/T sensor), from the URDF forward kinematics of the joint
// readings: the pose a robot uses for the sensor's orientation in gravity compensation, where a
// handheld device uses its tracker. The arm stack pushes every joint reading; Read(t) reports
// the frame at the kept reading nearest t - lag_s. Push and Read do not allocate, throw or read
// a clock.

#include <array>

#include <Eigen/Geometry>

#include "control/kinematics.h"
#include "control/robot_model.h"
#include "hal/devices.h"

namespace omniumi::runtime {

class ChainPose final : public hal::PoseTracker {
 public:
  struct Spec {
    Eigen::Isometry3d T_world_base = Eigen::Isometry3d::Identity();  // gravity's frame
    Eigen::Isometry3d T_tip_frame = Eigen::Isometry3d::Identity();   // in the chain's tip link
    // The reader's samples describe the state this much before their stamp: the pose asked at
    // t is the reading's nearest t - lag_s (in the twin, a MuJoCo sensor after mj_step measured
    // the state at the start of that step: one physics step).
    double lag_s = 0.0;
  };
  // chain: the URDF chain base -> tip (copied; an appended tool frame is kept in T_tip_frame's
  // stead, so pass the bare chain).
  ChainPose(const control::RobotModel& chain, const Spec& spec);

  // One joint reading (its stamp and q are used). The oldest of the kept ones is dropped.
  void Push(const hal::ArmState& state);
  // Invalid until a reading was pushed.
  hal::Status Read(double t, hal::PoseSample* sample) override;
  // The same frame in the chain's base (T_base_frame, without spec().T_world_base): what a
  // controller working in the base frame uses. False until a reading was pushed.
  bool ReadInBase(double t, Eigen::Isometry3d* T_base_frame);
  [[nodiscard]] const Spec& spec() const { return spec_; }

  static constexpr int kKept = 4;

 private:
  control::RobotModel chain_;
  Spec spec_;
  control::KinematicsData kin_;
  // FK of the kept reading nearest t - lag_s (the newer one on a tie) into kin_; false if none.
  bool Nearest(double t);
  std::array<double, kKept> stamp_{};
  std::array<Eigen::VectorXd, kKept> q_;
  int n_ = 0, next_ = 0;
};

}  // namespace omniumi::runtime
