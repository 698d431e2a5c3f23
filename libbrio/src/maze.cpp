#include "brio/maze.hpp"

#include "brio/error.hpp"
#include "brio/physics_params.hpp"
#include "number_text.hpp"
#include "wall_offset.hpp"

#include <algorithm>
#include <cmath>
#include <set>

namespace brio {
namespace {

// slack for geometry that touches the field edge exactly (m)
constexpr double edge_slack = 1e-9;

bool finite(const Vec2& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

std::string str(const Vec2& v) { return detail::point_text(v); }

bool inside_field(const Vec2& p, const Vec2& field) {
  return p.x() >= -edge_slack && p.y() >= -edge_slack && p.x() <= field.x() + edge_slack &&
         p.y() <= field.y() + edge_slack;
}

class ProblemList {
public:
  void add(MazeElement element, std::size_t index, std::string message) {
    problems.push_back({element, index, std::move(message)});
  }
  std::vector<MazeProblem> problems;
};

// a length in [lower, upper] (m); lower says why nothing shorter is meaningful
struct LengthBounds {
  double lower;
  double upper;
  const char* why_lower;
};

void check_length(ProblemList& out, MazeElement element, std::size_t index, const char* what, double value,
                  const LengthBounds& bounds) {
  if (!std::isfinite(value)) {
    out.add(element, index, std::string(what) + " must be a finite number");
  } else if (value <= 0.0) {
    out.add(element, index, std::string(what) + " must be greater than zero, got " + detail::number_text(value));
  } else if (value < bounds.lower) {
    out.add(element, index,
            std::string(what) + " " + detail::number_text(value) + " m is below " + detail::number_text(bounds.lower) +
                " m: " + bounds.why_lower);
  } else if (value > bounds.upper) {
    out.add(element, index, std::string(what) + " is absurdly large: " + detail::number_text(value) + " m");
  }
}

// the physical lower bounds of a maze's sizes, from BRIO's ball (PhysicsParams' default radius, 6.35 mm)
constexpr double ball_radius = PhysicsParams{}.ball_radius;
constexpr LengthBounds field_side{4.0 * ball_radius, MazeLimits::max_field, "the field must hold the ball (4 radii)"};
constexpr LengthBounds wall_height{ball_radius, 1.0, "a wall lower than the ball's radius lets it roll over"};
constexpr LengthBounds wall_thickness{0.0005, 1.0, "a wall thinner than 0.5 mm is no labyrinth wall (BRIO's are 5 mm)"};
constexpr LengthBounds hole_radius{0.001, 0.5, "a hole under 1 mm in radius takes no ball (BRIO's are 7.5-9.5 mm)"};
constexpr LengthBounds goal_radius{0.001, 1.0, "a goal under 1 mm in radius is a point the ball never covers"};

// whether the segment from p to q passes through the inside of the wall's footprint (touching a face is not)
bool segment_crosses_wall(const Wall& wall, const Vec2& p, const Vec2& q) {
  const Vec2 span = wall.b - wall.a;
  const double length = span.norm();
  const Vec2 unit = span / length;
  const Vec2 normal(-unit.y(), unit.x());
  constexpr double slack = 1e-9;
  // the segment in the wall's frame, clipped against the box [0, length] x [-t/2, t/2] (Liang-Barsky)
  const Vec2 d = q - p;
  const double u0 = (p - wall.a).dot(unit), du = d.dot(unit);
  const double v0 = (p - wall.a).dot(normal), dv = d.dot(normal);
  double enter = 0.0, leave = 1.0;
  const auto clip = [&](double start, double delta, double lo, double hi) {
    if (std::abs(delta) < 1e-15) return start > lo && start < hi;
    double t0 = (lo - start) / delta, t1 = (hi - start) / delta;
    if (t0 > t1) std::swap(t0, t1);
    enter = std::max(enter, t0);
    leave = std::min(leave, t1);
    return enter < leave;
  };
  const double half = wall.thickness / 2.0;
  return clip(u0, du, slack, length - slack) && clip(v0, dv, -half + slack, half - slack);
}

// the distance (m) from c to the segment from p to q
double distance_to_segment(const Vec2& c, const Vec2& p, const Vec2& q) {
  const Vec2 d = q - p;
  const double length2 = d.squaredNorm();
  const double t = length2 > 0.0 ? std::clamp((c - p).dot(d) / length2, 0.0, 1.0) : 0.0;
  return (p + t * d - c).norm();
}

}  // namespace

std::vector<Vec2> wall_corners(const Wall& wall) {
  const Vec2 along = wall.b - wall.a;
  const double length = along.norm();
  const Vec2 unit = length > 0.0 ? Vec2(along / length) : Vec2(1.0, 0.0);
  const Vec2 across = Vec2(-unit.y(), unit.x()) * (wall.thickness / 2.0);
  return {wall.a - across, wall.b - across, wall.b + across, wall.a + across};
}

double distance_to_wall(const Wall& wall, const Vec2& p) { return detail::wall_offset(wall, p).distance(); }

bool ball_fits(const Maze& maze, const Vec2& p, double r) {
  if (p.x() < r || p.y() < r || p.x() > maze.field().x() - r || p.y() > maze.field().y() - r) return false;
  for (const Wall& w : maze.walls()) {
    if (distance_to_wall(w, p) < r) return false;
  }
  for (const Hole& h : maze.holes()) {
    if ((p - h.centre).norm() <= h.radius) return false;
  }
  return true;
}

namespace {

// the maze's name, field, frame and element counts; whether the field's size is usable for the checks below
bool check_outline(ProblemList& out, const MazeDef& def) {
  const auto& field = def.field;
  if (def.name.empty()) {
    out.add(MazeElement::name, 0, "name must not be empty");
  } else if (def.name.find_first_of(" \t\r\n") != std::string::npos) {
    out.add(MazeElement::name, 0, "name must not contain spaces");
  }
  check_length(out, MazeElement::field, 0, "field width", field.x(), field_side);
  check_length(out, MazeElement::field, 0, "field depth", field.y(), field_side);
  check_length(out, MazeElement::frame, 0, "frame thickness", def.frame.thickness, wall_thickness);
  check_length(out, MazeElement::frame, 0, "frame height", def.frame.height, wall_height);
  const auto limit = [&](std::size_t count, std::size_t max, MazeElement element, const char* what) {
    if (count > max) out.add(element, max, std::string("too many ") + what + " (limit " + std::to_string(max) + ")");
  };
  limit(def.walls.size(), MazeLimits::max_walls, MazeElement::wall, "walls");
  limit(def.holes.size(), MazeLimits::max_holes, MazeElement::hole, "holes");
  limit(def.path.size(), MazeLimits::max_path, MazeElement::path, "path waypoints");
  limit(def.areas.size(), MazeLimits::max_areas, MazeElement::area, "areas");
  return std::isfinite(field.x()) && std::isfinite(field.y()) && field.x() > 0 && field.y() > 0;
}

// every wall's numbers and its place in the field; which walls are sound enough to check the rest against
std::vector<bool> check_walls(ProblemList& out, const MazeDef& def, bool field_ok) {
  std::vector<bool> wall_ok(def.walls.size(), false);
  for (std::size_t i = 0; i < def.walls.size(); ++i) {
    const Wall& w = def.walls[i];
    if (!finite(w.a) || !finite(w.b)) {
      out.add(MazeElement::wall, i, "wall ends must be finite numbers");
      continue;
    }
    const std::size_t before = out.problems.size();
    check_length(out, MazeElement::wall, i, "wall thickness", w.thickness, wall_thickness);
    check_length(out, MazeElement::wall, i, "wall height", w.height, wall_height);
    if ((w.b - w.a).norm() < 1e-6) {
      out.add(MazeElement::wall, i, "wall has zero length: both ends are " + str(w.a));
    }
    if (out.problems.size() != before) continue;
    wall_ok[i] = true;
    if (!field_ok) continue;
    for (const Vec2& c : wall_corners(w)) {
      if (!inside_field(c, def.field)) {
        out.add(MazeElement::wall, i,
                "wall from " + str(w.a) + " to " + str(w.b) + " reaches outside the playing field at " + str(c));
        break;
      }
    }
  }
  return wall_ok;
}

// every hole's numbers, its place in the field, and that it cuts no wall and overlaps no earlier hole
std::vector<bool> check_holes(ProblemList& out, const MazeDef& def, bool field_ok, const std::vector<bool>& wall_ok) {
  const auto& field = def.field;
  std::vector<bool> hole_ok(def.holes.size(), false);
  for (std::size_t i = 0; i < def.holes.size(); ++i) {
    const Hole& h = def.holes[i];
    if (!finite(h.centre)) {
      out.add(MazeElement::hole, i, "hole centre must be finite numbers");
      continue;
    }
    const std::size_t before = out.problems.size();
    check_length(out, MazeElement::hole, i, "hole radius", h.radius, hole_radius);
    if (out.problems.size() != before) continue;
    hole_ok[i] = true;
    if (field_ok &&
        (h.centre.x() - h.radius < -edge_slack || h.centre.y() - h.radius < -edge_slack ||
         h.centre.x() + h.radius > field.x() + edge_slack || h.centre.y() + h.radius > field.y() + edge_slack)) {
      out.add(MazeElement::hole, i, "hole at " + str(h.centre) + " reaches outside the playing field");
    }
    for (std::size_t j = 0; j < def.walls.size(); ++j) {
      if (wall_ok[j] && distance_to_wall(def.walls[j], h.centre) < h.radius) {
        out.add(MazeElement::hole, i, "hole at " + str(h.centre) + " cuts through wall " + std::to_string(j + 1));
        break;
      }
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (hole_ok[j] && (def.holes[j].centre - h.centre).norm() < h.radius + def.holes[j].radius) {
        out.add(MazeElement::hole, i, "hole at " + str(h.centre) + " overlaps hole " + std::to_string(j + 1));
        break;
      }
    }
  }
  return hole_ok;
}

// the checks of points the ball is meant to occupy, against the sound walls and holes
struct PointChecks {
  ProblemList& out;
  const MazeDef& def;
  bool field_ok;
  const std::vector<bool>& wall_ok;
  const std::vector<bool>& hole_ok;

