#include "brio/path_follower.hpp"

#include <algorithm>
#include <limits>

namespace brio {

Vec2 ahead_on_path(const std::vector<Vec2>& path, const Vec2& p, double lookahead) {
  if (path.empty()) return p;
  if (path.size() == 1) return path.front();
  std::size_t best_segment = 0;
  double best_t = 0.0, best_d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const Vec2 d = path[i + 1] - path[i];
    const double length2 = d.squaredNorm();
    const double t = length2 > 0.0 ? std::clamp((p - path[i]).dot(d) / length2, 0.0, 1.0) : 0.0;
    const double dist = (path[i] + t * d - p).norm();
    if (dist < best_d) {
      best_d = dist;
      best_segment = i;
      best_t = t;
    }
  }
  double left = lookahead;
  Vec2 at = path[best_segment] + best_t * (path[best_segment + 1] - path[best_segment]);
  for (std::size_t i = best_segment; i + 1 < path.size(); ++i) {
    const double room = (path[i + 1] - at).norm();
    if (room >= left && room > 0.0) return at + (path[i + 1] - at) * (left / room);
    left -= room;
    at = path[i + 1];
  }
  return at;
}

int steer_towards(const LearningTask& task, const TaskState& s, const Vec2& aim, double max_tilt_deg) {
  const auto ball = task.simulation().ball().position;
  const double scale = task.config().state_scale;
  // the push wanted, in state units: towards the aim point, less the velocity
  const double dx = scale * (aim.x() - ball.x()) - s[2], dy = scale * (aim.y() - ball.y()) - s[3];
  // positive pitch sends the ball to +x, positive roll to -y; the state's motor positions are degrees times motor_scale
  const double m = task.config().motor_scale;
  const double pitch = std::clamp(3.0 * dx, -max_tilt_deg, max_tilt_deg) * m;
  const double roll = std::clamp(-3.0 * dy, -max_tilt_deg, max_tilt_deg) * m;
  return LearningTask::action_towards(roll > s[5] ? 1 : -1, pitch > s[4] ? 1 : -1);
}

int follow_path(const LearningTask& task, const Maze& maze, const TaskState& s, double lookahead) {
  const auto b = task.simulation().ball().position;
  const Vec2 ball(b.x(), b.y());
  if (maze.path().size() >= 2) return steer_towards(task, s, ahead_on_path(maze.path(), ball, lookahead));
  return steer_towards(task, s, task.subgoal() ? *task.subgoal() : ball);
}

}  // namespace brio
