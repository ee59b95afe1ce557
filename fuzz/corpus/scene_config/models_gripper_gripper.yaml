# omniumi gripper: parameters shared by the hardware driver, the sensor models and the twin.
# The twin checks r_g against the MJCF motor gear (gear = 1/r_g) in gripper_top.xml.
k_tau: 0.2         # N m/A, motor torque constant at the gearbox output
r_g: 0.0125        # m, effective meshing radius: width closes r_g per motor radian; F = tau / r_g
width_open: 0.076  # m, pad-to-pad distance at motor angle 0
max_current: 2.5   # A, driver current limit (0.5 N m, 40 N per pad)
