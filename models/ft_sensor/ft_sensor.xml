<!-- 6-axis force/torque sensor (Mini45 class: 45 mm diameter, 15.7 mm high, 92 g) with the
     omniumi gripper on its tool side. Include inside the body it is mounted on (arm flange or
     handheld hub): the mounting half is rigid with that body; body "ft_tool" is the tool half.
     Site "ft_site" is the sensing frame: origin at the tool-side face centre, z along the gripper
     approach axis, rotated 30 deg about z against the gripper/TCP axes (as a sensor's cable exit
     usually is), so compensation code must apply the sensor-to-TCP rotation.
     MuJoCo's force/torque sensors at ft_site report the wrench the ft_tool subtree (tool half +
     gripper) exerts through the sensor, in the site frame. -->
<mujoco>
  <body name="ft_mount" childclass="ft_sensor">
    <geom name="ft_mount_geom" type="cylinder" size="0.0225 0.004" pos="0 0 0.004" mass="0.046"/>
    <body name="ft_tool" pos="0 0 0.0157">
      <site name="ft_site" quat="0.9659258262890683 0 0 0.25881904510252074" size="0.005"/>
      <geom name="ft_tool_geom" type="cylinder" size="0.0225 0.0039" pos="0 0 -0.0039" mass="0.046"/>
      <include file="../models/gripper/gripper.xml"/>
    </body>
  </body>
</mujoco>
