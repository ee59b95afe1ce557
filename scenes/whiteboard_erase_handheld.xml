<!-- The whiteboard scene for collection: the handheld device (mocap hand) holds the same
     gripper 0.26 m above the eraser, which stands on the same table beside the same board as in
     the arm-mounted scene (whiteboard_erase.xml, whose comment documents both). World z up,
     table top at z = 0. -->
<mujoco model="whiteboard_erase_handheld">
  <include file="common_options.xml"/>
  <include file="../models/handheld/device_top.xml"/>
  <include file="../models/ft_sensor/ft_sensor_top.xml"/>
  <include file="../models/gripper/gripper_top.xml"/>
  <include file="whiteboard_assets.xml"/>
  <worldbody>
    <light pos="0.4 0 2" dir="0 0 -1" directional="true"/>
    <light pos="1.2 -1 1.5" dir="-0.5 0.5 -0.6" directional="true" diffuse="0.3 0.3 0.3"/>
    <geom name="floor" type="plane" pos="0 0 -0.75" size="2 2 0.1" material="grid"/>
    <geom name="table" type="box" pos="0.45 0 -0.02" size="0.6 0.5 0.02" rgba="0.55 0.4 0.3 1"
          friction="0.5 0.005 0.0001"/>
    <body name="hand" mocap="true">
      <geom type="sphere" size="0.01" contype="0" conaffinity="0" rgba="0.9 0.7 0.6 0.5"/>
    </body>
    <camera name="third" pos="1.1 -0.75 0.65" xyaxes="0.7 0.714 0 -0.34 0.333 0.88"/>
    <include file="../models/handheld/device.xml"/>
    <include file="whiteboard_objects.xml"/>
  </worldbody>
  <keyframe>
    <!-- device free joint (7), fingers (2), trigger (1), eraser (7); mocap: hand -->
    <key name="start" qpos="0.45 0.25 0.44 0 1 0 0 0 0 0 0.45 0.25 0.0005 1 0 0 0" mpos="0.45 0.25 0.44" mquat="0 1 0 0"/>
  </keyframe>
</mujoco>
