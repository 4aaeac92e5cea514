<!-- Experiment-B prey robot (10 cm, 0.15 m/s), aquatic fidelity: a surface drone with two stern thrusters
     (differential thrust). The same task on water at the robot's own scale: round hull of the robot's 10 cm diameter, about 15 % headroom over its 0.15 m/s.
     Hull: box 0.1 x 0.1 x 0.04 m (geom "hull"), floating at a design draft of 0.015 m:
       mass = rho L B draft = 1000 * 0.1 * 0.1 * 0.015 = 0.15 kg.
     Inertia: that of a uniform 0.1 x 0.1 x 0.03 m box (twice the draft deep), centre of
       mass on the design waterline (the body origin). MuJoCo's inertia-box fluid model derives
       the drag from this box: surge drag = rho/2 * 0.1 * 0.03 v|v| = 1.5 v|v| N
       (+ a viscous 0.00065 v N), i.e. drag coefficient 1 on twice the wetted frontal area.
     Thrusters: sites left_thruster / right_thruster at x -0.045 m, y +-0.035 m, 0.009 m
       under the waterline; motor actuators with site transmission, ctrl = thrust (N) along the
       hull's x axis, at most 0.0224 N each. Both at full thrust, the drone settles where
       2 T = drag: 0.173 m/s.
     Turning: yaw drag rho s_z (s_x^4 + s_y^4) / 64 w|w| = 9.375e-05 w|w| N m (MuJoCo's inertia box).
       The numeric wheel_base d = 0.1 m is its kinematic twin's wheel base (prey_robot_kinematic.xml: 10 cm = the diameter):
       the thrusters hold yaw rate (vr - vl) / d by a thrust difference M(w) / arm over their
       0.035 m arms (src/physics/diff_drive.h). A pure turn at +-0.15 m/s: w = 3.0 rad/s,
       M = 8.44e-04 N m, 0.0121 N per thruster (within the range above).
     Bumper: the first geom (what touches walls and other robots, frictionlessly) is a sphere
       of bounding radius 0.05 m at the waterline.
     Buoyancy, restoring moments and heave/roll/pitch damping: src/physics/hull_hydrostatics.h
     (MuJoCo 2.2.2 has none). The scene sets the water's density and viscosity. -->
<mujoco model="prey_robot_aquatic">
  <compiler angle="radian"/>
  <option timestep="0.01" integrator="Euler" density="1000" viscosity="0.0009"/>
  <worldbody>
    <body name="base" pos="0 0 0">
      <freejoint name="root"/>
      <inertial pos="0 0 0" mass="0.15" diaginertia="0.00013625 0.00013625 0.00025"/>
      <geom name="bumper" type="sphere" size="0.05" group="2" contype="2" conaffinity="2"
            condim="1" priority="1" rgba="0.1 0.65 0.1 0"/>
      <geom name="hull" type="box" size="0.05 0.05 0.02" pos="0 0 0.005" group="2"
            contype="0" conaffinity="0" mass="0" rgba="0.1 0.65 0.1 1"/>
      <geom name="deck" type="box" size="0.03 0.03 0.002" pos="0.005 0 0.025"
            group="2" contype="0" conaffinity="0" mass="0" rgba="0.92 0.92 0.92 1"/>
      <geom name="left_pod" type="cylinder" size="0.006 0.008" pos="-0.045 0.035 -0.009"
            euler="0 1.5707963267948966 0" group="2" contype="0" conaffinity="0" mass="0"
            rgba="0.15 0.15 0.15 1"/>
      <geom name="right_pod" type="cylinder" size="0.006 0.008" pos="-0.045 -0.035 -0.009"
            euler="0 1.5707963267948966 0" group="2" contype="0" conaffinity="0" mass="0"
            rgba="0.15 0.15 0.15 1"/>
      <site name="left_thruster" pos="-0.045 0.035 -0.009" size="0.006" group="5"/>
      <site name="right_thruster" pos="-0.045 -0.035 -0.009" size="0.006" group="5"/>
    </body>
  </worldbody>
  <actuator>
    <motor name="left_thruster" site="left_thruster" gear="1 0 0 0 0 0" ctrllimited="true"
           ctrlrange="-0.0224 0.0224"/>
    <motor name="right_thruster" site="right_thruster" gear="1 0 0 0 0 0" ctrllimited="true"
           ctrlrange="-0.0224 0.0224"/>
  </actuator>
  <custom>
    <numeric name="wheel_base" data="0.1"/>
  </custom>
</mujoco>
