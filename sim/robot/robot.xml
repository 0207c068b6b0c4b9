<!-- The kbsearch robot: a differential-drive base (two slides and a hinge, so that the
     simulator can place it) with an RGB-D camera. Its sizes are kbsearch.robot.RobotSpec's
     defaults; kbsearch.world.model sets them from the RobotSpec in use, and attaches it
     to a scenario's world with the prefix robot_ (robot_base, robot_rgbd, ...). -->
<mujoco model="kbsearch-robot">
  <compiler angle="radian"/>
  <worldbody>
    <body name="body" pos="0 0 0">
      <joint name="x" type="slide" axis="1 0 0"/>
      <joint name="y" type="slide" axis="0 1 0"/>
      <joint name="yaw" type="hinge" axis="0 0 1" ref="0"/>
      <geom name="base" type="cylinder" size="0.18 0.175" pos="0 0 0.185"
            rgba="0.15 0.15 0.18 1" contype="1" conaffinity="1"/>
      <camera name="rgbd" pos="0.05 0 0.55" xyaxes="0 -1 0 0 0 1" fovy="43"/>
    </body>
  </worldbody>
</mujoco>
