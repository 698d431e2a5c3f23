<?xml version="1.0"?>
<!-- study S28 (docs/results.md): the real board with a servo acceleration of 1000 rad/s^2 instead of 100; everything else as libbrio/data/brio_board_real.urdf, whose comments below give the sources of the unchanged figures -->
<!-- The real BRIO Labyrinth as CyberRunner drives it (Bi and D'Andrea, ICRA 2024, arXiv 2312.09906): the same
     gimbal as brio_board.urdf (a ring rolls about x, the board pitches about y inside it), each knob turned by a
     Dynamixel XL330-M077-T servo. Figures and where they come from (docs/physics.md, "The real-board mechanism"):
     - tilt range +-8 deg = +-0.13962634015954636 rad: an ASSUMPTION. CyberRunner does not publish it; a MuJoCo copy
       of the board uses +-8 deg, a rebuilt rig measured 11 deg. The thesis's mechanism (+-3 deg) stays the default.
     - servo rate 3.5651258854070838 rad/s (204 deg/s) at the board: the XL330-M077-T's no-load speed, 383 rev/min =
       40.108 rad/s at 5 V (ROBOTIS e-Manual, XL330-M077-T specifications), times an ASSUMED knob-to-tilt ratio of
       16 deg of tilt per half turn of the knob (the whole +-8 deg range in 180 deg of knob: 0.0889 rad/rad).
     - servo acceleration 100 rad/s^2 at the board (the full rate within 36 ms): an ASSUMPTION. The datasheet gives
       no acceleration (its stall torque is 0.215 N m at 5 V); brio's own <brio_servo> element carries it, which
       other URDF readers ignore.
     Limits are radians, velocities rad/s, accelerations rad/s^2. -->
<robot name="brio_board_real">
  <link name="base"/>
  <link name="gimbal"/>
  <link name="board"/>
  <joint name="roll" type="revolute">
    <parent link="base"/>
    <child link="gimbal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.13962634015954636" upper="0.13962634015954636" velocity="3.5651258854070838" effort="1"/>
    <brio_servo acceleration="1000"/>
  </joint>
  <joint name="pitch" type="revolute">
    <parent link="gimbal"/>
    <child link="board"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.13962634015954636" upper="0.13962634015954636" velocity="3.5651258854070838" effort="1"/>
    <brio_servo acceleration="1000"/>
  </joint>
</robot>
