<!-- Force-sensitive pick-and-place (paper Sec. 4.3, internal grasp force): a full, unopened
     550 mL PET mineral-water bottle stands on the table in front of the arm; the policy grasps it
     from above-side, lifts it and places it upright in the tray on its left. World = arm base
     frame, table top at z = 0. The bottle's pose, mass, size and friction are randomised at
     reset (src/tasks/bottle_task.cc); these are the nominal values.
     Bottle: PET body 65 mm diameter, 210 mm tall (the 550 mL class), 0.57 kg full (550 g water
     + 20 g bottle and cap). A full unopened bottle is rigid at grasp forces: one cylinder.
     Friction PET on silicone gel mu 0.75 (0.6-0.9 randomised: dry to slightly moist); the
     gripper pads carry 0.5 so the bottle's value rules the pair (MuJoCo takes the larger).
     Contact: condim 4 (torsional friction, or the bottle spins about the grasp axis), stiff
     solref/solimp as the pads. The bottle stands on the five feet of its petaloid base. -->
<mujoco model="bottle_pick_place">
  <include file="common_options.xml"/>
  <include file="../models/arm/fr3_top.xml"/>
  <include file="../models/ft_sensor/ft_sensor_top.xml"/>
  <include file="../models/gripper/gripper_top.xml"/>
  <asset>
    <material name="pet" rgba="0.55 0.75 0.95 0.55" specular="0.6" shininess="0.8"/>
    <material name="cap" rgba="0.1 0.35 0.8 1"/>
    <material name="tray" rgba="0.25 0.5 0.3 1"/>
  </asset>
  <worldbody>
    <light pos="0.4 0 2" dir="0 0 -1" directional="true"/>
    <light pos="1.2 -1 1.5" dir="-0.5 0.5 -0.6" directional="true" diffuse="0.3 0.3 0.3"/>
    <geom name="floor" type="plane" pos="0 0 -0.75" size="2 2 0.1" material="grid"/>
    <geom name="table" type="box" pos="0.45 0 -0.02" size="0.6 0.5 0.02" rgba="0.55 0.4 0.3 1"
          friction="0.5 0.005 0.0001"/>
    <body name="tray" pos="0.45 0.3 0">
      <geom name="tray_base" type="box" size="0.1 0.08 0.004" pos="0 0 0.004" material="tray"/>
      <geom name="tray_wall_px" type="box" size="0.004 0.08 0.02" pos="0.1 0 0.02" material="tray"/>
      <geom name="tray_wall_nx" type="box" size="0.004 0.08 0.02" pos="-0.1 0 0.02" material="tray"/>
      <geom name="tray_wall_py" type="box" size="0.1 0.004 0.02" pos="0 0.08 0.02" material="tray"/>
      <geom name="tray_wall_ny" type="box" size="0.1 0.004 0.02" pos="0 -0.08 0.02" material="tray"/>
    </body>
    <camera name="third" pos="1.25 -0.85 0.75" xyaxes="0.765 0.644 0 -0.299 0.355 0.887"/>
    <include file="../models/arm/fr3.xml"/>
    <body name="bottle" pos="0.5 0 0.105">
      <freejoint name="bottle"/>
      <geom name="bottle_body" type="cylinder" size="0.0325 0.105" mass="0.55" material="pet"
            condim="4" friction="0.75 0.005 0.0001" solref="0.002 1" solimp="0.95 0.99 0.001"/>
      <geom name="bottle_cap" type="cylinder" size="0.015 0.009" pos="0 0 0.114" mass="0.02"
            material="cap" condim="4" friction="0.75 0.005 0.0001"/>
      <!-- The petaloid base's five feet (1 mm proud of the body): a cylinder standing on a box
           makes one contact point in MuJoCo 2.2.2 and rocks; the feet make it stand. -->
      <geom name="bottle_foot0" type="sphere" size="0.004" pos="0.0220 0.0000 -0.102" mass="0.0001" material="pet" condim="4" friction="0.75 0.005 0.0001" solref="0.002 1" solimp="0.95 0.99 0.001"/>
      <geom name="bottle_foot1" type="sphere" size="0.004" pos="0.0068 0.0209 -0.102" mass="0.0001" material="pet" condim="4" friction="0.75 0.005 0.0001" solref="0.002 1" solimp="0.95 0.99 0.001"/>
      <geom name="bottle_foot2" type="sphere" size="0.004" pos="-0.0178 0.0129 -0.102" mass="0.0001" material="pet" condim="4" friction="0.75 0.005 0.0001" solref="0.002 1" solimp="0.95 0.99 0.001"/>
      <geom name="bottle_foot3" type="sphere" size="0.004" pos="-0.0178 -0.0129 -0.102" mass="0.0001" material="pet" condim="4" friction="0.75 0.005 0.0001" solref="0.002 1" solimp="0.95 0.99 0.001"/>
      <geom name="bottle_foot4" type="sphere" size="0.004" pos="0.0068 -0.0209 -0.102" mass="0.0001" material="pet" condim="4" friction="0.75 0.005 0.0001" solref="0.002 1" solimp="0.95 0.99 0.001"/>
    </body>
  </worldbody>
  <keyframe>
    <!-- arm (7), fingers (2), bottle free joint (7) -->
    <key name="home" qpos="0 -0.7853981633974483 0 -2.356194490192345 0 1.5707963267948966 0.7853981633974483 0 0 0.5 0 0.105 1 0 0 0"/>
  </keyframe>
</mujoco>
