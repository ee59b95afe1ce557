<!-- Whiteboard erasing (paper Sec. 4.3, external wrench): a whiteboard lies on the table in
     front of the arm with red marker drawings on it; an eraser stands on the table beside it.
     The policy picks the eraser up, wipes the drawings off with sustained normal force and puts
     the eraser back. World = arm base frame, table top at z = 0. The board's height (+-5 mm)
     and tilt (+-2 deg), the eraser's pose, mass and frictions are randomised at reset
     (src/tasks/whiteboard_task.cc); these are the nominal values.
     Board: 0.40 x 0.30 m melamine on a 20 mm core (static). Its body frame sits at the centre of
     the writing surface, z = the surface normal; the ink lives on that surface as a 2 mm grid
     (src/tasks/ink.h) and shows through the "ink" texture.
     Eraser: a 45 x 120 x 69 mm block (ABS shell with a weight, 0.15 kg) on a 6 mm felt pad. The
     gripper takes it by its long sides; its pads reach 31 mm short of the fingertips, so the
     block is tall enough that the fingertips stay 9 mm above the felt.
     Felt on melamine: kinetic friction ~0.3 (textile on laminate). MuJoCo has one friction
     coefficient, so there is no stick-slip. Felt is soft: solimp 0.5 0.95 0.002 on the felt and
     the board keeps all four box-box contact points (see DESIGN, "Eraser"); about 1 mm of
     compression at 10 N. ABS on the gel pads: 0.6. -->
<mujoco model="whiteboard_erase">
  <include file="common_options.xml"/>
  <include file="../models/arm/fr3_top.xml"/>
  <include file="../models/ft_sensor/ft_sensor_top.xml"/>
  <include file="../models/gripper/gripper_top.xml"/>
  <include file="whiteboard_assets.xml"/>
  <worldbody>
    <light pos="0.4 0 2" dir="0 0 -1" directional="true"/>
    <light pos="1.2 -1 1.5" dir="-0.5 0.5 -0.6" directional="true" diffuse="0.3 0.3 0.3"/>
    <geom name="floor" type="plane" pos="0 0 -0.75" size="2 2 0.1" material="grid"/>
    <geom name="table" type="box" pos="0.45 0 -0.02" size="0.6 0.5 0.02" rgba="0.55 0.4 0.3 1"
          friction="0.5 0.005 0.0001"/>
    <camera name="third" pos="1.1 -0.75 0.65" xyaxes="0.7 0.714 0 -0.34 0.333 0.88"/>
    <include file="../models/arm/fr3.xml"/>
    <include file="whiteboard_objects.xml"/>
  </worldbody>
  <keyframe>
    <!-- arm (7), fingers (2), eraser free joint (7) -->
    <key name="home" qpos="0 -0.7853981633974483 0 -2.356194490192345 0 1.5707963267948966 0.7853981633974483 0 0 0.45 0.25 0.0005 1 0 0 0"/>
  </keyframe>
</mujoco>
