#pragma once
// a uniform grid over a rectangle of the board: which items lie near a point, in O(1).

#include "brio/maze.hpp"

#include <vector>

namespace brio::detail {

class NearbyIndex {
public:
  NearbyIndex() = default;
  // the grid covers [lo, hi] with square cells of side cell (m)
  NearbyIndex(const Vec2& lo, const Vec2& hi, double cell);
  // registers item id under every cell that the box [box_lo, box_hi] touches
  void insert(int id, const Vec2& box_lo, const Vec2& box_hi);
  // ids of items whose boxes touch p's cell; empty outside the grid
  const std::vector<int>& near(const Vec2& p) const;

private:
  Vec2 lo_{0.0, 0.0};
  double inv_cell_ = 1.0;
  int nx_ = 0;
  int ny_ = 0;
  std::vector<std::vector<int>> cells_;
  std::vector<int> empty_;
};

}  // namespace brio::detail
