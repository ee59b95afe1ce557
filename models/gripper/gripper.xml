<!-- omniumi motorized quick-swap parallel gripper: the single gripper model, included unchanged
     on the handheld device and on the arm flange (collection-deployment consistency).
     Include inside the F/T sensor's tool body; its top-level parts (defaults, transmission,
     motor, sensors) are in gripper_top.xml.

     Frame "gripper_base": origin at the quick-swap plate, z = approach axis (towards the
     fingertips), y = closing axis of the fingers. Site "tcp" is the gripper centre point between
     the finger pads.
     Mechanism: a backdrivable current-controlled motor (torque constant k_tau = 0.2 N m/A at the
     gearbox output) drives a pinion that meshes with two racks. Effective meshing radius
     r_g = 0.0125 m: motor angle theta closes the width by r_g * theta (each finger by
     r_g * theta / 2), so a motor torque tau squeezes with F = tau / r_g on each pad (paper eq.
     internal_force_estimation). Finger slides: q = closing travel of each finger (0 = open),
     width = 0.076 m - q_left - q_right. Reflected motor inertia = slide armature; gearbox
     friction = frictionloss (Coulomb, 0.1 N per finger: a backdrivable transmission) + damping
     (viscous, 2 N s/m).
     Masses: housing (motor, gearbox, electronics) 0.48 kg, each finger 0.05 kg + gel pad 0.01 kg.
     Each finger carries a biomimetic pad with a tactile gel (site pad_left / pad_right: origin at
     the gel surface centre, z = inward normal). -->
<mujoco>
  <body name="gripper_base" childclass="gripper">
    <geom name="gripper_plate" type="cylinder" size="0.03 0.003" pos="0 0 0.003" mass="0.03"/>
    <geom name="gripper_housing" type="box" size="0.035 0.06 0.028" pos="0 0 0.034" mass="0.45"/>
    <site name="tcp" pos="0 0 0.105" size="0.006" rgba="1 0 0 1"/>
    <body name="finger_left" pos="0 0.05 0.062">
      <joint name="finger_left" axis="0 -1 0"/>
      <geom name="finger_left_geom" type="box" size="0.012 0.006 0.045" pos="0 0 0.045" mass="0.05"/>
      <geom name="pad_left_geom" class="gripper_pad" type="box" size="0.011 0.003 0.016"
            pos="0 -0.009 0.043" mass="0.01"/>
      <site name="pad_left" pos="0 -0.012 0.043" zaxis="0 -1 0" size="0.004"/>
    </body>
    <body name="finger_right" pos="0 -0.05 0.062">
      <joint name="finger_right" axis="0 1 0"/>
      <geom name="finger_right_geom" type="box" size="0.012 0.006 0.045" pos="0 0 0.045" mass="0.05"/>
      <geom name="pad_right_geom" class="gripper_pad" type="box" size="0.011 0.003 0.016"
            pos="0 0.009 0.043" mass="0.01"/>
      <site name="pad_right" pos="0 0.012 0.043" zaxis="0 1 0" size="0.004"/>
    </body>
  </body>
</mujoco>
