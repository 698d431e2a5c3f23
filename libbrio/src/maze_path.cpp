#include "brio/maze_path.hpp"

#include "brio/error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace brio {

MazePath::MazePath(std::vector<Vec2> points) : points_(std::move(points)) {
  if (points_.size() < 2) points_.clear();
  along_.assign(points_.size(), 0.0);
  for (std::size_t k = 1; k < points_.size(); ++k) along_[k] = along_[k - 1] + (points_[k] - points_[k - 1]).norm();
  length_ = points_.empty() ? 0.0 : along_.back();
}

namespace {
// the segment k with along[k] <= s <= along[k + 1] (the last one for s at the end)
std::size_t segment_of(const std::vector<double>& along, double s) {
  const auto it = std::upper_bound(along.begin(), along.end(), s);
  const auto k = static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - along.begin() - 1, 0));
  return std::min(k, along.size() - 2);
}
}  // namespace

Vec2 MazePath::point_at(double s) const {
  if (points_.empty()) return Vec2::Zero();
  s = std::clamp(s, 0.0, length_);
  const std::size_t k = segment_of(along_, s);
  const double seg = along_[k + 1] - along_[k];
  const double u = seg > 0.0 ? (s - along_[k]) / seg : 0.0;
  return points_[k] + u * (points_[k + 1] - points_[k]);
}

Vec2 MazePath::tangent_at(double s) const {
  if (points_.empty()) return Vec2::Zero();
  s = std::clamp(s, 0.0, length_);
  // zero-length segments have no direction: use the next one that has
  for (std::size_t k = segment_of(along_, s); k + 1 < points_.size(); ++k) {
    const Vec2 d = points_[k + 1] - points_[k];
    if (d.norm() > 0.0) return d.normalized();
  }
  return Vec2::Zero();
}

double MazePath::nearest(const Vec2& p, double from, double to) const {
  if (points_.empty()) return 0.0;
  from = std::clamp(from, 0.0, length_);
  to = std::clamp(to, from, length_);
  double best = std::numeric_limits<double>::infinity();
  double at = from;
  for (std::size_t k = 0; k + 1 < points_.size(); ++k) {
    if (along_[k] > to || along_[k + 1] < from) continue;
    const Vec2 d = points_[k + 1] - points_[k];
    const double seg = along_[k + 1] - along_[k];
    double u = seg > 0.0 ? (p - points_[k]).dot(d) / (seg * seg) : 0.0;
    // stay inside [from, to] along this segment
    if (seg > 0.0) u = std::clamp(u, (from - along_[k]) / seg, (to - along_[k]) / seg);
    u = std::clamp(u, 0.0, 1.0);
    const double dist = (points_[k] + u * d - p).squaredNorm();
    if (dist < best) {
      best = dist;
      at = along_[k] + u * seg;
    }
  }
  return at;
}

std::optional<std::pair<double, double>> area_stretch(const MazePath& path, const Area& area) {
  if (!area.entry || path.length() <= 0.0) return std::nullopt;
  const double from = path.nearest(*area.entry);
  return std::make_pair(from, path.nearest(area.subgoal, from, path.length()));
}

PathProgress::PathProgress(MazePath path, double window) : path_(std::move(path)), window_(window) {}

double PathProgress::update(const Vec2& ball) {
  if (path_.length() <= 0.0) return 0.0;
  current_ = path_.nearest(ball, current_ - window_, current_ + window_);
  best_ = std::max(best_, current_);
  return best();
}

void ShortcutRule::validate(const std::string& what) const {
  auto in = [](double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; };
  if (!in(jump, 1e-4, 10.0)) throw Error(what + ": shortcut_jump must be in [0.0001, 10] m");
  if (!in(reach, jump, 10.0)) {
    throw Error(what + ": path_reach must be in [shortcut_jump, 10] m, so that a shortcut can be seen");
  }
  if (!in(back, 0.0, 1.0)) throw Error(what + ": path_back must be in [0, 1] m");
}

PathTracker::PathTracker(const Maze& maze, const ShortcutRule& rule) : path_(maze.path()), rule_(rule) {
  rule_.validate("path tracker");
  goal_along_ = maze.goal() ? path_.nearest(maze.goal()->centre) : 0.0;
}

void PathTracker::reset(const Vec2& start) { along_ = best_ = path_.nearest(start, 0.0, rule_.reach); }

PathMove PathTracker::update(const Vec2& ball, bool reached_goal) {
  // the path point, searched a little behind and up to reach ahead: a jump past the rule's jump is a shortcut (the
  // ball came to a later stretch of path without rolling along it), and so is a goal reached far short of its point
  const double now =
      path_.nearest(ball, std::max(0.0, along_ - rule_.back), std::min(path_.length(), along_ + rule_.reach));
  PathMove m;
  m.advance = now - along_;
  m.shortcut = m.advance > rule_.jump || (reached_goal && goal_along_ - now > rule_.jump);
  if (!m.shortcut) {
    along_ = now;
    best_ = std::max(best_, along_);
  }
  return m;
}

}  // namespace brio
