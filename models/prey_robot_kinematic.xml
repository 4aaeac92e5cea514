<!-- Experiment-B prey robot (10 cm like the predators; the thesis gives no size; max 15 cm/s), kinematic fidelity: planar joints x, y (slide) and yaw (hinge),
     velocity-controlled by swarmsense. The body is a sphere of radius 5 cm: seen from above it
     is the robot's disc, and sphere-sphere and sphere-box contacts are analytic in MuJoCo (a
     cylinder would go through the general convex solver at several times the cost). Contacts
     with walls and other robots are frictionless (condim 1, priority 1): robots slide along
     what they touch. The wheel geoms are visual only (wheel base 10 cm = the diameter). -->
<mujoco model="prey_robot_kinematic">
  <compiler angle="radian"/>
  <option timestep="0.05" gravity="0 0 0"/>
  <worldbody>
    <body name="base" pos="0 0 0.05">
      <joint name="x" type="slide" axis="1 0 0"/>
      <joint name="y" type="slide" axis="0 1 0"/>
      <joint name="yaw" type="hinge" axis="0 0 1"/>
      <geom name="chassis" type="sphere" size="0.05" mass="0.15" group="2" contype="2"
            conaffinity="2" condim="1" priority="1" rgba="0.1 0.65 0.1 1"/>
      <geom name="nose" type="box" size="0.015 0.008 0.002" pos="0.03 0 0.045" group="2"
            contype="0" conaffinity="0" mass="0" rgba="1 1 1 1"/>
      <geom name="left_wheel" type="cylinder" size="0.02 0.004" pos="0 0.05 -0.03"
            euler="1.5707963267948966 0 0" group="4" contype="0" conaffinity="0" mass="0"
            rgba="0.1 0.1 0.1 1"/>
      <geom name="right_wheel" type="cylinder" size="0.02 0.004" pos="0 -0.05 -0.03"
            euler="1.5707963267948966 0 0" group="4" contype="0" conaffinity="0" mass="0"
            rgba="0.1 0.1 0.1 1"/>
    </body>
  </worldbody>
</mujoco>
