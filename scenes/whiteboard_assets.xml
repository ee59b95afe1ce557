<!-- Materials of the whiteboard scenes (included by whiteboard_erase*.xml). The "ink" texture
     is the board's 2 mm ink grid (200 x 150 cells over the 0.40 x 0.30 m surface): the task
     uploads it as the drawings are erased, so the cameras see the ink go. -->
<mujoco>
  <asset>
    <texture name="ink" type="2d" builtin="flat" rgb1="0.97 0.97 0.97" width="200" height="150"/>
    <material name="board_surface" texture="ink" specular="0.5" shininess="0.6"/>
    <material name="board_edge" rgba="0.7 0.7 0.72 1"/>
    <material name="eraser" rgba="0.15 0.3 0.75 1"/>
    <material name="felt" rgba="0.3 0.3 0.3 1"/>
  </asset>
</mujoco>
