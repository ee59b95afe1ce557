<!-- Handheld device in free space: the operator's hand (mocap body "hand") holds the device
     1 m above the floor, gripper pointing down (keyframe "start"). scenes/handheld_free.yaml moves the hand and
     drives the gripper. -->
<mujoco model="handheld_free">
  <include file="common_options.xml"/>
  <include file="../models/handheld/device_top.xml"/>
  <include file="../models/ft_sensor/ft_sensor_top.xml"/>
  <include file="../models/gripper/gripper_top.xml"/>
  <worldbody>
    <light pos="0 0 3" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="2 2 0.1" material="grid"/>
    <!-- hand and handle are defined at the origin (so the weld's relative pose is identity)
         and placed by the keyframe "start", which the twin loads before the first step. -->
    <body name="hand" mocap="true">
      <geom type="sphere" size="0.01" contype="0" conaffinity="0" rgba="0.9 0.7 0.6 0.5"/>
    </body>
    <include file="../models/handheld/device.xml"/>
  </worldbody>
  <keyframe>
    <key name="start" qpos="0 0 1 0 1 0 0 0 0 0" mpos="0 0 1" mquat="0 1 0 0"/>
  </keyframe>
</mujoco>
