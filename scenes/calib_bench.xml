<!-- Calibration bench (omniumi protocol / calibrate): the handheld device held still by the hand,
     1 m above the floor, gripper pointing down, and an instrumented reference block: a mocap body
     (static for the physics, moved by the protocol script) 40 mm wide along the closing axis,
     whose contact forces with the pads are its load cell's reading. It is 16 mm tall along the
     approach axis, half the pads' 32 mm, so that at every spot of the scripts (within +-8 mm)
     its face lies within the pads': with the pads' fingertip edge on its face (a 24 mm block,
     spots below -4 mm) MuJoCo's box-box contact shuttles the block between the pads in a 12 ms
     cycle whose phase no twin repeats (docs/calibration.md, "Why the block is 16 mm tall").
     Its friction is low (0.05) so that the pads' own coefficient decides the pair's (MuJoCo
     takes the larger one). The block starts parked 0.3 m aside, out of the fingers' reach: the
     free-air protocol. -->
<mujoco model="calib_bench">
  <include file="common_options.xml"/>
  <include file="../models/handheld/device_top.xml"/>
  <include file="../models/ft_sensor/ft_sensor_top.xml"/>
  <include file="../models/gripper/gripper_top.xml"/>
  <worldbody>
    <light pos="0 0 3" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="2 2 0.1" material="grid"/>
    <body name="block_mount" mocap="true" pos="0.3 0 0.8543"/>
    <body name="block" pos="0.3 0 0.8543">
      <freejoint name="block_free"/>
      <geom name="block_geom" type="box" size="0.012 0.02 0.008" rgba="0.6 0.6 0.3 1" mass="0.05"
            friction="0.05 0.005 0.0001" solref="0.002 1" solimp="0.95 0.99 0.001"/>
    </body>
    <body name="hand" mocap="true">
      <geom type="sphere" size="0.01" contype="0" conaffinity="0" rgba="0.9 0.7 0.6 0.5"/>
    </body>
    <include file="../models/handheld/device.xml"/>
  </worldbody>
  <equality>
    <weld name="block_mount" body1="block_mount" body2="block" solref="0.002 1"/>
  </equality>
  <keyframe>
    <!-- qpos: block (free), handle (free), fingers, trigger; mocap order: block_mount, hand -->
    <key name="start" qpos="0.3 0 0.8543 1 0 0 0 0 0 1 0 1 0 0 0 0 0"
         mpos="0.3 0 0.8543 0 0 1" mquat="1 0 0 0 0 1 0 0"/>
  </keyframe>
</mujoco>
