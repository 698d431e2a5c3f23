#pragma once
/// @file data_files.hpp  Finding the shipped data: built-in mazes and the board URDF.

#include <brio/maze.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace brio {

/// The folder holding brio's shipped data (mazes/, brio_board.urdf): $BRIO_DATA_DIR, else the installed
/// share/brio, else the source tree's data folder; throws brio::Error when none exists.
std::filesystem::path data_directory();

/// Names of the built-in mazes, in a fixed order: classic, medium, easy, two-holes.
const std::vector<std::string>& builtin_maze_names();

/// The file a maze argument refers to: an existing path is a path, otherwise a built-in name; throws brio::Error.
std::filesystem::path resolve_maze_path(const std::string& path_or_name);

/// Loads a maze given as a path or a built-in name; throws brio::Error or brio::ParseError.
Maze load_maze_by_name(const std::string& path_or_name);

/// The path of the shipped board mechanism description (share/brio/brio_board.urdf).
std::filesystem::path default_board_urdf_path();

/// Names of the shipped mechanisms, in a fixed order: thesis (the default), real.
const std::vector<std::string>& builtin_mechanism_names();

/// The URDF a mechanism argument refers to: empty for the default (thesis), an existing path is a path, otherwise a
/// built-in name (thesis: brio_board.urdf, the thesis's +-3 deg; real: brio_board_real.urdf, the real board's
/// range and servos); throws brio::Error naming the argument otherwise.
std::filesystem::path resolve_mechanism_path(const std::string& path_or_name);

}  // namespace brio
