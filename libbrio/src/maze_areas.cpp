#include "brio/maze_areas.hpp"

#include "brio/error.hpp"
#include "brio/maze_path.hpp"
#include "wall_offset.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <tuple>

namespace brio {

void AreaOptions::validate() const {
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (max_holes < 0 || max_holes > 1000) throw Error("areas: max_holes must be 0 to 1000");
  if (!positive(margin) || margin > 1.0) throw Error("areas: margin must be in (0, 1] m");
  if (!positive(min_margin) || min_margin > margin) throw Error("areas: min_margin must be in (0, margin] m");
  if (!positive(min_length) || min_length > 10.0) throw Error("areas: min_length must be in (0, 10] m");
  if (!positive(max_length) || max_length < min_length) throw Error("areas: max_length must be >= min_length");
  if (!std::isfinite(subgoal_clearance) || subgoal_clearance < 0.0) {
    throw Error("areas: subgoal_clearance must be >= 0 m");
  }
  if (!positive(ball_radius) || ball_radius > 0.1) throw Error("areas: ball_radius must be in (0, 0.1] m");
  if (!positive(resolution) || resolution > 0.01) throw Error("areas: resolution must be in (0, 0.01] m");
}

namespace {

// the field as a grid of cells: where the ball's centre can be, and which hole (if any) swallows it there
class ReachGrid {
public:
  ReachGrid(const Maze& maze, const AreaOptions& o) : res_(o.resolution) {
    nx_ = static_cast<int>(std::ceil(maze.field().x() / res_));
    ny_ = static_cast<int>(std::ceil(maze.field().y() / res_));
    cell_.assign(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_), free_cell);
    // cells are judged by their centres, made conservative by half a cell's diagonal: a cell is blocked only when
    // the ball cannot be anywhere in it, and it lies over a hole when any part of it does
    const double half_cell = 0.5 * std::sqrt(2.0) * res_;
    const double r = o.ball_radius;
    for (int j = 0; j < ny_; ++j) {
      for (int i = 0; i < nx_; ++i) {
        const Vec2 c = centre(i, j);
        auto& v = cell_[index(i, j)];
        const double e = r - half_cell;
        if (c.x() < e || c.y() < e || c.x() > maze.field().x() - e || c.y() > maze.field().y() - e) v = blocked_cell;
        for (const Wall& w : maze.walls()) {
          if (v == blocked_cell) break;
          if (distance_to_wall(w, c) < r - half_cell) v = blocked_cell;
        }
        if (v == blocked_cell) continue;
        for (std::size_t h = 0; h < maze.holes().size(); ++h) {
          if ((maze.holes()[h].centre - c).norm() <= maze.holes()[h].radius + half_cell) v = static_cast<int>(h);
        }
      }
    }
    seen_.assign(cell_.size(), 0);
  }

  // the holes reached by a 4-connected flood from seeds, kept inside [lo, hi]; hole cells end the flood there
  std::vector<int> holes_reached(const std::vector<Vec2>& seeds, const Vec2& lo, const Vec2& hi) {
    ++stamp_;
    const int i0 = std::max(0, cell_x(lo.x())), i1 = std::min(nx_ - 1, cell_x(hi.x()));
    const int j0 = std::max(0, cell_y(lo.y())), j1 = std::min(ny_ - 1, cell_y(hi.y()));
    std::vector<int> holes;
    queue_.clear();
    auto visit = [&](int i, int j) {
      if (i < i0 || i > i1 || j < j0 || j > j1) return;
      const std::size_t k = index(i, j);
      if (seen_[k] == stamp_ || cell_[k] == blocked_cell) return;
      seen_[k] = stamp_;
      if (cell_[k] >= 0) {
        holes.push_back(cell_[k]);
        return;
      }
      queue_.push_back({i, j});
    };
    for (const Vec2& s : seeds) visit(cell_x(s.x()), cell_y(s.y()));
    for (std::size_t q = 0; q < queue_.size(); ++q) {
      const auto [i, j] = queue_[q];
      visit(i + 1, j);
      visit(i - 1, j);
      visit(i, j + 1);
      visit(i, j - 1);
    }
    std::sort(holes.begin(), holes.end());
    holes.erase(std::unique(holes.begin(), holes.end()), holes.end());
    return holes;
  }

private:
  static constexpr int free_cell = -1, blocked_cell = -2;
  Vec2 centre(int i, int j) const { return {(i + 0.5) * res_, (j + 0.5) * res_}; }
  int cell_x(double x) const { return std::clamp(static_cast<int>(std::floor(x / res_)), 0, nx_ - 1); }
  int cell_y(double y) const { return std::clamp(static_cast<int>(std::floor(y / res_)), 0, ny_ - 1); }
  std::size_t index(int i, int j) const {
    return static_cast<std::size_t>(j) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(i);
  }

