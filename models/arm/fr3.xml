<!-- omniumi arm (MJCF counterpart of models/arm/fr3.urdf; include inside <worldbody>).
     Same link frames, joint axes, limits and inertials as the URDF (checked by ctest).
     Geoms are capsule stand-ins (no meshes): class "fr3" collides with the world and objects
     but not with other arm links. The flange body fr3_link8 carries the F/T sensor and the
     gripper (models/ft_sensor/ft_sensor.xml). Include paths are relative to scenes/. -->
<mujoco>
  <body name="fr3_link0" childclass="fr3">
    <!-- principal axes of the URDF tensor (ixx iyy izz ixy ixz iyz = 0.00782229 0.0109028 0.0102356 -1.56e-05 -0.00323591 4.29e-06) -->
    <inertial pos="-0.025566 -2.88e-05 0.057332" mass="2.92" quat="0.9542974122375738 -0.004042344803074608 -0.2988311359395542 -0.0002462483276316584" diaginertia="0.005575357132066405 0.010902722509884647 0.012482610358048948"/>
    <geom type="capsule" fromto="0 0 0.05 0 0 0.25" size="0.07"/>
    <body name="fr3_link1" pos="0 0 0.333">
      <joint name="fr3_joint1" range="-2.8973 2.8973"/>
      <!-- principal axes of the URDF tensor (ixx iyy izz ixy ixz iyz = 0.70337 0.70661 0.009117 -0.000139 0.006772 0.019169) -->
      <inertial pos="0.003875 0.002081 -0.175" mass="4.970684" quat="0.5012176923422677 -0.49386953843305775 -0.49224657463339216 -0.512412932753168" diaginertia="0.008524556277543014 0.7034354292338563 0.7071370144886007"/>
      <geom type="capsule" fromto="0 0 -0.19 0 0 -0.02" size="0.065"/>
      <body name="fr3_link2" pos="0 0 0" quat="0.7071067811865476 -0.7071067811865475 0 0">
        <joint name="fr3_joint2" range="-1.7628 1.7628"/>
        <!-- principal axes of the URDF tensor (ixx iyy izz ixy ixz iyz = 0.007962 0.02811 0.025995 -0.003925 0.010254 0.000704) -->
        <inertial pos="-0.003141 -0.02872 0.003495" mass="0.646926" quat="0.20580509425502808 -0.95345790472119 -0.03202999277480977 0.21802836206834023" diaginertia="0.002734250497989516 0.02830010693683386 0.031032642565176634"/>
        <geom type="capsule" fromto="0 0 0 0 -0.24 0" size="0.065"/>
        <body name="fr3_link3" pos="0 -0.316 0" quat="0.7071067811865476 0.7071067811865475 0 0">
          <joint name="fr3_joint3" range="-2.8973 2.8973"/>
          <!-- principal axes of the URDF tensor (ixx iyy izz ixy ixz iyz = 0.037242 0.036155 0.01083 -0.004761 -0.011396 -0.012805) -->
          <inertial pos="0.027518 0.039252 -0.066502" mass="3.228604" quat="0.5033748604449931 0.29041981889885593 0.49378178099675357 -0.6468768286300055" diaginertia="0.0012463544407238334 0.04147925727066559 0.041501388288610566"/>
          <geom type="capsule" fromto="0 0 -0.16 0 0 -0.02" size="0.06"/>
          <body name="fr3_link4" pos="0.0825 0 0" quat="0.7071067811865476 0.7071067811865475 0 0">
            <joint name="fr3_joint4" range="-3.0718 -0.0698"/>
            <!-- principal axes of the URDF tensor (ixx iyy izz ixy ixz iyz = 0.025853 0.019552 0.028323 0.007796 -0.001332 0.008641) -->
            <inertial pos="-0.05317 0.104419 0.027454" mass="3.587895" quat="0.004027581007489542 0.5280558251662107 0.7533086443232513 -0.3920037123384494" diaginertia="0.010620083333833179 0.028148276242039763 0.03495964042412704"/>
            <geom type="capsule" fromto="0 0 0 -0.07 0.26 0" size="0.06"/>
            <body name="fr3_link5" pos="-0.0825 0.384 0" quat="0.7071067811865476 -0.7071067811865475 0 0">
              <joint name="fr3_joint5" range="-2.8973 2.8973"/>
              <!-- principal axes of the URDF tensor (ixx iyy izz ixy ixz iyz = 0.035549 0.029474 0.008627 -0.002117 -0.004037 0.000229) -->
              <inertial pos="-0.011953 0.041065 -0.038437" mass="1.225946" quat="0.10835180238847304 0.748990079214214 -0.09110497342440349 0.6472817253524108" diaginertia="0.008034370472607986 0.028853091260661556 0.036762538266730434"/>
              <geom type="capsule" fromto="0 0 -0.22 0 0 -0.03" size="0.055"/>
              <body name="fr3_link6" pos="0 0 0" quat="0.7071067811865476 0.7071067811865475 0 0">
                <joint name="fr3_joint6" range="-0.0175 3.7525"/>
                <!-- principal axes of the URDF tensor (ixx iyy izz ixy ixz iyz = 0.001964 0.004354 0.005433 0.000109 -0.001158 0.000341) -->
                <inertial pos="0.060149 -0.014117 -0.010517" mass="1.666555" quat="0.9838676776503132 -0.09178110174688686 -0.14478662523995428 -0.05116107298261115" diaginertia="0.0015978650692349981 0.004310373704197246 0.005842761226567755"/>
                <geom type="capsule" fromto="0 0 0 0.07 0 0" size="0.05"/>
                <body name="fr3_link7" pos="0.088 0 0" quat="0.7071067811865476 0.7071067811865475 0 0">
                  <joint name="fr3_joint7" range="-2.8973 2.8973"/>
                  <!-- principal axes of the URDF tensor (ixx iyy izz ixy ixz iyz = 0.012516 0.010027 0.004815 -0.000428 -0.001196 -0.000741) -->
                  <inertial pos="0.010517 -0.004252 0.061597" mass="0.735522" quat="0.09186079019795541 0.7539865750842357 0.015908110650689627 0.6502405492065815" diaginertia="0.00451802998091931 0.010105477144356218 0.012734492874724472"/>
                  <geom type="capsule" fromto="0 0 -0.01 0 0 0.08" size="0.045"/>
                  <body name="fr3_link8" pos="0 0 0.107">
                    <site name="flange" size="0.01"/>
                    <include file="../models/arm/wrist_cameras.xml"/>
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
