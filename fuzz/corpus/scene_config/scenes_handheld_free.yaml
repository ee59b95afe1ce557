# Handheld device in free space: the hand sways it gently while the gripper opens and closes.
mjcf: handheld_free.xml
keyframe: start
gripper:
  params: ../models/gripper/gripper.yaml
  kp: 0.5
  kd: 0.02
  width_cycle_m: [0.07, 0.03]
  cycle_period_s: 1.0
  rate_hz: 1000
hand:
  body: hand
  amplitude_m: 0.03
  rotation_amplitude_rad: 0.2
  frequency_hz: 0.4
  rate_hz: 1000
