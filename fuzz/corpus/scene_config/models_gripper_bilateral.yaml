# Bilateral master-slave gripper (paper eqs. slave_torque_main_revised, master_torque_main_revised)
#   slave:  tau_s = kp (b theta_m - theta_s - delta) + kd (b thetadot_m - thetadot_s)
#   master: tau_m = -(1/a) filtered(tau_s measured) + b_l thetadot_m
# Angles are motor angles (rad, positive closing). Loaded unchanged by the twin and the driver.
kp: 0.5                  # N m/rad, slave position gain
kd: 0.01                 # N m s/rad
b: 10.0                  # slave rad per master rad (trigger 0-0.6 rad spans the 6.1 rad stroke)
delta: 0.0               # rad, installation offset
a: 5.0                   # the operator feels 1/a of the slave torque
b_l: 0.001               # N m s/rad, below the trigger's own damping (0.002) for stability
filter_hz: 30.0          # cut-off of the measured slave torque filter
rate_hz: 1000.0          # control rate
k_tau_slave: 0.2         # N m/A, = k_tau in gripper.yaml
k_tau_master: 0.05       # N m/A, trigger motor
max_current_slave: 2.5   # A
max_current_master: 6.0  # A (0.3 N m on the trigger)
