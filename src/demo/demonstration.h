#pragma once
// Eraser pick-wipe-place demonstrations in the handheld whiteboard scene under three ways of
// collecting them (paper Sec. 4.2), with operator models whose differences come only from what
// the operator perceives and when — never from injected noise:
//
//   direct human  the hand holds the eraser itself: it feels the true grasp force and the true
//                 felt-board force after a reflex delay and regulates both to its intent.
//   teleop        teleoperation without force feedback: a remote arm holds the device stiffly,
//                 the master trigger renders nothing; the operator sees camera frames (30 Hz)
//                 after a visual delay and closes the trigger until the fingers look stopped,
//                 presses until contact looks made and then to a learned depth.
//   omniumi       the OmniUMI handheld device with the bilateral gripper: the operator feels the
//                 master's rendered torque (the slave torque / a, filtered) and, holding the
//                 device, the contact wrench through the handle; the same regulation as the
//                 human, through the device.
//
// Every demonstration follows one timeline (approach, grasp, lift, carry, press and wipe three
// strokes, lift, carry back, put down, release) and records, at 100 Hz, the signals the device
// measures: internal grasp force (motor current), the normal force F_z (compensated F/T) and the
// tactile deformation ||dm||_2 (both pads' marker fields, mean).

#include <cstdint>
#include <string>
#include <vector>

namespace omniumi::demo {

// What the operator perceives of the grasp and of the contact wrench.
enum class GraspFeel { kDirect, kBilateral, kVisual };
enum class WrenchFeel { kDirect, kHandheld, kVisual };

struct OperatorModel {
  std::string name;
  GraspFeel grasp = GraspFeel::kDirect;
  WrenchFeel wrench = WrenchFeel::kDirect;
  bool remote = false;                // a stiff remote arm holds the device (teleoperation)
  double reflex_delay_s = 0.065;      // haptic / proprioceptive loop delay
  double visual_delay_s = 0.25;       // camera to operator (visual channels)
  double visual_rate_hz = 30.0;       // frames the operator sees
  double grip_gain = 6.0;             // 1/s: grasp-force regulation (N/s per N of error)
  double press_gain = 0.0025;         // m/s per N: hand motion per N of normal-force error
  double visual_gain = 4.0;           // 1/s: visual servo on the seen depth
  double close_speed = 0.2;           // rad/s of trigger while closing
  double approach_speed = 0.02;       // m/s towards the board until contact is perceived
  double learned_stiffness = 2500.0;  // N/m: depth per N the teleoperator has learned
  double torque_jnd = 0.004;          // N m: smallest felt trigger-torque change acted upon
};

OperatorModel DirectHuman();
OperatorModel Teleoperator();
OperatorModel OmniumiOperator();

struct DemoOptions {
  double a = 5.0;           // bilateral reflected-torque scale of the device
  double a_operator = 5.0;  // the scale the operator has learned to expect
};

struct DemoTrace {
  std::string setting;
  std::uint64_t seed = 0;
  double dt = 0.01;                               // s between samples
  std::vector<double> grasp_force, fz, tactile;   // N, N (pressing > 0), um
  double grasp_target = 0.0, press_target = 0.0;  // the operator's intents (N)
  std::size_t wipe_from = 0, wipe_to = 0;         // samples of the wipe
  std::size_t hold_from = 0, hold_to = 0;         // samples of the carried grasp
  int mujoco_warnings = 0;
  bool eraser_lifted = false, eraser_on_board = false;
};

// One demonstration. Randomised per seed (the same for every operator): the operator's grasp
// and press intents, the reflex delay, the board height, the eraser mass.
DemoTrace RunDemonstration(const OperatorModel& op, std::uint64_t seed,
                           const DemoOptions& options = {});

}  // namespace omniumi::demo
