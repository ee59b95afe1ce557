<!-- Top-level parts of the handheld device: defaults, the hand weld, master trigger motors.
     Hand weld: solref 0.02 s / damping ratio 1, a compliant grasp of the handle by the hand. -->
<mujoco>
  <default>
    <default class="handheld">
      <geom contype="0" conaffinity="0" group="1" rgba="0.15 0.35 0.6 1"/>
    </default>
    <default class="master">
      <joint type="hinge" range="0 0.6" limited="true" armature="0.0001" damping="0.002"/>
      <geom contype="0" conaffinity="0" group="1" rgba="0.8 0.5 0.1 1"/>
    </default>
  </default>
  <equality>
    <weld name="hand_grip" body1="hand" body2="handle" solref="0.02 1"/>
  </equality>
  <actuator>
    <motor name="master_motor" joint="master_trigger" ctrllimited="true" ctrlrange="-0.3 0.3"/>
    <motor name="operator_finger" joint="master_trigger" ctrllimited="true" ctrlrange="-1 1"/>
  </actuator>
  <sensor>
    <jointpos name="master_angle" joint="master_trigger"/>
    <jointvel name="master_velocity" joint="master_trigger"/>
  </sensor>
</mujoco>
