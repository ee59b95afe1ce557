# Bilateral master-slave gripper transparency (paper Sec. 3.4): the slave follows the trigger in
# free motion, the operator feels 1/reflection_scale of the grasp torque on a rigid block, and
# the trigger stays still when held. Operator finger stiffness, damping and motion per seed.
# Starts deliberately poor: a soft, undamped slave loop and a 15x attenuated reflection.
evaluator: bilateral_gripper
description: bilateral gripper K_p, K_d, a, B_l for tracking and force reflection, stable
params:
  kp: {lo: 0.03, hi: 2.0, initial: 0.05, log: true}      # N m/rad
  kd: {lo: 0.0003, hi: 0.05, initial: 0.0004, log: true}  # N m s/rad
  a: {lo: 1.0, hi: 20.0, initial: 15.0, log: true}       # reflected torque scale
  b_l: {lo: 0.0, hi: 0.02, initial: 0.0}   # N m s/rad; above ~0.01 the trigger oscillates
weights: {tracking_mm: 0.5, reflection: 1.0, oscillation: 1.0}
settings: {reflection_scale: 5, unstable_velocity: 1.0}
train_seeds: [1, 2, 3, 4]
heldout_seeds: [101, 102, 103, 104]
algorithm: bobyqa
budget: 40
failed_objective: 10
