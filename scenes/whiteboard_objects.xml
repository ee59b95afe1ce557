<!-- The whiteboard and the eraser (included by whiteboard_erase*.xml; documented there). -->
<mujoco>
  <body name="board" pos="0.5 -0.08 0.02">
    <geom name="board" type="box" size="0.2 0.15 0.01" pos="0 0 -0.01" material="board_edge"
          friction="0.3 0.005 0.0001" solimp="0.5 0.95 0.002"/>
    <!-- The writing surface (visual only): a plane carrying the ink texture. -->
    <geom name="board_surface" type="plane" size="0.2 0.15 0.01" pos="0 0 0.0002"
          material="board_surface" contype="0" conaffinity="0" group="1"/>
  </body>
  <body name="eraser" pos="0.45 0.25 0.0005">
    <freejoint name="eraser"/>
    <geom name="eraser_block" type="box" size="0.0225 0.06 0.0345" pos="0 0 0.0405" mass="0.14"
          material="eraser" condim="4" friction="0.6 0.005 0.0001" solref="0.002 1"
          solimp="0.95 0.99 0.001"/>
    <geom name="eraser_felt" type="box" size="0.0225 0.06 0.003" pos="0 0 0.003" mass="0.01"
          material="felt" friction="0.3 0.005 0.0001" solimp="0.5 0.95 0.002"/>
  </body>
</mujoco>
