#pragma once
// Abstract device interfaces in the ros2_control manner: a driver (hardware or simulation) is
// read at the start of a loop tick and written at its end. Implementations must not allocate,
// throw or block in Read()/Write(); they report problems through the returned Status.

#include "core/status.h"
#include "hal/types.h"

namespace omniumi::hal {

using core::Status;

class Arm {
 public:
  virtual ~Arm() = default;
  [[nodiscard]] virtual int dof() const = 0;
  virtual Status Read(double t, ArmState* state) = 0;
  virtual Status Write(double t, const ArmCommand& command) = 0;
};

class Gripper {
 public:
  virtual ~Gripper() = default;
  virtual Status Read(double t, GripperState* state) = 0;
  virtual Status Write(double t, const GripperCommand& command) = 0;
};

class ForceTorqueSensor {
 public:
  virtual ~ForceTorqueSensor() = default;
  virtual Status Read(double t, WrenchSample* sample) = 0;
};

class PoseTracker {
 public:
  virtual ~PoseTracker() = default;
  virtual Status Read(double t, PoseSample* sample) = 0;
};

// Cameras fill caller-owned buffers; `Grab` is not a real-time call (it may block on a frame).
class Camera {
 public:
  virtual ~Camera() = default;
  [[nodiscard]] virtual int width() const = 0;
  [[nodiscard]] virtual int height() const = 0;
  virtual Status Grab(double t, ImageView* rgb) = 0;
};

class DepthCamera {
 public:
  virtual ~DepthCamera() = default;
  [[nodiscard]] virtual int width() const = 0;
  [[nodiscard]] virtual int height() const = 0;
  virtual Status Grab(double t, ImageView* depth) = 0;
};

// Marker-based visuotactile pad: displacement of each marker in the pad plane (m), 2 values per
// marker, in caller-owned storage of size 2 * markers().
class TactileSensor {
 public:
  virtual ~TactileSensor() = default;
  [[nodiscard]] virtual int markers() const = 0;
  virtual Status Read(double t, double* marker_offsets) = 0;
};

}  // namespace omniumi::hal
