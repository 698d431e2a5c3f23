#pragma once
// the editor's model: a maze description under edit, changed only by edits that keep it a valid maze, with undo
// and redo; cell edits work on a square grid over the field as in the thesis's editor; no GL, so tests drive it

#include <brio/maze.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace brio::view {

// what an edit did: nullopt on success, else why it was refused (the maze is unchanged)
using EditResult = std::optional<std::string>;

// which element a point picks, for select, drag and delete
struct Pick {
  enum class Kind { none, wall, hole, start, goal, waypoint, area } kind = Kind::none;
  std::size_t index = 0;
};

class MazeEditor {
public:
  // edits a copy of maze; cell is the grid pitch (m), hole_radius the radius of holes placed on cells (m)
  explicit MazeEditor(MazeDef maze, double cell = 0.005, double hole_radius = 0.0075, double ball_radius = 0.00635);

  const MazeDef& maze() const noexcept { return maze_; }
  double cell() const noexcept { return cell_; }
  // grid cell (column, row) holding a point (m, board frame), and a cell's centre
  std::pair<int, int> cell_at(const Vec2& p) const;
  Vec2 cell_centre(int column, int row) const;
  // a point snapped to the nearest cell centre
  Vec2 snap(const Vec2& p) const;

  // whether the cell holds a wall block placed by toggle_wall_cell
  bool wall_cell_at(int column, int row) const { return wall_block_at(cell_centre(column, row)).has_value(); }
  // the thesis's cell edits: a square wall block the size of a cell, or a hole centred on the cell, toggled
  EditResult toggle_wall_cell(int column, int row);
  EditResult toggle_hole_cell(int column, int row);
  // free edits
  EditResult add_wall(const Vec2& a, const Vec2& b, double thickness = 0.005, double height = 0.012);
  EditResult add_hole(const Vec2& centre, double radius);
  EditResult move(const Pick& what, const Vec2& delta);  // walls, holes, start, goal, waypoints, areas
  EditResult remove(const Pick& what);                   // walls, holes, goal, waypoints, areas
  EditResult set_start(const Vec2& p);
  EditResult set_goal(const Vec2& p, double radius = 0.01);
  EditResult add_waypoint(const Vec2& p);  // appended at the path's end
  EditResult add_area(const std::string& name, const Vec2& corner_a, const Vec2& corner_b);
  EditResult set_subgoal(std::size_t area, const Vec2& p);

  // the element nearest p within tolerance (m): holes, the start and goal, waypoints, walls, then areas
  Pick pick(const Vec2& p, double tolerance = 0.004) const;

  bool undo();
  bool redo();
  bool can_undo() const noexcept { return !undo_.empty(); }
  bool can_redo() const noexcept { return !redo_.empty(); }
  // edits since the last save
  bool modified() const noexcept { return modified_; }
  // writes the maze file atomically; throws brio::Error naming the file
  void save(const std::filesystem::path& path);

private:
  // applies a changed copy if it is a valid maze, else refuses with the first problem
  EditResult commit(MazeDef changed);
  std::optional<std::size_t> wall_block_at(const Vec2& centre) const;
  // moves the maze onto `to` and takes the last state of `from` (undo and redo, mirrored)
  bool step_history(std::vector<MazeDef>& from, std::vector<MazeDef>& to);

  MazeDef maze_;
  double cell_, hole_radius_, ball_radius_;
  std::vector<MazeDef> undo_, redo_;
  bool modified_ = false;
};

}  // namespace brio::view
