<!-- Nested-cup selective release (paper Sec. 4.3, tactile): two clear PET cups, upside down and
     nested (models/cups/nested_cups.xml), hang in the arm gripper 0.45 m above the table; the
     policy loosens the grip until the inner cup drops and keeps the outer one. The welds hold
     the cups in place while the gripper closes on them at the start (the task switches them off
     when the episode begins). World = arm base frame, table top at z = 0. -->
<mujoco model="nested_cup_release">
  <include file="common_options.xml"/>
  <include file="../models/arm/fr3_top.xml"/>
  <include file="../models/ft_sensor/ft_sensor_top.xml"/>
  <include file="../models/gripper/gripper_top.xml"/>
  <worldbody>
    <light pos="0.4 0 2" dir="0 0 -1" directional="true"/>
    <light pos="1.2 -1 1.5" dir="-0.5 0.5 -0.6" directional="true" diffuse="0.3 0.3 0.3"/>
    <geom name="floor" type="plane" pos="0 0 -0.75" size="2 2 0.1" material="grid"/>
    <geom name="table" type="box" pos="0.45 0 -0.02" size="0.6 0.5 0.02" rgba="0.55 0.4 0.3 1"
          friction="0.5 0.005 0.0001"/>
    <camera name="third" pos="0.85 -0.45 0.6" xyaxes="0.5 0.866 0 -0.26 0.15 0.954"/>
    <include file="../models/arm/fr3.xml"/>
    <include file="../models/cups/nested_cups.xml"/>
  </worldbody>
  <equality>
    <weld name="hold_outer" body1="cup_outer"/>
    <weld name="hold_inner" body1="cup_inner"/>
  </equality>
  <keyframe>
    <!-- arm (7), fingers (2), outer cup (7 + 2 patches), inner cup (7 + 2 patches) -->
    <key name="home" qpos="0 -0.7853981633974483 0 -2.356194490192345 0 1.5707963267948966 0.7853981633974483 0 0 0.30690 0 0.48960 0.382683 0 0 0.923880 0 0 0.30690 0 0.48960 0.382683 0 0 0.923880 0 0"/>
  </keyframe>
</mujoco>
