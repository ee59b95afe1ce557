<!-- Master gripper of the bilateral pair: the trigger on the handheld grip, a 1-DoF hinge
     (theta_m, rad, 0 = released, positive = squeezing) with its own backdrivable motor
     ("master_motor", renders the reflected grasp torque) and the operator's finger torque as a
     separate input ("operator_finger"). Include inside the handle body. -->
<mujoco>
  <body name="master_trigger" pos="-0.045 0 -0.06" childclass="master">
    <joint name="master_trigger" axis="0 1 0"/>
    <geom name="trigger_geom" type="box" size="0.006 0.012 0.02" pos="0.012 0 -0.018" mass="0.03"/>
  </body>
</mujoco>
