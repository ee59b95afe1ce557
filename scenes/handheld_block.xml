<!-- Handheld device over a rigid block fixed in the world between its open fingers (40 mm wide
     along the closing axis): a grasp of a rigid object for the bilateral gripper and grasp-force
     checks. The hand holds the device 1 m above the floor, gripper pointing down; the block is
     centred on the TCP (world z = 1 - 0.1457 m). The block is a mocap body: static for the
     physics, but a recorder can slide it between the pads (omniumi fit-tactile). -->
<mujoco model="handheld_block">
  <include file="common_options.xml"/>
  <include file="../models/handheld/device_top.xml"/>
  <include file="../models/ft_sensor/ft_sensor_top.xml"/>
  <include file="../models/gripper/gripper_top.xml"/>
  <worldbody>
    <light pos="0 0 3" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="2 2 0.1" material="grid"/>
    <body name="block" mocap="true" pos="0 0 0.8543">
      <geom name="block_geom" type="box" size="0.012 0.02 0.012" rgba="0.3 0.6 0.3 1"
            friction="1 0.005 0.0001" solref="0.002 1" solimp="0.95 0.99 0.001"/>
    </body>
    <body name="hand" mocap="true">
      <geom type="sphere" size="0.01" contype="0" conaffinity="0" rgba="0.9 0.7 0.6 0.5"/>
    </body>
    <include file="../models/handheld/device.xml"/>
  </worldbody>
  <keyframe>
    <!-- mocap order: block, hand -->
    <key name="start" qpos="0 0 1 0 1 0 0 0 0 0" mpos="0 0 0.8543 0 0 1" mquat="1 0 0 0 0 1 0 0"/>
  </keyframe>
</mujoco>
