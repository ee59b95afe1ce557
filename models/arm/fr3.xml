<!-- omniumi arm (MJCF counterpart of models/arm/fr3.urdf; include inside <worldbody>).
     Same link frames, joint axes, limits and inertials as the URDF (checked by ctest).
     Geoms are capsule stand-ins (no meshes): class "fr3" collides with the world and objects
     but not with other arm links. The flange body fr3_link8 carries the F/T sensor and the
     gripper (models/ft_sensor/ft_sensor.xml). Include paths are relative to scenes/. -->
<mujoco>
  <body name="fr3_link0" childclass="fr3">
    <inertial pos="-0.025566 -2.88e-05 0.057332" mass="2.92" fullinertia="0.00782229 0.0109028 0.0102356 -1.56e-05 -0.00323591 4.29e-06"/>
    <geom type="capsule" fromto="0 0 0.05 0 0 0.25" size="0.07"/>
    <body name="fr3_link1" pos="0 0 0.333">
      <joint name="fr3_joint1" range="-2.8973 2.8973"/>
      <inertial pos="0.003875 0.002081 -0.175" mass="4.970684" fullinertia="0.70337 0.70661 0.009117 -0.000139 0.006772 0.019169"/>
      <geom type="capsule" fromto="0 0 -0.19 0 0 -0.02" size="0.065"/>
      <body name="fr3_link2" pos="0 0 0" quat="0.7071067811865476 -0.7071067811865475 0 0">
        <joint name="fr3_joint2" range="-1.7628 1.7628"/>
        <inertial pos="-0.003141 -0.02872 0.003495" mass="0.646926" fullinertia="0.007962 0.02811 0.025995 -0.003925 0.010254 0.000704"/>
        <geom type="capsule" fromto="0 0 0 0 -0.24 0" size="0.065"/>
        <body name="fr3_link3" pos="0 -0.316 0" quat="0.7071067811865476 0.7071067811865475 0 0">
          <joint name="fr3_joint3" range="-2.8973 2.8973"/>
          <inertial pos="0.027518 0.039252 -0.066502" mass="3.228604" fullinertia="0.037242 0.036155 0.01083 -0.004761 -0.011396 -0.012805"/>
          <geom type="capsule" fromto="0 0 -0.16 0 0 -0.02" size="0.06"/>
          <body name="fr3_link4" pos="0.0825 0 0" quat="0.7071067811865476 0.7071067811865475 0 0">
            <joint name="fr3_joint4" range="-3.0718 -0.0698"/>
            <inertial pos="-0.05317 0.104419 0.027454" mass="3.587895" fullinertia="0.025853 0.019552 0.028323 0.007796 -0.001332 0.008641"/>
            <geom type="capsule" fromto="0 0 0 -0.07 0.26 0" size="0.06"/>
            <body name="fr3_link5" pos="-0.0825 0.384 0" quat="0.7071067811865476 -0.7071067811865475 0 0">
              <joint name="fr3_joint5" range="-2.8973 2.8973"/>
              <inertial pos="-0.011953 0.041065 -0.038437" mass="1.225946" fullinertia="0.035549 0.029474 0.008627 -0.002117 -0.004037 0.000229"/>
              <geom type="capsule" fromto="0 0 -0.22 0 0 -0.03" size="0.055"/>
              <body name="fr3_link6" pos="0 0 0" quat="0.7071067811865476 0.7071067811865475 0 0">
                <joint name="fr3_joint6" range="-0.0175 3.7525"/>
                <inertial pos="0.060149 -0.014117 -0.010517" mass="1.666555" fullinertia="0.001964 0.004354 0.005433 0.000109 -0.001158 0.000341"/>
                <geom type="capsule" fromto="0 0 0 0.07 0 0" size="0.05"/>
                <body name="fr3_link7" pos="0.088 0 0" quat="0.7071067811865476 0.7071067811865475 0 0">
                  <joint name="fr3_joint7" range="-2.8973 2.8973"/>
                  <inertial pos="0.010517 -0.004252 0.061597" mass="0.735522" fullinertia="0.012516 0.010027 0.004815 -0.000428 -0.001196 -0.000741"/>
                  <geom type="capsule" fromto="0 0 -0.01 0 0 0.08" size="0.045"/>
                  <body name="fr3_link8" pos="0 0 0.107">
                    <site name="flange" size="0.01"/>
                    <include file="../models/ft_sensor/ft_sensor.xml"/>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </body>
</mujoco>
