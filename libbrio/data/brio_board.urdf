<?xml version="1.0"?>
<!-- The BRIO Labyrinth tilt mechanism: a gimbal ring rolls about the board's x axis, the board pitches about y
     inside it. Joint origins give the pivot relative to the centre of the playing field's surface (m); limits are
     radians (+-3 deg as in the thesis, section 4.2.1) and velocity limits the servo rate (rad/s, 60 deg/s, our
     choice: a full +-3 deg swing takes 0.1 s). Edit the limits here to change them without recompiling. -->
<robot name="brio_board">
  <link name="base"/>
  <link name="gimbal"/>
  <link name="board"/>
  <joint name="roll" type="revolute">
    <parent link="base"/>
    <child link="gimbal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.05235987755982988" upper="0.05235987755982988" velocity="1.0471975511965976" effort="1"/>
  </joint>
  <joint name="pitch" type="revolute">
    <parent link="gimbal"/>
    <child link="board"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.05235987755982988" upper="0.05235987755982988" velocity="1.0471975511965976" effort="1"/>
  </joint>
</robot>
