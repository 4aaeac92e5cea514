<!-- Intruder boat (1.2 m, 36 kg, about 1 m/s), aquatic fidelity: a surface drone with two stern thrusters
     (differential thrust). Slower than the drones (1.1 m/s at full thrust), so that a swarm can keep up; driven by the task's scripted path.
     Hull: box 1.2 x 0.5 x 0.25 m (geom "hull"), floating at a design draft of 0.06 m:
       mass = rho L B draft = 1000 * 1.2 * 0.5 * 0.06 = 36 kg.
     Inertia: that of a uniform 1.2 x 0.5 x 0.12 m box (twice the draft deep), centre of
       mass on the design waterline (the body origin). MuJoCo's inertia-box fluid model derives
       the drag from this box: surge drag = rho/2 * 0.5 * 0.12 v|v| = 30 v|v| N
       (+ a viscous 0.00515 v N), i.e. drag coefficient 1 on twice the wetted frontal area.
     Thrusters: sites left_thruster / right_thruster at x -0.54 m, y +-0.175 m, 0.036 m
       under the waterline; motor actuators with site transmission, ctrl = thrust (N) along the
       hull's x axis, at most 18 N each. Both at full thrust, the drone settles where
       2 T = drag: 1.095 m/s.
     Turning: yaw drag rho s_z (s_x^4 + s_y^4) / 64 w|w| = 4.005 w|w| N m (MuJoCo's inertia box).
       The numeric wheel_base d = 1.746 m is its kinematic twin's wheel base (intruder_kinematic.xml's thruster sites at +-0.873 m):
       the thrusters hold yaw rate (vr - vl) / d by a thrust difference M(w) / arm over their
       0.175 m arms (src/physics/diff_drive.h). A pure turn at +-0.9 m/s: w = 1.031 rad/s,
       M = 4.26 N m, 12.2 N per thruster (within the range above).
     Bumper: the first geom (what touches walls and other robots, frictionlessly) is a capsule
       of bounding radius 0.6 m at the waterline.
     Buoyancy, restoring moments and heave/roll/pitch damping: src/physics/hull_hydrostatics.h
     (MuJoCo 2.2.2 has none). The scene sets the water's density and viscosity. -->
<mujoco model="intruder_aquatic">
  <compiler angle="radian"/>
  <option timestep="0.01" integrator="Euler" density="1000" viscosity="0.0009"/>
  <worldbody>
    <body name="base" pos="0 0 0">
      <freejoint name="root"/>
      <inertial pos="0 0 0" mass="36" diaginertia="0.7932 4.3632 5.07"/>
      <geom name="bumper" type="capsule" fromto="-0.35 0 0 0.35 0 0" size="0.25" group="2"
            contype="2" conaffinity="2" condim="1" priority="1" rgba="0.75 0.1 0.1 0"/>
      <geom name="hull" type="box" size="0.6 0.25 0.125" pos="0 0 0.065" group="2"
            contype="0" conaffinity="0" mass="0" rgba="0.75 0.1 0.1 1"/>
      <geom name="deck" type="box" size="0.36 0.15 0.0125" pos="0.06 0 0.19"
            group="2" contype="0" conaffinity="0" mass="0" rgba="0.92 0.92 0.92 1"/>
      <geom name="left_pod" type="cylinder" size="0.03 0.096" pos="-0.54 0.175 -0.036"
            euler="0 1.5707963267948966 0" group="2" contype="0" conaffinity="0" mass="0"
            rgba="0.15 0.15 0.15 1"/>
      <geom name="right_pod" type="cylinder" size="0.03 0.096" pos="-0.54 -0.175 -0.036"
            euler="0 1.5707963267948966 0" group="2" contype="0" conaffinity="0" mass="0"
            rgba="0.15 0.15 0.15 1"/>
      <site name="left_thruster" pos="-0.54 0.175 -0.036" size="0.03" group="5"/>
      <site name="right_thruster" pos="-0.54 -0.175 -0.036" size="0.03" group="5"/>
    </body>
  </worldbody>
  <actuator>
    <motor name="left_thruster" site="left_thruster" gear="1 0 0 0 0 0" ctrllimited="true"
           ctrlrange="-18 18"/>
    <motor name="right_thruster" site="right_thruster" gear="1 0 0 0 0 0" ctrllimited="true"
           ctrlrange="-18 18"/>
  </actuator>
  <custom>
    <numeric name="wheel_base" data="1.746"/>
  </custom>
</mujoco>
