<!-- Experiment-C robot (thesis ch. 4.3): a 1 m differential-drive robot, max 1 m/s, kinematic
     fidelity: planar joints x, y (slide) and yaw (hinge), velocity-controlled by swarmsense.
     A sphere of radius 0.5 m (seen from above: the robot's disc; analytic contacts) that
     touches other robots frictionlessly. The gripper is task logic (carry one unit); the
     "gripper" geom only marks the front. Wheel geoms are visual (wheel base 1 m = diameter). -->
<mujoco model="forager_kinematic">
  <compiler angle="radian"/>
  <option timestep="0.1" gravity="0 0 0"/>
  <worldbody>
    <body name="base" pos="0 0 0.5">
      <joint name="x" type="slide" axis="1 0 0"/>
      <joint name="y" type="slide" axis="0 1 0"/>
      <joint name="yaw" type="hinge" axis="0 0 1"/>
      <geom name="chassis" type="sphere" size="0.5" mass="20" group="2" contype="2"
            conaffinity="2" condim="1" priority="1" rgba="0.95 0.55 0.1 1"/>
      <geom name="gripper" type="box" size="0.12 0.2 0.02" pos="0.42 0 0.45" group="2"
            contype="0" conaffinity="0" mass="0" rgba="0.9 0.9 0.9 1"/>
      <geom name="left_wheel" type="cylinder" size="0.2 0.04" pos="0 0.5 -0.3"
            euler="1.5707963267948966 0 0" group="4" contype="0" conaffinity="0" mass="0"
            rgba="0.1 0.1 0.1 1"/>
      <geom name="right_wheel" type="cylinder" size="0.2 0.04" pos="0 -0.5 -0.3"
            euler="1.5707963267948966 0 0" group="4" contype="0" conaffinity="0" mass="0"
            rgba="0.1 0.1 0.1 1"/>
    </body>
  </worldbody>
</mujoco>
