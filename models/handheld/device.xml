<!-- omniumi handheld device (collection side). Include inside <worldbody>; top-level parts are
     in device_top.xml. Body "handle" floats (free joint) and is held by the operator's hand, a
     mocap body "hand" in the scene, through the soft weld in device_top.xml, so contacts push back
     on the hand.

     Frame "handle": origin at the hub centre, z = gripper approach axis, y = finger closing axis.
     Parts: grip with the master trigger (master gripper of the bilateral pair, its own motor),
     hub (custom hub, battery), fisheye RGB camera and depth camera mounts looking along +z,
     a tracking frame ("tracker" site, the pose a tracker reports), then the 6-axis F/T sensor
     between hub and gripper mount, which therefore sees gripper gravity and all gripper contact
     forces, and the same gripper model as the arm flange carries.
     Masses: grip 0.20 kg, hub with battery and cameras 0.25 kg, trigger 0.03 kg. -->
<mujoco>
  <body name="handle" childclass="handheld">
    <freejoint name="handle_free"/>
    <geom name="grip" type="capsule" fromto="0 0 -0.03 -0.11 0 -0.09" size="0.018" mass="0.2"/>
    <geom name="hub" type="box" size="0.04 0.045 0.025" mass="0.25"/>
    <site name="tracker" pos="-0.03 0 0.03" size="0.006" rgba="0 1 0 1"/>
    <!-- MuJoCo cameras look along their -z: rotate 180 deg about x to look along +z. These are
         the mounts (poses) only: the intrinsics come from the sensor profile (fisheye: and
         depth: in models/sensors/default.yaml); fovy only matters in MuJoCo's own viewer. -->
    <camera name="fisheye_mount" pos="0.045 0 0.02" quat="0 1 0 0" fovy="90"/>
    <camera name="depth_mount" pos="0.045 0.03 0.02" quat="0 1 0 0" fovy="58"/>
    <include file="../models/handheld/master_gripper.xml"/>
    <body name="hub_ft_plate" pos="0 0 0.025">
      <include file="../models/ft_sensor/ft_sensor.xml"/>
    </body>
  </body>
</mujoco>
