#pragma once
/// @file maze.hpp  The immutable maze model: playing field, walls, holes, start, goal, marked path, areas.

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace brio {

/// A point or size on the playing field, in metres, board frame (origin at a field corner, x long side, y short side).
using Vec2 = Eigen::Vector2d;

/// A straight wall: a box whose centreline runs from a to b on the floor (m, board frame), no end caps.
struct Wall {
  Vec2 a{0.0, 0.0};          ///< one end of the centreline (m)
  Vec2 b{0.0, 0.0};          ///< the other end of the centreline (m)
  double thickness = 0.005;  ///< full thickness across the centreline (m)
  double height = 0.012;     ///< height above the floor surface (m)
};

/// A round opening in the floor through which the ball drops.
struct Hole {
  Vec2 centre{0.0, 0.0};   ///< centre on the floor (m, board frame)
  double radius = 0.0075;  ///< radius of the opening (m)
};

/// The finish: the ball has won when its centre is within radius of centre.
struct Goal {
  Vec2 centre{0.0, 0.0};  ///< centre (m, board frame)
  double radius = 0.01;   ///< capture radius (m)
};

/// The outer frame: four walls just outside the playing field.
struct Frame {
  double thickness = 0.010;  ///< thickness of each side (m)
  double height = 0.012;     ///< height above the floor surface (m)
};

/// A learning area: an axis-aligned rectangle of the field with a subgoal the ball should reach.
struct Area {
  std::string name;        ///< unique short name, no spaces
  Vec2 min{0.0, 0.0};      ///< lower-left corner (m, board frame)
  Vec2 max{0.0, 0.0};      ///< upper-right corner (m, board frame)
  Vec2 subgoal{0.0, 0.0};  ///< point to reach inside the rectangle (m, board frame)
  /// Where the ball comes in (m, board frame): the previous area's subgoal or the maze's start; when given and the
  /// maze has a path, the area's stretch of path runs from here to the subgoal.
  std::optional<Vec2> entry;
};

/// Plain, editable description of a maze; validate it by constructing a brio::Maze from it.
struct MazeDef {
  std::string name;          ///< short name, no spaces (e.g. "classic")
  std::string source;        ///< free text: where the geometry comes from
  Vec2 field{0.276, 0.231};  ///< playing field size along x and y (m)
  Frame frame;               ///< the outer frame
  std::vector<Wall> walls;   ///< inner walls
  std::vector<Hole> holes;   ///< holes in the floor
  Vec2 start{0.0, 0.0};      ///< where the ball is placed (m, board frame)
  std::optional<Goal> goal;  ///< the finish, if the maze has one (the two holes task has none)
  std::vector<Vec2> path;    ///< the marked path, ordered waypoints from start to finish (m, board frame)
  std::vector<Area> areas;   ///< optional learning areas
};

/// Upper bounds on element counts that keep a hostile file from exhausting memory.
struct MazeLimits {
  static constexpr std::size_t max_walls = 4096;  ///< inner walls
  static constexpr std::size_t max_holes = 1024;  ///< holes
  static constexpr std::size_t max_path = 8192;   ///< path waypoints
  static constexpr std::size_t max_areas = 256;   ///< areas
  static constexpr double max_field = 10.0;       ///< largest field side (m)
};

/// Which part of a maze a validation problem concerns.
enum class MazeElement { name, field, frame, wall, hole, start, goal, path, area };

/// One reason a MazeDef is not a valid maze; index is the element's position in its list (0 for singletons).
struct MazeProblem {
  MazeElement element;  ///< the kind of element at fault
  std::size_t index;    ///< its index within walls, holes, path or areas
  std::string message;  ///< what is wrong, in words
};

/// Every problem that keeps def from being a valid maze (empty when it is valid).
std::vector<MazeProblem> find_maze_problems(const MazeDef& def);

/// The corners of a wall's footprint on the floor, counter-clockwise (m, board frame).
std::vector<Vec2> wall_corners(const Wall& wall);

/// Distance (m) from point p to a wall's footprint rectangle; 0 inside it.
double distance_to_wall(const Wall& wall, const Vec2& p);

/// A validated, immutable maze; construction throws brio::Error listing every problem.
class Maze {
public:
  /// Validates def and keeps it; throws brio::Error with one line per problem.
  explicit Maze(MazeDef def);

  /// The full description.
  const MazeDef& def() const noexcept { return def_; }
  /// Short name (e.g. "classic").
  const std::string& name() const noexcept { return def_.name; }
  /// Field size along x and y (m).
  const Vec2& field() const noexcept { return def_.field; }
  /// The outer frame.
  const Frame& frame() const noexcept { return def_.frame; }
  /// Inner walls.
  const std::vector<Wall>& walls() const noexcept { return def_.walls; }
  /// Holes.
  const std::vector<Hole>& holes() const noexcept { return def_.holes; }
  /// Start position (m, board frame).
  const Vec2& start() const noexcept { return def_.start; }
  /// The finish, if any.
  const std::optional<Goal>& goal() const noexcept { return def_.goal; }
  /// Marked path waypoints (m, board frame).
  const std::vector<Vec2>& path() const noexcept { return def_.path; }
  /// Learning areas.
  const std::vector<Area>& areas() const noexcept { return def_.areas; }

private:
  MazeDef def_;
};

/// True when a ball of radius r (m) at p (m, board frame) can be put there: it overlaps no wall and not the frame,
/// and its centre is over no hole (what Simulation::reset accepts).
bool ball_fits(const Maze& maze, const Vec2& p, double r);

/// True when two maze descriptions are equal element by element (exact comparison of every number).
bool operator==(const MazeDef& lhs, const MazeDef& rhs);

}  // namespace brio
