<!-- Experiment-C resource cluster marker (display only: task objects live in the episode):
     a flat disc of radius 1.5 m, the area in which a robot's gripper can pick a unit. -->
<mujoco model="resource_cluster">
  <compiler angle="radian"/>
  <worldbody>
    <body name="cluster" mocap="true" pos="0 0 0.01">
      <geom name="disc" type="cylinder" size="1.5 0.01" group="3" contype="0" conaffinity="0"
            rgba="0.1 0.65 0.1 0.8"/>
    </body>
  </worldbody>
</mujoco>
