<!-- Experiment-C nest marker (display only): a flat disc of radius 3 m at the origin. -->
<mujoco model="nest">
  <compiler angle="radian"/>
  <worldbody>
    <body name="nest" mocap="true" pos="0 0 0.005">
      <geom name="disc" type="cylinder" size="3 0.005" group="3" contype="0" conaffinity="0"
            rgba="0.48 0.31 0.84 0.7"/>
    </body>
  </worldbody>
</mujoco>
