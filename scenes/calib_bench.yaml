# Calibration bench: the handheld device held still, its gripper under a width script
# (omniumi protocol), and a reference block with a load cell parked aside.
mjcf: calib_bench.xml
keyframe: start
gripper:
  params: ../models/gripper/gripper.yaml
  kp: 0.5
  kd: 0.02
  width_cycle_m: [0.07]
  cycle_period_s: 1.0
  rate_hz: 1000
