#pragma once
// how far along a maze's marked path the ball has come: the arc length of its nearest path point, followed
// continuously from the start so that it cannot jump across a wall to a later stretch

#include <brio/maze.hpp>

#include <vector>

namespace brio::view {

class PathProgress {
public:
  // for the maze's path waypoints (fewer than two: no path, progress stays 0)
  explicit PathProgress(const std::vector<Vec2>& path);
  // back to the start
  void reset();
  // takes the ball's position (m, board frame); returns the best progress so far as a fraction 0..1
  double update(const Vec2& ball);
  // the best fraction so far
  double best() const noexcept { return length_ > 0.0 ? best_ / length_ : 0.0; }
  // the path's length (m)
  double length() const noexcept { return length_; }

private:
  std::vector<Vec2> points_;
  std::vector<double> along_;  // arc length at each waypoint (m)
  double length_ = 0.0;
  double current_ = 0.0;  // arc length of the ball's nearest point now (m)
  double best_ = 0.0;
};

}  // namespace brio::view
