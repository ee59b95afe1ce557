<!-- The nested-cup scene for collection: the handheld device (mocap hand) holds the same two
     cups (models/cups/nested_cups_handheld.xml) with its TCP 0.5 m above the table; the welds
     hold the cups while the gripper closes, as in the arm-mounted scene
     (nested_cup_release.xml, whose comment documents the cups). World z up, table top z = 0. -->
<mujoco model="nested_cup_release_handheld">
  <include file="common_options.xml"/>
  <include file="../models/handheld/device_top.xml"/>
  <include file="../models/ft_sensor/ft_sensor_top.xml"/>
  <include file="../models/gripper/gripper_top.xml"/>
  <worldbody>
    <light pos="0.4 0 2" dir="0 0 -1" directional="true"/>
    <light pos="1.2 -1 1.5" dir="-0.5 0.5 -0.6" directional="true" diffuse="0.3 0.3 0.3"/>
    <geom name="floor" type="plane" pos="0 0 -0.75" size="2 2 0.1" material="grid"/>
    <geom name="table" type="box" pos="0.45 0 -0.02" size="0.6 0.5 0.02" rgba="0.55 0.4 0.3 1"
          friction="0.5 0.005 0.0001"/>
    <body name="hand" mocap="true">
      <geom type="sphere" size="0.01" contype="0" conaffinity="0" rgba="0.9 0.7 0.6 0.5"/>
    </body>
    <camera name="third" pos="0.95 -0.45 0.65" xyaxes="0.5 0.866 0 -0.26 0.15 0.954"/>
    <include file="../models/handheld/device.xml"/>
    <include file="../models/cups/nested_cups_handheld.xml"/>
  </worldbody>
  <equality>
    <weld name="hold_outer" body1="cup_outer"/>
    <weld name="hold_inner" body1="cup_inner"/>
  </equality>
  <keyframe>
    <!-- device free joint (7), trigger and fingers (3), outer cup (7 + 2), inner cup (7 + 2);
         mocap: hand -->
    <key name="start" qpos="0.45 0 0.6457 0 1 0 0 0 0 0 0.45 0 0.52 1 0 0 0 0 0 0.45 0 0.52 1 0 0 0 0 0"
         mpos="0.45 0 0.6457" mquat="0 1 0 0"/>
  </keyframe>
</mujoco>
