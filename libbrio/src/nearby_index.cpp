#include "nearby_index.hpp"

#include <algorithm>
#include <cmath>

namespace brio::detail {

NearbyIndex::NearbyIndex(const Vec2& lo, const Vec2& hi, double cell)
    : lo_(lo),
      inv_cell_(1.0 / cell),
      nx_(std::max(1, static_cast<int>(std::ceil((hi.x() - lo.x()) / cell)))),
      ny_(std::max(1, static_cast<int>(std::ceil((hi.y() - lo.y()) / cell)))),
      cells_(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_)) {}

void NearbyIndex::insert(int id, const Vec2& box_lo, const Vec2& box_hi) {
  auto cell_of = [&](double v, double origin, int n) {
    return std::clamp(static_cast<int>(std::floor((v - origin) * inv_cell_)), 0, n - 1);
  };
  const int x0 = cell_of(box_lo.x(), lo_.x(), nx_), x1 = cell_of(box_hi.x(), lo_.x(), nx_);
  const int y0 = cell_of(box_lo.y(), lo_.y(), ny_), y1 = cell_of(box_hi.y(), lo_.y(), ny_);
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) cells_[static_cast<std::size_t>(y * nx_ + x)].push_back(id);
  }
}

const std::vector<int>& NearbyIndex::near(const Vec2& p) const {
  const double fx = std::floor((p.x() - lo_.x()) * inv_cell_);
  const double fy = std::floor((p.y() - lo_.y()) * inv_cell_);
  if (!(fx >= 0 && fy >= 0 && fx < nx_ && fy < ny_)) return empty_;
  return cells_[static_cast<std::size_t>(static_cast<int>(fy) * nx_ + static_cast<int>(fx))];
}

}  // namespace brio::detail
