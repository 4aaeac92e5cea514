<!-- Experiment-C robot, wheeled fidelity: a 20 kg free body (sphere of radius 0.5 m) on two
     driven sphere wheels of radius 0.2 m at +-0.5 m (wheel base = diameter) and two
     frictionless casters, ground friction 1. Velocity actuators (ctrl = wheel angular
     velocity, rad/s; 1 m/s = 5 rad/s), kv 2 N m s/rad, torque limit 10 N m per wheel (about
     what friction 1 transmits under the ~50 N each wheel carries, times 0.2 m), wheel armature
     0.02 kg m^2 (>= kv * dt at dt 0.01, MUJOCO-NOTES.md). -->
<mujoco model="forager_wheeled">
  <compiler angle="radian"/>
  <option timestep="0.01" integrator="Euler"/>
  <worldbody>
    <body name="base" pos="0 0 0.5">
      <freejoint name="root"/>
      <geom name="chassis" type="sphere" size="0.5" mass="20" group="2" contype="2"
            conaffinity="2" condim="1" priority="1" rgba="0.95 0.55 0.1 1"/>
      <geom name="gripper" type="box" size="0.12 0.2 0.02" pos="0.42 0 0.45" group="2"
            contype="0" conaffinity="0" mass="0" rgba="0.9 0.9 0.9 1"/>
      <geom name="front_caster" type="sphere" size="0.1" pos="0.35 0 -0.4" mass="0.2"
            group="4" contype="1" conaffinity="1" condim="1" priority="1"/>
      <geom name="rear_caster" type="sphere" size="0.1" pos="-0.35 0 -0.4" mass="0.2"
            group="4" contype="1" conaffinity="1" condim="1" priority="1"/>
      <body name="left_wheel_body" pos="0 0.5 -0.3">
        <joint name="left_hinge" type="hinge" axis="0 1 0" armature="0.02"/>
        <geom name="left_wheel" type="sphere" size="0.2" mass="1" group="4" contype="1"
              conaffinity="1" condim="3" friction="1 0.005 0.0001" rgba="0.1 0.1 0.1 1"/>
      </body>
      <body name="right_wheel_body" pos="0 -0.5 -0.3">
        <joint name="right_hinge" type="hinge" axis="0 1 0" armature="0.02"/>
        <geom name="right_wheel" type="sphere" size="0.2" mass="1" group="4" contype="1"
              conaffinity="1" condim="3" friction="1 0.005 0.0001" rgba="0.1 0.1 0.1 1"/>
      </body>
    </body>
  </worldbody>
  <actuator>
    <velocity name="left_motor" joint="left_hinge" kv="2" forcelimited="true"
              forcerange="-10 10"/>
    <velocity name="right_motor" joint="right_hinge" kv="2" forcelimited="true"
              forcerange="-10 10"/>
  </actuator>
</mujoco>
