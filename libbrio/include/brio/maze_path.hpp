#pragma once
/// @file maze_path.hpp  A maze's marked path as a polyline measured by arc length, and the ball's progress along
/// it (the game's own score: how far along the path the ball has come).

#include <brio/maze.hpp>

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace brio {

/// A polyline of waypoints (m, board frame) measured by arc length from its first point.
class MazePath {
public:
  /// Takes the waypoints; fewer than two make an empty path of length 0.
  explicit MazePath(std::vector<Vec2> points);
  /// The waypoints (m, board frame).
  const std::vector<Vec2>& points() const noexcept { return points_; }
  /// Total length (m).
  double length() const noexcept { return length_; }
  /// The point at arc length s (m), s clamped to [0, length].
  Vec2 point_at(double s) const;
  /// The unit direction of travel at arc length s (zero for an empty path).
  Vec2 tangent_at(double s) const;
  /// The arc length (m) of the path point nearest p, searched only within [from, to] (m).
  double nearest(const Vec2& p, double from, double to) const;
  /// The arc length (m) of the path point nearest p over the whole path.
  double nearest(const Vec2& p) const { return nearest(p, 0.0, length_); }

private:
  std::vector<Vec2> points_;
  std::vector<double> along_;  // arc length at each waypoint (m)
  double length_ = 0.0;
};

/// An area's stretch of path as the arc lengths (m) of its entry and of its subgoal after it, when the area has an
/// entry and the path a length.
std::optional<std::pair<double, double>> area_stretch(const MazePath& path, const Area& area);

/// How far along a path the ball has come, followed continuously from the start so that the nearest path point
/// cannot jump across a wall to a later stretch.
class PathProgress {
public:
  /// For this path; window (m) is how far the nearest point may move in one update.
  explicit PathProgress(MazePath path, double window = 0.03);
  /// Back to the start of the path.
  void reset() noexcept { current_ = best_ = 0.0; }
  /// Takes the ball's position (m, board frame); returns the best progress so far as a fraction 0..1.
  double update(const Vec2& ball);
  /// The arc length (m) of the ball's nearest path point at the last update.
  double current() const noexcept { return current_; }
  /// The best fraction so far (0 for an empty path).
  double best() const noexcept { return path_.length() > 0.0 ? best_ / path_.length() : 0.0; }
  /// The path's length (m).
  double length() const noexcept { return path_.length(); }
  /// The path.
  const MazePath& path() const noexcept { return path_; }

private:
  MazePath path_;
  double window_;
  double current_ = 0.0;
  double best_ = 0.0;
};

/// The rule that tells a run along the path from a shortcut (CyberRunner, Bi and D'Andrea 2024: 0.057 m at 55 Hz).
struct ShortcutRule {
  double jump = 0.057;  ///< a step whose path point moves more than this far ahead (m) is a shortcut
  double reach = 0.2;   ///< the path point is searched up to this far ahead of the last one (m), at least jump
  double back = 0.03;   ///< and up to this far behind it (m)
  /// Throws brio::Error naming the first field out of range (what names the owner, such as "board task").
  void validate(const std::string& what) const;
};

/// One step of the ball's path point: how far it moved and whether that was a shortcut.
struct PathMove {
  double advance = 0.0;   ///< arc length (m) the path point moved (negative back); its would-be move for a shortcut
  bool shortcut = false;  ///< it jumped more than the rule's jump ahead, or the goal was reached that far short of
                          ///< the goal's path point
};

/// The ball's path point followed step by step within the rule's search window, judging each step by the rule.
class PathTracker {
public:
  /// For maze's marked path, its goal at the path point nearest the goal's centre; throws brio::Error on a bad rule.
  PathTracker(const Maze& maze, const ShortcutRule& rule);
  /// Starts at the path point nearest start (m, board frame), within the first reach of the path.
  void reset(const Vec2& start);
  /// Takes the ball's position after a step (m, board frame) and whether it reached the goal in it; a shortcut
  /// leaves the path point where it was.
  PathMove update(const Vec2& ball, bool reached_goal);
  /// Puts the path point at along and the farthest one at best (m of arc length), as a snapshot had them.
  void restore(double along, double best) noexcept {
    along_ = along;
    best_ = best;
  }
  /// The path point's arc length (m).
  double along() const noexcept { return along_; }
  /// The farthest path point so far (m).
  double best() const noexcept { return best_; }
  /// The path.
  const MazePath& path() const noexcept { return path_; }
  /// The rule.
  const ShortcutRule& rule() const noexcept { return rule_; }

private:
  MazePath path_;
  double goal_along_ = 0.0;
  ShortcutRule rule_;
  double along_ = 0.0;
  double best_ = 0.0;
};

}  // namespace brio
