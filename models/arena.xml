<!-- Look and physics of arena parts, shared by every walled scenario.
     Scenarios copy the classes below ("water" is the aquatic fidelity's still surface) and generate floor and walls from their config (arena
     size); the bodies here make a standalone 8 x 8 m example that loads on its own.
     Geom groups: 0 floor, 1 walls/obstacles (what wall sensors see), 2 robot bodies,
     3 task objects (preys, resources), 4 wheels and casters, 5 sensor sites. -->
<mujoco model="arena">
  <compiler angle="radian"/>
  <default>
    <default class="floor">
      <geom type="plane" group="0" contype="1" conaffinity="1" condim="3"
            friction="1 0.005 0.0001" rgba="0.93 0.93 0.93 1"/>
    </default>
    <default class="water">
      <geom type="plane" group="0" contype="0" conaffinity="0" rgba="0.16 0.42 0.62 1"/>
    </default>
    <default class="wall">
      <geom type="box" group="1" contype="2" conaffinity="2" condim="1" rgba="0.35 0.35 0.4 1"/>
    </default>
  </default>
  <worldbody>
    <light pos="0 0 6" dir="0 0 -1" directional="true"/>
    <geom name="floor" class="floor" size="4.2 4.2 0.1"/>
    <geom name="wall_east" class="wall" pos="4.025 0 0.05" size="0.025 4.05 0.05"/>
    <geom name="wall_west" class="wall" pos="-4.025 0 0.05" size="0.025 4.05 0.05"/>
    <geom name="wall_north" class="wall" pos="0 4.025 0.05" size="4.05 0.025 0.05"/>
    <geom name="wall_south" class="wall" pos="0 -4.025 0.05" size="4.05 0.025 0.05"/>
  </worldbody>
</mujoco>