  double res_;
  int nx_ = 0, ny_ = 0;
  std::vector<int> cell_;
  std::vector<std::uint32_t> seen_;
  std::uint32_t stamp_ = 0;
  std::vector<std::pair<int, int>> queue_;
};

// path points every step (m) over [s0, s1], both ends included
std::vector<Vec2> stretch(const MazePath& path, double s0, double s1, double step) {
  std::vector<Vec2> out;
  const int n = std::max(1, static_cast<int>(std::ceil((s1 - s0) / step)));
  for (int k = 0; k <= n; ++k) out.push_back(path.point_at(s0 + (s1 - s0) * k / n));
  return out;
}

// the rectangle around points, margin wide, kept inside the field
std::pair<Vec2, Vec2> box_around(const std::vector<Vec2>& points, double margin, const Vec2& field) {
  Vec2 lo = points.front(), hi = points.front();
  for (const Vec2& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  lo = (lo - Vec2(margin, margin)).cwiseMax(Vec2::Zero());
  hi = (hi + Vec2(margin, margin)).cwiseMin(field);
  return {lo, hi};
}

// areas are kept to a tenth of a millimetre: points rounded, rectangles rounded inwards (so that they reach no hole
// the unrounded one does not)
// (divided by the whole number of grains per metre, so that the numbers print as short decimals)
constexpr double per_metre = 1e4;
Vec2 rounded(const Vec2& p) {
  return {std::round(p.x() * per_metre) / per_metre, std::round(p.y() * per_metre) / per_metre};
}
std::pair<Vec2, Vec2> rounded_in(const std::pair<Vec2, Vec2>& box) {
  const Vec2 lo(std::ceil(box.first.x() * per_metre) / per_metre, std::ceil(box.first.y() * per_metre) / per_metre);
  const Vec2 hi(std::floor(box.second.x() * per_metre) / per_metre, std::floor(box.second.y() * per_metre) / per_metre);
  return {lo, hi};
}

std::string where(const Vec2& p, double s) {
  std::ostringstream out;
  out << "(" << p.x() << ", " << p.y() << ") m, " << s << " m along the path";
  return out.str();
}

}  // namespace

std::vector<std::vector<int>> reachable_holes(const Maze& maze, const std::vector<Area>& areas,
                                              const AreaOptions& options) {
  options.validate();
  ReachGrid grid(maze, options);
  const MazePath path(maze.path());
  std::vector<std::vector<int>> out;
  for (const Area& area : areas) {
    std::vector<Vec2> seeds;
    if (const auto along = area_stretch(path, area)) {
      seeds = stretch(path, along->first, along->second, options.resolution);
    } else {
      seeds = {area.entry.value_or(area.subgoal), area.subgoal};
    }
    out.push_back(grid.holes_reached(seeds, area.min, area.max));
  }
  return out;
}

std::vector<int> reachable_holes(const Maze& maze, const Area& area, const AreaOptions& options) {
  return reachable_holes(maze, std::vector<Area>{area}, options).front();
}

std::vector<Area> compute_areas(const Maze& maze, const AreaOptions& options) {
  options.validate();
  const MazePath path(maze.path());
  if (path.length() <= 0.0) throw Error("areas: maze '" + maze.name() + "' has no marked path to cut into areas");
  ReachGrid grid(maze, options);
  // candidate subgoals every millimetre along the path
  const double step = 0.001;
  // a subgoal must keep clear of every hole's rim
  auto clear = [&](const Vec2& p) {
    for (const Hole& h : maze.holes()) {
      if ((h.centre - p).norm() < h.radius + options.subgoal_clearance) return false;
    }
    return true;
  };
  auto fits = [&](double s0, double s1, double margin) {
    const auto points = stretch(path, s0, s1, options.resolution);
    const auto [lo, hi] = box_around(points, margin, maze.field());
    return static_cast<int>(grid.holes_reached(points, lo, hi).size()) <= options.max_holes;
  };
  // the cut points: every step along the path where a subgoal keeps clear of the holes, and both ends
  std::vector<double> cuts{0.0};
  for (double s = step; s < path.length(); s += step) {
    if (clear(path.point_at(s))) cuts.push_back(s);
  }
  cuts.push_back(path.length());
  const std::size_t n = cuts.size();
  // reach[i]: the last cut an area from cuts[i] may end at with the narrowest margin. fits is monotone in the end
  // (more path, a larger rectangle) and in the beginning (a later one covers less), so reach never decreases with i
  std::vector<std::size_t> reach(n, 0);
  for (std::size_t i = 0, j = 0; i + 1 < n; ++i) {
    j = std::max(j, i);
    while (j + 1 < n && cuts[j + 1] - cuts[i] <= options.max_length + 1e-12 &&
           fits(cuts[i], cuts[j + 1], options.min_margin))
      ++j;
    reach[i] = j;
  }
  // the fewest areas from each cut to the path's end (backwards); unreachable: n + 1
  const std::size_t none = n + 1;
  std::vector<std::size_t> count(n, none);
  count[n - 1] = 0;
  for (std::size_t i = n - 1; i-- > 0;) {
    for (std::size_t j = i + 1; j <= reach[i]; ++j) {
      if (count[j] != none && (cuts[j] - cuts[i] >= options.min_length || j + 1 == n)) {
        count[i] = std::min(count[i], count[j] + 1);
      }
    }
  }
  if (count[0] == none) {
    // the farthest cut any chain of areas reaches from the start names where the path cannot be cut
    std::vector<bool> reached(n, false);
    reached[0] = true;
    std::size_t far = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (!reached[i]) continue;
      far = i;
      for (std::size_t j = i + 1; j <= reach[i]; ++j) reached[j] = true;
    }
    throw Error("areas: maze '" + maze.name() + "': no stretch of path from " +
                where(path.point_at(cuts[far]), cuts[far]) + " of at least " + std::to_string(options.min_length) +
                " m keeps to " + std::to_string(options.max_holes) + " reachable holes and ends clear of them, even " +
                std::to_string(options.min_margin) + " m around the path");
  }
  std::vector<double> margins;
  for (double m = options.margin; m > options.min_margin + 1e-12; m -= 0.002) margins.push_back(m);
  margins.push_back(options.min_margin);
  std::vector<Area> areas;
  for (std::size_t i = 0; i + 1 < n;) {
    // the longest next area that keeps the count fewest, with the widest margin that fits it
    std::size_t j = reach[i];
    while (count[j] == none || count[j] + 1 != count[i] || (cuts[j] - cuts[i] < options.min_length && j + 1 != n)) --j;
    double margin = options.min_margin;
    for (double m : margins) {
      if (fits(cuts[i], cuts[j], m)) {
        margin = m;
        break;
      }
    }
    auto points = stretch(path, cuts[i], cuts[j], options.resolution);
    Area a;
    a.name = "a" + std::to_string(areas.size() + 1);
    a.entry = areas.empty() ? maze.start() : areas.back().subgoal;
    a.subgoal = j + 1 == n && maze.goal() ? maze.goal()->centre : rounded(path.point_at(cuts[j]));
    points.push_back(*a.entry);
    points.push_back(a.subgoal);
    std::tie(a.min, a.max) = rounded_in(box_around(points, margin, maze.field()));
    areas.push_back(std::move(a));
    i = j;
  }
  if (areas.size() > MazeLimits::max_areas) {
    throw Error("areas: maze '" + maze.name() + "' needs more than " + std::to_string(MazeLimits::max_areas) +
                " areas");
  }
  return areas;
}

