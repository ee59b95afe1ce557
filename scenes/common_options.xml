<!-- Physics options shared by all omniumi scenes (see README "Contact settings").
     1 kHz, Newton solver, elliptic friction cones with impratio 10 and 10 noslip iterations:
     MuJoCo's defaults let grasped objects creep out of the fingers. -->
<mujoco>
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.001" integrator="Euler" solver="Newton" cone="elliptic" impratio="10"
          noslip_iterations="10" gravity="0 0 -9.81"/>
  <size njmax="1000" nconmax="200"/>
  <visual>
    <global offwidth="1280" offheight="1024"/>
    <quality shadowsize="2048"/>
  </visual>
  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.85 0.85 0.85" rgb2="0.75 0.75 0.75"
             width="256" height="256"/>
    <material name="grid" texture="grid" texrepeat="8 8"/>
  </asset>
</mujoco>
