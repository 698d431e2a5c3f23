// the marked path as arc length, the ball's progress along it, and the labyrinth cut into areas: checked against
// hand-made geometry whose answers follow from the layout (a corridor between two walls), and on the built-in boards.
#include "check.hpp"

#include <brio/data_files.hpp>
#include <brio/error.hpp>
#include <brio/maze_areas.hpp>
#include <brio/maze_format.hpp>
#include <brio/maze_path.hpp>

#include <algorithm>
#include <cstdio>
#include <string>

namespace {

using brio::Vec2;

TEST_CASE(path_geometry) {
  // a U: along y = 0 for 0.1 m, up 0.02 m, back 0.1 m along y = 0.02 (0.22 m)
  const brio::MazePath u({{0.0, 0.0}, {0.1, 0.0}, {0.1, 0.02}, {0.0, 0.02}});
  CHECK_NEAR(u.length(), 0.22, 1e-12);
  CHECK((u.point_at(0.05) - Vec2(0.05, 0.0)).norm() < 1e-12);
  CHECK((u.point_at(0.11) - Vec2(0.1, 0.01)).norm() < 1e-12);
  CHECK((u.point_at(0.2) - Vec2(0.02, 0.02)).norm() < 1e-12);
  CHECK((u.point_at(-1.0) - Vec2(0.0, 0.0)).norm() < 1e-12);
  CHECK((u.point_at(9.0) - Vec2(0.0, 0.02)).norm() < 1e-12);
  CHECK((u.tangent_at(0.05) - Vec2(1.0, 0.0)).norm() < 1e-12);
  CHECK((u.tangent_at(0.15) - Vec2(-1.0, 0.0)).norm() < 1e-12);
  // the nearest point of (0.03, 0.013) is on the return leg, 0.19 m along; searched in the first leg only, 0.03 m
  CHECK_NEAR(u.nearest({0.03, 0.013}), 0.19, 1e-12);
  CHECK_NEAR(u.nearest({0.03, 0.013}, 0.0, 0.1), 0.03, 1e-12);
  CHECK(brio::MazePath({{0.1, 0.1}}).length() == 0.0);

  brio::PathProgress p(u);
  p.update({0.0, 0.0});
  // next to the path's far end but at its start: no jump across to the last stretch
  CHECK(p.update({0.01, 0.019}) < 0.1);
  p.reset();
  double last = 0.0;
  bool monotone = true;
  for (int k = 0; k <= 220; ++k) {
    const double s = k * 0.001;
    const Vec2 ball = s <= 0.1 ? Vec2(s, 0.002) : s <= 0.12 ? Vec2(0.098, s - 0.1) : Vec2(0.22 - s, 0.018);
    const double f = p.update(ball);
    monotone = monotone && f >= last;
    last = f;
  }
  CHECK(monotone);
  CHECK(last > 0.97);
}

// a straight corridor along y = 0.05 between walls at y = 0.03 and y = 0.07 (inner faces 0.0325 and 0.0675),
// holes in it at the given x beside the path (y = 0.058: a path may not run over a hole), and one hole behind the
// lower wall at x = 0.1 that the ball cannot reach
brio::MazeDef corridor(const std::vector<double>& hole_x, bool gap_in_lower_wall = false) {
  brio::MazeDef d;
  d.name = "corridor";
  d.field = {0.3, 0.1};
  if (gap_in_lower_wall) {
    d.walls.push_back({{0.0, 0.03}, {0.08, 0.03}, 0.005, 0.012});
    d.walls.push_back({{0.12, 0.03}, {0.3, 0.03}, 0.005, 0.012});
  } else {
    d.walls.push_back({{0.0, 0.03}, {0.3, 0.03}, 0.005, 0.012});
  }
  d.walls.push_back({{0.0, 0.07}, {0.3, 0.07}, 0.005, 0.012});
  for (double x : hole_x) d.holes.push_back({{x, 0.058}, 0.0075});
  d.holes.push_back({{0.1, 0.012}, 0.0075});
  d.start = {0.01, 0.05};
  d.goal = brio::Goal{{0.29, 0.05}, 0.01};
  d.path = {{0.01, 0.05}, {0.29, 0.05}};
  return d;
}

TEST_CASE(reachability) {
  const brio::Maze closed(corridor({0.2}));
  brio::Area all{"all", {0.0, 0.0}, {0.3, 0.1}, {0.25, 0.05}, Vec2(0.01, 0.05)};
  // the corridor's own hole only: the one behind the wall is out of reach
  CHECK(brio::reachable_holes(closed, all) == std::vector<int>{0});
  // a gap in the wall lets the ball reach it
  const brio::Maze open(corridor({0.2}, true));
  CHECK(brio::reachable_holes(open, all) == (std::vector<int>{0, 1}));
  // a rectangle that stops short of a hole does not count it
  brio::Area left{"left", {0.0, 0.0}, {0.15, 0.1}, {0.14, 0.05}, Vec2(0.01, 0.05)};
  CHECK(brio::reachable_holes(closed, left).empty());
}

// the holes of the corridor an area can reach: those whose opening overlaps the area's x range (by the layout)
int corridor_holes(const brio::Maze& m, const brio::Area& a) {
  int n = 0;
  for (std::size_t h = 0; h + 1 < m.holes().size(); ++h) {
    const double x = m.holes()[h].centre.x(), r = m.holes()[h].radius;
    n += x + r > a.min.x() && x - r < a.max.x() ? 1 : 0;
  }
  return n;
}

TEST_CASE(cut_a_corridor) {
  // the path passes over no hole here: holes beside it, alternately above and below the centreline
  brio::MazeDef d = corridor({});
  for (double x : {0.06, 0.09, 0.14, 0.17, 0.22, 0.25}) d.holes.insert(d.holes.begin(), {{x, 0.05}, 0.0075});
  for (std::size_t h = 0; h < 6; ++h) d.holes[h].centre.y() = h % 2 ? 0.0405 : 0.0595;
  d.path = {{0.01, 0.05}, {0.29, 0.05}};
  for (std::size_t h = 0; h < 6; ++h) d.holes[h].radius = 0.004;
  for (int max_holes : {1, 2, 3}) {
    brio::AreaOptions o;
    o.max_holes = max_holes;
    o.subgoal_clearance = 0.004;
    const brio::Maze m(d);
    const auto areas = brio::compute_areas(m, o);
    std::printf("corridor with 6 holes, at most %d per area: %zu areas\n", max_holes, areas.size());
    CHECK(!areas.empty());
    // six holes, at most max_holes each: at least ceil(6 / max_holes) areas
    CHECK(static_cast<int>(areas.size()) >= (6 + max_holes - 1) / max_holes);
    for (std::size_t k = 0; k < areas.size(); ++k) {
      const brio::Area& a = areas[k];
      CHECK(corridor_holes(m, a) <= max_holes);
      CHECK(a.entry.has_value());
      CHECK(a.min.x() <= a.subgoal.x() && a.subgoal.x() <= a.max.x());
      CHECK(a.min.x() <= a.entry->x() && a.entry->x() <= a.max.x());
      // each area begins where the previous one's subgoal lies, the first at the start, the last ends at the goal
      CHECK(k == 0 ? (*a.entry - m.start()).norm() < 1e-9 : (*a.entry - areas[k - 1].subgoal).norm() < 1e-12);
      CHECK(k + 1 < areas.size() || (a.subgoal - m.goal()->centre).norm() < 1e-12);
      // subgoals keep clear of the holes' rims
      for (const auto& h : m.holes()) CHECK((h.centre - a.subgoal).norm() >= h.radius + o.subgoal_clearance - 1e-9);
      // and the rectangle holds the ball around its stretch of path (at least the narrowest margin)
      CHECK(a.min.y() <= 0.05 - o.min_margin + 1e-9 && a.max.y() >= 0.05 + o.min_margin - 1e-9);
    }
    // the maze with its areas is a valid maze that reads back equal
    brio::MazeDef with = d;
    with.areas = areas;
    const brio::Maze w(with);
    CHECK(brio::parse_maze(brio::format_maze(w), "areas").def() == with);
  }
  // three holes within a centimetre of one point of the path: no area there keeps to two
  brio::MazeDef crowded = corridor({});
  crowded.holes = {{{0.15, 0.0405}, 0.004}, {{0.155, 0.0595}, 0.004}, {{0.16, 0.0405}, 0.004}};
  bool named = false;
  try {
    brio::compute_areas(brio::Maze(crowded));
  } catch (const brio::Error& e) {
    named = std::string(e.what()).find("m along the path") != std::string::npos;
  }
  CHECK(named);
  brio::MazeDef pathless = corridor({});
  pathless.path.clear();
  CHECK_THROWS(brio::Error, brio::compute_areas(brio::Maze(pathless)));
  brio::AreaOptions bad;
  bad.min_margin = 0.05;
  CHECK_THROWS(brio::Error, bad.validate());
}

TEST_CASE(built_in_boards) {
  for (const char* name : {"classic", "medium", "easy"}) {
    const brio::Maze m = brio::load_maze(brio::resolve_maze_path(name));
    std::printf("%s ships %zu areas\n", name, m.areas().size());
    CHECK(m.areas().size() >= 2);
    const brio::MazePath path(m.path());
    double covered = 0.0;
    const auto holes = brio::reachable_holes(m, m.areas());
    for (std::size_t k = 0; k < m.areas().size(); ++k) {
      const brio::Area& a = m.areas()[k];
      CHECK(holes[k].size() <= 2);
      CHECK(a.entry.has_value());
      if (!a.entry) continue;
      CHECK(k == 0 ? (*a.entry - m.start()).norm() < 1e-9 : (*a.entry - m.areas()[k - 1].subgoal).norm() < 1e-12);
      const double from = path.nearest(*a.entry), to = path.nearest(a.subgoal, from, path.length());
      CHECK(std::abs(from - covered) < 1e-3);
      covered = to;
    }
    // the areas run the whole path, the last one to the goal
    CHECK(std::abs(covered - path.length()) < 2e-3);
    CHECK(m.goal() && (m.areas().back().subgoal - m.goal()->centre).norm() < 1e-9);
    // and the project's subdivision gives them again (the files are its output, rounded to 0.1 mm)
    const auto again = brio::compute_areas(m);
    CHECK(again.size() == m.areas().size());
    for (std::size_t k = 0; k < std::min(again.size(), m.areas().size()); ++k) {
      CHECK((again[k].subgoal - m.areas()[k].subgoal).norm() < 1e-9);
    }
  }
}

}  // namespace

