<!-- Experiment-B prey robot (10 cm like the predators; the thesis gives no size; max 15 cm/s), wheeled fidelity: a free body on two driven sphere wheels (radius 2 cm at
     +-5 cm: wheel base = diameter) and two frictionless casters, with ground friction.
     Velocity actuators (ctrl = wheel angular velocity, rad/s), kv 0.01 N m s/rad, torque limit
     0.015 N m per wheel (about what friction 1 transmits under 0.75 N per wheel), armature
     1e-4 kg m^2 (>= kv * dt at dt 0.01, MUJOCO-NOTES.md). Chassis 0.15 kg sphere of radius
     5 cm (frictionless contacts with walls and robots), wheels 15 g, casters 2 g.
     Experiment B steps this robot at dt 0.05 (docs/wheeled-speed.md): the numeric
     "implicit_servo" has DiffDrive integrate the servos' velocity feedback implicitly
     (src/physics/diff_drive.h), which the explicit servo's armature >= kv * dt would otherwise
     forbid. Wheels and casters touch the ground only (conaffinity 0): robots touch each other
     and walls through their chassis, as in the kinematic fidelity (and 15-25 % faster). -->
<mujoco model="prey_robot_wheeled">
  <compiler angle="radian"/>
  <option timestep="0.01" integrator="Euler"/>
  <worldbody>
    <body name="base" pos="0 0 0.05">
      <freejoint name="root"/>
      <geom name="chassis" type="sphere" size="0.05" mass="0.15" group="2" contype="2"
            conaffinity="2" condim="1" priority="1" rgba="0.1 0.65 0.1 1"/>
      <geom name="nose" type="box" size="0.015 0.008 0.002" pos="0.03 0 0.045" group="2"
            contype="0" conaffinity="0" mass="0" rgba="1 1 1 1"/>
      <geom name="front_caster" type="sphere" size="0.01" pos="0.035 0 -0.04" mass="0.002"
            group="4" contype="1" conaffinity="0" condim="1" priority="1"/>
      <geom name="rear_caster" type="sphere" size="0.01" pos="-0.035 0 -0.04" mass="0.002"
            group="4" contype="1" conaffinity="0" condim="1" priority="1"/>
      <body name="left_wheel_body" pos="0 0.05 -0.03">
        <joint name="left_hinge" type="hinge" axis="0 1 0" armature="0.0001"/>
        <geom name="left_wheel" type="sphere" size="0.02" mass="0.015" group="4" contype="1"
              conaffinity="0" condim="3" friction="1 0.005 0.0001" rgba="0.1 0.1 0.1 1"/>
      </body>
      <body name="right_wheel_body" pos="0 -0.05 -0.03">
        <joint name="right_hinge" type="hinge" axis="0 1 0" armature="0.0001"/>
        <geom name="right_wheel" type="sphere" size="0.02" mass="0.015" group="4" contype="1"
              conaffinity="0" condim="3" friction="1 0.005 0.0001" rgba="0.1 0.1 0.1 1"/>
      </body>
    </body>
  </worldbody>
  <custom>
    <numeric name="implicit_servo" data="1"/>
  </custom>
  <actuator>
    <velocity name="left_motor" joint="left_hinge" kv="0.01" forcelimited="true"
              forcerange="-0.015 0.015"/>
    <velocity name="right_motor" joint="right_hinge" kv="0.01" forcelimited="true"
              forcerange="-0.015 0.015"/>
  </actuator>
</mujoco>
