#include "maze_editor.hpp"

#include <brio/maze_format.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace brio::view {
namespace {

std::string where(const MazeProblem& p) {
  static const char* names[] = {"name", "field", "frame", "wall", "hole", "start", "goal", "path", "area"};
  const std::size_t k = static_cast<std::size_t>(p.element);
  const bool listed = p.element == MazeElement::wall || p.element == MazeElement::hole ||
                      p.element == MazeElement::path || p.element == MazeElement::area;
  return std::string(names[k]) + (listed ? " " + std::to_string(p.index + 1) : std::string()) + ": " + p.message;
}

double distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double len2 = d.squaredNorm();
  const double u = len2 > 0.0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
  return (a + u * d - p).norm();
}

}  // namespace

MazeEditor::MazeEditor(MazeDef maze, double cell, double hole_radius, double ball_radius)
    : maze_(std::move(maze)), cell_(cell), hole_radius_(hole_radius), ball_radius_(ball_radius) {}

std::pair<int, int> MazeEditor::cell_at(const Vec2& p) const {
  return {static_cast<int>(std::floor(p.x() / cell_)), static_cast<int>(std::floor(p.y() / cell_))};
}

Vec2 MazeEditor::cell_centre(int column, int row) const { return {(column + 0.5) * cell_, (row + 0.5) * cell_}; }

Vec2 MazeEditor::snap(const Vec2& p) const {
  const auto [c, r] = cell_at(p);
  return cell_centre(c, r);
}

std::optional<std::size_t> MazeEditor::wall_block_at(const Vec2& centre) const {
  for (std::size_t k = 0; k < maze_.walls.size(); ++k) {
    const Wall& w = maze_.walls[k];
    if (((w.a + w.b) / 2.0 - centre).norm() < cell_ * 1e-3 && std::abs((w.b - w.a).norm() - cell_) < cell_ * 1e-3 &&
        std::abs(w.thickness - cell_) < cell_ * 1e-3) {
      return k;
    }
  }
  return std::nullopt;
}

EditResult MazeEditor::toggle_wall_cell(int column, int row) {
  const Vec2 c = cell_centre(column, row);
  MazeDef changed = maze_;
  if (const auto k = wall_block_at(c)) {
    changed.walls.erase(changed.walls.begin() + static_cast<std::ptrdiff_t>(*k));
  } else {
    changed.walls.push_back({c - Vec2(cell_ / 2.0, 0.0), c + Vec2(cell_ / 2.0, 0.0), cell_, maze_.frame.height});
  }
  return commit(std::move(changed));
}

EditResult MazeEditor::toggle_hole_cell(int column, int row) {
  const Vec2 c = cell_centre(column, row);
  MazeDef changed = maze_;
  for (std::size_t k = 0; k < maze_.holes.size(); ++k) {
    if ((maze_.holes[k].centre - c).norm() < cell_ / 2.0) {
      changed.holes.erase(changed.holes.begin() + static_cast<std::ptrdiff_t>(k));
      return commit(std::move(changed));
    }
  }
  changed.holes.push_back({c, hole_radius_});
  return commit(std::move(changed));
}

EditResult MazeEditor::add_wall(const Vec2& a, const Vec2& b, double thickness, double height) {
  MazeDef changed = maze_;
  changed.walls.push_back({a, b, thickness, height});
  return commit(std::move(changed));
}

EditResult MazeEditor::add_hole(const Vec2& centre, double radius) {
  MazeDef changed = maze_;
  changed.holes.push_back({centre, radius});
  return commit(std::move(changed));
}

EditResult MazeEditor::move(const Pick& what, const Vec2& delta) {
  MazeDef changed = maze_;
  switch (what.kind) {
    case Pick::Kind::wall:
      changed.walls.at(what.index).a += delta;
      changed.walls.at(what.index).b += delta;
      break;
    case Pick::Kind::hole: changed.holes.at(what.index).centre += delta; break;
    case Pick::Kind::start: changed.start += delta; break;
    case Pick::Kind::goal:
      if (!changed.goal) return "the maze has no goal to move";
      changed.goal->centre += delta;
      break;
    case Pick::Kind::waypoint: changed.path.at(what.index) += delta; break;
    case Pick::Kind::area: {
      Area& a = changed.areas.at(what.index);
      a.min += delta;
      a.max += delta;
      a.subgoal += delta;
      break;
    }
    case Pick::Kind::none: return "nothing is selected";
  }
  return commit(std::move(changed));
}

