#include "scene_mesh.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>

namespace brio::view {
namespace {

std::array<float, 3> f3(const Eigen::Vector3d& v) {
  return {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())};
}

std::uint32_t add_vertex(Mesh& m, const Eigen::Vector3d& p, const Eigen::Vector3d& n, const std::array<float, 4>& c) {
  m.vertices.push_back({f3(p), f3(n), c});
  return static_cast<std::uint32_t>(m.vertices.size() - 1);
}

// a planar quad a, b, c, d counter-clockwise seen from its normal's side
void add_quad(Mesh& m, const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
              const Eigen::Vector3d& d, const std::array<float, 4>& colour) {
  const Eigen::Vector3d n = (b - a).cross(d - a).normalized();
  const std::uint32_t i = add_vertex(m, a, n, colour);
  add_vertex(m, b, n, colour);
  add_vertex(m, c, n, colour);
  add_vertex(m, d, n, colour);
  m.indices.insert(m.indices.end(), {i, i + 1, i + 2, i, i + 2, i + 3});
}

Eigen::Vector3d at(const Vec2& p, double z) { return {p.x(), p.y(), z}; }

}  // namespace

void Mesh::add_box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, const std::array<float, 4>& colour) {
  add_prism({{lo.x(), lo.y()}, {hi.x(), lo.y()}, {hi.x(), hi.y()}, {lo.x(), hi.y()}}, lo.z(), hi.z(), colour);
  // the bottom face
  add_quad(*this, {lo.x(), lo.y(), lo.z()}, {lo.x(), hi.y(), lo.z()}, {hi.x(), hi.y(), lo.z()},
           {hi.x(), lo.y(), lo.z()}, colour);
}

void Mesh::add_prism(const std::vector<Vec2>& footprint, double z0, double z1, const std::array<float, 4>& colour) {
  const std::size_t n = footprint.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2& a = footprint[k];
    const Vec2& b = footprint[(k + 1) % n];
    add_quad(*this, at(a, z0), at(b, z0), at(b, z1), at(a, z1), colour);
  }
  add_polygon(footprint, z1, colour);
}

void Mesh::add_polygon(const std::vector<Vec2>& outline, double z, const std::array<float, 4>& colour) {
  const std::uint32_t first = static_cast<std::uint32_t>(vertices.size());
  for (const Vec2& p : outline) add_vertex(*this, at(p, z), {0.0, 0.0, 1.0}, colour);
  for (std::uint32_t k = 1; k + 1 < outline.size(); ++k)
    indices.insert(indices.end(), {first, first + k, first + k + 1});
}

void Mesh::add_tube_inside(const Vec2& centre, double radius, double z0, double z1, int segments,
                           const std::array<float, 4>& colour) {
  const std::uint32_t first = static_cast<std::uint32_t>(vertices.size());
  for (int k = 0; k <= segments; ++k) {
    const double a = 2.0 * std::numbers::pi * k / segments;
    const Eigen::Vector3d radial(std::cos(a), std::sin(a), 0.0);
    const Eigen::Vector3d p = at(centre, 0.0) + radius * radial;
    add_vertex(*this, {p.x(), p.y(), z0}, -radial, colour);
    add_vertex(*this, {p.x(), p.y(), z1}, -radial, colour);
  }
  for (std::uint32_t k = 0; k < static_cast<std::uint32_t>(segments); ++k) {
    const std::uint32_t a = first + 2 * k;
    indices.insert(indices.end(), {a, a + 3, a + 1, a, a + 2, a + 3});
  }
}

void Mesh::add_ring(const Vec2& centre, double inner, double outer, double z, int segments,
                    const std::array<float, 4>& colour) {
  const std::uint32_t first = static_cast<std::uint32_t>(vertices.size());
  for (int k = 0; k <= segments; ++k) {
    const double a = 2.0 * std::numbers::pi * k / segments;
    const Vec2 radial(std::cos(a), std::sin(a));
    add_vertex(*this, at(centre + inner * radial, z), {0.0, 0.0, 1.0}, colour);
    add_vertex(*this, at(centre + outer * radial, z), {0.0, 0.0, 1.0}, colour);
  }
  for (std::uint32_t k = 0; k < static_cast<std::uint32_t>(segments); ++k) {
    const std::uint32_t a = first + 2 * k;
    indices.insert(indices.end(), {a, a + 1, a + 3, a, a + 3, a + 2});
  }
}

void Mesh::add_polyline(const std::vector<Vec2>& points, double width, double z, const std::array<float, 4>& colour) {
  for (std::size_t k = 0; k + 1 < points.size(); ++k) {
    const Vec2 d = points[k + 1] - points[k];
    if (d.norm() <= 0.0) continue;
    const Vec2 side = Vec2(-d.y(), d.x()).normalized() * (width / 2.0);
    add_polygon({points[k] - side, points[k + 1] - side, points[k + 1] + side, points[k] + side}, z, colour);
  }
  // round joints
  for (const Vec2& p : points) add_ring(p, 0.0, width / 2.0, z, 12, colour);
}

