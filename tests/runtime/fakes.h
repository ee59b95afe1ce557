#pragma once
// Fake hal devices for the runtime's tests: what a robot's drivers would return, set by hand.

#include <gmock/gmock.h>

#include "hal/devices.h"

namespace omniumi::runtime::testing {

class FakeFt final : public hal::ForceTorqueSensor {
 public:
  hal::Status Read(double t, hal::WrenchSample* s) override {
    s->stamp = t;
    s->w = w;
    return hal::Status::Ok();
  }
  core::Vector6d w = core::Vector6d::Zero();
};

class FakePose final : public hal::PoseTracker {
 public:
  hal::Status Read(double t, hal::PoseSample* s) override {
    s->stamp = t;
    s->pose = pose;
    s->valid = valid;
    return hal::Status::Ok();
  }
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  bool valid = true;
};

class FakeGripper final : public hal::Gripper {
 public:
  hal::Status Read(double t, hal::GripperState* s) override {
    *s = state;
    s->stamp = t;
    return hal::Status::Ok();
  }
  hal::Status Write(double, const hal::GripperCommand& c) override {
    written = c;
    ++writes;
    return hal::Status::Ok();
  }
  hal::GripperState state;
  hal::GripperCommand written;
  int writes = 0;
};

class FakeTactile final : public hal::TactileSensor {
 public:
  [[nodiscard]] int markers() const override { return 63; }
  hal::Status Read(double, double* offsets) override {
    for (int i = 0; i < 126; ++i) offsets[i] = value;
    return hal::Status::Ok();
  }
  double value = 0.0;
};

class MockArm : public hal::Arm {
 public:
  MOCK_METHOD(int, dof, (), (const, override));
  MOCK_METHOD(hal::Status, Read, (double t, hal::ArmState* state), (override));
  MOCK_METHOD(hal::Status, Write, (double t, const hal::ArmCommand& command), (override));
};

// The arm at rest at *q (read anew each time, so a test can move it): what a held arm reports.
inline void HoldAt(MockArm* arm, const Eigen::VectorXd* q) {
  ON_CALL(*arm, dof()).WillByDefault(::testing::Invoke([q] {
    return static_cast<int>(q->size());
  }));
  ON_CALL(*arm, Read(::testing::_, ::testing::_))
      .WillByDefault(::testing::Invoke([q](double t, hal::ArmState* s) {
        s->stamp = t;
        s->q = *q;
        s->qd.setZero(q->size());
        s->tau_measured.setZero(q->size());
        return hal::Status::Ok();
      }));
}

}  // namespace omniumi::runtime::testing
