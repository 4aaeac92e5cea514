<!-- Experiment-A robot (7.5 cm, 0.1 m/s), aquatic fidelity: a surface drone with two stern thrusters
     (differential thrust). The same task on water at the robot's own scale: round hull of the robot's 7.5 cm diameter, about 15 % headroom over its 0.1 m/s.
     Hull: box 0.075 x 0.075 x 0.03 m (geom "hull"), floating at a design draft of 0.012 m:
       mass = rho L B draft = 1000 * 0.075 * 0.075 * 0.012 = 0.0675 kg.
     Inertia: that of a uniform 0.075 x 0.075 x 0.024 m box (twice the draft deep), centre of
       mass on the design waterline (the body origin). MuJoCo's inertia-box fluid model derives
       the drag from this box: surge drag = rho/2 * 0.075 * 0.024 v|v| = 0.9 v|v| N
       (+ a viscous 0.000492 v N), i.e. drag coefficient 1 on twice the wetted frontal area.
     Thrusters: sites left_thruster / right_thruster at x -0.03375 m, y +-0.02625 m, 0.0072 m
       under the waterline; motor actuators with site transmission, ctrl = thrust (N) along the
       hull's x axis, at most 0.00598 N each. Both at full thrust, the drone settles where
       2 T = drag: 0.115 m/s.
     Turning: yaw drag rho s_z (s_x^4 + s_y^4) / 64 w|w| = 2.373e-05 w|w| N m (MuJoCo's inertia box).
       The numeric wheel_base d = 0.075 m is its kinematic twin's wheel base (foraging_robot_kinematic.xml: 7.5 cm = the diameter, SPEC):
       the thrusters hold yaw rate (vr - vl) / d by a thrust difference M(w) / arm over their
       0.02625 m arms (src/physics/diff_drive.h). A pure turn at +-0.1 m/s: w = 2.667 rad/s,
       M = 1.687e-04 N m, 0.00321 N per thruster (within the range above).
     Bumper: the first geom (what touches walls and other robots, frictionlessly) is a sphere
       of bounding radius 0.0375 m at the waterline.
     Buoyancy, restoring moments and heave/roll/pitch damping: src/physics/hull_hydrostatics.h
     (MuJoCo 2.2.2 has none). The scene sets the water's density and viscosity. -->
<mujoco model="foraging_robot_aquatic">
  <compiler angle="radian"/>
  <option timestep="0.01" integrator="Euler" density="1000" viscosity="0.0009"/>
  <worldbody>
    <body name="base" pos="0 0 0">
      <freejoint name="root"/>
      <inertial pos="0 0 0" mass="0.0675" diaginertia="3.48806e-05 3.48806e-05 6.32813e-05"/>
      <geom name="bumper" type="sphere" size="0.0375" group="2" contype="2" conaffinity="2"
            condim="1" priority="1" rgba="0.95 0.55 0.1 0"/>
      <geom name="hull" type="box" size="0.0375 0.0375 0.015" pos="0 0 0.003" group="2"
            contype="0" conaffinity="0" mass="0" rgba="0.95 0.55 0.1 1"/>
      <geom name="deck" type="box" size="0.0225 0.0225 0.0015" pos="0.00375 0 0.018"
            group="2" contype="0" conaffinity="0" mass="0" rgba="0.92 0.92 0.92 1"/>
      <geom name="left_pod" type="cylinder" size="0.0045 0.006" pos="-0.03375 0.02625 -0.0072"
            euler="0 1.5707963267948966 0" group="2" contype="0" conaffinity="0" mass="0"
            rgba="0.15 0.15 0.15 1"/>
      <geom name="right_pod" type="cylinder" size="0.0045 0.006" pos="-0.03375 -0.02625 -0.0072"
            euler="0 1.5707963267948966 0" group="2" contype="0" conaffinity="0" mass="0"
            rgba="0.15 0.15 0.15 1"/>
      <site name="left_thruster" pos="-0.03375 0.02625 -0.0072" size="0.0045" group="5"/>
      <site name="right_thruster" pos="-0.03375 -0.02625 -0.0072" size="0.0045" group="5"/>
    </body>
  </worldbody>
  <actuator>
    <motor name="left_thruster" site="left_thruster" gear="1 0 0 0 0 0" ctrllimited="true"
           ctrlrange="-0.00598 0.00598"/>
    <motor name="right_thruster" site="right_thruster" gear="1 0 0 0 0 0" ctrllimited="true"
           ctrlrange="-0.00598 0.00598"/>
  </actuator>
  <custom>
    <numeric name="wheel_base" data="0.075"/>
  </custom>
</mujoco>
