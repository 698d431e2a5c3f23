#include "path_progress.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace brio::view {
namespace {
// how far along the path the nearest point may move in one update (m): more than a ball travels in a frame
constexpr double window = 0.03;
}  // namespace

PathProgress::PathProgress(const std::vector<Vec2>& path) : points_(path) {
  along_.assign(points_.size(), 0.0);
  for (std::size_t k = 1; k < points_.size(); ++k) along_[k] = along_[k - 1] + (points_[k] - points_[k - 1]).norm();
  length_ = points_.size() >= 2 ? along_.back() : 0.0;
}

void PathProgress::reset() { current_ = best_ = 0.0; }

double PathProgress::update(const Vec2& ball) {
  if (length_ <= 0.0) return 0.0;
  double nearest = std::numeric_limits<double>::infinity();
  double at = current_;
  for (std::size_t k = 0; k + 1 < points_.size(); ++k) {
    if (along_[k] > current_ + window || along_[k + 1] < current_ - window) continue;
    const Vec2 d = points_[k + 1] - points_[k];
    const double len2 = d.squaredNorm();
    double u = len2 > 0.0 ? (ball - points_[k]).dot(d) / len2 : 0.0;
    // stay inside the window along this segment
    const double seg = std::sqrt(len2);
    if (seg > 0.0) {
      u = std::clamp(u, (current_ - window - along_[k]) / seg, (current_ + window - along_[k]) / seg);
    }
    u = std::clamp(u, 0.0, 1.0);
    const double dist = (points_[k] + u * d - ball).squaredNorm();
    if (dist < nearest) {
      nearest = dist;
      at = along_[k] + u * seg;
    }
  }
  current_ = at;
  best_ = std::max(best_, current_);
  return best();
}

}  // namespace brio::view
