#pragma once
/// @file board_mechanism.hpp  The tilt mechanism (two revolute joints read from URDF) and its rate-limited servos.

#include <Eigen/Core>
#include <filesystem>
#include <limits>
#include <string>

namespace brio {

/// The fastest servo rate a mechanism may have (rad/s): the whole +-0.5 rad range in 10 ms; CyberRunner's
/// XL330-M077-T turns at most 383 rev/min = 40 rad/s (its datasheet, no load).
constexpr double max_servo_rate = 100.0;
/// The fastest servo acceleration a mechanism may have (rad/s^2): the fastest rate reached in 1 ms.
constexpr double max_servo_acceleration = 1e5;

/// One motorised revolute joint of the board.
struct TiltJoint {
  std::string name;                          ///< joint name in the URDF ("roll" or "pitch")
  Eigen::Vector3d axis{1.0, 0.0, 0.0};       ///< unit rotation axis in the parent link's frame
  double lower = -0.05235987755982988;       ///< lowest angle (rad), -3 deg by default
  double upper = 0.05235987755982988;        ///< highest angle (rad), +3 deg by default
  double max_velocity = 1.0471975511965976;  ///< servo rate (rad/s), 60 deg/s by default
  /// Servo acceleration (rad/s^2); infinite (the default, the thesis's servo): the rate is reached at once.
  double max_acceleration = std::numeric_limits<double>::infinity();
};

/// The board's gimbal: roll turns a ring about axis x of the base, pitch turns the board inside the ring.
struct BoardMechanism {
  TiltJoint roll{"roll", {1.0, 0.0, 0.0}};    ///< outer joint, about x by default
  TiltJoint pitch{"pitch", {0.0, 1.0, 0.0}};  ///< inner joint, about y by default
  Eigen::Vector3d pivot{0.0, 0.0, 0.0};       ///< rotation centre relative to the centre of the field surface (m)
};

/// Parses a URDF text holding revolute joints "roll" (base to gimbal) and "pitch" (gimbal to board); throws
/// brio::ParseError naming source and the joint at fault.
BoardMechanism parse_board_urdf(const std::string& xml, const std::string& source);

/// Reads a URDF file (see parse_board_urdf).
BoardMechanism load_board_mechanism(const std::filesystem::path& path);

/// Throws brio::Error naming what the URDF reader would refuse: a joint whose axis is not a horizontal unit vector,
/// whose limits are not finite with lower <= 0 <= upper inside +-0.5 rad, whose servo rate is not in (0, 100]
/// rad/s or whose acceleration is neither infinite nor in (0, 1e5] rad/s^2; parallel axes; a pivot not finite or
/// beyond 1 m.
void validate_mechanism(const BoardMechanism& mechanism);

/// The command clamped into the joint's limits (rad).
double clamp_to_limits(const TiltJoint& joint, double angle);

/// Angle (rad) of a rate-limited servo after dt seconds moving from angle towards command at max_velocity.
double servo_advance(const TiltJoint& joint, double angle, double command, double dt);

/// A servo's joint angle (rad) and rate (rad/s) after one step.
struct ServoMotion {
  double angle = 0.0;  ///< joint angle at the end of the step (rad)
  double rate = 0.0;   ///< its rate during the step (rad/s)
};

/// One step of dt seconds of a servo at angle (rad) turning at rate (rad/s) towards command: with an infinite
/// max_acceleration servo_advance's move; else the rate changes by at most max_acceleration dt towards the fastest
/// rate (at most max_velocity) from which it can still stop at the command, and the servo stops on arriving.
ServoMotion servo_move(const TiltJoint& joint, double angle, double rate, double command, double dt);

/// Board orientation for the given joint angles (rad): R = R(roll axis, roll) * R(pitch axis, pitch).
Eigen::Matrix3d board_rotation(const BoardMechanism& mechanism, double roll, double pitch);

/// Board angular velocity in the base frame (rad/s) for joint angles (rad) and joint rates (rad/s).
Eigen::Vector3d board_angular_velocity(const BoardMechanism& mechanism, double roll, double roll_rate,
                                       double pitch_rate);

}  // namespace brio