EditResult MazeEditor::remove(const Pick& what) {
  MazeDef changed = maze_;
  switch (what.kind) {
    case Pick::Kind::wall: changed.walls.erase(changed.walls.begin() + static_cast<std::ptrdiff_t>(what.index)); break;
    case Pick::Kind::hole: changed.holes.erase(changed.holes.begin() + static_cast<std::ptrdiff_t>(what.index)); break;
    case Pick::Kind::goal: changed.goal.reset(); break;
    case Pick::Kind::waypoint:
      changed.path.erase(changed.path.begin() + static_cast<std::ptrdiff_t>(what.index));
      break;
    case Pick::Kind::area: changed.areas.erase(changed.areas.begin() + static_cast<std::ptrdiff_t>(what.index)); break;
    case Pick::Kind::start: return "the start cannot be deleted, only moved";
    case Pick::Kind::none: return "nothing is selected";
  }
  return commit(std::move(changed));
}

EditResult MazeEditor::set_start(const Vec2& p) {
  MazeDef changed = maze_;
  changed.start = p;
  return commit(std::move(changed));
}

EditResult MazeEditor::set_goal(const Vec2& p, double radius) {
  MazeDef changed = maze_;
  changed.goal = Goal{p, radius};
  return commit(std::move(changed));
}

EditResult MazeEditor::add_waypoint(const Vec2& p) {
  MazeDef changed = maze_;
  changed.path.push_back(p);
  return commit(std::move(changed));
}

EditResult MazeEditor::add_area(const std::string& name, const Vec2& corner_a, const Vec2& corner_b) {
  MazeDef changed = maze_;
  Area a;
  a.name = name;
  a.min = corner_a.cwiseMin(corner_b);
  a.max = corner_a.cwiseMax(corner_b);
  a.subgoal = (a.min + a.max) / 2.0;
  changed.areas.push_back(a);
  return commit(std::move(changed));
}

EditResult MazeEditor::set_subgoal(std::size_t area, const Vec2& p) {
  MazeDef changed = maze_;
  changed.areas.at(area).subgoal = p;
  return commit(std::move(changed));
}

Pick MazeEditor::pick(const Vec2& p, double tolerance) const {
  Pick best;
  double nearest = tolerance;
  auto consider = [&](Pick::Kind kind, std::size_t index, double d) {
    if (d < nearest || (d == nearest && best.kind == Pick::Kind::none)) {
      nearest = d;
      best = {kind, index};
    }
  };
  for (std::size_t k = 0; k < maze_.holes.size(); ++k) {
    consider(Pick::Kind::hole, k, std::max(0.0, (maze_.holes[k].centre - p).norm() - maze_.holes[k].radius));
  }
  consider(Pick::Kind::start, 0, (maze_.start - p).norm());
  if (maze_.goal) consider(Pick::Kind::goal, 0, (maze_.goal->centre - p).norm());
  for (std::size_t k = 0; k < maze_.path.size(); ++k) consider(Pick::Kind::waypoint, k, (maze_.path[k] - p).norm());
  if (best.kind != Pick::Kind::none) return best;
  for (std::size_t k = 0; k < maze_.walls.size(); ++k)
    consider(Pick::Kind::wall, k, distance_to_wall(maze_.walls[k], p));
  if (best.kind != Pick::Kind::none) return best;
  for (std::size_t k = 0; k < maze_.areas.size(); ++k) {
    const Area& a = maze_.areas[k];
    const Vec2 corners[4] = {a.min, {a.max.x(), a.min.y()}, a.max, {a.min.x(), a.max.y()}};
    double d = std::numeric_limits<double>::infinity();
    for (int e = 0; e < 4; ++e) d = std::min(d, distance_to_segment(p, corners[e], corners[(e + 1) % 4]));
    consider(Pick::Kind::area, k, d);
  }
  return best;
}

bool MazeEditor::undo() { return step_history(undo_, redo_); }

bool MazeEditor::redo() { return step_history(redo_, undo_); }

bool MazeEditor::step_history(std::vector<MazeDef>& from, std::vector<MazeDef>& to) {
  if (from.empty()) return false;
  to.push_back(std::move(maze_));
  maze_ = std::move(from.back());
  from.pop_back();
  modified_ = true;
  return true;
}

void MazeEditor::save(const std::filesystem::path& path) {
  save_maze(Maze(maze_), path);
  modified_ = false;
}

EditResult MazeEditor::commit(MazeDef changed) {
  const std::vector<MazeProblem> problems = find_maze_problems(changed);
  if (!problems.empty()) return "refused: " + where(problems.front());
  // the ball must fit where it starts (unless it did not before this edit either)
  auto overlapped = [&](const MazeDef& m) -> std::optional<std::size_t> {
    for (std::size_t k = 0; k < m.walls.size(); ++k) {
      if (distance_to_wall(m.walls[k], m.start) < ball_radius_) return k;
    }
    return std::nullopt;
  };
  if (const auto k = overlapped(changed); k && !overlapped(maze_)) {
    return "refused: the ball at the start would overlap wall " + std::to_string(*k + 1);
  }
  undo_.push_back(std::move(maze_));
  redo_.clear();
  maze_ = std::move(changed);
  modified_ = true;
  return std::nullopt;
}

}  // namespace brio::view
