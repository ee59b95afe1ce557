<!-- Top-level parts of the omniumi arm: defaults and joint torque motors.
     Effort limits are Franka's (87 N m joints 1-4, 12 N m joints 5-7). -->
<mujoco>
  <default>
    <default class="fr3">
      <joint type="hinge" axis="0 0 1" damping="0.1" armature="0.1" limited="true"/>
      <geom contype="2" conaffinity="1" group="1" rgba="0.92 0.92 0.95 1" density="0"/>
    </default>
  </default>
  <actuator>
    <motor name="fr3_motor1" joint="fr3_joint1" ctrllimited="true" ctrlrange="-87 87"/>
    <motor name="fr3_motor2" joint="fr3_joint2" ctrllimited="true" ctrlrange="-87 87"/>
    <motor name="fr3_motor3" joint="fr3_joint3" ctrllimited="true" ctrlrange="-87 87"/>
    <motor name="fr3_motor4" joint="fr3_joint4" ctrllimited="true" ctrlrange="-87 87"/>
    <motor name="fr3_motor5" joint="fr3_joint5" ctrllimited="true" ctrlrange="-12 12"/>
    <motor name="fr3_motor6" joint="fr3_joint6" ctrllimited="true" ctrlrange="-12 12"/>
    <motor name="fr3_motor7" joint="fr3_joint7" ctrllimited="true" ctrlrange="-12 12"/>
  </actuator>
</mujoco>
