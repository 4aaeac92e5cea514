<!-- Experiment-C robot (1 m, 1 m/s), aquatic fidelity: a surface drone with two stern thrusters
     (differential thrust). The same task on water at the robot's own scale: round 1 m hull, 20 kg like the wheeled robot, about 15 % headroom over its 1 m/s.
     Hull: box 1 x 1 x 0.3 m (geom "hull"), floating at a design draft of 0.02 m:
       mass = rho L B draft = 1000 * 1 * 1 * 0.02 = 20 kg.
     Inertia: that of a uniform 1 x 1 x 0.04 m box (twice the draft deep), centre of
       mass on the design waterline (the body origin). MuJoCo's inertia-box fluid model derives
       the drag from this box: surge drag = rho/2 * 1 * 0.04 v|v| = 20 v|v| N
       (+ a viscous 0.00577 v N), i.e. drag coefficient 1 on twice the wetted frontal area.
     Thrusters: sites left_thruster / right_thruster at x -0.45 m, y +-0.35 m, 0.012 m
       under the waterline; motor actuators with site transmission, ctrl = thrust (N) along the
       hull's x axis, at most 13.2 N each. Both at full thrust, the drone settles where
       2 T = drag: 1.149 m/s.
     Turning: yaw drag rho s_z (s_x^4 + s_y^4) / 64 w|w| = 1.25 w|w| N m (MuJoCo's inertia box).
       The numeric wheel_base d = 1 m is its kinematic twin's wheel base (forager_kinematic.xml: 1 m = the diameter):
       the thrusters hold yaw rate (vr - vl) / d by a thrust difference M(w) / arm over their
       0.35 m arms (src/physics/diff_drive.h). A pure turn at +-1.0 m/s: w = 2.0 rad/s,
       M = 5.0 N m, 7.14 N per thruster (within the range above).
     Bumper: the first geom (what touches walls and other robots, frictionlessly) is a sphere
       of bounding radius 0.5 m at the waterline.
     Buoyancy, restoring moments and heave/roll/pitch damping: src/physics/hull_hydrostatics.h
     (MuJoCo 2.2.2 has none). The scene sets the water's density and viscosity. -->
<mujoco model="forager_aquatic">
  <compiler angle="radian"/>
  <option timestep="0.01" integrator="Euler" density="1000" viscosity="0.0009"/>
  <worldbody>
    <body name="base" pos="0 0 0">
      <freejoint name="root"/>
      <inertial pos="0 0 0" mass="20" diaginertia="1.66933 1.66933 3.33333"/>
      <geom name="bumper" type="sphere" size="0.5" group="2" contype="2" conaffinity="2"
            condim="1" priority="1" rgba="0.95 0.55 0.1 0"/>
      <geom name="hull" type="box" size="0.5 0.5 0.15" pos="0 0 0.13" group="2"
            contype="0" conaffinity="0" mass="0" rgba="0.95 0.55 0.1 1"/>
      <geom name="deck" type="box" size="0.3 0.3 0.015" pos="0.05 0 0.28"
            group="2" contype="0" conaffinity="0" mass="0" rgba="0.92 0.92 0.92 1"/>
      <geom name="left_pod" type="cylinder" size="0.06 0.08" pos="-0.45 0.35 -0.012"
            euler="0 1.5707963267948966 0" group="2" contype="0" conaffinity="0" mass="0"
            rgba="0.15 0.15 0.15 1"/>
      <geom name="right_pod" type="cylinder" size="0.06 0.08" pos="-0.45 -0.35 -0.012"
            euler="0 1.5707963267948966 0" group="2" contype="0" conaffinity="0" mass="0"
            rgba="0.15 0.15 0.15 1"/>
      <site name="left_thruster" pos="-0.45 0.35 -0.012" size="0.06" group="5"/>
      <site name="right_thruster" pos="-0.45 -0.35 -0.012" size="0.06" group="5"/>
    </body>
  </worldbody>
  <actuator>
    <motor name="left_thruster" site="left_thruster" gear="1 0 0 0 0 0" ctrllimited="true"
           ctrlrange="-13.2 13.2"/>
    <motor name="right_thruster" site="right_thruster" gear="1 0 0 0 0 0" ctrllimited="true"
           ctrlrange="-13.2 13.2"/>
  </actuator>
  <custom>
    <numeric name="wheel_base" data="1"/>
  </custom>
</mujoco>