  // a point inside the field, not in a hole, not in a wall
  void free_point(MazeElement element, std::size_t index, const std::string& what, const Vec2& p) const {
    if (!finite(p)) {
      out.add(element, index, what + " must be finite numbers");
      return;
    }
    if (field_ok && !inside_field(p, def.field)) {
      out.add(element, index, what + " " + str(p) + " lies outside the playing field");
      return;
    }
    for (std::size_t j = 0; j < def.holes.size(); ++j) {
      if (hole_ok[j] && (def.holes[j].centre - p).norm() <= def.holes[j].radius) {
        out.add(element, index, what + " " + str(p) + " lies inside hole " + std::to_string(j + 1));
        return;
      }
    }
    for (std::size_t j = 0; j < def.walls.size(); ++j) {
      if (wall_ok[j] && distance_to_wall(def.walls[j], p) <= 0.0) {
        out.add(element, index, what + " " + str(p) + " lies inside wall " + std::to_string(j + 1));
        return;
      }
    }
  }

  // the ball is placed at the start: it must fit there (BRIO's ball, PhysicsParams' default radius), as the
  // simulation demands
  void start() const {
    free_point(MazeElement::start, 0, "start", def.start);
    const double ball = ball_radius;
    const Vec2& s = def.start;
    if (!finite(s) || !field_ok || !inside_field(s, def.field)) return;
    const std::string no_room =
        "start " + str(s) + " leaves no room for the ball (radius " + detail::number_text(ball) + " m): it overlaps ";
    if (s.x() < ball || s.y() < ball || s.x() > def.field.x() - ball || s.y() > def.field.y() - ball) {
      out.add(MazeElement::start, 0, no_room + "the frame of the playing field");
      return;
    }
    for (std::size_t j = 0; j < def.walls.size(); ++j) {
      if (!wall_ok[j]) continue;
      const double gap = distance_to_wall(def.walls[j], s);  // 0 inside the wall: free_point says so
      if (gap > 0.0 && gap < ball) {
        out.add(MazeElement::start, 0, no_room + "wall " + std::to_string(j + 1));
        return;
      }
    }
  }
};

// the path's waypoints: finite and inside the field; its segments cross no sound wall and pass over no sound hole
void check_path(const PointChecks& points) {
  ProblemList& out = points.out;
  const MazeDef& def = points.def;
  const std::size_t n = std::min(def.path.size(), MazeLimits::max_path);
  std::vector<bool> point_ok(n, false);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& p = def.path[i];
    if (!finite(p)) {
      out.add(MazeElement::path, i, "path waypoint must be finite numbers");
    } else if (points.field_ok && !inside_field(p, def.field)) {
      out.add(MazeElement::path, i, "path waypoint " + str(p) + " lies outside the playing field");
    } else {
      point_ok[i] = true;
    }
  }
  for (std::size_t i = 1; i < n; ++i) {
    if (!point_ok[i - 1] || !point_ok[i]) continue;
    const Vec2& p = def.path[i - 1];
    const Vec2& q = def.path[i];
    const std::string segment = "path segment from " + str(p) + " to " + str(q);
    for (std::size_t j = 0; j < def.walls.size(); ++j) {
      if (points.wall_ok[j] && segment_crosses_wall(def.walls[j], p, q)) {
        out.add(MazeElement::path, i, segment + " crosses wall " + std::to_string(j + 1));
        break;
      }
    }
    for (std::size_t j = 0; j < def.holes.size(); ++j) {
      if (points.hole_ok[j] && distance_to_segment(def.holes[j].centre, p, q) < def.holes[j].radius) {
        out.add(MazeElement::path, i, segment + " runs over hole " + std::to_string(j + 1));
        break;
      }
    }
  }
}

// whether p lies in the closed box from lo to hi
bool in_box(const Vec2& p, const Vec2& lo, const Vec2& hi) {
  return !(p.x() < lo.x() || p.x() > hi.x() || p.y() < lo.y() || p.y() > hi.y());
}

// every area: a one-word name used once, finite ordered corners inside the field, its subgoal and entry inside it
// and clear of holes and walls (so no area lies wholly inside a wall)
void check_areas(const PointChecks& points) {
  ProblemList& out = points.out;
  const MazeDef& def = points.def;
  const bool field_ok = points.field_ok;
  std::set<std::string> area_names;
  for (std::size_t i = 0; i < def.areas.size() && i < MazeLimits::max_areas; ++i) {
    const Area& a = def.areas[i];
    if (a.name.empty() || a.name.find_first_of(" \t\r\n") != std::string::npos) {
      out.add(MazeElement::area, i, "area name must be one word");
    } else if (!area_names.insert(a.name).second) {
      out.add(MazeElement::area, i, "area name '" + a.name + "' is used twice");
    }
    if (!finite(a.min) || !finite(a.max) || !finite(a.subgoal) || (a.entry && !finite(*a.entry))) {
      out.add(MazeElement::area, i, "area corners, subgoal and entry must be finite numbers");
      continue;
    }
    if (!(a.min.x() < a.max.x() && a.min.y() < a.max.y())) {
      out.add(MazeElement::area, i, "area corners must satisfy x0 < x1 and y0 < y1");
      continue;
    }
    if (field_ok && (!inside_field(a.min, def.field) || !inside_field(a.max, def.field))) {
      out.add(MazeElement::area, i, "area '" + a.name + "' reaches outside the playing field");
    }
    if (!in_box(a.subgoal, a.min, a.max)) {
      out.add(MazeElement::area, i, "subgoal " + str(a.subgoal) + " lies outside area '" + a.name + "'");
    } else {
      points.free_point(MazeElement::area, i, "area '" + a.name + "': subgoal", a.subgoal);
    }
    if (a.entry && !in_box(*a.entry, a.min, a.max)) {
      out.add(MazeElement::area, i, "entry " + str(*a.entry) + " lies outside area '" + a.name + "'");
    } else if (a.entry) {
      points.free_point(MazeElement::area, i, "area '" + a.name + "': entry", *a.entry);
    }
  }
}

}  // namespace

std::vector<MazeProblem> find_maze_problems(const MazeDef& def) {
  ProblemList out;
  const bool field_ok = check_outline(out, def);
  const std::vector<bool> wall_ok = check_walls(out, def, field_ok);
  const std::vector<bool> hole_ok = check_holes(out, def, field_ok, wall_ok);
  const PointChecks points{out, def, field_ok, wall_ok, hole_ok};
  points.start();
  if (def.goal) {
    points.free_point(MazeElement::goal, 0, "goal", def.goal->centre);
    check_length(out, MazeElement::goal, 0, "goal radius", def.goal->radius, goal_radius);
  }
  check_path(points);
  check_areas(points);
  return std::move(out.problems);
}

Maze::Maze(MazeDef def) : def_(std::move(def)) {
  const auto problems = find_maze_problems(def_);
  if (!problems.empty()) {
    std::string message = "maze '" + def_.name + "' is invalid:";
    for (const auto& p : problems) message += "\n  " + p.message;
    throw Error(message);
  }
}

namespace {
bool same(const Vec2& a, const Vec2& b) { return a.x() == b.x() && a.y() == b.y(); }
}  // namespace

bool operator==(const MazeDef& l, const MazeDef& r) {
  auto same_walls = [](const Wall& a, const Wall& b) {
    return same(a.a, b.a) && same(a.b, b.b) && a.thickness == b.thickness && a.height == b.height;
  };
  auto same_holes = [](const Hole& a, const Hole& b) { return same(a.centre, b.centre) && a.radius == b.radius; };
  auto same_areas = [](const Area& a, const Area& b) {
    return a.name == b.name && same(a.min, b.min) && same(a.max, b.max) && same(a.subgoal, b.subgoal) &&
           a.entry.has_value() == b.entry.has_value() && (!a.entry || same(*a.entry, *b.entry));
  };
  return l.name == r.name && l.source == r.source && same(l.field, r.field) && l.frame.thickness == r.frame.thickness &&
         l.frame.height == r.frame.height &&
         std::equal(l.walls.begin(), l.walls.end(), r.walls.begin(), r.walls.end(), same_walls) &&
         std::equal(l.holes.begin(), l.holes.end(), r.holes.begin(), r.holes.end(), same_holes) &&
         same(l.start, r.start) && l.goal.has_value() == r.goal.has_value() &&
         (!l.goal || (same(l.goal->centre, r.goal->centre) && l.goal->radius == r.goal->radius)) &&
         std::equal(l.path.begin(), l.path.end(), r.path.begin(), r.path.end(), same) &&
         std::equal(l.areas.begin(), l.areas.end(), r.areas.begin(), r.areas.end(), same_areas);
}

}  // namespace brio
