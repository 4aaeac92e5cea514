<!-- Experiment-A robot, wheeled fidelity: a free body on two driven sphere wheels and two
     frictionless casters, with ground friction. Velocity actuators (ctrl = wheel angular
     velocity, rad/s) with a torque limit; armature >= kv * dt keeps Euler stable at dt 0.01
     (MUJOCO-NOTES.md). Sphere wheels track commands far better than cylinders.
     Values: chassis 0.2 kg, wheels 1 cm radius at +-3.75 cm (wheel base = diameter, SPEC),
     kv 0.01 N m s/rad, torque limit 0.01 N m per wheel. -->
<mujoco model="foraging_robot_wheeled">
  <compiler angle="radian"/>
  <option timestep="0.01" integrator="Euler"/>
  <worldbody>
    <body name="base" pos="0 0 0.025">
      <freejoint name="root"/>
      <geom name="chassis" type="cylinder" size="0.0375 0.015" mass="0.2" group="2" contype="2"
            conaffinity="2" condim="1" priority="1" rgba="0.95 0.55 0.1 1"/>
      <geom name="nose" type="box" size="0.012 0.006 0.002" pos="0.022 0 0.016" group="2"
            contype="0" conaffinity="0" mass="0" rgba="1 1 1 1"/>
      <geom name="front_caster" type="sphere" size="0.005" pos="0.025 0 -0.02" mass="0.001"
            group="4" contype="1" conaffinity="1" condim="1" priority="1"/>
      <geom name="rear_caster" type="sphere" size="0.005" pos="-0.025 0 -0.02" mass="0.001"
            group="4" contype="1" conaffinity="1" condim="1" priority="1"/>
      <body name="left_wheel_body" pos="0 0.0375 -0.015">
        <joint name="left_hinge" type="hinge" axis="0 1 0" armature="0.0001"/>
        <geom name="left_wheel" type="sphere" size="0.01" mass="0.01" group="4" contype="1"
              conaffinity="1" condim="3" friction="1 0.005 0.0001" rgba="0.1 0.1 0.1 1"/>
      </body>
      <body name="right_wheel_body" pos="0 -0.0375 -0.015">
        <joint name="right_hinge" type="hinge" axis="0 1 0" armature="0.0001"/>
        <geom name="right_wheel" type="sphere" size="0.01" mass="0.01" group="4" contype="1"
              conaffinity="1" condim="3" friction="1 0.005 0.0001" rgba="0.1 0.1 0.1 1"/>
      </body>
    </body>
  </worldbody>
  <actuator>
    <velocity name="left_motor" joint="left_hinge" kv="0.01" forcelimited="true"
              forcerange="-0.01 0.01"/>
    <velocity name="right_motor" joint="right_hinge" kv="0.01" forcelimited="true"
              forcerange="-0.01 0.01"/>
  </actuator>
</mujoco>
