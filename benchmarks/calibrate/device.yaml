# Calibration spec (omniumi calibrate --params): every parameter of the gripper, the pads, the
# F/T sensor, the current sensor and the tactile pads the four protocols excite
# (docs/calibration.md).
# Replay-fitted parameters need bounds (searched on a log scale); the initial value is the
# nominal twin's (models/gripper, models/sensors/default.yaml) unless `initial:` is given.
params:
  gripper.k_tau: {lo: 0.1, hi: 0.4}
  gripper.coulomb_N: {lo: 0.03, hi: 0.3}
  gripper.viscous_Ns_per_m: {lo: 0.5, hi: 8}
  gripper.inertia_kg: {lo: 0.15, hi: 1.5}
  pad.timeconst_s: {lo: 0.002, hi: 0.005}   # MuJoCo keeps it >= 2 steps
  pad.friction: {lo: 0.2, hi: 1.0}
  ft.bias_fx_N: {}
  ft.bias_fy_N: {}
  ft.bias_fz_N: {}
  ft.bias_tx_Nm: {}
  ft.bias_ty_Nm: {}
  ft.bias_tz_Nm: {}
  ft.noise_force_N: {}
  ft.noise_torque_Nm: {}
  ft.drift_force_N_per_sqrt_s: {}
  ft.drift_torque_Nm_per_sqrt_s: {}
  motor_current.noise_A: {}
  tactile.youngs_modulus_Pa: {}   # from the pad_press and gripper_block logs' marker frames
  tactile.marker_noise_m: {}
# The scale of each stream's error: its resolution or noise (the objective sums MSE / scale^2).
streams:
  gripper_width: 2.0e-5    # m (an encoder of 4096 counts per motor turn: 19 um of width)
  motor_velocity: 0.05     # rad/s
  motor_current: 0.01      # A (the driver's current noise)
  block_force: 0.5         # N (the load cell reads 0.02 N, but a stalled grasp's force depends on
                           #   where the gearbox friction stuck, which the solver settles from
                           #   the history: a finer scale makes the fit hinge on that)
  block_shear: 0.02        # N
algorithm: bobyqa
budget: 80
refine_iterations: 30
identifiable_rel_se: 0.01
