<!-- The drone of the intruder task, kinematic fidelity: planar joints x, y (slide) and yaw
     (hinge), velocity-controlled by swarmsense (exact differential drive, for fast evolution).
     Same bumper and look as drone_aquatic.xml. The thruster sites stand at y +-0.493 m: their
     spacing is the kinematic "wheel base" d, omega = (vr - vl) / d. drone_aquatic.xml declares the
     same d (numeric wheel_base) and its thrusters hold that yaw rate; d was chosen as the
     fastest turn the hull can hold: a full-speed pure turn (+-1.5 m/s, 3.04 rad/s) takes 22.5 of its 25 N per thruster
     (thrust torque against MuJoCo's inertia-box yaw drag rho s_z (s_x^4 + s_y^4) / 64 w|w|). -->
<mujoco model="drone_kinematic">
  <compiler angle="radian"/>
  <option timestep="0.02" integrator="Euler"/>
  <worldbody>
    <body name="base" pos="0 0 0">
      <joint name="x" type="slide" axis="1 0 0" damping="0"/>
      <joint name="y" type="slide" axis="0 1 0" damping="0"/>
      <joint name="yaw" type="hinge" axis="0 0 1" damping="0"/>
      <geom name="bumper" type="capsule" fromto="-0.2 0 0 0.2 0 0" size="0.2" group="2"
            contype="2" conaffinity="2" condim="1" priority="1" rgba="0.95 0.55 0.1 0" mass="16"/>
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
      <site name="left_thruster" pos="-0.36 0.493 0" size="0.01" group="5"/>
      <site name="right_thruster" pos="-0.36 -0.493 0" size="0.01" group="5"/>
    </body>
  </worldbody>
</mujoco>
