<!-- Experiment-A robot, kinematic fidelity: a 7.5 cm disc driven as an exact planar
     differential drive. Planar joints x, y (slide) and yaw (hinge), velocity-controlled by
     swarmsense (qvel set before every physics step); no ground contact, gravity irrelevant.
     The chassis touches walls and other robots frictionlessly (condim 1, priority 1), so a
     robot driving into a wall slides along it. The wheel geoms are visual only: their distance
     (7.5 cm = the diameter, SPEC) is the wheel base; their radius is the wheel radius. -->
<mujoco model="foraging_robot_kinematic">
  <compiler angle="radian"/>
  <option timestep="0.02" gravity="0 0 0"/>
  <worldbody>
    <body name="base" pos="0 0 0.025">
      <joint name="x" type="slide" axis="1 0 0"/>
      <joint name="y" type="slide" axis="0 1 0"/>
      <joint name="yaw" type="hinge" axis="0 0 1"/>
      <geom name="chassis" type="cylinder" size="0.0375 0.015" mass="0.2" group="2" contype="2"
            conaffinity="2" condim="1" priority="1" rgba="0.95 0.55 0.1 1"/>
      <geom name="nose" type="box" size="0.012 0.006 0.002" pos="0.022 0 0.016" group="2"
            contype="0" conaffinity="0" mass="0" rgba="1 1 1 1"/>
      <geom name="left_wheel" type="cylinder" size="0.01 0.003" pos="0 0.0375 -0.015"
            euler="1.5707963267948966 0 0" group="4" contype="0" conaffinity="0" mass="0"
            rgba="0.1 0.1 0.1 1"/>
      <geom name="right_wheel" type="cylinder" size="0.01 0.003" pos="0 -0.0375 -0.015"
            euler="1.5707963267948966 0 0" group="4" contype="0" conaffinity="0" mass="0"
            rgba="0.1 0.1 0.1 1"/>
    </body>
  </worldbody>
</mujoco>
