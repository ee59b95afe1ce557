<!-- The arm on a table in its home pose, with the F/T sensor and the same gripper as the
     handheld device on its flange. scenes/arm_home.yaml holds the pose with joint impedance and
     URDF-based gravity compensation. World frame = arm base frame (fr3_link0), z up; the table
     top is at z = 0. -->
<mujoco model="arm_home">
  <include file="common_options.xml"/>
  <include file="../models/arm/fr3_top.xml"/>
  <include file="../models/ft_sensor/ft_sensor_top.xml"/>
  <include file="../models/gripper/gripper_top.xml"/>
  <worldbody>
    <light pos="0 0 3" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" pos="0 0 -0.75" size="2 2 0.1" material="grid"/>
    <geom name="table" type="box" pos="0.45 0 -0.02" size="0.6 0.5 0.02" rgba="0.55 0.4 0.3 1"/>
    <include file="../models/arm/fr3.xml"/>
  </worldbody>
  <keyframe>
    <key name="home" qpos="0 -0.7853981633974483 0 -2.356194490192345 0 1.5707963267948966 0.7853981633974483 0 0"/>
  </keyframe>
</mujoco>
