# Nested-cup selective release, handheld (collection): the hand holds the device still with the
# gripper squeezing the welded cups; demonstrations drive the hand and the trigger.
mjcf: nested_cup_release_handheld.xml
keyframe: start
gripper:
  params: ../models/gripper/gripper.yaml
  kp: 0.5
  kd: 0.02
  width_cycle_m: [0.051]
  rate_hz: 1000
