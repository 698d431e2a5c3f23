#pragma once
// where a point lies beside a wall's box footprint: the one decomposition behind distance_to_wall and the
// adaptive step's closing speeds

#include "brio/maze.hpp"

#include <cmath>

namespace brio::detail {

struct WallOffset {
  Vec2 unit{1.0, 0.0};    // along the wall, from a to b
  Vec2 normal{0.0, 1.0};  // across it, unit turned left
  double along = 0.0;     // m beyond an end of the wall along unit (negative before a, positive after b), else 0
  double across = 0.0;    // m beyond its faces along normal (signed), else 0
  // from the footprint's nearest point to the point (board frame, m)
  Vec2 vector() const { return along * unit + across * normal; }
  // the distance from the footprint (m)
  double distance() const { return std::hypot(along, across); }
};

inline WallOffset wall_offset(const Wall& wall, const Vec2& p) {
  WallOffset o;
  const Vec2 span = wall.b - wall.a;
  const double length = span.norm();
  if (length > 0.0) o.unit = span / length;
  o.normal = Vec2(-o.unit.y(), o.unit.x());
  const Vec2 d = p - wall.a;
  const double u = d.dot(o.unit), v = d.dot(o.normal);
  const double half = wall.thickness / 2.0;
  o.along = u < 0.0 ? u : u > length ? u - length : 0.0;
  o.across = v > half ? v - half : v < -half ? v + half : 0.0;
  return o;
}

}  // namespace brio::detail
