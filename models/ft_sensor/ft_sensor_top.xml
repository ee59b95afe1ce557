<!-- Top-level parts of the F/T sensor: defaults and the raw force/torque channels. -->
<mujoco>
  <default>
    <default class="ft_sensor">
      <geom contype="0" conaffinity="0" group="1" rgba="0.25 0.25 0.28 1"/>
    </default>
  </default>
  <sensor>
    <force name="ft_force" site="ft_site"/>
    <torque name="ft_torque" site="ft_site"/>
  </sensor>
</mujoco>