// a ball against a wall just beyond its area's side is held in by it; anywhere else beyond the side it has left
TEST_CASE(walls_hold_the_ball_in) {
  const double r = 0.00635;
  const brio::Maze m(corridor({}));
  const brio::Maze gap(corridor({}, true));
  brio::Area a{"a", {0.008, 0.04}, {0.2, 0.06}, {0.19, 0.05}, std::nullopt};
  // the lower wall's upper face is at y = 0.0325: a ball touching it has its centre r above, 1.15 mm below the side
  const double touching = 0.0325 + r;
  CHECK(brio::area_holds(m, a, {0.05, 0.05}, r, 0.0, 0.0));
  CHECK(!brio::area_holds(m, a, {0.05, touching}, r, 0.0, 0.0));
  CHECK(brio::area_holds(m, a, {0.05, touching}, r, 0.0, 0.003));
  CHECK(brio::area_holds(m, a, {0.05, touching + 0.0004}, r, 0.0, 0.003));
  // not pressed against it: a millimetre off the wall, or over the gap in it
  CHECK(!brio::area_holds(m, a, {0.05, touching + 0.0007}, r, 0.0, 0.003));
  CHECK(!brio::area_holds(gap, a, {0.1, touching}, r, 0.0, 0.003));
  CHECK(brio::area_holds(gap, a, {0.06, touching}, r, 0.0, 0.003));
  // further beyond the side than the hold
  CHECK(!brio::area_holds(m, a, {0.05, touching}, r, 0.0, 0.001));
  // the margin widens the rectangle itself
  CHECK(brio::area_holds(m, a, {0.05, touching}, r, 0.0012, 0.0));
  // beyond the left side (x = 0.008) the frame holds a ball that touches it (centre at x = r), not one that does not
  CHECK(brio::area_holds(m, a, {r, 0.05}, r, 0.0, 0.003));
  CHECK(!brio::area_holds(m, a, {r + 0.001, 0.05}, r, 0.0, 0.003));
  // a wall that touches the ball across the other axis does not hold it beyond this side
  brio::Area right{"b", {0.1, 0.04}, {0.2, 0.06}, {0.19, 0.05}, std::nullopt};
  CHECK(!brio::area_holds(m, right, {0.099, touching + 0.002}, r, 0.0, 0.003));
  CHECK(!brio::area_holds(m, right, {0.099, touching}, r, 0.0, 0.003));
  // beyond two sides at a corner, each must be held
  brio::Area corner{"c", {0.1, 0.04}, {0.2, 0.06}, {0.19, 0.05}, std::nullopt};
  CHECK(!brio::area_holds(m, corner, {0.0995, touching}, r, 0.0, 0.003));
  CHECK(brio::area_holds(m, corner, {0.1, touching}, r, 0.0, 0.003));
}

TEST_MAIN("test_maze_areas")
