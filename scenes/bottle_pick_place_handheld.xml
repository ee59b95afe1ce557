<!-- The bottle pick-and-place scene for collection: the handheld device (mocap hand) holds
     the same gripper 0.26 m above the bottle, which stands on the same table beside the same
     tray as in the arm-mounted scene (bottle_pick_place.xml, whose comment documents the
     bottle). World z up, table top at z = 0. -->
<mujoco model="bottle_pick_place_handheld">
  <include file="common_options.xml"/>
  <include file="../models/handheld/device_top.xml"/>
  <include file="../models/ft_sensor/ft_sensor_top.xml"/>
  <include file="../models/gripper/gripper_top.xml"/>
  <asset>
    <material name="pet" rgba="0.55 0.75 0.95 0.55" specular="0.6" shininess="0.8"/>
    <material name="cap" rgba="0.1 0.35 0.8 1"/>
    <material name="tray" rgba="0.25 0.5 0.3 1"/>
  </asset>
  <worldbody>
    <light pos="0.4 0 2" dir="0 0 -1" directional="true"/>
    <light pos="1.2 -1 1.5" dir="-0.5 0.5 -0.6" directional="true" diffuse="0.3 0.3 0.3"/>
    <geom name="floor" type="plane" pos="0 0 -0.75" size="2 2 0.1" material="grid"/>
    <geom name="table" type="box" pos="0.45 0 -0.02" size="0.6 0.5 0.02" rgba="0.55 0.4 0.3 1"
          friction="0.5 0.005 0.0001"/>
    <body name="tray" pos="0.45 0.3 0">
      <geom name="tray_base" type="box" size="0.1 0.08 0.004" pos="0 0 0.004" material="tray"/>
      <geom name="tray_wall_px" type="box" size="0.004 0.08 0.02" pos="0.1 0 0.02" material="tray"/>
      <geom name="tray_wall_nx" type="box" size="0.004 0.08 0.02" pos="-0.1 0 0.02" material="tray"/>
      <geom name="tray_wall_py" type="box" size="0.1 0.004 0.02" pos="0 0.08 0.02" material="tray"/>
      <geom name="tray_wall_ny" type="box" size="0.1 0.004 0.02" pos="0 -0.08 0.02" material="tray"/>
    </body>
    <body name="hand" mocap="true">
      <geom type="sphere" size="0.01" contype="0" conaffinity="0" rgba="0.9 0.7 0.6 0.5"/>
    </body>
    <camera name="third" pos="1.25 -0.85 0.75" xyaxes="0.765 0.644 0 -0.299 0.355 0.887"/>
    <include file="../models/handheld/device.xml"/>
    <body name="bottle" pos="0.5 0 0.105">
      <freejoint name="bottle"/>
      <geom name="bottle_body" type="cylinder" size="0.0325 0.105" mass="0.55" material="pet"
            condim="4" friction="0.75 0.005 0.0001" solref="0.002 1" solimp="0.95 0.99 0.001"/>
      <geom name="bottle_cap" type="cylinder" size="0.015 0.009" pos="0 0 0.114" mass="0.02"
            material="cap" condim="4" friction="0.75 0.005 0.0001"/>
      <!-- The petaloid base's five feet (1 mm proud of the body): a cylinder standing on a box
           makes one contact point in MuJoCo 2.2.2 and rocks; the feet make it stand. -->
      <geom name="bottle_foot0" type="sphere" size="0.004" pos="0.0220 0.0000 -0.102" mass="0.0001" material="pet" condim="4" friction="0.75 0.005 0.0001" solref="0.002 1" solimp="0.95 0.99 0.001"/>
      <geom name="bottle_foot1" type="sphere" size="0.004" pos="0.0068 0.0209 -0.102" mass="0.0001" material="pet" condim="4" friction="0.75 0.005 0.0001" solref="0.002 1" solimp="0.95 0.99 0.001"/>
      <geom name="bottle_foot2" type="sphere" size="0.004" pos="-0.0178 0.0129 -0.102" mass="0.0001" material="pet" condim="4" friction="0.75 0.005 0.0001" solref="0.002 1" solimp="0.95 0.99 0.001"/>
      <geom name="bottle_foot3" type="sphere" size="0.004" pos="-0.0178 -0.0129 -0.102" mass="0.0001" material="pet" condim="4" friction="0.75 0.005 0.0001" solref="0.002 1" solimp="0.95 0.99 0.001"/>
      <geom name="bottle_foot4" type="sphere" size="0.004" pos="0.0068 -0.0209 -0.102" mass="0.0001" material="pet" condim="4" friction="0.75 0.005 0.0001" solref="0.002 1" solimp="0.95 0.99 0.001"/>
    </body>
  </worldbody>
  <keyframe>
    <!-- device free joint (7), fingers (2), trigger (1), bottle (7); mocap: hand -->
    <key name="start" qpos="0.5 0 0.47 0 1 0 0 0 0 0 0.5 0 0.107 1 0 0 0" mpos="0.5 0 0.47" mquat="0 1 0 0"/>
  </keyframe>
</mujoco>
