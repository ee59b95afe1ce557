# Handheld device closing its gripper on a rigid block fixed in the world, then opening again.
mjcf: handheld_block.xml
keyframe: start
gripper:
  params: ../models/gripper/gripper.yaml
  kp: 0.5
  kd: 0.02
  width_cycle_m: [0.07, 0.03]
  cycle_period_s: 2.0
  rate_hz: 1000