void Mesh::add_sphere(const Eigen::Vector3d& centre, double radius, int slices, int stacks,
                      const std::array<float, 4>& colour) {
  const std::uint32_t first = static_cast<std::uint32_t>(vertices.size());
  for (int i = 0; i <= stacks; ++i) {
    const double theta = std::numbers::pi * i / stacks;
    for (int j = 0; j <= slices; ++j) {
      const double phi = 2.0 * std::numbers::pi * j / slices;
      const Eigen::Vector3d n(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
      add_vertex(*this, centre + radius * n, n, colour);
    }
  }
  const auto row = static_cast<std::uint32_t>(slices + 1);
  for (std::uint32_t i = 0; i < static_cast<std::uint32_t>(stacks); ++i) {
    for (std::uint32_t j = 0; j < static_cast<std::uint32_t>(slices); ++j) {
      const std::uint32_t a = first + i * row + j;
      indices.insert(indices.end(), {a, a + row, a + row + 1, a, a + row + 1, a + 1});
    }
  }
}

BoardMeshes build_board_meshes(const MazeDef& maze) {
  BoardMeshes m;
  const double fx = maze.field.x(), fy = maze.field.y();
  const double t = maze.frame.thickness, h = maze.frame.height;
  m.floor.add_polygon({{0.0, 0.0}, {fx, 0.0}, {fx, fy}, {0.0, fy}}, 0.0, palette::floor);

  // the frame's four sides, outside the field
  m.solid.add_box({-t, -t, 0.0}, {fx + t, 0.0, h}, palette::frame);
  m.solid.add_box({-t, fy, 0.0}, {fx + t, fy + t, h}, palette::frame);
  m.solid.add_box({-t, 0.0, 0.0}, {0.0, fy, h}, palette::frame);
  m.solid.add_box({fx, 0.0, 0.0}, {fx + t, fy, h}, palette::frame);
  // the board's slab under the floor and frame: sides and bottom, no top (the floor is the top)
  const double z0 = -board_thickness, z1 = 0.0;
  const std::vector<Vec2> rim{{-t, -t}, {fx + t, -t}, {fx + t, fy + t}, {-t, fy + t}};
  for (std::size_t k = 0; k < 4; ++k) {
    add_quad(m.slab, at(rim[k], z0), at(rim[(k + 1) % 4], z0), at(rim[(k + 1) % 4], z1), at(rim[k], z1),
             palette::frame);
  }
  add_quad(m.slab, at(rim[0], z0), at(rim[3], z0), at(rim[2], z0), at(rim[1], z0), palette::frame);
  for (const Wall& w : maze.walls) m.solid.add_prism(wall_corners(w), 0.0, w.height, palette::wall);

  for (const Hole& hole : maze.holes) {
    m.holes.add_tube_inside(hole.centre, hole.radius, 0.0, -board_thickness, 48, palette::hole_inside);
  }

  constexpr double mark = 0.0002;
  if (maze.path.size() >= 2) m.markings.add_polyline(maze.path, 0.0025, mark, palette::path);
  m.markings.add_ring(maze.start, 0.0045, 0.0065, mark, 32, palette::start);
  if (maze.goal) {
    m.markings.add_ring(maze.goal->centre, maze.goal->radius * 0.55, maze.goal->radius, mark, 40, palette::goal);
    m.markings.add_ring(maze.goal->centre, 0.0, maze.goal->radius * 0.25, mark, 24, palette::goal);
  }

  for (const Area& a : maze.areas) {
    Mesh fill;
    fill.add_polygon({a.min, {a.max.x(), a.min.y()}, a.max, {a.min.x(), a.max.y()}}, 0.0004, {1, 1, 1, 1});
    m.area_fills.push_back(std::move(fill));
    const std::vector<Vec2> outline{a.min, {a.max.x(), a.min.y()}, a.max, {a.min.x(), a.max.y()}, a.min};
    Mesh lines;
    lines.add_polyline(outline, 0.0008, 0.0005, {1, 1, 1, 1});
    lines.add_ring(a.subgoal, 0.0015, 0.0028, 0.0005, 24, {1, 1, 1, 1});
    m.area_outlines.push_back(std::move(lines));
  }
  return m;
}

Eigen::Matrix4d board_to_world(const MazeDef& maze, const BoardMechanism& mechanism, double roll, double pitch) {
  const Eigen::Vector3d pivot = Eigen::Vector3d(maze.field.x() / 2.0, maze.field.y() / 2.0, 0.0) + mechanism.pivot;
  const Eigen::Matrix3d r = board_rotation(mechanism, roll, pitch);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<3, 3>(0, 0) = r;
  m.block<3, 1>(0, 3) = pivot - r * pivot;
  return m;
}

Mesh build_base_mesh(const MazeDef& maze) {
  Mesh m;
  const double margin = 0.015;
  const double fx = maze.field.x(), fy = maze.field.y();
  m.add_box({-margin, -margin, -base_depth - 0.004}, {fx + margin, fy + margin, -base_depth}, palette::base);
  return m;
}

}  // namespace brio::view
