# Whiteboard erasing, handheld (collection): the hand holds the device still above the
# eraser with the gripper open; demonstrations drive the hand and the trigger.
mjcf: whiteboard_erase_handheld.xml
keyframe: start
gripper:
  params: ../models/gripper/gripper.yaml
  kp: 0.5
  kd: 0.02
  width_cycle_m: [0.076]
  rate_hz: 1000
