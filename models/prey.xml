<!-- A prey of experiment A: a passive marker, moved by the task (mocap), sensed by cone
     sensors from its centre, never in contact with anything. Group 3: task objects. -->
<mujoco model="prey">
  <compiler angle="radian"/>
  <worldbody>
    <body name="prey" mocap="true" pos="0 0 0.01">
      <geom name="marker" type="cylinder" size="0.025 0.01" group="3" contype="0" conaffinity="0"
            rgba="0.1 0.65 0.1 1"/>
    </body>
  </worldbody>
</mujoco>
