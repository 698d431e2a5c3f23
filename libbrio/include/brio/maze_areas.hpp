#pragma once
/// @file maze_areas.hpp  The labyrinth cut into learning areas along its marked path, as the thesis cut it by hand:
/// at most a few holes the ball can reach in each area, ordered from start to goal, each area's subgoal where the
/// next area's stretch of path begins.

#include <brio/maze.hpp>

#include <vector>

namespace brio {

/// How compute_areas cuts a maze.
struct AreaOptions {
  int max_holes = 2;                 ///< most holes the ball can reach inside one area (the thesis: two)
  double margin = 0.02;              ///< the area's rectangle reaches this far around its stretch of path (m)
  double min_margin = 0.008;         ///< where holes crowd the path the margin shrinks, down to this (m)
  double max_length = 0.12;          ///< longest stretch of path one area covers (m)
  double min_length = 0.01;          ///< shortest stretch of path an area may cover before it is refused (m)
  double subgoal_clearance = 0.008;  ///< least distance from a subgoal to a hole's rim (m)
  double ball_radius = 0.00635;      ///< the ball's radius (m): where its centre can go between the walls
  double resolution = 0.0005;        ///< cell size of the reachability grid (m)
  /// Throws brio::Error naming the first invalid field.
  void validate() const;
};

/// An area's holes: those whose opening the ball's centre can reach from the area's stretch of path without
/// crossing a wall or leaving the area's rectangle (0-based hole indices, ascending).
std::vector<int> reachable_holes(const Maze& maze, const Area& area, const AreaOptions& options = {});
/// reachable_holes of each of areas, in order (one reachability grid for all).
std::vector<std::vector<int>> reachable_holes(const Maze& maze, const std::vector<Area>& areas,
                                              const AreaOptions& options = {});

/// Cuts the maze's path into areas; throws brio::Error saying where (the point and arc length along the path) when
/// no stretch of path there keeps to options.max_holes, or when the maze has no path.
std::vector<Area> compute_areas(const Maze& maze, const AreaOptions& options = {});

/// How far from a wall's footprint or the frame a ball's surface may be and still press against it (m).
inline constexpr double wall_touch_distance = 0.0005;

/// True when a ball of radius r (m) centred at p (m, board frame) is in area: inside its rectangle widened by
/// margin (m), or, beyond a side by at most hold (m), pressed against a wall or the frame that lies beyond that side
/// (within wall_touch_distance of it, the wall's nearest point outwards of the ball), so that the wall keeps it in.
bool area_holds(const Maze& maze, const Area& area, const Vec2& p, double r, double margin, double hold);

}  // namespace brio
