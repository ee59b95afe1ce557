# Arm on a table holding its home pose: joint impedance + URDF gravity compensation.
mjcf: arm_home.xml
keyframe: home
arm:
  urdf: ../models/arm/fr3.urdf
  base_link: fr3_link0
  tip_link: fr3_link8
  joints: [fr3_joint1, fr3_joint2, fr3_joint3, fr3_joint4, fr3_joint5, fr3_joint6, fr3_joint7]
  actuators: [fr3_motor1, fr3_motor2, fr3_motor3, fr3_motor4, fr3_motor5, fr3_motor6, fr3_motor7]
  home: [0, -0.7853981633974483, 0, -2.356194490192345, 0, 1.5707963267948966, 0.7853981633974483]
  stiffness: [600, 600, 600, 600, 250, 150, 50]   # N m/rad (franka_example_controllers defaults)
  damping: [50, 50, 50, 50, 30, 25, 15]           # N m s/rad
  tau_rate_limit: 1000                             # N m/s, as Franka's torque-rate limit
  rate_hz: 1000
  flange_site: flange
gripper:
  params: ../models/gripper/gripper.yaml
  kp: 0.5
  kd: 0.02
  width_cycle_m: [0.07]
  rate_hz: 1000
