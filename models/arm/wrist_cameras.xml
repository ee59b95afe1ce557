<!-- Wrist camera mounts on the arm flange (fr3_link8), as on the handheld device's hub: the same
     names, so policies and camera code run unchanged on the device and on the arm. MuJoCo cameras
     look along their -z: rotated 180 deg about x they look along the approach axis (+z). Poses
     only; the intrinsics are in the sensor profile (models/sensors/default.yaml). -->
<mujoco>
  <camera name="fisheye_mount" pos="0.06 0 0.03" quat="0 1 0 0" fovy="90"/>
  <camera name="depth_mount" pos="0.06 0.03 0.03" quat="0 1 0 0" fovy="58"/>
</mujoco>
