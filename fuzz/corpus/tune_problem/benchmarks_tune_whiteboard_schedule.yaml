# Virtual-target stiffness schedule and damping for whiteboard erasing (paper Sec. 3.3, 4.3):
# full whiteboard_erase episodes with the reference policy ref-wrench (10 N into the board).
# Starts deliberately poor: a stiff, nearly flat schedule with little damping.
evaluator: whiteboard_schedule
description: stiffness schedule k_min, k_max, f_scale and damping ratio for wiping
params:
  k_min: {lo: 100, hi: 6000, initial: 4500, log: true}         # N/m at large predicted force
  k_max: {lo: 300, hi: 8000, initial: 5000, log: true}         # N/m at zero predicted force
  f_scale: {lo: 1, hi: 40, initial: 30, log: true}             # N (exponential schedule)
  damping_ratio: {lo: 0.1, hi: 2.0, initial: 0.15}              # hybrid law's zeta
weights: {residual: 1.0, force_error: 1.0, oscillation: 1.0}
settings: {press_force_N: 10, max_saturation_s: 0.5}
train_seeds: [1000, 1001]
heldout_seeds: [2000, 2001]
algorithm: bobyqa
budget: 20
failed_objective: 10
