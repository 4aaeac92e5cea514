<!-- The intruder of the intruder task, kinematic fidelity: planar joints x, y (slide) and yaw
     (hinge), velocity-controlled by swarmsense (exact differential drive, for fast evolution).
     Same bumper and look as intruder_aquatic.xml. The thruster sites stand at y +-0.873 m: their
     spacing is the kinematic "wheel base" d, omega = (vr - vl) / d. intruder_aquatic.xml declares the
     same d (numeric wheel_base) and its thrusters hold that yaw rate; d was chosen as the
     fastest turn the hull can hold: a pure turn at its top speed (+-1.1 m/s) takes about its full 18 N per thruster
     (thrust torque against MuJoCo's inertia-box yaw drag rho s_z (s_x^4 + s_y^4) / 64 w|w|). -->
<mujoco model="intruder_kinematic">
  <compiler angle="radian"/>
  <option timestep="0.02" integrator="Euler"/>
  <worldbody>
    <body name="base" pos="0 0 0">
      <joint name="x" type="slide" axis="1 0 0" damping="0"/>
      <joint name="y" type="slide" axis="0 1 0" damping="0"/>
      <joint name="yaw" type="hinge" axis="0 0 1" damping="0"/>
      <geom name="bumper" type="capsule" fromto="-0.35 0 0 0.35 0 0" size="0.25" group="2"
            contype="2" conaffinity="2" condim="1" priority="1" rgba="0.75 0.1 0.1 0" mass="36"/>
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
      <site name="left_thruster" pos="-0.54 0.873 0" size="0.01" group="5"/>
      <site name="right_thruster" pos="-0.54 -0.873 0" size="0.01" group="5"/>
    </body>
  </worldbody>
</mujoco>
