#include "holed_floor.hpp"

#include "ode_runtime.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>

namespace brio::detail {
namespace {

int floor_class = -1;
constexpr double touch_tolerance = 1e-9;  // m

const HoledFloorShape& shape_of(dGeomID g) { return **static_cast<const HoledFloorShape**>(dGeomGetClassData(g)); }

// contact between the floor (o1) and a sphere (o2); the normal points from the sphere into the floor
int collide_floor_sphere(dGeomID floor, dGeomID sphere, int flags, dContactGeom* contact, int) {
  if ((flags & 0xffff) < 1) return 0;
  const HoledFloorShape& shape = shape_of(floor);
  const dReal* origin = dGeomGetPosition(floor);
  const dReal* R = dGeomGetRotation(floor);
  const dReal* cw = dGeomGetPosition(sphere);
  const double r = dGeomSphereGetRadius(sphere);

  // sphere centre in the floor's frame: c = R^T (cw - origin); dMatrix3 is row-major 3x4
  const double d[3] = {cw[0] - origin[0], cw[1] - origin[1], cw[2] - origin[2]};
  const double c[3] = {R[0] * d[0] + R[4] * d[1] + R[8] * d[2], R[1] * d[0] + R[5] * d[1] + R[9] * d[2],
                       R[2] * d[0] + R[6] * d[1] + R[10] * d[2]};

  // closest point p of the solid floor to c, and the unit vector n from p towards c
  double p[3];
  double n[3];
  double distance;
  const int hole = hole_under(shape, {c[0], c[1]});
  if (hole < 0) {
    p[0] = c[0];
    p[1] = c[1];
    p[2] = 0.0;
    n[0] = 0.0;
    n[1] = 0.0;
    n[2] = 1.0;
    distance = c[2];
  } else {
    const Hole& h = shape.holes[static_cast<std::size_t>(hole)];
    const double ox = c[0] - h.centre.x();
    const double oy = c[1] - h.centre.y();
    const double rho = std::hypot(ox, oy);
    const double ux = rho > 1e-12 ? ox / rho : 1.0;
    const double uy = rho > 1e-12 ? oy / rho : 0.0;
    p[0] = h.centre.x() + ux * h.radius;
    p[1] = h.centre.y() + uy * h.radius;
    p[2] = std::clamp(c[2], -shape.thickness, 0.0);
    const double v[3] = {c[0] - p[0], c[1] - p[1], c[2] - p[2]};
    distance = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (distance < 1e-12) return 0;
    n[0] = v[0] / distance;
    n[1] = v[1] / distance;
    n[2] = v[2] / distance;
  }
  // a contact exactly touching (as a ball placed on the floor is) still counts, within rounding
  if (distance > r + touch_tolerance) return 0;

  for (int i = 0; i < 3; ++i) {
    contact->pos[i] = origin[i] + R[4 * i] * p[0] + R[4 * i + 1] * p[1] + R[4 * i + 2] * p[2];
    contact->normal[i] = -(R[4 * i] * n[0] + R[4 * i + 1] * n[1] + R[4 * i + 2] * n[2]);
  }
  contact->depth = r - distance;
  contact->g1 = floor;
  contact->g2 = sphere;
  contact->side1 = -1;
  contact->side2 = -1;
  return 1;
}

dColliderFn* floor_collider(int other_class) { return other_class == dSphereClass ? &collide_floor_sphere : nullptr; }

void infinite_aabb(dGeomID, dReal aabb[6]) {
  for (int i = 0; i < 6; ++i) aabb[i] = (i % 2 == 0) ? -dInfinity : dInfinity;
}

}  // namespace

int hole_under(const HoledFloorShape& shape, const Vec2& p) {
  for (int id : shape.index.near(p)) {
    const Hole& h = shape.holes[static_cast<std::size_t>(id)];
    const double dx = p.x() - h.centre.x();
    const double dy = p.y() - h.centre.y();
    if (dx * dx + dy * dy < h.radius * h.radius) return id;
  }
  return -1;
}

dGeomID create_holed_floor(const HoledFloorShape* shape) {
  ensure_ode_ready();
  static std::once_flag registered;
  std::call_once(registered, [] {
    dGeomClass c{};
    c.bytes = static_cast<int>(sizeof(const HoledFloorShape*));
    c.collider = &floor_collider;
    c.aabb = &infinite_aabb;
    c.aabb_test = nullptr;
    c.dtor = nullptr;
    floor_class = dCreateGeomClass(&c);
  });
  dGeomID g = dCreateGeom(floor_class);
  *static_cast<const HoledFloorShape**>(dGeomGetClassData(g)) = shape;
  return g;
}

}  // namespace brio::detail
