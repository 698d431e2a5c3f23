#pragma once
/// @file path_speed_planner.hpp  A fast play of a whole board that knows the model: a speed profile along the marked
/// path, braking by the rolling law into each corner, tracked by tilt-rate commands; the same law as a teacher of an
/// area's learning task; and the analytic floors on the time to the goal that bound any play of a path.

#include <brio/board_task.hpp>
#include <brio/learning_task.hpp>

#include <array>
#include <vector>

namespace brio {

/// How the planner plays: its speed profile and its tracking.
struct PathSpeedPlannerConfig {
  double braking = 1.0;          ///< braking into a corner at this fraction of the rolling law's most at tilt_limit
  double corner_speed = 0.06;    ///< speed allowed at a corner of the path (m/s)
  double top_speed = 0.6;        ///< speed never exceeded (m/s)
  double lead = 0.03;            ///< the ball is steered at the path point this far ahead of its own (m)
  double gain = 8.0;             ///< acceleration commanded per m/s of velocity error (1/s)
  double tilt_limit_deg = 0.0;   ///< most tilt used (deg); 0: the mechanism's own limit
  double corner_angle_deg = 20;  ///< a path waypoint whose direction turns by more than this is a corner (deg)
  /// Braking begins this many swings of the tilt early: a swing is the time the commands take to turn the tilt from
  /// one limit to the other (the servo's rate, or one action_step_deg per period for discrete actions), so the ball
  /// rolls on v times that before the brake bites; 0: the tilt turns at once.
  double reaction = 0.0;
  /// Throws brio::Error naming the first invalid field.
  void validate() const;
};

/// The tilt (rad) the planner uses on mechanism: the least of its joints' limits either way, or config's
/// tilt_limit_deg where that is set and less.
double planner_tilt_limit(const BoardMechanism& mechanism, const PathSpeedPlannerConfig& config);

/// The planner's law without a task: a speed profile along a path, braking by the rolling law into each corner, and
/// the tilt that rolls a ball towards the profile's velocity.
class PathSpeedProfile {
public:
  /// For path (m, board frame) on mechanism under gravity (m/s^2), with commands that turn the tilt at most swing_rate
  /// (rad/s); throws brio::Error on a bad config, a swing_rate that is not positive and finite, or a path of length 0.
  PathSpeedProfile(MazePath path, const BoardMechanism& mechanism, double gravity, double swing_rate,
                   const PathSpeedPlannerConfig& config);
  /// The speed the profile allows at arc length s (m/s).
  double speed_at(double s) const;
  /// The (pitch, roll) tilt (rad, within tilt_limit) that rolls a ball at p (m, board frame) moving at v (m/s), its
  /// path point at arc length s (m), towards speed (m/s) along the path point lead ahead of s.
  std::array<double, 2> wanted_tilt(const Vec2& p, const Vec2& v, double s, double speed) const;
  /// The speed (m/s) from which the profile's braking, after its reaction time, comes down to end_speed (m/s) within
  /// distance (m).
  double braking_speed(double distance, double end_speed) const;
  /// Arc lengths of the path's corners (m), ascending, the path's end last.
  const std::vector<double>& corners() const noexcept { return corners_; }
  /// The tilt used (rad).
  double tilt_limit() const noexcept { return tilt_limit_; }
  /// The path.
  const MazePath& path() const noexcept { return path_; }

private:
  PathSpeedPlannerConfig config_;
  MazePath path_;
  std::vector<double> corners_;
  double gravity_ = 0.0;
  double tilt_limit_ = 0.0;
  double deceleration_ = 0.0;
  double swing_s_ = 0.0;  // time to turn the tilt from one limit to the other (s)
};

/// Plays a BoardTask from its state each control period, by rate commands or by the thesis's four discrete
/// actions; holds only the path's corners.
class PathSpeedPlanner {
public:
  /// Throws brio::Error on a bad config.
  PathSpeedPlanner(const BoardTask& task, const PathSpeedPlannerConfig& config);
  /// The rate commands (pitch, roll; each in [-1, 1]) for the task's state now; throws on a discrete task.
  std::array<double, 2> act(const BoardTask& task) const;
  /// The discrete action (0 to 3, BoardTask::step(int)) whose turn of each motor command goes towards the tilt the
  /// planner wants now; throws on a rate task.
  int act_discrete(const BoardTask& task) const;
  /// One control step of task by the planner: act's rate commands or act_discrete's action, as task acts.
  BoardStep step(BoardTask& task) const;
  /// The speed the profile allows at arc length s (m/s).
  double speed_at(double s) const { return profile_.speed_at(s); }
  /// Arc lengths of the path's corners (m), ascending, the path's end last.
  const std::vector<double>& corners() const noexcept { return profile_.corners(); }
  /// The tilt used (rad).
  double tilt_limit() const noexcept { return profile_.tilt_limit(); }

private:
  // the (pitch, roll) tilt (rad) that rolls the ball towards the profile's velocity now
  std::array<double, 2> wanted_tilt(const BoardTask& task) const;

  PathSpeedProfile profile_;
};

/// The thesis action (0 to 3) that turns each motor command of an area's task towards the tilt profile wants for
/// its ball now (a teacher of the area, as follow_path is): the ball's path point is searched within the area's
/// stretch of path and 5 cm either side (the whole path where the task has no stretch), and where the task's
/// hand-overs need a ball at most handover_speed the profile also brakes to that speed at the stretch's end.
int follow_speed_profile(const LearningTask& task, const PathSpeedProfile& profile);

/// Estimates of the time (s) to roll a path tilted at most tilt (rad), by the rolling law a = 5/7 g sin(tilt).
struct PathTimeFloors {
  double stop_at_corners = 0.0;  ///< every segment from rest to rest: 2 sqrt(l / a) each
  double wall_at_corners = 0.0;  ///< every segment from rest, accelerating into a wall at its end: sqrt(2 l / a) each
  double straight = 0.0;         ///< the whole length L as one straight line from rest to rest: 2 sqrt(L / a)
};

/// The floors of path (m, board frame) at gravity (m/s^2) and tilt (rad); infinite for a tilt of 0.
PathTimeFloors path_time_floors(const std::vector<Vec2>& path, double gravity, double tilt);

}  // namespace brio
