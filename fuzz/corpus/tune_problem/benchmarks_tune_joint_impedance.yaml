# Joint impedance K_q (and K_qd) added to J^T K_x J by the hybrid execution path (paper eqs.
# joint_gains_main, tau_fb_main): a free-space minimum-jerk reach, then a virtual-target push of
# force_N onto the table at contact_stiffness. Target, speed and force are randomised per seed.
# Starts deliberately poor: stiff joints that fight the Cartesian compliance at contact.
evaluator: joint_impedance
description: hybrid execution's joint stiffness K_q (shoulder, wrist) and damping K_qd
params:
  k_q_shoulder: {lo: 0.5, hi: 500, initial: 300, log: true}  # N m/rad, joints 1-4
  k_q_wrist: {lo: 0.5, hi: 200, initial: 100, log: true}     # N m/rad, joints 5-7
  d_q: {lo: 0.2, hi: 30, initial: 0.3, log: true}            # N m s/rad, every joint
weights: {tracking_mm: 0.1, overshoot: 1.0, force_error: 1.0}
settings: {force_N: 10, stiffness: 2000, contact_stiffness: 1000, surface_z: 0.047}
train_seeds: [1, 2, 3]
heldout_seeds: [101, 102, 103]
algorithm: crs2        # the landscape has a poor local basin at low K_qd: a global search
budget: 30
failed_objective: 10
