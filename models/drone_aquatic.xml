<!-- Intruder-task drone (0.8 m, 16 kg, about 1.5 m/s), aquatic fidelity: a surface drone with two stern thrusters
     (differential thrust). Size and speed of a small survey drone (e.g. 0.6-1 m autonomous surface vehicles); full thrust 25 N per thruster, the class of small ROV thrusters.
     Hull: box 0.8 x 0.4 x 0.2 m (geom "hull"), floating at a design draft of 0.05 m:
       mass = rho L B draft = 1000 * 0.8 * 0.4 * 0.05 = 16 kg.
     Inertia: that of a uniform 0.8 x 0.4 x 0.1 m box (twice the draft deep), centre of
       mass on the design waterline (the body origin). MuJoCo's inertia-box fluid model derives
       the drag from this box: surge drag = rho/2 * 0.4 * 0.1 v|v| = 20 v|v| N
       (+ a viscous 0.00368 v N), i.e. drag coefficient 1 on twice the wetted frontal area.
     Thrusters: sites left_thruster / right_thruster at x -0.36 m, y +-0.14 m, 0.03 m
       under the waterline; motor actuators with site transmission, ctrl = thrust (N) along the
       hull's x axis, at most 25 N each. Both at full thrust, the drone settles where
       2 T = drag: 1.581 m/s.
     Turning: yaw drag rho s_z (s_x^4 + s_y^4) / 64 w|w| = 0.68 w|w| N m (MuJoCo's inertia box).
       The numeric wheel_base d = 0.986 m is its kinematic twin's wheel base (drone_kinematic.xml's thruster sites at +-0.493 m, chosen so that a full-speed pure turn needs about the full thrust):
       the thrusters hold yaw rate (vr - vl) / d by a thrust difference M(w) / arm over their
       0.14 m arms (src/physics/diff_drive.h). A pure turn at +-1.5 m/s: w = 3.043 rad/s,
       M = 6.30 N m, 22.5 N per thruster (within the range above).
     Bumper: the first geom (what touches walls and other robots, frictionlessly) is a capsule
       of bounding radius 0.4 m at the waterline.
     Buoyancy, restoring moments and heave/roll/pitch damping: src/physics/hull_hydrostatics.h
     (MuJoCo 2.2.2 has none). The scene sets the water's density and viscosity. -->
<mujoco model="drone_aquatic">
  <compiler angle="radian"/>
  <option timestep="0.01" integrator="Euler" density="1000" viscosity="0.0009"/>
  <worldbody>
    <body name="base" pos="0 0 0">
      <freejoint name="root"/>
      <inertial pos="0 0 0" mass="16" diaginertia="0.226667 0.866667 1.06667"/>
      <geom name="bumper" type="capsule" fromto="-0.2 0 0 0.2 0 0" size="0.2" group="2"
            contype="2" conaffinity="2" condim="1" priority="1" rgba="0.95 0.55 0.1 0"/>
      <geom name="hull" type="box" size="0.4 0.2 0.1" pos="0 0 0.05" group="2"
            contype="0" conaffinity="0" mass="0" rgba="0.95 0.55 0.1 1"/>
      <geom name="deck" type="box" size="0.24 0.12 0.01" pos="0.04 0 0.15"
            group="2" contype="0" conaffinity="0" mass="0" rgba="0.92 0.92 0.92 1"/>
      <geom name="left_pod" type="cylinder" size="0.024 0.064" pos="-0.36 0.14 -0.03"
            euler="0 1.5707963267948966 0" group="2" contype="0" conaffinity="0" mass="0"
            rgba="0.15 0.15 0.15 1"/>
      <geom name="right_pod" type="cylinder" size="0.024 0.064" pos="-0.36 -0.14 -0.03"
            euler="0 1.5707963267948966 0" group="2" contype="0" conaffinity="0" mass="0"
            rgba="0.15 0.15 0.15 1"/>
      <site name="left_thruster" pos="-0.36 0.14 -0.03" size="0.024" group="5"/>
      <site name="right_thruster" pos="-0.36 -0.14 -0.03" size="0.024" group="5"/>
    </body>
  </worldbody>
  <actuator>
    <motor name="left_thruster" site="left_thruster" gear="1 0 0 0 0 0" ctrllimited="true"
           ctrlrange="-25 25"/>
    <motor name="right_thruster" site="right_thruster" gear="1 0 0 0 0 0" ctrllimited="true"
           ctrlrange="-25 25"/>
  </actuator>
  <custom>
    <numeric name="wheel_base" data="0.986"/>
  </custom>
</mujoco>
