#pragma once
// an ODE geom class for the board floor: the plane z = 0 (board frame) with round holes bored through a slab
// of the given thickness; contacts with a sphere are computed exactly, so there are no internal edges.

#include "brio/maze.hpp"
#include "nearby_index.hpp"

#include <ode/ode.h>
#include <vector>

namespace brio::detail {

struct HoledFloorShape {
  std::vector<Hole> holes;
  NearbyIndex index;     // holes near a point (the hole's square grown by nothing: the centre must be inside it)
  double thickness = 0;  // depth of each bore (m)
};

// index of the hole whose opening contains the point p (board frame), or -1
int hole_under(const HoledFloorShape& shape, const Vec2& p);

// creates a floor geom reading its shape from *shape, which must outlive the geom
dGeomID create_holed_floor(const HoledFloorShape* shape);

}  // namespace brio::detail