namespace {

// true when a wall or the frame touches the ball centred at p (radius r) on its side towards out (a unit axis)
bool pressed_outwards(const Maze& maze, const Vec2& p, double r, const Vec2& out) {
  const double reach = r + wall_touch_distance;
  const double frame_gap = out.x() < 0.0   ? p.x()
                           : out.x() > 0.0 ? maze.field().x() - p.x()
                           : out.y() < 0.0 ? p.y()
                                           : maze.field().y() - p.y();
  if (frame_gap <= reach) return true;
  for (const Wall& w : maze.walls()) {
    const detail::WallOffset o = detail::wall_offset(w, p);
    const double d = o.distance();
    // from the ball towards the wall's nearest point, mostly along out
    if (d > 0.0 && d <= reach && -o.vector().dot(out) >= 0.7 * d) return true;
  }
  return false;
}

}  // namespace

bool area_holds(const Maze& maze, const Area& area, const Vec2& p, double r, double margin, double hold) {
  const Vec2 lo = area.min - Vec2(margin, margin), hi = area.max + Vec2(margin, margin);
  const bool below_x = lo.x() > p.x(), above_x = p.x() > hi.x();
  const bool below_y = lo.y() > p.y(), above_y = p.y() > hi.y();
  if (!below_x && !above_x && !below_y && !above_y) return true;
  if (!(hold > 0.0)) return false;
  if (lo.x() - p.x() > hold || p.x() - hi.x() > hold || lo.y() - p.y() > hold || p.y() - hi.y() > hold) return false;
  if ((below_x || above_x) && !pressed_outwards(maze, p, r, Vec2(below_x ? -1.0 : 1.0, 0.0))) return false;
  if ((below_y || above_y) && !pressed_outwards(maze, p, r, Vec2(0.0, below_y ? -1.0 : 1.0))) return false;
  return true;
}

}  // namespace brio
